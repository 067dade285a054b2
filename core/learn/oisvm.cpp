#include "core/learn/oisvm.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "core/learn/serialize.h"
#include "core/util/error.h"

namespace hribench::learn {

std::string OisvmOptions::Check() const {
  if (!(c > 0.0)) return StrCat("oisvm.c must be > 0, got ", c);
  if (!(eta > 0.0)) return StrCat("oisvm.eta must be > 0, got ", eta);
  if (max_newton < 1) return StrCat("oisvm.max_newton must be >= 1, got ", max_newton);
  return "";
}

OneVsAllOisvm OneVsAllOisvm::Train(const Matrix& k, const std::vector<int>& labels, int num_classes,
                                   const OisvmOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  const int n = static_cast<int>(k.rows());
  HRIBENCH_CHECK(k.cols() == n && static_cast<int>(labels.size()) == n && num_classes > 0);
  for (int l : labels) HRIBENCH_CHECK_MSG(l >= 0 && l < num_classes, "label ", l, " out of range");
  OneVsAllOisvm m;
  m.num_train_ = n;

  // Basis: incremental Cholesky factor L of K_BB (L L^T = K_BB); delta = K(x,x) - |L^-1 k_B(x)|^2.
  Matrix l(0, 0);
  for (int t = 0; t < n; ++t) {
    const int b = static_cast<int>(m.basis_.size());
    Eigen::VectorXd kb(b);
    for (int j = 0; j < b; ++j) kb[j] = k(m.basis_[j], t);
    Eigen::VectorXd z = kb;
    if (b > 0) l.topLeftCorner(b, b).triangularView<Eigen::Lower>().solveInPlace(z);
    const double delta = k(t, t) - z.squaredNorm();
    if (delta <= options.eta) continue;
    Matrix grown = Matrix::Zero(b + 1, b + 1);
    grown.topLeftCorner(b, b) = l;
    grown.block(b, 0, 1, b) = z.transpose();
    grown(b, b) = std::sqrt(delta);
    l = std::move(grown);
    m.basis_.push_back(t);
  }
  const int nb = static_cast<int>(m.basis_.size());
  HRIBENCH_CHECK_MSG(nb > 0, "oisvm: empty basis (eta ", options.eta, " >= every K(x, x))");
  Matrix knb(n, nb), kbb(nb, nb);
  for (int j = 0; j < nb; ++j) {
    for (int i = 0; i < n; ++i) knb(i, j) = k(i, m.basis_[j]);
    for (int i = 0; i < nb; ++i) kbb(i, j) = k(m.basis_[i], m.basis_[j]);
  }

  m.beta_ = Matrix::Zero(nb, num_classes);
  m.bias_.assign(num_classes, 0.0);
  const double c = options.c;
  for (int cls = 0; cls < num_classes; ++cls) {
    Eigen::VectorXd y(n);
    int positives = 0;
    for (int i = 0; i < n; ++i) {
      y[i] = labels[i] == cls ? 1.0 : -1.0;
      positives += labels[i] == cls;
    }
    if (positives == 0 || positives == n) {
      m.bias_[cls] = positives == 0 ? -1e9 : 1e9;
      continue;
    }
    // Active set S = {i : y_i f(x_i) < 1}; start with every sample. On a fixed S the objective is
    // quadratic: [K_BB + C K_SB^T K_SB, C K_SB^T 1; C 1^T K_SB, C |S|] [beta; b] = C [K_SB^T y_S;
    // 1^T y_S].
    std::vector<char> active(n, 1), previous;
    Eigen::VectorXd beta = Eigen::VectorXd::Zero(nb);
    double bias = 0.0;
    int steps = 0;
    while (steps < options.max_newton && active != previous) {
      ++steps;
      previous = active;
      Matrix a = kbb;
      Eigen::VectorXd ks = Eigen::VectorXd::Zero(nb), rhs = Eigen::VectorXd::Zero(nb + 1);
      double count = 0.0, ysum = 0.0;
      Matrix ksb(0, nb);
      std::vector<int> s;
      for (int i = 0; i < n; ++i)
        if (active[i]) s.push_back(i);
      ksb.resize(static_cast<Eigen::Index>(s.size()), nb);
      for (size_t r = 0; r < s.size(); ++r) {
        ksb.row(static_cast<Eigen::Index>(r)) = knb.row(s[r]);
        ks += knb.row(s[r]).transpose();
        rhs.head(nb) += y[s[r]] * knb.row(s[r]).transpose();
        count += 1.0;
        ysum += y[s[r]];
      }
      Matrix sys(nb + 1, nb + 1);
      sys.topLeftCorner(nb, nb) = a + c * ksb.transpose() * ksb;
      sys.block(0, nb, nb, 1) = c * ks;
      sys.block(nb, 0, 1, nb) = c * ks.transpose();
      sys(nb, nb) = c * std::max(count, 1.0);
      rhs.head(nb) *= c;
      rhs[nb] = c * ysum;
      const Eigen::VectorXd sol = sys.partialPivLu().solve(rhs);
      beta = sol.head(nb);
      bias = sol[nb];
      const Eigen::VectorXd f = knb * beta;
      for (int i = 0; i < n; ++i) active[i] = y[i] * (f[i] + bias) < 1.0;
    }
    m.beta_.col(cls) = beta;
    m.bias_[cls] = bias;
    m.max_steps_ = std::max(m.max_steps_, steps);
  }
  return m;
}

Matrix OneVsAllOisvm::Margins(const Matrix& k_test) const {
  HRIBENCH_CHECK_MSG(k_test.cols() == num_train_, "kernel has ", k_test.cols(),
                     " columns, model was trained on ", num_train_);
  Matrix kb(k_test.rows(), static_cast<Eigen::Index>(basis_.size()));
  for (size_t j = 0; j < basis_.size(); ++j)
    kb.col(static_cast<Eigen::Index>(j)) = k_test.col(basis_[j]);
  Matrix out = kb * beta_;
  for (int c = 0; c < num_classes(); ++c) out.col(c).array() += bias_[c];
  return out;
}

void OneVsAllOisvm::Margins(const double* k_row, double* margins) const {
  for (int c = 0; c < num_classes(); ++c) {
    double s = bias_[c];
    for (size_t j = 0; j < basis_.size(); ++j)
      s += beta_(static_cast<Eigen::Index>(j), c) * k_row[basis_[j]];
    margins[c] = s;
  }
}

std::string OneVsAllOisvm::Summary() const {
  return StrCat(num_classes(), " classes, basis of ", basis_.size(), " of ", num_train_,
                " training samples, ", max_steps_, " Newton steps at most");
}

std::string OneVsAllOisvm::Serialize() const {
  Matrix head(1, 3);
  head << num_train_, max_steps_, num_classes();
  Matrix basis(static_cast<Eigen::Index>(basis_.size()), 1), bias(1, num_classes());
  for (size_t j = 0; j < basis_.size(); ++j) basis(static_cast<Eigen::Index>(j), 0) = basis_[j];
  for (int c = 0; c < num_classes(); ++c) bias(0, c) = bias_[c];
  return PackParts({SerializeMatrix(head), SerializeMatrix(basis), SerializeMatrix(beta_),
                    SerializeMatrix(bias)});
}

OneVsAllOisvm OneVsAllOisvm::Deserialize(const std::string& bytes) {
  const std::vector<std::string> parts = UnpackParts(bytes, "oisvm model", 4);
  const Matrix head = DeserializeMatrix(parts[0]);
  const Matrix basis = DeserializeMatrix(parts[1]);
  OneVsAllOisvm m;
  m.beta_ = DeserializeMatrix(parts[2]);
  const Matrix bias = DeserializeMatrix(parts[3]);
  if (head.rows() != 1 || head.cols() != 3 || basis.cols() != 1 || m.beta_.rows() != basis.rows() ||
      m.beta_.cols() != head(0, 2) || bias.rows() != 1 || bias.cols() != head(0, 2))
    throw Error("oisvm model: inconsistent sizes");
  m.num_train_ = static_cast<int>(head(0, 0));
  m.max_steps_ = static_cast<int>(head(0, 1));
  for (Eigen::Index j = 0; j < basis.rows(); ++j) {
    const int b = static_cast<int>(basis(j, 0));
    if (b < 0 || b >= m.num_train_)
      throw Error(StrCat("oisvm model: basis index ", b, " outside [0, ", m.num_train_, ")"));
    m.basis_.push_back(b);
  }
  for (Eigen::Index c = 0; c < bias.cols(); ++c) m.bias_.push_back(bias(0, c));
  return m;
}

OneVsAllOisvm OneVsAllOisvm::FromParts(std::vector<int> basis, Matrix beta,
                                       std::vector<double> bias, int num_train, int max_steps) {
  HRIBENCH_CHECK(beta.rows() == static_cast<Eigen::Index>(basis.size()) &&
                 beta.cols() == static_cast<Eigen::Index>(bias.size()));
  for (int b : basis) HRIBENCH_CHECK(b >= 0 && b < num_train);
  OneVsAllOisvm m;
  m.basis_ = std::move(basis);
  m.beta_ = std::move(beta);
  m.bias_ = std::move(bias);
  m.num_train_ = num_train;
  m.max_steps_ = max_steps;
  return m;
}

}  // namespace hribench::learn
