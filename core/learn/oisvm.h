// Online independent SVM (OISVM; Orabona, Castellini, Caputo, Jie and Sandini, "On-line
// independent support vector machines", Pattern Recognition 43(4), 2010), the classifier of the
// thesis (Sect. 3.1), as a second classifier beside libsvm's C-SVC (core/learn/svm.h).
//
// The model is a kernel expansion over a basis B of training samples that are linearly independent
// in feature space: a sample joins B when the squared distance of phi(x) from the span of
// phi(B) exceeds eta,
//   delta(x) = K(x, x) - k_B(x)^T K_BB^-1 k_B(x) > eta,
// so |B| stays small (fewer stored vectors, faster classification). Each binary classifier
// f(x) = sum_{j in B} beta_j K(x, b_j) + bias minimises, over all training samples,
//   1/2 beta^T K_BB beta + C/2 sum_i max(0, 1 - y_i f(x_i))^2
// (squared hinge loss, solved exactly by Newton steps on the active set, as in the OISVM paper).
// This is the batch form: samples are offered to the basis in training order, then each class is
// fitted on all of them; training samples arriving one by one give the same basis.
// One-vs-all over the classes, like OneVsAllSvm; works on precomputed kernel matrices.
#pragma once

#include <string>
#include <vector>

#include "core/learn/types.h"

namespace hribench::learn {

struct OisvmOptions {
  // Cost C of the squared hinge loss (same role as C-SVC's C; not given in the thesis).
  double c = 10.0;
  // Independence threshold eta, in kernel units (K(x, x) = 1 for exp-chi2): larger = smaller basis.
  double eta = 0.1;
  // Newton iterations per binary classifier at most (each one a linear solve of size |B| + 1).
  int max_newton = 50;
  // Empty when valid, else what is wrong.
  std::string Check() const;
};

class OneVsAllOisvm {
 public:
  // k_train: n x n kernel among the training samples (in the order they are offered to the
  // basis); labels in [0, num_classes). A class without training samples never wins.
  static OneVsAllOisvm Train(const Matrix& k_train, const std::vector<int>& labels, int num_classes,
                             const OisvmOptions& options);
  // k_test: m x n kernel between test samples and all training samples (only the basis columns
  // are read). Returns m x num_classes margins.
  Matrix Margins(const Matrix& k_test) const;
  // Margins of one sample given its kernel values against the training samples (size n; only the
  // basis entries are read).
  void Margins(const double* k_row, double* margins) const;
  // Training indices of the basis, in the order they joined it.
  const std::vector<int>& basis() const { return basis_; }
  int num_classes() const { return static_cast<int>(bias_.size()); }
  // "9 classes, basis of 120 of 5000 training samples, 7 Newton steps at most".
  std::string Summary() const;

  // Exact binary round trip (basis, coefficients and biases bit for bit), for the stage cache.
  // Deserialize throws hribench::Error on a malformed buffer.
  std::string Serialize() const;
  static OneVsAllOisvm Deserialize(const std::string& bytes);

  // A model from its parts (the online form's ToBatchModel): basis indices into num_train
  // training samples, |B| x classes coefficients, per-class biases, Newton steps for Summary().
  static OneVsAllOisvm FromParts(std::vector<int> basis, Matrix beta, std::vector<double> bias,
                                 int num_train, int max_steps);

 private:
  std::vector<int> basis_;
  Matrix beta_;               // |B| x classes
  std::vector<double> bias_;  // per class
  int num_train_ = 0;
  int max_steps_ = 0;
};

}  // namespace hribench::learn
