#include "core/learn/oisvm_online.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/learn/serialize.h"
#include "core/util/error.h"
#include "core/util/parallel.h"

namespace hribench::learn {
namespace {
constexpr double kNeverWins = 1e9;  // margin of a class without positives (as OneVsAllOisvm)

// Capacities are a function of the size only (powers of two), so a deserialised model has the
// same memory layout as the uninterrupted one and continues bit for bit (Eigen's vectorised
// reductions depend on alignment).
Eigen::Index Capacity(Eigen::Index size) {
  Eigen::Index cap = 64;
  while (cap < size) cap *= 2;
  return cap;
}

void GrowMatrix(Matrix& m, Eigen::Index rows, Eigen::Index cols, Eigen::Index used_rows,
                Eigen::Index used_cols) {
  if (m.rows() >= rows && m.cols() >= cols) return;
  Matrix grown = Matrix::Zero(std::max(rows, m.rows()), std::max(cols, m.cols()));
  used_rows = std::min(used_rows, m.rows());
  used_cols = std::min(used_cols, m.cols());
  grown.topLeftCorner(used_rows, used_cols) = m.topLeftCorner(used_rows, used_cols);
  m = std::move(grown);
}

void GrowVector(Eigen::VectorXd& v, Eigen::Index size, Eigen::Index used) {
  if (v.size() >= size) return;
  Eigen::VectorXd grown = Eigen::VectorXd::Zero(size);
  used = std::min(used, v.size());
  grown.head(used) = v.head(used);
  v = std::move(grown);
}

// In-place rank-one update (sign +1) or downdate (sign -1) of the lower Cholesky factor of size m
// at the top left of `l`: L L^T + sign v v^T. Returns false when a downdate loses positive
// definiteness (then `l` is garbage and must be rebuilt).
bool CholeskyRank1(Matrix& l, Eigen::Index m, Eigen::VectorXd v, double sign) {
  for (Eigen::Index k = 0; k < m; ++k) {
    const double lkk = l(k, k);
    const double r2 = lkk * lkk + sign * v[k] * v[k];
    if (!(r2 > 1e-14 * lkk * lkk)) return false;
    const double r = std::sqrt(r2), c = r / lkk, s = v[k] / lkk;
    l(k, k) = r;
    const Eigen::Index rest = m - k - 1;
    if (rest == 0) break;
    auto col = l.col(k).segment(k + 1, rest);
    auto vv = v.segment(k + 1, rest);
    col = (col + (sign * s) * vv) / c;
    vv = c * vv - s * col;
  }
  return true;
}
}  // namespace

std::string OnlineOisvmOptions::Check() const {
  if (!(c > 0.0)) return StrCat("oisvm.c must be > 0, got ", c);
  if (!(eta > 0.0)) return StrCat("oisvm.eta must be > 0, got ", eta);
  if (max_newton < 1) return StrCat("oisvm.max_newton must be >= 1, got ", max_newton);
  if (!(bias_ridge > 0.0)) return StrCat("oisvm.bias_ridge must be > 0, got ", bias_ridge);
  return "";
}

OnlineOisvm::OnlineOisvm(int num_classes, const OnlineOisvmOptions& options) : options_(options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  if (num_classes < 1) throw Error(StrCat("oisvm: num_classes must be >= 1, got ", num_classes));
  classes_.resize(num_classes);
  Reserve(1, 1);
  for (ClassState& s : classes_) s.l(0, 0) = std::sqrt(options_.bias_ridge);
}

void OnlineOisvm::Reserve(int rows, int cols) {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  const Eigen::Index cap_r = Capacity(rows), cap_c = Capacity(cols + 1);
  GrowMatrix(z_, cap_r, cap_c, n_, d);
  GrowMatrix(kinv_, cap_c, cap_c, d, d);
  GrowMatrix(lk_, cap_c, cap_c, d, d);
  for (ClassState& s : classes_) {
    GrowMatrix(s.l, cap_c, cap_c, d + 1, d + 1);
    GrowVector(s.ss, cap_c, d + 1);
    GrowVector(s.x, cap_c, d + 1);
  }
}

double OnlineOisvm::Margin(const ClassState& s, int i) const {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  double f = s.x[0];
  for (Eigen::Index j = 0; j < d; ++j) f += z_(i, j) * s.x[j + 1];
  return f;
}

OnlineOisvmStep OnlineOisvm::Add(int label, const KernelFn& kernel) {
  if (label < 0 || label >= num_classes())
    throw Error(StrCat("oisvm: label ", label, " outside [0, ", num_classes(), ")"));
  OnlineOisvmStep step;
  const int t = n_;
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  Reserve(t + 1, static_cast<int>(d) + 1);
  labels_.push_back(label);
  for (Eigen::Index j = 0; j < d; ++j) z_(t, j) = kernel(t, basis_[j]);
  const double ktt = kernel(t, t);
  step.kernel_evals = d + 1;

  // ALD test: delta = K(x, x) - k^T K_BB^-1 k, from the Cholesky factor of K_BB (as the batch
  // form, stable when K_BB is ill-conditioned) or from the Gram inverse (as DOGMA).
  Eigen::VectorXd a, zl;
  if (d == 0) {
    step.delta = ktt;
  } else if (options_.ald_from_inverse) {
    a = kinv_.topLeftCorner(d, d) * z_.row(t).head(d).transpose();
    step.delta = ktt - z_.row(t).head(d).dot(a);
  } else {
    zl = z_.row(t).head(d).transpose();
    lk_.topLeftCorner(d, d).triangularView<Eigen::Lower>().solveInPlace(zl);
    step.delta = ktt - zl.squaredNorm();
  }
  n_ = t + 1;
  for (ClassState& s : classes_) s.active.push_back(0);

  // Online prediction before any update (the new basis coefficient would be 0 anyway).
  std::vector<double> margins(num_classes());
  {
    Eigen::VectorXd kb = z_.row(t).head(d).transpose();
    MarginsFromBasis(kb.data(), margins.data());
    step.predicted =
        static_cast<int>(std::max_element(margins.begin(), margins.end()) - margins.begin());
    step.mistake = step.predicted != label;
    mistakes_ += step.mistake;
  }

  if (step.delta > options_.eta) {
    step.joined = true;
    for (int i = 0; i < t; ++i) z_(i, d) = kernel(t, i);
    z_(t, d) = ktt;
    step.kernel_evals += t;
    if (d == 0) {
      kinv_(0, 0) = 1.0 / ktt;
      lk_(0, 0) = std::sqrt(ktt);
    } else {
      // Both factorisations grow by their bordered updates, whichever one decided.
      const Eigen::VectorXd kb = z_.row(t).head(d).transpose();
      if (a.size() == 0) a = kinv_.topLeftCorner(d, d) * kb;
      if (zl.size() == 0) {
        zl = kb;
        lk_.topLeftCorner(d, d).triangularView<Eigen::Lower>().solveInPlace(zl);
      }
      const double inv_delta = ktt - kb.dot(a), chol_delta = ktt - zl.squaredNorm();
      lk_.row(d).head(d) = zl.transpose();
      lk_.col(d).head(d).setZero();
      lk_(d, d) = std::sqrt(chol_delta > 0.0 ? chol_delta : inv_delta);
      const double sd = inv_delta > 0.0 ? inv_delta : chol_delta;
      auto inv = kinv_.topLeftCorner(d, d);
      inv.noalias() += (a / sd) * a.transpose();
      kinv_.row(d).head(d) = -a.transpose() / sd;
      kinv_.col(d).head(d) = -a / sd;
      kinv_(d, d) = 1.0 / sd;
    }
    basis_.push_back(t);
    ParallelFor(classes_.size(), options_.threads,
                [&](size_t c) { GrowClass(classes_[c], static_cast<int>(c), t); });
  }
  kernel_evals_ += step.kernel_evals;
  classes_[label].positives += 1;

  std::vector<int> steps(classes_.size(), 0);
  ParallelFor(classes_.size(), options_.threads, [&](size_t c) {
    ClassState& s = classes_[c];
    const int cls = static_cast<int>(c);
    if (Y(cls, t) * Margin(s, t) >= 1.0) return;
    Rank1(s, cls, t, +1.0);
    steps[c] = Newton(s, cls, options_.max_newton);
  });
  for (int s : steps) step.newton_steps += s;
  return step;
}

void OnlineOisvm::GrowClass(ClassState& s, int cls, int t) {
  // New basis vector b = column dn - 1 of z_; H gains the row [C sum_S w, K(B, b) + C Z_S^T w,
  // K(b, b) + C |w|^2] with w_i = K(x_i, b) on the active set.
  const Eigen::Index dn = static_cast<Eigen::Index>(basis_.size()), m = dn;  // old H size = dn
  const double c = options_.c;
  Eigen::VectorXd w = z_.col(dn - 1).head(n_);
  double ysum = 0.0;
  for (int i = 0; i < n_; ++i) {
    if (!s.active[i]) w[i] = 0.0;
    ysum += Y(cls, i) * w[i];
  }
  Eigen::VectorXd h(m);
  h[0] = c * w.sum();
  if (dn > 1) {
    h.tail(dn - 1) = c * (z_.topLeftCorner(n_, dn - 1).transpose() * w);
    h.tail(dn - 1) += z_.row(t).head(dn - 1).transpose();
  }
  const double corner = z_(t, dn - 1) + c * w.squaredNorm();
  s.l.topLeftCorner(m, m).triangularView<Eigen::Lower>().solveInPlace(h);
  const double diag = corner - h.squaredNorm();
  s.ss[dn] = ysum;
  s.x[dn] = 0.0;
  s.l.row(dn).head(m) = h.transpose();
  s.l.col(dn).head(m).setZero();
  if (diag > 1e-14 * corner) {
    s.l(dn, dn) = std::sqrt(diag);
  } else {
    Rebuild(s, cls);
  }
}

void OnlineOisvm::Rank1(ClassState& s, int cls, int i, double sign) {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  const double y = Y(cls, i);
  s.active[i] = sign > 0 ? 1 : 0;
  s.ss[0] += sign * y;
  s.ss.segment(1, d) += (sign * y) * z_.row(i).head(d).transpose();
  Eigen::VectorXd v(d + 1);
  v[0] = 1.0;
  v.tail(d) = z_.row(i).head(d).transpose();
  v *= std::sqrt(options_.c);
  if (!CholeskyRank1(s.l, d + 1, std::move(v), sign)) Rebuild(s, cls);
}

void OnlineOisvm::Rebuild(ClassState& s, int cls) {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  Matrix h = Matrix::Zero(d + 1, d + 1);
  h(0, 0) = options_.bias_ridge;
  for (Eigen::Index j = 0; j < d; ++j)
    for (Eigen::Index k = 0; k < d; ++k)
      h(j + 1, k + 1) = z_(basis_[std::max(j, k)], std::min(j, k));
  Eigen::VectorXd zi(d + 1), ss = Eigen::VectorXd::Zero(d + 1);
  for (int i = 0; i < n_; ++i) {
    if (!s.active[i]) continue;
    zi[0] = 1.0;
    zi.tail(d) = z_.row(i).head(d).transpose();
    h.selfadjointView<Eigen::Lower>().rankUpdate(zi, options_.c);
    ss += Y(cls, i) * zi;
  }
  Eigen::LLT<Matrix, Eigen::Lower> llt(h);  // reads the lower triangle only
  // A nearly flat kernel with a tiny eta makes the bias column nearly a combination of the basis
  // columns: H is then singular to rounding. Add the smallest diagonal jitter that works.
  double jitter = 1e-14 * h.diagonal().cwiseAbs().maxCoeff();
  for (int k = 0; llt.info() != Eigen::Success; ++k, jitter *= 10.0) {
    if (k == 8)
      throw Error(StrCat("oisvm: Hessian not positive definite with ", basis_.size(),
                         " basis vectors even with diagonal jitter ", jitter, " (eta ",
                         options_.eta, " too small for this kernel?)"));
    h.diagonal().array() += jitter;
    llt.compute(h);
  }
  s.l.topLeftCorner(d + 1, d + 1) = llt.matrixL();
  s.ss.head(d + 1) = ss;
  ++s.rebuilds;
}

int OnlineOisvm::Newton(ClassState& s, int cls, int max_iterations) {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size()), m = d + 1;
  auto solve = [&] {
    auto l = s.l.topLeftCorner(m, m).triangularView<Eigen::Lower>();
    Eigen::VectorXd x = options_.c * s.ss.head(m);
    l.solveInPlace(x);
    l.transpose().solveInPlace(x);
    s.x.head(m) = x;
  };
  std::vector<int> enter, leave;
  for (int it = 1; it <= max_iterations; ++it) {
    solve();
    Eigen::VectorXd f = z_.topLeftCorner(n_, d) * s.x.segment(1, d);
    enter.clear();
    leave.clear();
    for (int i = 0; i < n_; ++i) {
      const bool violates = Y(cls, i) * (f[i] + s.x[0]) < 1.0;
      if (violates && !s.active[i]) enter.push_back(i);
      if (!violates && s.active[i]) leave.push_back(i);
    }
    if (enter.empty() && leave.empty()) return it;
    // Updates before downdates keep H as well conditioned as possible in between.
    for (int i : enter) Rank1(s, cls, i, +1.0);
    for (int i : leave) Rank1(s, cls, i, -1.0);
  }
  solve();  // coefficients of the last active set
  return max_iterations;
}

int OnlineOisvm::Refit(int max_iterations) {
  HRIBENCH_CHECK(max_iterations >= 1);
  std::vector<int> steps(classes_.size(), 0);
  ParallelFor(classes_.size(), options_.threads, [&](size_t c) {
    steps[c] = Newton(classes_[c], static_cast<int>(c), max_iterations);
  });
  return steps.empty() ? 0 : *std::max_element(steps.begin(), steps.end());
}

void OnlineOisvm::MarginsFromBasis(const double* k_basis, double* margins) const {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  for (int c = 0; c < num_classes(); ++c) {
    const ClassState& s = classes_[c];
    if (s.positives == 0 || s.positives == n_) {
      margins[c] = s.positives == 0 ? -kNeverWins : kNeverWins;
      continue;
    }
    double f = s.x[0];
    for (Eigen::Index j = 0; j < d; ++j) f += k_basis[j] * s.x[j + 1];
    margins[c] = f;
  }
}

Matrix OnlineOisvm::Margins(const Matrix& k) const {
  HRIBENCH_CHECK_MSG(k.cols() >= n_, "kernel has ", k.cols(), " columns, ", n_, " samples seen");
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  Matrix out(k.rows(), num_classes());
  std::vector<double> kb(d), mg(num_classes());
  for (Eigen::Index i = 0; i < k.rows(); ++i) {
    for (Eigen::Index j = 0; j < d; ++j) kb[j] = k(i, basis_[j]);
    MarginsFromBasis(kb.data(), mg.data());
    for (int c = 0; c < num_classes(); ++c) out(i, c) = mg[c];
  }
  return out;
}

OneVsAllOisvm OnlineOisvm::ToBatchModel() const {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  Matrix beta = Matrix::Zero(d, num_classes());
  std::vector<double> bias(num_classes());
  for (int c = 0; c < num_classes(); ++c) {
    const ClassState& s = classes_[c];
    if (s.positives == 0 || s.positives == n_) {
      bias[c] = s.positives == 0 ? -kNeverWins : kNeverWins;
      continue;
    }
    beta.col(c) = s.x.segment(1, d);
    bias[c] = s.x[0];
  }
  return OneVsAllOisvm::FromParts(basis_, beta, bias, n_, options_.max_newton);
}

int64_t OnlineOisvm::refactorisations() const {
  int64_t total = 0;
  for (const ClassState& s : classes_) total += s.rebuilds;
  return total;
}

Matrix OnlineOisvm::GramInverse() const {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size());
  return kinv_.topLeftCorner(d, d);
}

Matrix OnlineOisvm::Hessian(int c) const {
  const Eigen::Index m = static_cast<Eigen::Index>(basis_.size()) + 1;
  const Matrix l = classes_.at(c).l.topLeftCorner(m, m).triangularView<Eigen::Lower>();
  return l * l.transpose();
}

std::vector<int> OnlineOisvm::ActiveSet(int c) const {
  std::vector<int> out;
  for (int i = 0; i < n_; ++i)
    if (classes_.at(c).active[i]) out.push_back(i);
  return out;
}

Eigen::VectorXd OnlineOisvm::Coefficients(int c) const {
  return classes_.at(c).x.head(static_cast<Eigen::Index>(basis_.size()) + 1);
}

std::string OnlineOisvm::Summary() const {
  return StrCat(num_classes(), " classes, basis of ", basis_.size(), " of ", n_, " samples seen, ",
                mistakes_, " online mistakes, ", refactorisations(), " refactorisations");
}

// Parts: header, labels, basis, z, K_BB^-1, chol(K_BB), then per class L, [ss x],
// [active; positives].
std::string OnlineOisvm::Serialize() const {
  const Eigen::Index d = static_cast<Eigen::Index>(basis_.size()), m = d + 1;
  Matrix head(1, 12);
  head << 1, n_, static_cast<double>(d), num_classes(), options_.c, options_.eta,
      options_.max_newton, options_.bias_ridge, static_cast<double>(mistakes_),
      static_cast<double>(kernel_evals_), static_cast<double>(refactorisations()),
      options_.ald_from_inverse ? 1.0 : 0.0;
  Matrix labels(n_, 1), basis(d, 1);
  for (int i = 0; i < n_; ++i) labels(i, 0) = labels_[i];
  for (Eigen::Index j = 0; j < d; ++j) basis(j, 0) = basis_[j];
  std::vector<std::string> parts{SerializeMatrix(head),
                                 SerializeMatrix(labels),
                                 SerializeMatrix(basis),
                                 SerializeMatrix(Matrix(z_.topLeftCorner(n_, d))),
                                 SerializeMatrix(Matrix(kinv_.topLeftCorner(d, d))),
                                 SerializeMatrix(Matrix(lk_.topLeftCorner(d, d)))};
  for (const ClassState& s : classes_) {
    Matrix vec(m, 2), act(n_ + 1, 1);
    vec.col(0) = s.ss.head(m);
    vec.col(1) = s.x.head(m);
    for (int i = 0; i < n_; ++i) act(i, 0) = s.active[i];
    act(n_, 0) = static_cast<double>(s.positives);
    parts.push_back(SerializeMatrix(Matrix(s.l.topLeftCorner(m, m))));
    parts.push_back(SerializeMatrix(vec));
    parts.push_back(SerializeMatrix(act));
  }
  return PackParts(parts);
}

OnlineOisvm OnlineOisvm::Deserialize(const std::string& bytes) {
  const std::vector<std::string> parts = UnpackParts(bytes, "online oisvm");
  if (parts.size() < 6) throw Error("online oisvm: fewer than 6 parts");
  const Matrix head = DeserializeMatrix(parts[0]);
  if (head.rows() != 1 || head.cols() != 12 || head(0, 0) != 1)
    throw Error("online oisvm: bad header (expected version 1)");
  const int n = static_cast<int>(head(0, 1)), d = static_cast<int>(head(0, 2));
  const int classes = static_cast<int>(head(0, 3));
  if (n < 0 || d < 0 || d > n || classes < 1 ||
      parts.size() != 6 + 3 * static_cast<size_t>(classes))
    throw Error("online oisvm: inconsistent sizes in the header");
  OnlineOisvm o;
  o.options_.c = head(0, 4);
  o.options_.eta = head(0, 5);
  o.options_.max_newton = static_cast<int>(head(0, 6));
  o.options_.bias_ridge = head(0, 7);
  o.options_.ald_from_inverse = head(0, 11) != 0.0;
  const std::string err = o.options_.Check();
  if (!err.empty()) throw Error("online oisvm: " + err);
  o.mistakes_ = static_cast<int64_t>(head(0, 8));
  o.kernel_evals_ = static_cast<int64_t>(head(0, 9));
  const Matrix labels = DeserializeMatrix(parts[1]), basis = DeserializeMatrix(parts[2]);
  const Matrix z = DeserializeMatrix(parts[3]), kinv = DeserializeMatrix(parts[4]);
  const Matrix lk = DeserializeMatrix(parts[5]);
  if (labels.rows() != n || labels.cols() != 1 || basis.rows() != d || basis.cols() != 1 ||
      z.rows() != n || z.cols() != d || kinv.rows() != d || kinv.cols() != d || lk.rows() != d ||
      lk.cols() != d)
    throw Error("online oisvm: inconsistent matrix sizes");
  for (int i = 0; i < n; ++i) {
    const int l = static_cast<int>(labels(i, 0));
    if (l < 0 || l >= classes) throw Error(StrCat("online oisvm: label ", l, " out of range"));
    o.labels_.push_back(l);
  }
  o.classes_.resize(classes);
  o.Reserve(n, d);  // while basis_ and n_ are still empty
  for (int j = 0; j < d; ++j) {
    const int b = static_cast<int>(basis(j, 0));
    if (b < 0 || b >= n || (j > 0 && b <= o.basis_.back()))
      throw Error(StrCat("online oisvm: basis index ", b, " invalid"));
    o.basis_.push_back(b);
  }
  o.n_ = n;
  o.z_.topLeftCorner(n, d) = z;
  o.kinv_.topLeftCorner(d, d) = kinv;
  o.lk_.topLeftCorner(d, d) = lk;
  for (int c = 0; c < classes; ++c) {
    ClassState& s = o.classes_[c];
    const Matrix l = DeserializeMatrix(parts[6 + 3 * c]);
    const Matrix vec = DeserializeMatrix(parts[7 + 3 * c]);
    const Matrix act = DeserializeMatrix(parts[8 + 3 * c]);
    if (l.rows() != d + 1 || l.cols() != d + 1 || vec.rows() != d + 1 || vec.cols() != 2 ||
        act.rows() != n + 1 || act.cols() != 1)
      throw Error(StrCat("online oisvm: class ", c, " is malformed"));
    s.l.topLeftCorner(d + 1, d + 1) = l;
    s.ss.head(d + 1) = vec.col(0);
    s.x.head(d + 1) = vec.col(1);
    for (int i = 0; i < n; ++i) s.active.push_back(act(i, 0) != 0.0);
    s.positives = static_cast<int64_t>(act(n, 0));
  }
  o.classes_[0].rebuilds = static_cast<int64_t>(head(0, 10));  // the total, kept on class 0
  return o;
}

}  // namespace hribench::learn
