#include "core/learn/oisvm_online.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <catch.hpp>
#include <cmath>

#include "core/learn/learn_test_util.h"
#include "core/learn/oisvm.h"
#include "core/learn/svm.h"
#include "core/learn/toy2d.h"
#include "core/util/error.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::learn;

namespace {

Matrix RandomPoints(int n, uint64_t seed) {
  Rng rng(seed);
  Matrix x(n, 2);
  for (int i = 0; i < n; ++i) x(i, 0) = rng.Normal(), x(i, 1) = rng.Normal();
  return x;
}

// Explicit feature map of the kernel (1 + a.b)^2 in 2-D: phi(a).phi(b) = (1 + a.b)^2.
Eigen::VectorXd Phi(const Matrix& x, int i) {
  const double a = x(i, 0), b = x(i, 1), r2 = std::sqrt(2.0);
  Eigen::VectorXd p(6);
  p << 1.0, r2 * a, r2 * b, a * a, b * b, r2 * a * b;
  return p;
}

// Squared distance of phi(x_t) from span(phi(B)) for a Gaussian kernel, from a fresh
// eigen-decomposition of K_BB (no incremental state).
double GaussianAldBruteForce(const Matrix& x, const std::vector<int>& basis, int t, double gamma) {
  const int d = static_cast<int>(basis.size());
  if (d == 0) return 1.0;
  Matrix kbb(d, d);
  Eigen::VectorXd kb(d);
  for (int j = 0; j < d; ++j) {
    kb[j] = GaussianKernel(x, t, x, basis[j], gamma);
    for (int k = 0; k < d; ++k) kbb(j, k) = GaussianKernel(x, basis[j], x, basis[k], gamma);
  }
  const Eigen::SelfAdjointEigenSolver<Matrix> es(kbb);
  const Eigen::VectorXd proj = es.eigenvectors().transpose() * kb;
  return 1.0 - (proj.array().square() / es.eigenvalues().array()).sum();
}

double ErrorRate(const std::vector<int>& predicted, const std::vector<int>& truth) {
  return 1.0 - hribench::learn::testing::Accuracy(predicted, truth);
}

}  // namespace

TEST_CASE("Online OISVM: ALD distance is the least-squares residual in feature space") {
  // Polynomial kernel with a 6-D feature map: the residual of projecting phi(x_t) on the basis'
  // features is computed with a QR least-squares solve, independently of the Gram inverse.
  const Matrix x = RandomPoints(60, 3);
  auto kernel = [&](int i, int j) {
    const double dot = x(i, 0) * x(j, 0) + x(i, 1) * x(j, 1);
    return (1.0 + dot) * (1.0 + dot);
  };
  OnlineOisvmOptions o;
  o.eta = 0.05;
  o.c = 1.0;
  OnlineOisvm m(2, o);
  for (int t = 0; t < x.rows(); ++t) {
    double brute = Phi(x, t).squaredNorm();
    if (!m.basis().empty()) {
      Matrix fb(6, static_cast<Eigen::Index>(m.basis().size()));
      for (size_t j = 0; j < m.basis().size(); ++j) fb.col(j) = Phi(x, m.basis()[j]);
      const Eigen::VectorXd a = fb.colPivHouseholderQr().solve(Phi(x, t));
      brute = (Phi(x, t) - fb * a).squaredNorm();
    }
    const OnlineOisvmStep s = m.Add(x(t, 0) + x(t, 1) > 0 ? 1 : 0, kernel);
    INFO("sample " << t);
    CHECK(s.delta == Approx(brute).margin(1e-7));
    if (std::abs(brute - o.eta) > 1e-6) CHECK(s.joined == (brute > o.eta));
  }
  // The feature space has 6 dimensions: the basis spans it and stops growing.
  CHECK(m.basis().size() == 6);
}

TEST_CASE("Online OISVM: Gram inverse, Hessian and coefficients match fresh computations") {
  const double gamma = 1.0;
  const Matrix x = RandomPoints(400, 5);
  std::vector<int> labels(400);
  for (int i = 0; i < 400; ++i) labels[i] = (x(i, 0) * x(i, 0) + x(i, 1) > 0.5) ? 1 : 0;
  auto kernel = [&](int i, int j) { return GaussianKernel(x, i, x, j, gamma); };
  OnlineOisvmOptions o;
  o.eta = 0.01;
  o.c = 1.0;
  OnlineOisvm m(2, o);
  int checked = 0;
  for (int t = 0; t < 400; ++t) {
    const double brute = GaussianAldBruteForce(x, m.basis(), t, gamma);
    const OnlineOisvmStep s = m.Add(labels[t], kernel);
    if (t % 7 == 0) {
      INFO("sample " << t);
      CHECK(s.delta == Approx(brute).margin(1e-8));
      ++checked;
    }
  }
  CHECK(checked > 50);
  const int d = static_cast<int>(m.basis().size());
  CHECK(d > 30);
  CHECK(d < 200);
  Matrix kbb(d, d);
  for (int j = 0; j < d; ++j)
    for (int k = 0; k < d; ++k) kbb(j, k) = kernel(m.basis()[j], m.basis()[k]);
  CHECK((m.GramInverse() * kbb - Matrix::Identity(d, d)).cwiseAbs().maxCoeff() < 1e-6);

  // After Refit: the active set is exactly the margin violators of the coefficients, and the
  // coefficients solve [diag(r, K_BB) + C Z_S^T Z_S] x = C Z_S^T y_S (built here from scratch).
  m.Refit();
  CHECK(m.refactorisations() == 0);
  for (int c = 0; c < 2; ++c) {
    const Eigen::VectorXd coef = m.Coefficients(c);
    Matrix h = Matrix::Zero(d + 1, d + 1);
    h(0, 0) = o.bias_ridge;
    h.bottomRightCorner(d, d) = kbb;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(d + 1), z(d + 1);
    std::vector<int> violators;
    for (int i = 0; i < 400; ++i) {
      z[0] = 1.0;
      for (int j = 0; j < d; ++j) z[j + 1] = kernel(i, m.basis()[j]);
      const double y = labels[i] == c ? 1.0 : -1.0;
      if (y * z.dot(coef) < 1.0) {
        violators.push_back(i);
        h += o.c * z * z.transpose();
        rhs += o.c * y * z;
      }
    }
    CHECK(violators == m.ActiveSet(c));
    CHECK((m.Hessian(c) - h).cwiseAbs().maxCoeff() < 1e-8 * h.cwiseAbs().maxCoeff());
    const Eigen::VectorXd direct = h.ldlt().solve(rhs);
    CHECK((direct - coef).cwiseAbs().maxCoeff() < 1e-6 * (1.0 + direct.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("Online OISVM after Refit: the batch form's basis and margins") {
  SECTION("exp-chi2, 3 classes") {
    const auto [ytr, yte, k, kt] = hribench::learn::testing::ToyKernels(150, 60, 6, 0.6, 11);
    OisvmOptions bo;
    bo.eta = 0.2;
    const OneVsAllOisvm batch = OneVsAllOisvm::Train(k, ytr, 3, bo);
    OnlineOisvmOptions o;
    o.eta = bo.eta;
    o.c = bo.c;
    OnlineOisvm m(3, o);
    for (size_t t = 0; t < ytr.size(); ++t) m.Add(ytr[t], [&](int i, int j) { return k(i, j); });
    m.Refit();
    CHECK(m.basis() == batch.basis());
    const Matrix want = batch.Margins(kt);
    CHECK((m.Margins(kt) - want).cwiseAbs().maxCoeff() < 1e-6);
    CHECK((m.ToBatchModel().Margins(kt) - want).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(m.ToBatchModel().basis() == batch.basis());
  }
  SECTION("Gaussian kernel, noisy half-plane") {
    const NoisyHalfplane p = MakeNoisyHalfplane(1200, 0.1, 21);
    const int ntr = p.num_train(), nte = 1200 - ntr;
    Matrix k(ntr, ntr), kt(nte, ntr);
    for (int i = 0; i < ntr; ++i)
      for (int j = 0; j < ntr; ++j) k(i, j) = GaussianKernel(p.x, i, p.x, j, 1.0);
    for (int i = 0; i < nte; ++i)
      for (int j = 0; j < ntr; ++j) kt(i, j) = GaussianKernel(p.x, ntr + i, p.x, j, 1.0);
    const std::vector<int> ytr(p.label.begin(), p.label.begin() + ntr);
    OisvmOptions bo;
    bo.eta = 0.01;
    bo.c = 1.0;
    const OneVsAllOisvm batch = OneVsAllOisvm::Train(k, ytr, 2, bo);
    OnlineOisvmOptions o;
    o.eta = bo.eta;
    o.c = bo.c;
    OnlineOisvm m(2, o);
    for (int t = 0; t < ntr; ++t) m.Add(ytr[t], [&](int i, int j) { return k(i, j); });
    const Matrix before = m.Margins(kt);
    m.Refit();
    CHECK(m.basis() == batch.basis());
    const Matrix want = batch.Margins(kt);
    CHECK((m.Margins(kt) - want).cwiseAbs().maxCoeff() < 1e-6);
    // The online coefficients before the refit are already close to the optimum.
    CHECK((before - want).cwiseAbs().maxCoeff() < 0.5);
  }
}

TEST_CASE("Online OISVM: ALD from the Cholesky factor keeps the batch basis at tiny eta") {
  // eta 1e-8 with a Gaussian kernel: K_BB's smallest eigenvalue is ~1e-13, the Gram inverse has
  // lost most of its digits; the Cholesky factor (default) still decides like the batch form.
  const NoisyHalfplane p = MakeNoisyHalfplane(1200, 0.1, 3);
  const int n = 600;
  Matrix k(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) k(i, j) = GaussianKernel(p.x, i, p.x, j, 1.0);
  const std::vector<int> y(p.label.begin(), p.label.begin() + n);
  auto kernel = [&](int i, int j) { return k(i, j); };
  for (double eta : {1e-2, 1e-8}) {
    OisvmOptions bo;
    bo.eta = eta;
    bo.c = 100.0;
    const OneVsAllOisvm batch = OneVsAllOisvm::Train(k, y, 2, bo);
    OnlineOisvmOptions o;
    o.eta = eta;
    o.c = 100.0;
    OnlineOisvm chol(2, o);
    o.ald_from_inverse = true;
    OnlineOisvm inv(2, o);
    for (int t = 0; t < n; ++t) chol.Add(y[t], kernel), inv.Add(y[t], kernel);
    INFO("eta " << eta << ": batch " << batch.basis().size() << ", Cholesky " << chol.basis().size()
                << ", Gram inverse " << inv.basis().size());
    CHECK(chol.basis() == batch.basis());
    if (eta > 1e-3) CHECK(inv.basis() == batch.basis());  // well conditioned: both agree
  }
}

TEST_CASE("Online OISVM: a lost downdate rebuilds the Hessian, which stays exact") {
  // C 1e6 on an ill-conditioned basis: some Cholesky downdates lose positive definiteness and H
  // is rebuilt from scratch; afterwards the factor still equals H built here from the kernel.
  const NoisyHalfplane p = MakeNoisyHalfplane(1200, 0.1, 3);
  const int n = 600;
  auto kernel = [&](int i, int j) { return GaussianKernel(p.x, i, p.x, j, 1.0); };
  OnlineOisvmOptions o;
  o.eta = 1e-6;
  o.c = 1e6;
  OnlineOisvm m(2, o);
  for (int t = 0; t < n; ++t) m.Add(p.label[t], kernel);
  m.Refit();
  CHECK(m.refactorisations() > 0);
  const int d = static_cast<int>(m.basis().size());
  for (int c = 0; c < 2; ++c) {
    Matrix h = Matrix::Zero(d + 1, d + 1);
    h(0, 0) = o.bias_ridge;
    for (int j = 0; j < d; ++j)
      for (int k = 0; k < d; ++k) h(j + 1, k + 1) = kernel(m.basis()[j], m.basis()[k]);
    Eigen::VectorXd z(d + 1);
    for (int i : m.ActiveSet(c)) {
      z[0] = 1.0;
      for (int j = 0; j < d; ++j) z[j + 1] = kernel(i, m.basis()[j]);
      h += o.c * z * z.transpose();
    }
    CHECK((m.Hessian(c) - h).cwiseAbs().maxCoeff() < 1e-8 * h.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("Online OISVM: exact serialisation, learning continues bit for bit, any thread count") {
  const auto [ytr, yte, k, kt] = hribench::learn::testing::ToyKernels(160, 30, 6, 0.6, 4);
  auto kernel = [&](int i, int j) { return k(i, j); };
  OnlineOisvmOptions o;
  o.eta = 0.15;
  OnlineOisvm whole(3, o);
  for (int t = 0; t < 160; ++t) whole.Add(ytr[t], kernel);

  OnlineOisvm first(3, o);
  for (int t = 0; t < 90; ++t) first.Add(ytr[t], kernel);
  const std::string bytes = first.Serialize();
  OnlineOisvm resumed = OnlineOisvm::Deserialize(bytes);
  CHECK(resumed.Serialize() == bytes);
  CHECK(resumed.Summary() == first.Summary());
  for (int t = 90; t < 160; ++t) resumed.Add(ytr[t], kernel);
  CHECK(resumed.Serialize() == whole.Serialize());
  CHECK(resumed.Margins(kt) == whole.Margins(kt));

  OnlineOisvmOptions threaded = o;
  threaded.threads = 3;
  OnlineOisvm parallel(3, threaded);
  for (int t = 0; t < 160; ++t) parallel.Add(ytr[t], kernel);
  CHECK(parallel.Serialize() == whole.Serialize());
  CHECK(parallel.Refit() == whole.Refit());
  CHECK(parallel.Serialize() == whole.Serialize());

  CHECK_THROWS_AS(OnlineOisvm::Deserialize(bytes.substr(0, bytes.size() - 8)), Error);
  std::string bad = bytes;
  bad[20] ^= 0x40;  // inside the header matrix
  CHECK_THROWS_AS(OnlineOisvm::Deserialize(bad), Error);
}

TEST_CASE("Online OISVM: continuous learning adds a class that was never seen") {
  // Sequence 1 has classes 0 and 1 only; sequence 2 brings class 2. Before any sample of class 2
  // it never wins; afterwards its test samples are recognised.
  const auto [ytr, yte, k, kt] = hribench::learn::testing::ToyKernels(150, 60, 6, 0.6, 8);
  OnlineOisvmOptions o;
  o.eta = 0.2;
  OnlineOisvm m(3, o);
  // Training order: first every sample of classes 0 and 1, then all samples (class 2 included).
  std::vector<int> order;
  for (int i = 0; i < 150; ++i)
    if (ytr[i] != 2) order.push_back(i);
  for (int i = 0; i < 150; ++i)
    if (ytr[i] == 2) order.push_back(i);
  const int first_block = 100;
  Matrix kp(150, 150), ktp(kt.rows(), 150);  // kernels permuted into arrival order
  for (int a = 0; a < 150; ++a) {
    for (int b = 0; b < 150; ++b) kp(a, b) = k(order[a], order[b]);
    for (Eigen::Index r = 0; r < kt.rows(); ++r) ktp(r, a) = kt(r, order[a]);
  }
  auto kernel_p = [&](int i, int j) { return kp(i, j); };
  for (int a = 0; a < first_block; ++a) m.Add(ytr[order[a]], kernel_p);
  const Matrix mid = m.Margins(ktp);
  for (Eigen::Index r = 0; r < mid.rows(); ++r) CHECK(mid(r, 2) == -1e9);
  for (int a = first_block; a < 150; ++a) m.Add(ytr[order[a]], kernel_p);
  m.Refit();
  const std::vector<int> pred = ArgMaxRows(m.Margins(ktp));
  int hits = 0, total = 0;
  for (size_t r = 0; r < yte.size(); ++r)
    if (yte[r] == 2) total += 1, hits += pred[r] == 2;
  CHECK(total > 10);
  CHECK(hits >= 0.8 * total);
}

TEST_CASE("Online OISVM on DOGMA's demo problem (scaled): sparse basis, libsvm-like error") {
  // DOGMA's demo (n = 20000, 10% label noise, Gaussian gamma 1, C 1, eta 0.01) reports 144 basis
  // vectors and 10.01% test error; libsvm keeps ~3,000 SVs at ~10.6%. Here 3,000 + 3,000 samples.
  const NoisyHalfplane p = MakeNoisyHalfplane(6000, 0.1, 2010);
  const int ntr = p.num_train(), nte = 6000 - ntr;
  OnlineOisvmOptions o;
  o.eta = 0.01;
  o.c = 1.0;
  OnlineOisvm m(2, o);
  auto kernel = [&](int i, int j) { return GaussianKernel(p.x, i, p.x, j, 1.0); };
  for (int t = 0; t < ntr; ++t) m.Add(p.label[t], kernel);
  const int d = static_cast<int>(m.basis().size());
  std::vector<int> pred(nte), truth(p.label.begin() + ntr, p.label.end());
  std::vector<double> kb(d), mg(2);
  for (int i = 0; i < nte; ++i) {
    for (int j = 0; j < d; ++j) kb[j] = GaussianKernel(p.x, ntr + i, p.x, m.basis()[j], 1.0);
    m.MarginsFromBasis(kb.data(), mg.data());
    pred[i] = mg[1] > mg[0] ? 1 : 0;
  }
  const double err = ErrorRate(pred, truth);

  SvmOptions so;
  so.c = 1.0;
  const Matrix xtr = p.x.topRows(ntr);
  const std::vector<int> ytr(p.label.begin(), p.label.begin() + ntr);
  const OneVsAllSvm svm = OneVsAllSvm::TrainRbf(xtr, ytr, 2, 1.0, so);
  const std::vector<int> svs = svm.SupportVectors();
  std::vector<double> row(ntr, 0.0), smg(2);
  std::vector<int> spred(nte);
  for (int i = 0; i < nte; ++i) {
    for (int s : svs) row[s] = GaussianKernel(p.x, ntr + i, p.x, s, 1.0);
    svm.Margins(row.data(), smg.data());
    spred[i] = smg[1] > smg[0] ? 1 : 0;
  }
  const double svm_err = ErrorRate(spred, truth);
  const double bayes = p.BayesTestError();
  INFO("basis " << d << ", error " << err << "; libsvm " << svs.size() << " SVs, error " << svm_err
                << "; Bayes " << bayes << "; online mistakes " << m.mistakes());
  // With 10% label noise every flipped sample is a margin error, so C-SVC keeps > 20% of the
  // training set; the ALD basis only covers the input distribution at resolution eta.
  CHECK(svs.size() > 0.2 * ntr);
  CHECK(d < 0.1 * ntr);
  CHECK(5 * d < static_cast<int>(svs.size()));
  CHECK(err < bayes + 0.02);
  CHECK(err < svm_err + 0.02);
  CHECK(static_cast<double>(m.mistakes()) / ntr < bayes + 0.08);
  CHECK(m.refactorisations() == 0);
}

TEST_CASE("Online OISVM rejects bad options and labels") {
  OnlineOisvmOptions o;
  o.eta = 0;
  CHECK(!o.Check().empty());
  CHECK_THROWS_AS(OnlineOisvm(2, o), Error);
  CHECK_THROWS_AS(OnlineOisvm(0, OnlineOisvmOptions()), Error);
  OnlineOisvm m(2, OnlineOisvmOptions());
  CHECK_THROWS_AS(m.Add(2, [](int, int) { return 1.0; }), Error);
}
