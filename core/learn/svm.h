// One-vs-all SVM on a precomputed kernel, through libsvm (C-SVC). The thesis used online
// independent SVMs (Sect. 3.1); libsvm's batch C-SVC with the same exp-chi2 kernel stands in.
// libsvm stays inside svm.cpp; models are plain (support vector indices and coefficients) so they
// can be cached and evaluated without libsvm.
#pragma once

#include <string>
#include <vector>

#include "core/learn/types.h"

namespace hribench::learn {

struct SvmOptions {
  // Soft-margin cost C of C-SVC (libsvm -c). Not given in the thesis.
  double c = 10.0;
  // Stopping tolerance of libsvm's solver (libsvm -e).
  double epsilon = 1e-3;
  // libsvm kernel cache per binary problem, MB (libsvm -m); 0 = room for the whole Q matrix of
  // the problem (n^2 floats, at least libsvm's 100 MB default), so that no kernel row is computed
  // twice. The cache size changes libsvm's speed, never its result. Measured (`hribench bench
  // svm`, 9 classes, n = 6,400, 3,889 SVs): 0.88 s with 100 MB, 0.92 s with the whole Q: on that
  // problem no row is evicted; the whole-Q cache only removes the recomputation when one is.
  double cache_mb = 0.0;
  // libsvm shrinking heuristic (libsvm -h).
  bool shrinking = true;
  // Threads: binary problems are trained in parallel (results do not depend on it).
  int threads = 1;
  std::string Check() const;
};

// One binary classifier: margin(x) = sum_s coef[s] * K(x, train[sv[s]]) - rho; positive = class.
struct BinarySvm {
  std::vector<int> sv;       // indices into the training set the kernel was built on
  std::vector<double> coef;  // y_s * alpha_s
  double rho = 0.0;
};

class OneVsAllSvm {
 public:
  // k_train: n x n kernel among the training samples; labels in [0, num_classes). A class without
  // training samples gets a classifier with margin -1e9 (never predicted).
  static OneVsAllSvm Train(const Matrix& k_train, const std::vector<int>& labels, int num_classes,
                           const SvmOptions& options);
  // The same with libsvm's own Gaussian kernel exp(-gamma |x_i - x_j|^2) on x (n x dim, one
  // sample per row), for training sets whose n x n kernel would not fit in memory. Margins take
  // K(test, train) as above (only the support vector entries are read).
  static OneVsAllSvm TrainRbf(const Matrix& x, const std::vector<int>& labels, int num_classes,
                              double gamma, const SvmOptions& options);

  // k_test: m x n kernel between test samples (rows) and the training samples (columns, in the
  // order used for training). Returns m x num_classes one-vs-all margins.
  Matrix Margins(const Matrix& k_test) const;
  // Margins of one sample given its kernel values against the training samples (size n; only the
  // entries of SupportVectors() are read).
  void Margins(const double* k_row, double* margins) const;
  // argmax of the margins per row.
  std::vector<int> Predict(const Matrix& k_test) const;

  // Sorted union of the support vectors of all classes (the training samples a test sample must be
  // compared with).
  std::vector<int> SupportVectors() const;
  int num_classes() const { return static_cast<int>(binaries_.size()); }
  int num_train() const { return num_train_; }
  const std::vector<BinarySvm>& binaries() const { return binaries_; }
  // "9 classes, 1234 SVs (union) of 5000 training samples".
  std::string Summary() const;

  // Exact binary round trip (support vectors, coefficients and rho bit for bit), for the stage
  // cache. Deserialize throws hribench::Error on a malformed buffer.
  std::string Serialize() const;
  static OneVsAllSvm Deserialize(const std::string& bytes);

 private:
  std::vector<BinarySvm> binaries_;
  int num_train_ = 0;
};

// Row-wise argmax (ties: lowest index).
std::vector<int> ArgMaxRows(const Matrix& m);

}  // namespace hribench::learn
