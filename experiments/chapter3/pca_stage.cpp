#include "experiments/chapter3/pca_stage.h"

#include <algorithm>

#include "core/eval/accuracy.h"
#include "core/eval/folds.h"
#include "core/learn/pca.h"
#include "core/util/hash.h"
#include "core/util/parallel.h"

namespace hribench::exp::ch3 {

namespace {
const StageVersion kPcaFoldStage{"ch3_pca_fold", "1"};
const StageVersion kPcaTestStage{"ch3_pca_test", "1"};
}  // namespace
namespace {

// Accuracy per test block of the Gaussian-kernel SVM on the first k PCA components.
std::vector<double> EvalK(const FeatureMatrix& ptr, const FeatureMatrix& pte, int k,
                          const std::vector<int>& ytr, const std::vector<std::vector<int>>& yte,
                          int classes, const ClassifierOptions& co) {
  const FeatureMatrix a = ptr.leftCols(k), b = pte.leftCols(k);
  Matrix dtr = SquaredEuclidean(a, a);
  Matrix dte = SquaredEuclidean(b, a);
  ClassifierOptions one = co;
  one.svm.threads = 1;
  std::vector<double> accs;
  for (const auto& e : TrainTestBlocks(std::move(dtr), std::move(dte), ytr, yte, classes, one))
    accs.push_back(e.accuracy);
  return accs;
}

// Stage "ch3_pca_fold": PCA fitted on the training folds of fold f; accuracy per k on fold f.
// `base`: the stage spec of every fold, without its "fold" parameter.
std::vector<double> PcaFold(JobContext& ctx, const FrameSet& frames, const EvalKeys& keys,
                            const StageSpec& base, const FeatureMatrix& ctr,
                            const std::vector<int>& dims, size_t f, int num_folds) {
  StageSpec spec = base;
  spec.params["fold"] = Value(static_cast<int64_t>(f));
  const Artifact art = ctx.Stage(spec, [&] {
    const auto tr = eval::FoldTrain(frames.folds, static_cast<int>(f));
    const auto te = eval::FoldTest(frames.folds, static_cast<int>(f));
    FeatureMatrix xtr(tr.size(), ctr.cols()), xte(te.size(), ctr.cols());
    std::vector<int> ytr, yte;
    for (size_t i = 0; i < tr.size(); ++i)
      xtr.row(i) = ctr.row(tr[i]), ytr.push_back(frames.y_train[tr[i]]);
    for (size_t i = 0; i < te.size(); ++i)
      xte.row(i) = ctr.row(te[i]), yte.push_back(frames.y_train[te[i]]);
    learn::PcaOptions po;
    po.components = *std::max_element(dims.begin(), dims.end());
    const learn::Pca pca = learn::Pca::Fit(xtr, po);
    const FeatureMatrix ptr = pca.Transform(xtr), pte = pca.Transform(xte);
    std::vector<double> accs;
    for (int k : dims)
      accs.push_back(EvalK(ptr, pte, k, ytr, {yte}, frames.classes, keys.classifier)[0]);
    return PackDoubles(accs);
  });
  ctx.Log(StrCat("PCA fold ", f + 1, "/", num_folds, art.reused ? " (cached)" : ""));
  return UnpackDoubles(art.data, dims.size());
}

}  // namespace

std::vector<PcaResult> EvaluatePca(JobContext& ctx, const Chapter3Options& o,
                                   const FrameSet& frames, const Histograms& hist,
                                   const EvalKeys& keys, FeatureMatrix cat) {
  const int threads = std::max(1, ctx.threads());
  const size_t ntr = frames.ntr();
  const int nf = o.folds.num_folds;
  // The test rows of `cat` follow the training ones; cat is not needed after the split.
  const FeatureMatrix ctr = cat.topRows(ntr);
  const FeatureMatrix cte = cat.bottomRows(cat.rows() - ntr);
  cat = FeatureMatrix();
  std::vector<int> dims;
  for (int k : o.pca_dims)
    if (k < static_cast<int64_t>(ntr) * (nf - 1) / nf && k < ctr.cols()) dims.push_back(k);
  if (dims.empty()) return {};
  // Keyed by the histograms of all 42 descriptors and the dimensions.
  std::string all_hist;
  for (const auto& h : hist.hash) all_hist += h;
  auto pca_spec = [&](const StageVersion& stage) {
    StageSpec spec = keys.Spec(stage, {Sha256Hex(all_hist)});
    std::string dv;
    for (int k : dims) dv += StrCat(dv.empty() ? "" : ",", k);
    spec.params["dims"] = Value(dv);
    return spec;
  };
  // Cross-validation: PCA fitted on the training folds only; and the test stage, PCA fitted on all
  // training frames. The eleven stages run `threads` at a time, the test stage first (it is the
  // longest: 7,112 frames against 6,400 per fold), so that it does not run alone at the end.
  std::vector<std::vector<double>> cv(dims.size(), std::vector<double>(nf));
  const StageSpec fold_spec = pca_spec(kPcaFoldStage);
  const size_t nt = frames.tests.size();
  Artifact test_art;
  ParallelFor(static_cast<size_t>(nf) + 1, threads, [&](size_t task) {
    if (task > 0) {
      const size_t f = task - 1;
      const std::vector<double> accs = PcaFold(ctx, frames, keys, fold_spec, ctr, dims, f, nf);
      for (size_t k = 0; k < dims.size(); ++k) cv[k][f] = accs[k];
      return;
    }
    test_art = ctx.Stage(pca_spec(kPcaTestStage), [&] {
      learn::PcaOptions po;
      po.components = *std::max_element(dims.begin(), dims.end());
      const learn::Pca pca = learn::Pca::Fit(ctr, po);
      const FeatureMatrix ptr = pca.Transform(ctr), pte = pca.Transform(cte);
      std::vector<double> accs;  // k-major: dims x tests
      for (int k : dims)
        for (double a :
             EvalK(ptr, pte, k, frames.y_train, frames.y_test, frames.classes, keys.classifier))
          accs.push_back(a);
      return PackDoubles(accs);
    });
  });
  const std::vector<double> test_acc = UnpackDoubles(test_art.data, dims.size() * nt);
  std::vector<PcaResult> out;
  for (size_t k = 0; k < dims.size(); ++k) {
    const eval::MeanStd ms = eval::ComputeMeanStd(cv[k]);
    out.push_back(
        {dims[k], ms.mean, ms.std,
         std::vector<double>(test_acc.begin() + k * nt, test_acc.begin() + (k + 1) * nt)});
  }
  return out;
}

}  // namespace hribench::exp::ch3
