#include "core/learn/pca.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::learn {

std::string PcaOptions::Check() const {
  if (components < 1) return StrCat("pca.components must be >= 1, got ", components);
  if (power_iterations < 1)
    return StrCat("pca.power_iterations must be >= 1, got ", power_iterations);
  return "";
}

namespace {
// Orthonormal basis of the columns of a (n x b, n >= b), by Householder QR.
Eigen::MatrixXd Orthonormalise(const Eigen::MatrixXd& a) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.householderQ() * Eigen::MatrixXd::Identity(a.rows(), a.cols());
}
}  // namespace

Pca Pca::Fit(const FeatureMatrix& x, const PcaOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  const Eigen::Index n = x.rows();
  const Eigen::Index d = x.cols();
  const Eigen::Index k = options.components;
  if (n < 2 || k > std::min(n, d))
    throw Error(StrCat("pca: ", k,
                       " components need at least that many samples and dimensions, got ", n,
                       " samples of ", d, " dimensions"));
  Pca p;
  p.whiten_ = options.whiten;
  // Centred in place: one n x d double copy of x instead of two (the same values).
  Eigen::MatrixXd c = x.cast<double>();
  p.mean_ = c.colwise().mean().transpose();
  c.rowwise() -= p.mean_.transpose();
  const double norm = 1.0 / static_cast<double>(n - 1);
  p.components_.resize(d, k);
  p.variances_.resize(k);
  if (d <= n) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es((c.transpose() * c) * norm);
    // Eigen sorts ascending: take the last k, largest first.
    for (Eigen::Index j = 0; j < k; ++j) {
      p.components_.col(j) = es.eigenvectors().col(d - 1 - j);
      p.variances_[j] = std::max(0.0, es.eigenvalues()[d - 1 - j]);
    }
  } else {
    // Gram matrix G = c c^T / (n - 1); component j is c^T u_j / |c^T u_j| for its eigenvector u_j.
    const Eigen::Index b = std::min<Eigen::Index>(n, k + std::max<Eigen::Index>(64, k / 4));
    const bool iterative = options.solver == PcaOptions::Solver::kIterative ||
                           (options.solver == PcaOptions::Solver::kAuto && 4 * b <= n);
    if (!iterative) {
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es((c * c.transpose()) * norm);
      for (Eigen::Index j = 0; j < k; ++j) {
        p.variances_[j] = std::max(0.0, es.eigenvalues()[n - 1 - j]);
        p.components_.col(j) = c.transpose() * es.eigenvectors().col(n - 1 - j);
      }
    } else {
      // Lower triangle by a rank update (half the products of c c^T), then mirrored.
      Eigen::MatrixXd g = Eigen::MatrixXd::Zero(n, n);
      g.selfadjointView<Eigen::Lower>().rankUpdate(c, norm);
      g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
      Rng rng(options.seed);
      Eigen::MatrixXd q(n, b);
      for (Eigen::Index j = 0; j < b; ++j)
        for (Eigen::Index i = 0; i < n; ++i) q(i, j) = rng.Normal();
      q = Orthonormalise(g * q);
      for (int it = 1; it < options.power_iterations; ++it) q = Orthonormalise(g * q);
      // Rayleigh-Ritz on span(q): eigenpairs of q^T G q (b x b).
      const Eigen::MatrixXd t = q.transpose() * (g * q);
      g = Eigen::MatrixXd();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (t + t.transpose()));
      Eigen::MatrixXd u(n, k);  // Gram eigenvectors, largest first
      for (Eigen::Index j = 0; j < k; ++j) {
        p.variances_[j] = std::max(0.0, es.eigenvalues()[b - 1 - j]);
        u.col(j) = q * es.eigenvectors().col(b - 1 - j);
      }
      p.components_ = c.transpose() * u;  // all k in one pass over c
    }
    for (Eigen::Index j = 0; j < k; ++j) {
      const double len = p.components_.col(j).norm();
      if (len > 0)
        p.components_.col(j) /= len;
      else
        p.components_.col(j).setZero();
    }
  }
  // Deterministic sign: the largest-magnitude entry of each component is positive.
  for (Eigen::Index j = 0; j < k; ++j) {
    Eigen::Index imax = 0;
    p.components_.col(j).cwiseAbs().maxCoeff(&imax);
    if (p.components_(imax, j) < 0) p.components_.col(j) *= -1.0;
  }
  return p;
}

FeatureMatrix Pca::Transform(const FeatureMatrix& x) const {
  HRIBENCH_CHECK_MSG(x.cols() == mean_.size(), "pca: ", x.cols(), " columns, fitted on ",
                     mean_.size());
  Eigen::MatrixXd y = (x.cast<double>().rowwise() - mean_.transpose()) * components_;
  if (whiten_)
    for (Eigen::Index j = 0; j < y.cols(); ++j)
      y.col(j) /= std::sqrt(std::max(variances_[j], 1e-300));
  return y.cast<float>();
}

std::string Pca::Summary() const {
  return StrCat("PCA ", mean_.size(), " -> ", components_.cols(), " dimensions, top variance ",
                variances_.size() ? variances_[0] : 0.0);
}

}  // namespace hribench::learn
