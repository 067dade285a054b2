#include "core/learn/oisvm.h"

#include <catch.hpp>
#include <cmath>

#include "core/learn/chi2.h"
#include "core/learn/learn_test_util.h"
#include "core/learn/svm.h"
#include "core/util/error.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::learn;

namespace {
double Acc(const std::vector<int>& p, const std::vector<int>& t) {
  return hribench::learn::testing::Accuracy(p, t);
}
}  // namespace

TEST_CASE("OISVM: linear kernel, known answer") {
  // x = +1 (class 0) and x = -1 (class 1), linear kernel K = x y: both samples are independent
  // only if eta < K(x,x) - projection; the second is a multiple of the first, so the basis is {0}.
  // Class 0: f(x) = beta x + b with f(1) = 1, f(-1) = -1 at the optimum for large C: beta -> 1, b
  // -> 0.
  Matrix k(2, 2);
  k << 1, -1, -1, 1;
  OisvmOptions o;
  o.c = 1e6;
  o.eta = 1e-6;
  const OneVsAllOisvm m = OneVsAllOisvm::Train(k, {0, 1}, 2, o);
  CHECK(m.basis() == std::vector<int>{0});
  Matrix kt(2, 2);  // test x = 2 and x = -0.5
  kt << 2, -2, -0.5, 0.5;
  const Matrix mg = m.Margins(kt);
  CHECK(mg(0, 0) == Approx(2.0).margin(1e-4));
  CHECK(mg(1, 0) == Approx(-0.5).margin(1e-4));
  CHECK(mg(0, 1) == Approx(-2.0).margin(1e-4));
}

TEST_CASE("OISVM on exp-chi2: accurate like C-SVC, with a basis smaller than the training set") {
  const auto [ytr, yte, k, kt] = hribench::learn::testing::ToyKernels(120, 60, 6, 0.6, 11);
  OisvmOptions o;
  o.eta = 0.2;  // 32 of 120 training samples in the basis here
  const OneVsAllOisvm m = OneVsAllOisvm::Train(k, ytr, 3, o);
  CHECK(m.basis().size() < ytr.size() / 2);
  CHECK(m.basis().size() >= 3);
  const double acc = Acc(ArgMaxRows(m.Margins(kt)), yte);
  const double acc_svm =
      Acc(ArgMaxRows(OneVsAllSvm::Train(k, ytr, 3, SvmOptions()).Margins(kt)), yte);
  CHECK(acc >= 0.9);
  CHECK(acc >= acc_svm - 0.05);
  // A larger threshold keeps fewer basis vectors; training is deterministic.
  OisvmOptions coarse = o;
  coarse.eta = 0.5;
  CHECK(OneVsAllOisvm::Train(k, ytr, 3, coarse).basis().size() < m.basis().size());
  CHECK(OneVsAllOisvm::Train(k, ytr, 3, o).Margins(kt) == m.Margins(kt));
  CHECK(m.Summary().find("basis of") != std::string::npos);
  // Exact round trip through the stage-cache format.
  const std::string bytes = m.Serialize();
  const OneVsAllOisvm back = OneVsAllOisvm::Deserialize(bytes);
  CHECK(back.Margins(kt) == m.Margins(kt));
  CHECK(back.basis() == m.basis());
  CHECK(back.Summary() == m.Summary());
  CHECK_THROWS_AS(OneVsAllOisvm::Deserialize(bytes.substr(0, bytes.size() - 8)), Error);
}

TEST_CASE("OISVM rejects bad options and a missing class never wins") {
  OisvmOptions o;
  o.eta = 0;
  CHECK(!o.Check().empty());
  CHECK_THROWS_AS(OneVsAllOisvm::Train(Matrix::Identity(2, 2), {0, 1}, 2, o), Error);
  const OneVsAllOisvm m =
      OneVsAllOisvm::Train(Matrix::Identity(3, 3), {0, 1, 0}, 3, OisvmOptions());
  const Matrix mg = m.Margins(Matrix::Identity(3, 3));
  for (int i = 0; i < 3; ++i) CHECK(mg(i, 2) < mg(i, 0));
}
