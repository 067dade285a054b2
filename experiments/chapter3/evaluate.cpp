#include "experiments/chapter3/evaluate.h"

#include <algorithm>

#include "core/eval/accuracy.h"
#include "core/eval/imageclef_score.h"
#include "core/eval/selection.h"
#include "core/learn/chi2.h"
#include "core/learn/combination.h"
#include "core/learn/oisvm_online.h"
#include "core/learn/serialize.h"
#include "core/util/hash.h"
#include "core/util/parallel.h"
#include "core/util/timer.h"

namespace hribench::exp::ch3 {

namespace {
// The evaluation stages and their code versions (StageVersion). ch3_continual is at 2: version 1
// (branch issue-19's) held its times in the data.
const StageVersion kSingleStage{"ch3_single", "1"};
const StageVersion kDlcStage{"ch3_dlc", "1"};
const StageVersion kContinualStage{"ch3_continual", "2"};
}  // namespace

StageSpec EvalKeys::Spec(const StageVersion& stage, std::vector<std::string> input_hashes) const {
  const ClassifierOptions& co = classifier;
  StageSpec spec{stage.name,
                 {{"classifier", Value(co.Name())},
                  {"c", Value(co.svm.c)},
                  {"epsilon", Value(co.svm.epsilon)},
                  {"shrinking", Value(co.svm.shrinking)},
                  {"eta", Value(co.oisvm() ? co.oisvm_options.eta : 0.0)},
                  {"max_newton", Value(static_cast<int64_t>(co.oisvm_options.max_newton))}},
                 std::move(input_hashes),
                 stage.version};
  spec.input_hashes.push_back(inputs);
  return spec;
}

EvalKeys MakeEvalKeys(const Chapter3Options& o, const FrameSet& frames) {
  EvalKeys k;
  k.classifier = o.classifier;
  std::string b = StrCat("folds ", o.folds.num_folds, "\n");
  for (size_t i = 0; i < frames.ntr(); ++i)
    b += StrCat(frames.y_train[i], ":", frames.folds[i], " ");
  for (const auto& y : frames.y_test) {
    b += "\ntest";
    for (int v : y) b += StrCat(" ", v);
  }
  b += StrCat("\nclasses ", frames.classes);
  k.inputs = Sha256Hex(b);
  return k;
}

ImageClefScores Score(const Evaluation& e, const FrameSet& frames, size_t t,
                      const eval::MarginThresholdOptions& threshold) {
  // margins is column-major; PredictWithThreshold wants row-major.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = e.margins;
  const std::vector<double> m(r.data(), r.data() + r.size());
  const auto all = eval::ComputeImageClefScore(e.predicted, frames.y_test[t]);
  const auto thr = eval::ComputeImageClefScore(
      eval::PredictWithThreshold(m, frames.classes, threshold), frames.y_test[t]);
  return {all.score, thr.score, thr.unclassified};
}

SingleOutcome EvaluateSingles(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                              const Histograms& hist, const EvalKeys& keys) {
  const int threads = std::max(1, ctx.threads());
  const auto& specs = hist.specs;
  const int nf = o.folds.num_folds;
  SingleOutcome out;
  out.evals.resize(specs.size());
  out.models.resize(specs.size());
  size_t dist_bytes = 0;  // one descriptor's float matrices (for the memory estimate in the log)
  Timer phase;
  for (size_t s = 0; s < specs.size(); ++s) {
    phase.Restart();
    // Stage "ch3_single": fold accuracies, test margins and the model trained on training1-3.
    StageSpec spec = keys.Spec(kSingleStage, {hist.hash[s]});
    spec.params["descriptor"] = Value(specs[s].Name());
    double secs_dist = 0;
    const Artifact art = ctx.Stage(spec, [&] {
      DistPair d = Distances(ctx, hist, s, frames.ntr());
      dist_bytes = d.bytes();
      secs_dist = phase.Seconds();
      const std::vector<double> cv = CrossValidate(d.train, frames.y_train, frames.folds, nf,
                                                   frames.classes, keys.classifier, threads);
      Matrix dtr = d.train.cast<double>();
      d.train = FeatureMatrix();
      Matrix dte = d.test.cast<double>();
      d.test = FeatureMatrix();
      TrainedModel m;
      const std::vector<Evaluation> ev =
          TrainTestBlocks(std::move(dtr), std::move(dte), frames.y_train, frames.y_test,
                          frames.classes, keys.classifier, &m);
      return PackEvaluations(ev, {PackDoubles(cv), PackModel(m)});
    });
    std::vector<std::string> extra;
    out.evals[s] = UnpackEvaluations(art.data, frames.y_test, 2, &extra);
    const std::vector<double> acc = UnpackDoubles(extra[0], static_cast<size_t>(nf));
    out.models[s] = UnpackModel(extra[1]);
    out.distance_s += secs_dist;
    const eval::MeanStd ms = eval::ComputeMeanStd(acc);
    DescriptorResult r;
    r.name = specs[s].Name();
    r.modality = kTypes[specs[s].type];
    r.dictionary_size = specs[s].dict;
    r.level = specs[s].pyr.level;
    r.division = specs[s].Division();
    r.size = specs[s].size();
    r.cv_mean = ms.mean;
    r.cv_std = ms.std;
    r.cv_folds = acc;
    for (size_t t = 0; t < frames.tests.size(); ++t)
      r.test.push_back({out.evals[s][t].accuracy, Score(out.evals[s][t], frames, t, o.score)});
    out.results.push_back(std::move(r));
    ctx.Log(StrCat("descriptor ", s + 1, "/", specs.size(), " ", specs[s].Name(), ": cv ", ms.mean,
                   " +- ", ms.std,
                   art.reused ? " (cached)"
                              : StrCat(" (", secs_dist, " s distances, ",
                                       phase.Seconds() - secs_dist, " s SVMs)")));
    out.svm_s += phase.Seconds() - secs_dist;
  }
  ctx.Log(StrCat("chapter3: one descriptor's distance matrices take ", dist_bytes / 1048576.0,
                 " MiB as float (", 2 * dist_bytes / 1048576.0, " MiB as double); ", specs.size(),
                 " descriptors are streamed one at a time instead of held together"));
  return out;
}

std::string Selection::IdOf(size_t descriptor) const {
  for (const auto& s : selected)
    if (s.descriptor == descriptor) return s.id;
  return "";
}

Selection SelectDescriptors(const Chapter3Options& o, const Histograms& hist,
                            const std::vector<DescriptorResult>& singles) {
  const auto& specs = hist.specs;
  std::vector<eval::SelectionCandidate> cands;
  for (size_t s = 0; s < specs.size(); ++s)
    cands.push_back({specs[s].Name(), kTypes[specs[s].type], static_cast<double>(specs[s].size()),
                     singles[s].cv_mean});
  Selection out;
  for (const auto& s : eval::SelectDescriptors(cands, o.selection)) {
    auto& list = specs[s.index].type == 0 ? out.visual : out.depth;
    list.push_back(s.index);
    out.selected.push_back(
        {StrCat(specs[s.index].type == 0 ? "V" : "D", list.size()), s.index, s.interval, s.weight});
  }
  return out;
}

const DistPair& DlcEvaluator::Parent(size_t a) {
  if (held_ != a) parent_ = Distances(ctx_, hist_, a, frames_.ntr()), held_ = a;
  return parent_;
}

std::vector<std::vector<Evaluation>> DlcEvaluator::EvaluateAll(
    const std::vector<std::pair<size_t, size_t>>& pairs, int workers) {
  std::vector<std::vector<Evaluation>> out(pairs.size());
  const size_t w = std::min(pairs.size(), static_cast<size_t>(std::max(1, workers)));
  if (w <= 1) {
    for (size_t p = 0; p < pairs.size(); ++p)
      out[p] = Evaluate(pairs[p].first, pairs[p].second, nullptr);
    return out;
  }
  // One pair per thread instead of one pair on all threads: a pair's SVMs are 9 binary problems
  // (5 + 4 on 2 threads) between single-threaded steps (cache read, kernel, margins).
  EvalKeys one = keys_;
  one.classifier.svm.threads = 1;
  ParallelFor(w, static_cast<int>(w), [&](size_t k) {
    DlcEvaluator local(ctx_, frames_, hist_, one);
    for (size_t p = k * pairs.size() / w; p < (k + 1) * pairs.size() / w; ++p) {
      out[p] = local.Evaluate(pairs[p].first, pairs[p].second, nullptr);
      ctx_.Log(StrCat("DLC pair ", p + 1, "/", pairs.size(), " done (worker ", k + 1, "/", w, ")"));
    }
  });
  return out;
}

void DlcEvaluator::DropParent() { parent_ = DistPair(), held_ = hist_.specs.size(); }

std::vector<Evaluation> DlcEvaluator::Evaluate(size_t a, size_t b, TrainedModel* model) {
  StageSpec spec = keys_.Spec(kDlcStage, {hist_.hash[a], hist_.hash[b]});
  spec.params["a"] = Value(hist_.specs[a].Name());
  spec.params["b"] = Value(hist_.specs[b].Name());
  const Artifact art = ctx_.Stage(spec, [&] {
    const DistPair& pa = Parent(a);
    Matrix dtr, dte;
    {
      const DistPair db = Distances(ctx_, hist_, b, frames_.ntr());
      dtr = pa.train.cast<double>() + db.train.cast<double>();
      dte = pa.test.cast<double>() + db.test.cast<double>();
    }
    TrainedModel m;
    const std::vector<Evaluation> ev =
        TrainTestBlocks(std::move(dtr), std::move(dte), frames_.y_train, frames_.y_test,
                        frames_.classes, keys_.classifier, &m);
    return PackEvaluations(ev, {PackModel(m)});
  });
  std::vector<std::string> extra;
  std::vector<Evaluation> ev = UnpackEvaluations(art.data, frames_.y_test, 1, &extra);
  if (model) *model = UnpackModel(extra[0]);
  return ev;
}

std::vector<CombinationResult> EvaluateCombinations(JobContext& ctx, const Chapter3Options& o,
                                                    const FrameSet& frames, const Histograms& hist,
                                                    const SingleOutcome& singles,
                                                    const Selection& selection, DlcEvaluator& dlc) {
  const auto& sel_v = selection.visual;
  const auto& sel_d = selection.depth;
  std::vector<std::pair<size_t, size_t>> pairs;
  std::vector<std::string> kinds;
  for (size_t i = 0; i < sel_v.size(); ++i)
    for (size_t j = i + 1; j < sel_v.size(); ++j)
      pairs.push_back({sel_v[i], sel_v[j]}), kinds.push_back("visual_visual");
  for (size_t i = 0; i < sel_d.size(); ++i)
    for (size_t j = i + 1; j < sel_d.size(); ++j)
      pairs.push_back({sel_d[i], sel_d[j]}), kinds.push_back("depth_depth");
  for (size_t dd : sel_d)
    for (size_t vv : sel_v) pairs.push_back({dd, vv}), kinds.push_back("depth_visual");
  std::vector<CombinationResult> out(pairs.size());
  const std::vector<std::vector<Evaluation>> all_dlcs =
      dlc.EvaluateAll(pairs, std::max(1, ctx.threads()));
  for (size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    CombinationResult& c = out[p];
    c.kind = kinds[p];
    c.a = selection.IdOf(a);
    c.b = selection.IdOf(b);
    c.size_a = hist.specs[a].size();
    c.size_b = hist.specs[b].size();
    const std::vector<Evaluation>& dlcs = all_dlcs[p];
    for (size_t t = 0; t < frames.tests.size(); ++t) {
      const auto& sa = singles.evals[a][t];
      const auto& sb = singles.evals[b][t];
      const Matrix clc_m = learn::ClcMargins({&sa.margins, &sb.margins});
      const double clc = 100.0 * eval::Accuracy(learn::ArgMaxRows(clc_m), frames.y_test[t]);
      c.test.push_back(
          {sa.accuracy, sb.accuracy, clc, dlcs[t].accuracy, Score(dlcs[t], frames, t, o.score)});
    }
    ctx.Log(
        StrCat("combination ", p + 1, "/", pairs.size(), " ", c.a, "+", c.b, " (", kinds[p], ")"));
  }
  dlc.DropParent();
  return out;
}

std::optional<ContinualResult> EvaluateContinual(JobContext& ctx, const Chapter3Options& o,
                                                 const FrameSet& frames, const Histograms& hist,
                                                 const EvalKeys& keys,
                                                 const std::vector<DescriptorResult>& singles) {
  if (!keys.classifier.online() || singles.empty()) return std::nullopt;
  const int threads = std::max(1, ctx.threads());
  size_t best = 0;
  for (size_t s = 1; s < singles.size(); ++s)
    if (singles[s].cv_mean > singles[best].cv_mean) best = s;
  // Training frames are contiguous per sequence, in the order of dataset.training.
  std::vector<size_t> seq_end;
  for (size_t i = 0; i < frames.ntr(); ++i) {
    HRIBENCH_CHECK(i == 0 || frames.train[i].seq_index >= frames.train[i - 1].seq_index);
    if (i + 1 == frames.ntr() || frames.train[i + 1].seq_index != frames.train[i].seq_index)
      seq_end.push_back(i + 1);
  }
  const size_t nt = frames.tests.size(), steps = seq_end.size(), cols = 3 + 3 * nt;
  StageSpec spec = keys.Spec(kContinualStage, {hist.hash[best]});
  spec.params["descriptor"] = Value(hist.specs[best].Name());
  const Artifact art = ctx.Stage(
      spec, std::function<StageOutput()>([&] {
        Matrix k, kt;
        {
          const DistPair d = Distances(ctx, hist, best, frames.ntr());
          k = d.train.cast<double>();
          kt = d.test.cast<double>();
        }
        const double a = learn::MeanPairDistance(k);
        learn::ExpChi2KernelInPlace(&k, a > 0 ? a : 1.0);
        learn::ExpChi2KernelInPlace(&kt, a > 0 ? a : 1.0);
        learn::OnlineOisvm online(frames.classes, OnlineOptions(keys.classifier, threads));
        auto kernel = [&](int i, int j) { return k(i, j); };
        auto accuracies = [&](const Matrix& margins, Eigen::Index row, Matrix* table, size_t col0) {
          Eigen::Index off = 0;
          for (size_t t = 0; t < nt; ++t) {
            const auto rows = static_cast<Eigen::Index>(frames.y_test[t].size());
            (*table)(row, static_cast<Eigen::Index>(col0 + t)) =
                100.0 *
                eval::Accuracy(learn::ArgMaxRows(margins.middleRows(off, rows)), frames.y_test[t]);
            off += rows;
          }
        };
        Matrix table(static_cast<Eigen::Index>(steps), static_cast<Eigen::Index>(cols));
        StageOutput out;
        size_t begin = 0;
        for (size_t q = 0; q < steps; ++q) {
          const auto row = static_cast<Eigen::Index>(q);
          Timer tu;
          for (size_t i = begin; i < seq_end[q]; ++i) online.Add(frames.y_train[i], kernel);
          out.timings.push_back(tu.Seconds());
          begin = seq_end[q];
          table(row, 0) = static_cast<double>(seq_end[q]);
          table(row, 1) = static_cast<double>(online.basis().size());
          accuracies(online.Margins(kt), row, &table, 3);
          learn::OnlineOisvm refitted = online;
          Timer tr;
          refitted.Refit();
          out.timings.push_back(tr.Seconds());
          accuracies(refitted.Margins(kt), row, &table, 3 + nt);
          const auto n = static_cast<Eigen::Index>(seq_end[q]);
          const std::vector<int> y(frames.y_train.begin(), frames.y_train.begin() + n);
          Timer tb;
          const learn::OneVsAllOisvm batch = learn::OneVsAllOisvm::Train(
              k.topLeftCorner(n, n), y, frames.classes, keys.classifier.oisvm_options);
          out.timings.push_back(tb.Seconds());
          table(row, 2) = static_cast<double>(batch.basis().size());
          accuracies(batch.Margins(kt.leftCols(n)), row, &table, 3 + 2 * nt);
        }
        out.data = learn::SerializeMatrix(table);
        return out;
      }));
  const Matrix table = learn::DeserializeMatrix(art.data);
  if (table.rows() != static_cast<Eigen::Index>(steps) ||
      table.cols() != static_cast<Eigen::Index>(cols))
    throw Error(StrCat("chapter3: malformed ch3_continual artifact (", table.rows(), " x ",
                       table.cols(), ", expected ", steps, " x ", cols, ")"));
  ContinualResult c;
  c.descriptor = hist.specs[best].Name();
  for (size_t q = 0; q < steps; ++q) {
    const auto row = static_cast<Eigen::Index>(q);
    ContinualStep st;
    st.after = o.training.at(static_cast<size_t>(frames.train[seq_end[q] - 1].seq_index));
    st.frames = static_cast<int>(table(row, 0));
    st.basis = static_cast<int>(table(row, 1));
    st.batch_basis = static_cast<int>(table(row, 2));
    if (art.timings.size() == 3 * steps) {
      st.update_s = art.timings[3 * q];
      st.refit_s = art.timings[3 * q + 1];
      st.batch_retrain_s = art.timings[3 * q + 2];
    }
    for (size_t t = 0; t < nt; ++t) {
      const auto c0 = static_cast<Eigen::Index>(3 + t);
      st.online.push_back(table(row, c0));
      st.refit.push_back(table(row, c0 + static_cast<Eigen::Index>(nt)));
      st.batch.push_back(table(row, c0 + static_cast<Eigen::Index>(2 * nt)));
    }
    c.steps.push_back(std::move(st));
  }
  ctx.Log(StrCat("continual learning on ", c.descriptor, ": ", steps, " training sequences",
                 art.reused ? " (cached)" : ""));
  return c;
}

}  // namespace hribench::exp::ch3
