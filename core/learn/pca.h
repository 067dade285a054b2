// PCA baseline of the thesis (Sect. 3.1.4.3, Figs. 3.5 and 3.6): the 42 spatial-pyramid
// descriptors concatenated (11,220 values) and projected to k in 20..800 dimensions, fitted on the
// training data only.
#pragma once

#include <cstdint>
#include <string>

#include "core/learn/types.h"

namespace hribench::learn {

struct PcaOptions {
  // Output dimensions k (<= min(samples, input dimensions)).
  int components = 50;
  // Divide projections by sqrt(eigenvalue) (unit variance per component).
  bool whiten = false;
  // Solver for the n x n Gram matrix when d > n. A full eigendecomposition is O(n^3) and memory
  // bound (Eigen: ~10 min for n = 6,400, the full Chapter 3 profile's training folds). The
  // iterative solver computes only the top k eigenvectors, by block subspace iteration (Halko,
  // Martinsson and Tropp 2011, Alg. 4.4, + Rayleigh-Ritz) on a block of b = k + max(64, k / 4)
  // columns from a seeded Gaussian start: `power_iterations` products with the Gram matrix, each
  // followed by a QR re-orthonormalisation. Deterministic (fixed seed); its variances and leading
  // spans agree with the full decomposition to ~1e-6 on the test spectra (kmeans_test). kAuto
  // takes it when b <= n / 4 and the full decomposition otherwise.
  enum class Solver { kAuto, kExact, kIterative };
  Solver solver = Solver::kAuto;
  int power_iterations = 6;
  uint64_t seed = 1;
  std::string Check() const;
};

class Pca {
 public:
  // Fits on the rows of x. Uses the eigen-decomposition of the d x d covariance when d <= n and of
  // the n x n Gram matrix of the centred data otherwise (same components, cheaper for d > n).
  static Pca Fit(const FeatureMatrix& x, const PcaOptions& options);
  // (x - mean) * components: rows projected to k dimensions.
  FeatureMatrix Transform(const FeatureMatrix& x) const;

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::MatrixXd& components() const { return components_; }  // d x k, orthonormal columns
  const Eigen::VectorXd& variances() const { return variances_; }     // k eigenvalues, descending
  std::string Summary() const;

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd components_;
  Eigen::VectorXd variances_;
  bool whiten_ = false;
};

}  // namespace hribench::learn
