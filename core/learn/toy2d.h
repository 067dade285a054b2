// The 2-D problem of DOGMA's budget-algorithms demo (Orabona's MATLAB toolbox, demo of
// k_oisvm_train), regenerated with our own seeded generator since MATLAB's randn stream cannot be
// reproduced: n points x ~ N(0, I_2), a random hyperplane through the origin w ~ N(0, I_2), labels
// sign(w^T x), then exactly round(flip * n) labels flipped at positions of a random permutation;
// the first half is the training set, the second half the test set. The Bayes classifier
// sign(w^T x) errs exactly on the flipped test labels, so its test error is the flipped fraction
// of the test half (about `flip`).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/learn/types.h"

namespace hribench::learn {

struct NoisyHalfplane {
  Matrix x;                // n x 2, one sample per row
  std::vector<int> label;  // 1 where the (possibly flipped) label is +1, else 0
  std::vector<char> flipped;
  double w[2] = {0.0, 0.0};
  // Samples [0, n/2) train, [n/2, n) test.
  int num_train() const { return static_cast<int>(x.rows()) / 2; }
  // Test error of sign(w^T x): the flipped fraction of the test half.
  double BayesTestError() const;
};

// Draw from Rng(seed): x row by row (Normal), then w, then the permutation (Rng::Shuffle).
NoisyHalfplane MakeNoisyHalfplane(int n, double flip, uint64_t seed);

// Gaussian kernel exp(-gamma |a - b|^2) between rows i of `a` and j of `b` (DOGMA's 'rbf').
inline double GaussianKernel(const Matrix& a, int i, const Matrix& b, int j, double gamma) {
  const double d0 = a(i, 0) - b(j, 0), d1 = a(i, 1) - b(j, 1);
  return std::exp(-gamma * (d0 * d0 + d1 * d1));
}

}  // namespace hribench::learn
