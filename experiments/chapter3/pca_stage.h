// Step 7 of thesis 3.1: PCA of the 42 descriptors concatenated, k in params.pca.dims, fitted on
// training data only (per CV fold: stage "ch3_pca_fold"; on the training sequences: stage
// "ch3_pca_test"). PCA features can be negative, so they are classified with the Gaussian kernel
// exp(-||x-y||^2 / A) (A = mean training squared distance) instead of exp-chi2: Figs. 3.5, 3.6.
#pragma once

#include <vector>

#include "experiments/chapter3/evaluate.h"
#include "experiments/chapter3/result.h"

namespace hribench::exp::ch3 {

// `cat`: Histograms::cat, moved in (it is freed once split into training and test rows).
// Logs "PCA fold i/N" as each fold finishes.
std::vector<PcaResult> EvaluatePca(JobContext& ctx, const Chapter3Options& o,
                                   const FrameSet& frames, const Histograms& hist,
                                   const EvalKeys& keys, FeatureMatrix cat);

}  // namespace hribench::exp::ch3
