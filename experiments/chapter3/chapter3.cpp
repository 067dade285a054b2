// Experiment "chapter3": thesis section 3.1 on RobotVision@ImageCLEF-2012-layout data (synthetic by
// default, the real dataset when dataset.root points at it).
//
// One job runs the whole section for one setting of the SIFT/dictionary/SVM parameters:
//  1. dense SIFT of every visual and depth frame (core/image/dsift.h) -> visual words for each
//     dictionary |D| (k-means on descriptors sampled from the training frames); stages "ch3_dict"
//     (one per |D| and image type) and "ch3_words" (per frame and image type) are cached;
//  2. the 21 spatial-pyramid descriptors per image type (|D| x L x S, only level-L grids, Eq. 3.3),
//     cached per descriptor (stage "ch3_hist": a resumed run does not read the words);
//  3. chi2 distance matrices per descriptor (stage "ch3_dist": training x training and
//     test x training, float), exp-chi2 kernel with A = mean training chi2. Streamed: one
//     descriptor's matrices at a time (steps 4 and 6 read them from the stage), so memory does not
//     grow with the 42 descriptors (full profile: 368 MiB each as float);
//  4. 10-fold block cross-validation over training1-3 (same folds for all descriptors): Table 3.3;
//  5. selection rule (Eq. 3.4, Algorithm 1 in the prose's reading): Table 3.4;
//  6. every pair of selected descriptors, same source and across sources, DLC (summed chi2 =
//     chi2 of the concatenation, one SVM) and CLC (sum of the parents' one-vs-all margins), trained
//     on training1-3 and tested on test1 and test2: Tables 3.5, 3.6, 3.7, 3.8;
//  7. PCA of the 42 descriptors concatenated, k in params.pca.dims, fitted on training data; PCA
//     features can be negative, so they are classified with the Gaussian kernel
//     exp(-||x-y||^2 / A) (A = mean training squared distance) instead of exp-chi2: Figs. 3.5, 3.6;
//  8. ImageCLEF score on test1 (all frames classified, and with a margin threshold): Fig. 3.8;
//  9. per-frame phase times and the |x| = 800 DLC frame time on this machine: Tables 3.1, 3.2.
// Every SVM evaluation is a stage too ("ch3_single" per descriptor: fold accuracies, test margins
// and model; "ch3_dlc" per pair; "ch3_pca_fold" per fold and "ch3_pca_test"), so a killed run
// resumes after the last finished evaluation; the job log (flushed per line, with elapsed seconds)
// shows "descriptor i/42", "combination i/N" and "PCA fold i/10" as they finish.
// The thesis used online independent SVMs; libsvm's C-SVC is the default classifier,
// params.classifier = oisvm selects the batch OISVM (core/learn/oisvm.h) and oisvm_online the
// incremental one (core/learn/oisvm_online.h: frames offered one by one in training order, then
// Refit), which also learns the training sequences one after the other (stage "ch3_continual",
// table_continuous_learning; evaluate.h).
//
// The steps live in stage modules joined by one options struct (options.h, bound once to the
// config keys) and one typed result (result.h, the job's JSON record):
//   frames.h     step 0: frame lists, labels, image hashes, block folds
//   words.h      steps 1-2: dictionaries, words, spatial-pyramid histograms
//   distances.h  step 3: chi2 distance matrices, streamed per descriptor
//   classify.h   SVM/OISVM on precomputed kernels, CV, model and evaluation codecs
//   evaluate.h   steps 4-6, 8: single descriptors, selection, DLC/CLC, ImageCLEF score
//   pca_stage.h  step 7
//   timing.h     step 9
//   tables.h     aggregation: one function per thesis table or figure
#include "core/image/imageclef.h"
#include "core/util/timer.h"
#include "experiments/chapter3/classify.h"
#include "experiments/chapter3/distances.h"
#include "experiments/chapter3/evaluate.h"
#include "experiments/chapter3/figures.h"
#include "experiments/chapter3/frames.h"
#include "experiments/chapter3/options.h"
#include "experiments/chapter3/pca_stage.h"
#include "experiments/chapter3/result.h"
#include "experiments/chapter3/tables.h"
#include "experiments/chapter3/timing.h"
#include "experiments/chapter3/words.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"
#include "experiments/harness/text.h"

namespace hribench::exp {
namespace {

using nlohmann::json;

class Chapter3Experiment : public Experiment {
 public:
  std::string name() const override { return "chapter3"; }
  std::string description() const override {
    return "Thesis 3.1: spatial-pyramid descriptors, 10-fold block CV, selection, DLC/CLC, PCA, "
           "ImageCLEF score (Tables 3.3-3.8)";
  }
  std::vector<ParamSpec> params() const override { return ch3::Chapter3Schema(); }
  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;
};

// The steps of thesis 3.1 in order (numbers as in the comment at the top of the file).
json Chapter3Experiment::RunJob(JobContext& ctx) const {
  using namespace ch3;
  Timer total, phase;
  const Chapter3Options o = Chapter3FromParams(ctx.params(), std::max(1, ctx.threads()));
  Chapter3Result r;
  const FrameSet frames = LoadFrames(ctx, o);

  phase.Restart();
  const Dictionaries dicts = BuildDictionaries(ctx, o, frames);  // 1
  r.timing_s.dictionaries = phase.Seconds();
  phase.Restart();
  Histograms hist = ComputeHistograms(ctx, o, frames, dicts);  // 1-2
  r.timing_s.words = phase.Seconds();

  const EvalKeys keys = MakeEvalKeys(o, frames);
  SingleOutcome singles = EvaluateSingles(ctx, o, frames, hist, keys);  // 3-4, Table 3.3
  r.timing_s.distances = singles.distance_s;
  r.timing_s.single = singles.svm_s;
  const Selection selection = SelectDescriptors(o, hist, singles.results);       // 5, Table 3.4
  r.continual = EvaluateContinual(ctx, o, frames, hist, keys, singles.results);  // oisvm_online

  phase.Restart();
  DlcEvaluator dlc(ctx, frames, hist, keys);
  r.combinations =
      EvaluateCombinations(ctx, o, frames, hist, singles, selection, dlc);  // 6, Tables 3.5-3.8
  r.timing_s.combinations = phase.Seconds();

  phase.Restart();
  r.frame_timings =
      MeasureFrameTimings(o, frames, hist, dicts, singles.models, dlc);  // 9, Tables 3.1, 3.2
  r.timing_s.frame_timings = phase.Seconds();

  phase.Restart();
  r.pca = EvaluatePca(ctx, o, frames, hist, keys, std::move(hist.cat));  // 7, Figs. 3.5, 3.6
  r.timing_s.pca = phase.Seconds();

  r.categories = imageclef::Categories(imageclef::Edition::k2012);
  r.tests = o.tests;
  r.train_frames = frames.ntr();
  r.test_frames = frames.num_test();
  r.descriptors = std::move(singles.results);
  r.selected = selection.selected;
  // Fig. 3.3: class distribution per fold.
  r.fold_class_counts.assign(o.folds.num_folds, std::vector<int>(frames.classes, 0));
  for (size_t i = 0; i < frames.ntr(); ++i)
    ++r.fold_class_counts[frames.folds[i]][frames.y_train[i]];
  const ClassifierOptions& co = o.classifier;
  r.classifier = co.oisvm() ? StrCat(co.online() ? "online " : "", "OISVM (eta ",
                                     co.oisvm_options.eta, ", C ", co.svm.c, ")")
                            : StrCat("libsvm C-SVC (C ", co.svm.c, ")");
  r.timing_s.total = total.Seconds();
  return ToJson(r);
}

AggregateOutput Chapter3Experiment::Aggregate(const std::vector<JobOutcome>& jobs) const {
  const JobOutcome* job = nullptr;
  for (const auto& j : jobs)
    if (j.ok) {
      job = &j;
      break;
    }
  if (!job) {
    AggregateOutput out;
    out.findings.push_back("chapter3: no job finished; no tables.");
    return out;
  }
  // The selection rule's options of the job, for the check on the thesis's own Table 3.3.
  ch3::Chapter3Options o;
  ParamBinder b;
  ch3::BindChapter3Options(b, &o);
  b.Apply(job->params);
  AggregateOutput out =
      ch3::BuildChapter3Output(ch3::Chapter3ResultFromJson(job->result), o.selection);
  AddChapter3Figures(&out, ReferenceDir());  // Figs 3.7, 3.8 and their claims, from the tables
  if (jobs.size() > 1) {
    out.findings.insert(out.findings.begin(),
                        StrCat("chapter3: the sweep has ", jobs.size(),
                               " jobs; table_3_sweep has one row per finished job, the other "
                               "tables show the first finished one (",
                               job->hash.substr(0, 12), ")."));
    // The plan's swept keys name each row.
    std::vector<ch3::SweepJob> rows;
    for (const auto& j : jobs) {
      if (!j.ok) continue;
      rows.push_back({SweptText(j.params, j.swept_keys), ch3::Chapter3ResultFromJson(j.result)});
      out.findings.push_back(StrCat("Sweep job ", rows.back().swept, ": ",
                                    static_cast<int64_t>(rows.back().result.timing_s.total),
                                    " s."));
    }
    out.tables.insert(out.tables.begin(), ch3::SweepTable(rows));  // a sweep's first question
  }
  return out;
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter3Experiment);

}  // namespace
}  // namespace hribench::exp
