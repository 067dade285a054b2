#include <catch.hpp>
#include <cmath>

#include "core/learn/chi2.h"
#include "core/learn/learn_test_util.h"
#include "core/learn/combination.h"
#include "core/learn/serialize.h"
#include "core/learn/svm.h"
#include "core/util/error.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::learn;

TEST_CASE("one-vs-all SVM: hard-margin known answer on a linear kernel") {
  // Points x = +1 (class 0) and x = -1 (class 1), linear kernel K = x y, large C: the max-margin
  // separator is w = 1, b = 0, so margin_0(x) = x and margin_1(x) = -x.
  Matrix k(2, 2);
  k << 1, -1, -1, 1;
  SvmOptions opt;
  opt.c = 1e6;
  opt.epsilon = 1e-8;
  const OneVsAllSvm svm = OneVsAllSvm::Train(k, {0, 1}, 2, opt);
  Matrix kt(3, 2);  // test points x = 2, -0.5, 0.25: K(x, +1) = x, K(x, -1) = -x
  kt << 2, -2, -0.5, 0.5, 0.25, -0.25;
  const Matrix m = svm.Margins(kt);
  CHECK(m(0, 0) == Approx(2.0).margin(1e-5));
  CHECK(m(0, 1) == Approx(-2.0).margin(1e-5));
  CHECK(m(1, 0) == Approx(-0.5).margin(1e-5));
  CHECK(m(2, 1) == Approx(-0.25).margin(1e-5));
  CHECK(svm.Predict(kt) == std::vector<int>{0, 1, 0});
  CHECK(svm.SupportVectors() == std::vector<int>{0, 1});
}

namespace {
FeatureMatrix Toy(const std::vector<int>& labels, const std::vector<int>& peak, int bins,
                  Rng& rng) {
  return hribench::learn::testing::ToyHistograms(labels, peak, bins, 0.2, rng);
}
double Acc(const std::vector<int>& p, const std::vector<int>& t) {
  return hribench::learn::testing::Accuracy(p, t);
}
struct Eval {
  Matrix margins;
  double acc;
};
Eval TrainTest(const Matrix& dtrain, const Matrix& dtest, const std::vector<int>& ytr,
               const std::vector<int>& yte, int threads) {
  const double a = MeanPairDistance(dtrain);
  SvmOptions opt;
  opt.threads = threads;
  const OneVsAllSvm svm = OneVsAllSvm::Train(ExpChi2Kernel(dtrain, a), ytr, 3, opt);
  Eval e;
  e.margins = svm.Margins(ExpChi2Kernel(dtest, a));
  e.acc = Acc(ArgMaxRows(e.margins), yte);
  return e;
}
}  // namespace

TEST_CASE("DLC and CLC on a toy problem where each parent sees only part of the classes") {
  // Descriptor A tells class 0 from {1, 2} (1 and 2 share a peak); descriptor B tells class 2 from
  // {0, 1}. Alone each is at most ~2/3 accurate; combined they identify every class.
  Rng rng(7);
  std::vector<int> ytr, yte;
  for (int i = 0; i < 90; ++i) ytr.push_back(i % 3);
  for (int i = 0; i < 60; ++i) yte.push_back(i % 3);
  const FeatureMatrix atr = Toy(ytr, {0, 1, 1}, 4, rng), ate = Toy(yte, {0, 1, 1}, 4, rng);
  const FeatureMatrix btr = Toy(ytr, {2, 2, 3}, 4, rng), bte = Toy(yte, {2, 2, 3}, 4, rng);
  const Matrix da = Chi2DistanceMatrix(atr), dat = Chi2DistanceMatrix(ate, atr);
  const Matrix db = Chi2DistanceMatrix(btr), dbt = Chi2DistanceMatrix(bte, btr);
  const Eval ea = TrainTest(da, dat, ytr, yte, 1);
  const Eval eb = TrainTest(db, dbt, ytr, yte, 2);
  CHECK(ea.acc < 0.75);
  CHECK(eb.acc < 0.75);
  const Matrix dab = DlcDistance({&da, &db}), dabt = DlcDistance({&dat, &dbt});
  const Eval dlc = TrainTest(dab, dabt, ytr, yte, 2);
  CHECK(dlc.acc == 1.0);
  const Matrix clc = ClcMargins({&ea.margins, &eb.margins});
  CHECK(clc(5, 2) == Approx(ea.margins(5, 2) + eb.margins(5, 2)));
  CHECK(Acc(ArgMaxRows(clc), yte) > std::max(ea.acc, eb.acc));
  // Threads do not change the model.
  const Eval dlc1 = TrainTest(dab, dabt, ytr, yte, 1);
  CHECK(dlc1.margins == dlc.margins);
}

TEST_CASE("SVM rejects bad options") {
  SvmOptions o;
  o.c = 0;
  CHECK(!o.Check().empty());
  Matrix k = Matrix::Identity(2, 2);
  CHECK_THROWS_AS(OneVsAllSvm::Train(k, {0, 1}, 2, o), Error);
}

TEST_CASE("one-vs-all SVM serialises bit for bit and rejects damaged buffers") {
  const auto [ytr, yte, k, kt] = hribench::learn::testing::ToyKernels(60, 30, 6, 0.2, 5);
  const OneVsAllSvm svm = OneVsAllSvm::Train(k, ytr, 3, SvmOptions());
  const std::string bytes = svm.Serialize();
  const OneVsAllSvm back = OneVsAllSvm::Deserialize(bytes);
  CHECK(back.Margins(kt) == svm.Margins(kt));  // exact, not approximate
  CHECK(back.SupportVectors() == svm.SupportVectors());
  CHECK(back.num_train() == 60);
  CHECK(back.Serialize() == bytes);
  CHECK_THROWS_AS(OneVsAllSvm::Deserialize(bytes.substr(0, bytes.size() - 1)), Error);
  CHECK_THROWS_AS(OneVsAllSvm::Deserialize("HRBP"), Error);
  CHECK_THROWS_AS(OneVsAllSvm::Deserialize(PackParts({})), Error);
}

TEST_CASE("PackParts round trip and malformed buffers") {
  const std::vector<std::string> parts = {"", "abc", std::string(1000, 'x')};
  const std::string b = PackParts(parts);
  CHECK(UnpackParts(b, "t") == parts);
  CHECK(UnpackParts(b, "t", 3) == parts);
  CHECK_THROWS_WITH(UnpackParts(b, "blob", 2), Catch::Contains("blob: 3 parts, expected 2"));
  CHECK_THROWS_AS(UnpackParts(b + "y", "t"), Error);            // trailing byte
  CHECK_THROWS_AS(UnpackParts(b.substr(0, b.size() - 1), "t"), Error);  // truncated
  std::string huge = b;
  huge[4] = '\x7f';  // count far beyond the buffer
  CHECK_THROWS_AS(UnpackParts(huge, "t"), Error);
  CHECK_THROWS_AS(UnpackParts("HRBM", "t"), Error);
}
