#include "core/learn/chi2.h"

#include <Eigen/Eigenvalues>
#include <catch.hpp>
#include <cmath>

#include "core/learn/combination.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::learn;

namespace {
FeatureMatrix RandomHistograms(int n, int d, uint64_t seed, bool with_zeros) {
  Rng rng(seed);
  FeatureMatrix x(n, d);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j)
      x(i, j) = (with_zeros && rng.Uniform() < 0.3) ? 0.f : float(rng.Uniform());
    x.row(i) /= std::max(1e-6f, x.row(i).sum());
  }
  return x;
}
// Straightforward reference: chi2 = sum (a-b)^2/(a+b), skipping empty bins.
double BruteChi2(const FeatureMatrix& x, int i, const FeatureMatrix& y, int j) {
  double s = 0;
  for (int k = 0; k < x.cols(); ++k) {
    double a = x(i, k), b = y(j, k);
    if (a + b != 0) s += (a - b) * (a - b) / (a + b);
  }
  return s;
}
}  // namespace

TEST_CASE("chi2 distance matrix equals a brute-force reference") {
  const FeatureMatrix x = RandomHistograms(17, 23, 1, true);
  const FeatureMatrix y = RandomHistograms(9, 23, 2, true);
  const Matrix dxy = Chi2DistanceMatrix(x, y, 2);
  const Matrix dxx = Chi2DistanceMatrix(x, 2);
  for (int i = 0; i < x.rows(); ++i) {
    for (int j = 0; j < y.rows(); ++j)
      CHECK(dxy(i, j) == Approx(BruteChi2(x, i, y, j)).epsilon(1e-9));
    for (int j = 0; j < x.rows(); ++j)
      CHECK(dxx(i, j) == Approx(BruteChi2(x, i, x, j)).margin(1e-12));
    CHECK(dxx(i, i) == 0.0);
  }
  // Known value: a = (1, 0), b = (0, 1): chi2 = 1 + 1 = 2; a = b: 0.
  const float a[2] = {1.f, 0.f}, b[2] = {0.f, 1.f};
  CHECK(Chi2Distance(a, b, 2) == Approx(2.0));
  CHECK(Chi2Distance(a, a, 2) == 0.0);
}

TEST_CASE("exp-chi2 kernel uses A = mean chi2 over training pairs") {
  const FeatureMatrix x = RandomHistograms(12, 8, 3, false);
  const Matrix d = Chi2DistanceMatrix(x);
  double s = 0;
  int c = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j) s += BruteChi2(x, i, x, j), ++c;
  const double a = MeanPairDistance(d);
  CHECK(a == Approx(s / c));
  const std::vector<int> sub = {1, 4, 7};
  CHECK(MeanPairDistance(d, sub) == Approx((d(1, 4) + d(1, 7) + d(4, 7)) / 3));
  const Matrix k = ExpChi2Kernel(d, a);
  CHECK(k(0, 0) == 1.0);
  CHECK(k(2, 5) == Approx(std::exp(-d(2, 5) / a)));
  // In place: bit-identical (the chapter3 tables must not depend on which one is used).
  Matrix kin = d;
  ExpChi2KernelInPlace(&kin, a);
  CHECK(kin == k);
  const Matrix odd = Chi2DistanceMatrix(RandomHistograms(7, 8, 9, true), x);  // 7 x 12, odd size
  Matrix oddin = odd;
  ExpChi2KernelInPlace(&oddin, a);
  CHECK(oddin == ExpChi2Kernel(odd, a));
  // The kernel matrix of a valid kernel is positive semi-definite.
  Eigen::SelfAdjointEigenSolver<Matrix> es(k);
  CHECK(es.eigenvalues().minCoeff() > -1e-9);
}

TEST_CASE("distance matrices do not depend on the thread count") {
  const FeatureMatrix x = RandomHistograms(40, 30, 4, true);
  CHECK(Chi2DistanceMatrix(x, 1) == Chi2DistanceMatrix(x, 2));
}

TEST_CASE("DLC distance equals the distance of the concatenated descriptors") {
  const FeatureMatrix a = RandomHistograms(10, 5, 5, true);
  const FeatureMatrix b = RandomHistograms(10, 7, 6, true);
  const FeatureMatrix ab = ConcatenateDescriptors({&a, &b});
  REQUIRE(ab.cols() == 12);
  CHECK(ab(3, 6) == b(3, 1));
  const Matrix da = Chi2DistanceMatrix(a), db = Chi2DistanceMatrix(b);
  const Matrix dab = Chi2DistanceMatrix(ab);
  CHECK((DlcDistance({&da, &db}) - dab).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("distance matrices are bit-identical to the scalar chi2 of each pair (AVX2 lanes)") {
  // Sizes around the 4-row blocks of the vector path, empty bins in both, and whole empty rows.
  if (!Chi2UsesAvx2()) WARN("this CPU has no AVX2: only the scalar path is checked");
  for (int m : {1, 2, 3, 4, 5, 9}) {
    FeatureMatrix x = RandomHistograms(6, 37, 10 + m, true);
    FeatureMatrix y = RandomHistograms(m, 37, 20 + m, true);
    x.row(2).setZero();
    y.row(m - 1).setZero();
    const Matrix dxy = Chi2DistanceMatrix(x, y, 2);
    const Matrix dyy = Chi2DistanceMatrix(y, 1);
    for (int i = 0; i < x.rows(); ++i)
      for (int j = 0; j < m; ++j) {
        const double ref = Chi2Distance(x.row(i).data(), y.row(j).data(), 37);
        CHECK(dxy(i, j) == ref);  // exact: tables must not depend on the path that ran
      }
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        CHECK(dyy(i, j) == (i == j ? 0.0 : Chi2Distance(y.row(i).data(), y.row(j).data(), 37)));
  }
}
