#include <catch.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "core/learn/kmeans.h"
#include "core/learn/knn.h"
#include "core/learn/pca.h"
#include "core/util/error.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::learn;

namespace {
FeatureMatrix Blobs(const std::vector<std::vector<float>>& centres, int per, double sigma, Rng& rng,
                    std::vector<int>* labels) {
  const int d = static_cast<int>(centres[0].size());
  FeatureMatrix x(centres.size() * per, d);
  for (size_t c = 0; c < centres.size(); ++c)
    for (int i = 0; i < per; ++i) {
      for (int j = 0; j < d; ++j) x(c * per + i, j) = centres[c][j] + float(rng.Normal(0, sigma));
      if (labels) labels->push_back(static_cast<int>(c));
    }
  return x;
}
}  // namespace

TEST_CASE("k-means finds well-separated blobs, is seeded and thread-independent") {
  Rng rng(1);
  const std::vector<std::vector<float>> c = {{0, 0, 0}, {10, 0, 0}, {0, 10, 5}};
  const FeatureMatrix x = Blobs(c, 300, 0.5, rng, nullptr);
  KMeansOptions o;
  o.k = 3;
  o.seed = 11;
  const KMeansResult r1 = KMeans(x, o);
  o.threads = 2;
  const KMeansResult r2 = KMeans(x, o);
  CHECK(r1.assignment == r2.assignment);
  CHECK(r1.centers == r2.centers);
  for (const auto& want : c) {
    double best = 1e9;
    for (int k = 0; k < 3; ++k) {
      double d = 0;
      for (int j = 0; j < 3; ++j) d += (r1.centers(k, j) - want[j]) * (r1.centers(k, j) - want[j]);
      best = std::min(best, d);
    }
    CHECK(best < 0.05);
  }
  // All points of one blob share a cluster.
  for (int b = 0; b < 3; ++b)
    for (int i = 1; i < 300; ++i) CHECK(r1.assignment[b * 300 + i] == r1.assignment[b * 300]);
  o.k = 2000;
  CHECK_THROWS_AS(KMeans(x, o), Error);
}

TEST_CASE("AssignNearest picks the closest centre") {
  FeatureMatrix c(2, 1), x(3, 1);
  c << 0, 10;
  x << 4.9f, 5.1f, -3;
  CHECK(AssignNearest(x, c) == std::vector<int>{0, 1, 0});
}

TEST_CASE("k-NN and k-medoids on a distance matrix") {
  Rng rng(2);
  std::vector<int> y;
  const FeatureMatrix x = Blobs({{0, 0}, {5, 5}}, 20, 0.3, rng, &y);
  Matrix d(40, 40);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) d(i, j) = (x.row(i) - x.row(j)).norm();
  KnnOptions ko;
  ko.k = 3;
  // Each sample's own distance is 0, so leave-in k-NN reproduces the labels.
  CHECK(KnnPredict(d, y, 2, ko) == y);
  KMedoidsOptions mo;
  mo.k = 2;
  mo.seed = 5;
  const KMedoidsResult r = KMedoids(d, mo);
  for (int i = 0; i < 40; ++i) CHECK((r.assignment[i] == r.assignment[0]) == (y[i] == y[0]));
  CHECK(y[r.medoids[0]] != y[r.medoids[1]]);
}

TEST_CASE("PCA recovers a planted subspace; Gram and covariance paths agree") {
  Rng rng(3);
  // Points on span{e0, e1} in 6D with variances 9 and 1.
  FeatureMatrix x(50, 6);
  x.setZero();
  for (int i = 0; i < 50; ++i) {
    x(i, 0) = float(rng.Normal(0, 3));
    x(i, 1) = float(rng.Normal(0, 1));
    x(i, 2) = 4.f;
  }
  PcaOptions o;
  o.components = 2;
  const Pca p = Pca::Fit(x, o);
  // Both components lie in span{e0, e1}; the first is (nearly) e0.
  for (int j = 0; j < 2; ++j)
    CHECK(p.components().col(j).head(2).squaredNorm() == Approx(1.0).margin(1e-9));
  CHECK(std::abs(p.components()(0, 0)) > 0.99);
  CHECK(p.variances()[0] > p.variances()[1]);
  const FeatureMatrix y = p.Transform(x);
  CHECK(y.col(0).mean() == Approx(0.0).margin(1e-4));
  // Fewer samples than dimensions takes the Gram path: same top component as the covariance.
  const FeatureMatrix few = x.topRows(5);
  const Pca pc = Pca::Fit(few, o);
  const Eigen::MatrixXd f = few.cast<double>();
  const Eigen::MatrixXd cen = f.rowwise() - f.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cen.transpose() * cen / 4.0);
  CHECK(std::abs(pc.components().col(0).dot(es.eigenvectors().col(5))) == Approx(1.0).margin(1e-6));
  CHECK(pc.variances()[0] == Approx(es.eigenvalues()[5]).epsilon(1e-6));
  o.components = 7;
  CHECK_THROWS_AS(Pca::Fit(x, o), Error);
}

TEST_CASE("PCA by subspace iteration agrees with the full Gram decomposition") {
  // n = 600 samples of d = 900 dimensions (d > n: Gram path), spectrum decaying like 1/j; k = 60
  // gives a block of 124 <= n / 4, so kAuto takes the iterative solver.
  Rng rng(8);
  const int n = 600, d = 900, k = 60;
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(d, 200);
  for (int j = 0; j < 200; ++j)
    for (int i = 0; i < d; ++i) basis(i, j) = rng.Normal();
  basis = Eigen::HouseholderQR<Eigen::MatrixXd>(basis).householderQ() *
          Eigen::MatrixXd::Identity(d, 200);
  FeatureMatrix x(n, d);
  for (int s = 0; s < n; ++s) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(d);
    for (int j = 0; j < 200; ++j) v += basis.col(j) * rng.Normal(0, 10.0 / (j + 1));
    for (int i = 0; i < d; ++i) x(s, i) = static_cast<float>(v[i] + rng.Normal(0, 0.01));
  }
  PcaOptions o;
  o.components = k;
  const Pca it = Pca::Fit(x, o);
  o.solver = PcaOptions::Solver::kExact;
  const Pca ex = Pca::Fit(x, o);
  for (int j = 0; j < k; ++j) CHECK(it.variances()[j] == Approx(ex.variances()[j]).epsilon(1e-6));
  // The spans of the first m components agree (projectors). At m = 60 the eigenvalue gap is 3%
  // (variances ~ 1/j^2), where the span itself is ill-conditioned: 8e-5 measured.
  for (auto [m, tol] : {std::pair<int, double>{10, 1e-6}, {30, 1e-5}, {60, 1e-3}}) {
    const Eigen::MatrixXd a = it.components().leftCols(m), b = ex.components().leftCols(m);
    CHECK((a * a.transpose() - b * b.transpose()).norm() < tol);
  }
  // Deterministic: the same fit twice is bit-identical; kAuto took the iterative solver.
  o.solver = PcaOptions::Solver::kIterative;
  CHECK(Pca::Fit(x, o).components() == it.components());
  CHECK(it.components() != ex.components());
  o.power_iterations = 0;
  CHECK_THROWS_AS(Pca::Fit(x, o), Error);
}
