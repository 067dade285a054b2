// Chi-square distance and the exponential chi-square kernel (thesis Sect. 3.1.4.2, after Zhang et
// al. [202]):
//   chi2(a, b) = sum_i (a_i - b_i)^2 / (a_i + b_i)     (terms with a_i + b_i = 0 are 0)
//   K(a, b)    = exp(-chi2(a, b) / A),  A = mean chi2 over all pairs of training samples.
// Descriptors are non-negative histograms. Note: the chi2 distance is additive over dimensions, so
// the distance between two concatenations (DLC, Sect. 3.1.5) is the sum of the parents' distances.
#pragma once

#include <string>
#include <vector>

#include "core/learn/types.h"

namespace hribench::learn {

struct Chi2KernelOptions {
  // Normaliser A of K = exp(-chi2/A), in chi2 units. <= 0: A = mean chi2 over distinct training
  // pairs (i < j), the thesis's choice (Zhang et al.).
  double a = 0.0;
  // Threads for distance matrices (results do not depend on it).
  int threads = 1;
  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// chi2 between two histograms of `dim` values.
double Chi2Distance(const float* a, const float* b, int dim);

// D(i, j) = chi2(x_i, y_j): |x| x |y| distances. Columns of x and y must agree. On CPUs with
// AVX2 four pairs run at once, one per lane, each bit-identical to Chi2Distance (set
// HRIBENCH_NO_AVX2 to force the scalar loop); results never depend on the path or threads.
Matrix Chi2DistanceMatrix(const FeatureMatrix& x, const FeatureMatrix& y, int threads = 1);
// D(i, j) = chi2(x_i, x_j), symmetric with zero diagonal (computes each pair once).
Matrix Chi2DistanceMatrix(const FeatureMatrix& x, int threads = 1);

// True when the distance matrices use the AVX2 path.
bool Chi2UsesAvx2();

// Mean of D(i, j) over distinct pairs i < j of `indices` (all rows when empty). D must be square.
double MeanPairDistance(const Matrix& d, const std::vector<int>& indices = {});

// K = exp(-D / a) elementwise; a > 0.
Matrix ExpChi2Kernel(const Matrix& d, double a);
// The same in place (D becomes K, bit-identical to ExpChi2Kernel): no second n x n matrix, which
// matters for the full ImageCLEF-size training sets (7,112 frames: 405 MB per matrix).
void ExpChi2KernelInPlace(Matrix* d, double a);

// Rows/columns of a square or rectangular matrix selected by index lists (for slicing kernel
// matrices per fold).
Matrix Slice(const Matrix& m, const std::vector<int>& rows, const std::vector<int>& cols);

}  // namespace hribench::learn
