// Steps 4-6 and 8 of thesis 3.1 on the streamed distance matrices: every single descriptor's
// 10-fold block CV (Table 3.3) and train/test evaluation (stage "ch3_single"), the selection rule
// (Eq. 3.4, Table 3.4), and the DLC/CLC combinations of the selected descriptors (stage
// "ch3_dlc", Tables 3.5-3.8), each with its ImageCLEF score (Fig. 3.8).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/chapter3/classify.h"
#include "experiments/chapter3/distances.h"
#include "experiments/chapter3/frames.h"
#include "experiments/chapter3/options.h"
#include "experiments/chapter3/result.h"
#include "experiments/chapter3/words.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

// What every evaluation stage is keyed by besides its histograms: the classifier with its
// parameters, and a hash of the labels, folds, test split and class count.
struct EvalKeys {
  ClassifierOptions classifier;
  std::string inputs;
  StageSpec Spec(const StageVersion& stage, std::vector<std::string> input_hashes) const;
};
EvalKeys MakeEvalKeys(const Chapter3Options& o, const FrameSet& frames);

// ImageCLEF score of `e` on test sequence t, with and without the margin threshold.
ImageClefScores Score(const Evaluation& e, const FrameSet& frames, size_t t,
                      const eval::MarginThresholdOptions& threshold);

// Step 4: every descriptor on its own.
struct SingleOutcome {
  std::vector<DescriptorResult> results;       // per descriptor (Table 3.3)
  std::vector<std::vector<Evaluation>> evals;  // [descriptor][test]
  std::vector<TrainedModel> models;            // trained on the training sequences
  double distance_s = 0, svm_s = 0;            // time of the computed stages
};
// Streamed: distances of descriptor s are computed or read, evaluated and dropped. Logs
// "descriptor i/N <name>: cv <mean> +- <std> ..." as each finishes.
SingleOutcome EvaluateSingles(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                              const Histograms& hist, const EvalKeys& keys);

// Step 5: the descriptors the selection rule keeps, with their ids (V1.., D1..).
struct Selection {
  std::vector<SelectedResult> selected;
  std::vector<size_t> visual, depth;          // descriptor indices per modality, in selection order
  std::string IdOf(size_t descriptor) const;  // empty when not selected
};
Selection SelectDescriptors(const Chapter3Options& o, const Histograms& hist,
                            const std::vector<DescriptorResult>& singles);

// DLC evaluation of a pair of descriptors (stage "ch3_dlc": the DLC's test margins and model).
// DLC distance = sum of the parents' chi2 distances (chi2 is additive over dimensions); the
// parents' matrices are read back from the stage cache. Consecutive pairs share parent a, whose
// matrices are kept while its pairs are computed; DropParent() frees them.
class DlcEvaluator {
 public:
  DlcEvaluator(JobContext& ctx, const FrameSet& frames, const Histograms& hist,
               const EvalKeys& keys)
      : ctx_(ctx), frames_(frames), hist_(hist), keys_(keys), held_(hist.specs.size()) {}
  // Evaluations per test sequence; `model`, when given, receives the trained classifier.
  std::vector<Evaluation> Evaluate(size_t a, size_t b, TrainedModel* model);
  // Evaluate() of every pair, `workers` pairs at a time (each on one thread, with its own held
  // parent; the pairs are split into contiguous runs so consecutive pairs share a parent). The
  // results are those of Evaluate(), whatever `workers` (the stages do not depend on threads).
  std::vector<std::vector<Evaluation>> EvaluateAll(
      const std::vector<std::pair<size_t, size_t>>& pairs, int workers);
  void DropParent();

 private:
  const DistPair& Parent(size_t a);
  JobContext& ctx_;
  const FrameSet& frames_;
  const Histograms& hist_;
  const EvalKeys& keys_;
  size_t held_;  // descriptor whose matrices `parent_` holds (specs.size() = none)
  DistPair parent_;
};

// Step 6: every pair of selected descriptors, same source and across sources (depth + visual),
// DLC and CLC (sum of the parents' one-vs-all margins). Logs "combination i/N a+b (kind)".
std::vector<CombinationResult> EvaluateCombinations(JobContext& ctx, const Chapter3Options& o,
                                                    const FrameSet& frames, const Histograms& hist,
                                                    const SingleOutcome& singles,
                                                    const Selection& selection, DlcEvaluator& dlc);

// Continual learning (issue 19; only with params.classifier = oisvm_online, else nullopt): the
// online OISVM of the best single descriptor (highest CV mean) learns the training sequences one
// after the other (dataset.training order: training1, then 2, then 3), the setting the thesis
// motivates OISVMs with (3.1). After each sequence (stage "ch3_continual"): the test accuracy of
// the online coefficients as they are and after Refit, and of the batch OISVM retrained on the
// sequences so far; the update, refit and retraining seconds are the stage's timings (outside its
// content hash). The kernel normaliser A is the mean training chi2 over all training sequences,
// as in every other evaluation (a robot learning online would have to fix it earlier).
std::optional<ContinualResult> EvaluateContinual(JobContext& ctx, const Chapter3Options& o,
                                                 const FrameSet& frames, const Histograms& hist,
                                                 const EvalKeys& keys,
                                                 const std::vector<DescriptorResult>& singles);

}  // namespace hribench::exp::ch3
