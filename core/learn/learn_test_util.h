// Test helpers shared by the classifier tests (svm_test, oisvm_test).
#pragma once

#include <vector>

#include "core/learn/chi2.h"
#include "core/util/rng.h"

namespace hribench::learn::testing {

// L1-normalised histograms of `bins` bins; class c puts unit mass on bin `peak[c]` on top of
// uniform noise in [0, noise) per bin.
inline FeatureMatrix ToyHistograms(const std::vector<int>& labels, const std::vector<int>& peak,
                                   int bins, double noise, Rng& rng) {
  FeatureMatrix x(static_cast<Eigen::Index>(labels.size()), bins);
  for (size_t i = 0; i < labels.size(); ++i) {
    for (int b = 0; b < bins; ++b) x(i, b) = static_cast<float>(noise * rng.Uniform());
    x(i, peak[labels[i]]) += 1.0f;
    x.row(i) /= x.row(i).sum();
  }
  return x;
}

// A three-class exp-chi2 problem: labels i % 3, class c peaking on bin c of `bins`, training then
// test histograms drawn from one Rng(seed); kernels with A = mean training chi2.
struct ToyKernelProblem {
  std::vector<int> ytr, yte;
  Matrix k, kt;  // train x train, test x train
};
inline ToyKernelProblem ToyKernels(int ntr, int nte, int bins, double noise, uint64_t seed) {
  Rng rng(seed);
  ToyKernelProblem p;
  for (int i = 0; i < ntr; ++i) p.ytr.push_back(i % 3);
  for (int i = 0; i < nte; ++i) p.yte.push_back(i % 3);
  const FeatureMatrix xtr = ToyHistograms(p.ytr, {0, 1, 2}, bins, noise, rng);
  const FeatureMatrix xte = ToyHistograms(p.yte, {0, 1, 2}, bins, noise, rng);
  const Matrix d = Chi2DistanceMatrix(xtr), dt = Chi2DistanceMatrix(xte, xtr);
  const double a = MeanPairDistance(d);
  p.k = ExpChi2Kernel(d, a);
  p.kt = ExpChi2Kernel(dt, a);
  return p;
}

// Fraction of predictions equal to the truth.
inline double Accuracy(const std::vector<int>& predicted, const std::vector<int>& truth) {
  int ok = 0;
  for (size_t i = 0; i < predicted.size(); ++i) ok += predicted[i] == truth[i];
  return static_cast<double>(ok) / static_cast<double>(predicted.size());
}

}  // namespace hribench::learn::testing
