// Incremental (online) OISVM: the online algorithm of Orabona, Castellini, Caputo, Jie and Sandini,
// "On-line independent support vector machines", Pattern Recognition 43(4):1402-1412, 2010 (the
// classifier of the thesis, Sect. 3.1; the public MATLAB implementation is DOGMA's
// k_oisvm_train). The batch form of the same model is core/learn/oisvm.h; this class learns it one
// sample at a time and, after Refit(), reaches the same basis and margins (OneVsAllOisvm).
//
// Samples arrive one by one (index t = 0, 1, ... in arrival order). For each sample x_t:
//  1. Independence (ALD) test against the basis B:
//       a = K_BB^-1 k_B(x_t),  delta_t = K(x_t, x_t) - k_B(x_t)^T a          (paper Eq. 4)
//     delta_t is the squared distance of phi(x_t) from span(phi(B)) in feature space. When
//     delta_t > eta, x_t joins B and K_BB^-1 grows by the bordered rank-one update
//       K_BB^-1 <- [K_BB^-1 + a a^T / delta, -a / delta; -a^T / delta, 1 / delta],
//     and the Cholesky factor L_K of K_BB by the row [(L_K^-1 k_B(x_t))^T, sqrt(delta)].
//     delta_t is computed as K(x_t, x_t) - |L_K^-1 k_B(x_t)|^2 by default (as the batch form:
//     stable for an ill-conditioned K_BB) or from K_BB^-1 (DOGMA; options.ald_from_inverse).
//  2. Online prediction with the current coefficients (counted as an online mistake or not).
//  3. Per class c (one-vs-all: y = +1 for class c, -1 for every other class; the basis is shared
//     by all classes because the ALD test does not look at labels), the objective over every
//     sample seen so far, restricted to the basis,
//       J(b, beta) = 1/2 beta^T K_BB beta + C/2 sum_i max(0, 1 - y_i (b + k_B(x_i)^T beta))^2,
//     is minimised by Newton steps on its active set S = {i : y_i f(x_i) < 1} (paper Sect. 3.2,
//     after Keerthi and DeCoste's finite Newton method): with z_i = [1; k_B(x_i)],
//       H = diag(r, K_BB) + C sum_{i in S} z_i z_i^T,   [b; beta] = C H^-1 sum_{i in S} y_i z_i,
//     r = options.bias_ridge (numerical only). The Cholesky factor of H is kept across samples and
//     changed by rank-one updates (a sample enters S) and downdates (it leaves S), and grows by one
//     bordered row when the basis grows; it is not refactorised per sample (only when a downdate
//     loses positive definiteness, e.g. C 1e6 on an ill-conditioned basis: then H is rebuilt
//     from the kernel rows, with the smallest diagonal jitter that factorises, and
//     refactorisations() counts it; 0 on DOGMA's problem). As in the paper,
//     Newton runs only when x_t violates the margin (y_t f(x_t) < 1) for that class.
// Refit() runs the Newton iterations of every class to convergence on all samples seen, which is
// the exact minimiser of J, i.e. what the batch form computes on the same basis.
//
// Costs per sample: |B| + 1 kernel evaluations for the ALD test, t more when x_t joins the basis
// (its kernel column against every sample seen, as in the paper), O(|B|^2) for the ALD solve and
// the bordered updates,
// and O(t |B|) per Newton iteration (margins of all samples seen). Memory O(t |B|).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/learn/oisvm.h"
#include "core/learn/types.h"

namespace hribench::learn {

struct OnlineOisvmOptions {
  // Cost C of the squared hinge loss (OisvmOptions::c; DOGMA's model.C).
  double c = 10.0;
  // Independence threshold eta, in kernel units (OisvmOptions::eta; DOGMA's model.eta).
  double eta = 0.1;
  // Newton iterations per class and per update at most (DOGMA's model.maxiter is 20).
  int max_newton = 50;
  // Regulariser of the bias in the Hessian, kernel units: keeps H positive definite while no
  // sample violates the margin (DOGMA uses 1e-10). Numerical only; changes margins by ~r / (C |S|).
  double bias_ridge = 1e-10;
  // ALD test from the Gram inverse K_BB^-1 (DOGMA's way) instead of the Cholesky factor of K_BB
  // (the batch form's way). Both are kept up to date by bordered updates; they decide alike unless
  // K_BB is ill-conditioned (eta below ~1e-6 with a Gaussian kernel), where the inverse loses
  // accuracy and rejects samples the factor keeps (tested: the factor matches the batch form).
  bool ald_from_inverse = false;
  // Threads for the per-class updates (<= 0: all cores). Results do not depend on it.
  int threads = 1;
  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Kernel value K(x_i, x_j) between two samples by arrival index (0 = the first sample added). Add()
// asks for K(t, j) with j <= t only, so the caller may keep just the samples added so far.
using KernelFn = std::function<double(int i, int j)>;

// What Add() did with one sample.
struct OnlineOisvmStep {
  double delta = 0.0;        // squared distance from span(phi(B)) before the sample was added
  bool joined = false;       // the sample became a basis vector
  int predicted = 0;         // argmax of the margins before the update (the online prediction)
  bool mistake = false;      // predicted != label
  int newton_steps = 0;      // Newton iterations summed over the classes
  int64_t kernel_evals = 0;  // kernel evaluations of this step
};

class OnlineOisvm {
 public:
  // Throws hribench::Error on invalid options or num_classes < 1.
  OnlineOisvm(int num_classes, const OnlineOisvmOptions& options);

  // Adds sample t = num_seen() with `label` in [0, num_classes) and updates the model.
  OnlineOisvmStep Add(int label, const KernelFn& kernel);
  // Newton iterations of every class until its active set no longer changes (at most
  // `max_iterations` each) on all samples seen. Returns the largest number of iterations a class
  // needed; 0 = already optimal.
  int Refit(int max_iterations = 200);

  // Margins (num_classes values) of a sample given its kernel values against basis() in order
  // (|B| kernel evaluations per prediction, for all classes together). A class that has had no
  // positive sample yet gets -1e9, a class that had only positives +1e9 (as OneVsAllOisvm).
  void MarginsFromBasis(const double* k_basis, double* margins) const;
  // k: m x n kernel between test samples and n >= num_seen() samples in arrival order (only the
  // basis columns are read). Returns m x num_classes margins.
  Matrix Margins(const Matrix& k) const;
  // The same model in the batch form's type (basis indices, coefficients and biases copied), for
  // OneVsAllOisvm::Margins and its stage-cache format.
  OneVsAllOisvm ToBatchModel() const;

  // Arrival indices of the basis, in the order they joined it.
  const std::vector<int>& basis() const { return basis_; }
  int num_seen() const { return n_; }
  int num_classes() const { return static_cast<int>(classes_.size()); }
  const OnlineOisvmOptions& options() const { return options_; }
  void set_threads(int threads) { options_.threads = threads; }
  // Online mistakes (prediction before the update differed from the label) so far.
  int64_t mistakes() const { return mistakes_; }
  int64_t kernel_evals() const { return kernel_evals_; }
  // Times a Cholesky downdate lost positive definiteness and H was rebuilt from scratch instead.
  int64_t refactorisations() const;

  // Diagnostics for tests: the basis Gram inverse (|B| x |B|), class `c`'s Hessian L L^T
  // ((|B|+1) x (|B|+1), bias first), its active set (sorted arrival indices), its coefficients
  // [b; beta].
  Matrix GramInverse() const;
  Matrix Hessian(int c) const;
  std::vector<int> ActiveSet(int c) const;
  Eigen::VectorXd Coefficients(int c) const;

  // "9 classes, basis of 120 of 5000 samples seen, 812 online mistakes, 0 refactorisations".
  std::string Summary() const;

  // Exact binary round trip of the whole learning state (so learning can continue after it):
  // options except threads, labels, basis, kernel rows, Gram inverse, and per class the Cholesky
  // factor, sums, coefficients and active set, all bit for bit. Deserialize throws hribench::Error
  // on a malformed buffer.
  std::string Serialize() const;
  static OnlineOisvm Deserialize(const std::string& bytes);

 private:
  struct ClassState {
    Matrix l;                  // lower Cholesky factor of H, capacity-sized; (d+1) x (d+1) in use
    Eigen::VectorXd ss;        // sum_{i in S} y_i z_i, capacity-sized; d+1 in use
    Eigen::VectorXd x;         // [b; beta], capacity-sized; d+1 in use
    std::vector<char> active;  // per sample seen
    int64_t positives = 0;     // samples of this class seen
    int64_t rebuilds = 0;      // Rebuild() calls (per class: classes are updated in parallel)
  };
  OnlineOisvm() = default;
  void Reserve(int rows, int cols);
  double Margin(const ClassState& s, int i) const;  // b + k_B(x_i)^T beta of sample i
  void GrowClass(ClassState& s, int cls, int t);    // bordered row of L for the new basis vector
  int Newton(ClassState& s, int cls, int max_iterations);
  void Rank1(ClassState& s, int cls, int i, double sign);
  void Rebuild(ClassState& s, int cls);
  double Y(int cls, int i) const { return labels_[i] == cls ? 1.0 : -1.0; }

  OnlineOisvmOptions options_;
  int n_ = 0;                // samples seen
  std::vector<int> labels_;  // per sample seen
  std::vector<int> basis_;   // arrival indices
  Matrix z_;                 // capacity-sized; (n_ x d) in use: z_(i, j) = K(x_i, b_j)
  Matrix kinv_;              // capacity-sized; (d x d) in use: K_BB^-1
  Matrix lk_;                // capacity-sized; (d x d) in use: lower Cholesky factor of K_BB
  std::vector<ClassState> classes_;
  int64_t mistakes_ = 0, kernel_evals_ = 0;
};

}  // namespace hribench::learn
