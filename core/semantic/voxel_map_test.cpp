#include "core/semantic/voxel_map.h"

#include <catch.hpp>
#include <cmath>

#include "core/semantic/classes.h"
#include "core/util/error.h"

using namespace hribench::semantic;

namespace {
VoxelMapOptions Small(UpdateRule rule) {
  VoxelMapOptions o;
  o.voxel_size = 0.1;
  o.max_corner = Eigen::Vector3d(1, 1, 1);
  o.rule = rule;
  return o;
}
std::vector<float> OneHot(int c) {
  std::vector<float> p(kNumClasses, 0.f);
  p[c] = 1.f;
  return p;
}
}  // namespace

TEST_CASE("Eq. 4.3 matches hand-computed values") {
  SemanticVoxelMap map(Small(UpdateRule::kThesis));  // alpha = 0.6, uniform start 1/8
  const int64_t b = map.BinOf(Eigen::Vector3f(0.55f, 0.25f, 0.95f));
  REQUIRE(b >= 0);
  REQUIRE(map.Label(b) == -1);
  for (float v : map.Distribution(b)) CHECK(v == Approx(0.125));
  std::vector<float> p(kNumClasses, 0.f);
  p[0] = 0.7f;
  p[1] = 0.1f;
  p[2] = 0.2f;
  map.Integrate({b}, p);
  auto d = map.Distribution(b);
  CHECK(d[0] == Approx(0.47));  // 0.4 * 0.125 + 0.6 * 0.7
  CHECK(d[1] == Approx(0.11));
  CHECK(d[2] == Approx(0.17));
  CHECK(d[5] == Approx(0.05));
  map.Integrate({b}, OneHot(1));
  d = map.Distribution(b);
  CHECK(d[0] == Approx(0.188));
  CHECK(d[1] == Approx(0.644));
  CHECK(d[2] == Approx(0.068));
  CHECK(d[7] == Approx(0.02));
  CHECK(map.Label(b) == 1);
  CHECK(map.Observations(b) == 2);
}

TEST_CASE("log-odds update equals the closed-form posterior") {
  SemanticVoxelMap map(Small(UpdateRule::kLogOdds));  // p_meas = 0.8
  const int64_t b = 17;
  for (int i = 0; i < 3; ++i) map.Integrate({b}, OneHot(0));
  std::vector<float> soft(kNumClasses, 0.05f);
  soft[2] = 0.65f;  // top label 2: only the argmax enters Kimera's measurement model
  map.Integrate({b}, soft);
  const double p = 0.8, q = 0.2 / 7;
  // posterior(c) proportional to p^{n_c} q^{n - n_c}, n = 4, n_0 = 3, n_2 = 1.
  const double u0 = p * p * p * q, u2 = p * q * q * q, uo = q * q * q * q;
  const double z = u0 + u2 + 6 * uo;
  const auto d = map.Distribution(b);
  CHECK(d[0] == Approx(u0 / z).epsilon(1e-5));
  CHECK(d[2] == Approx(u2 / z).epsilon(1e-4));
  CHECK(d[4] == Approx(uo / z).epsilon(1e-4));
  CHECK(map.Label(b) == 0);
}

TEST_CASE("counting keeps normalised top-label counts") {
  SemanticVoxelMap map(Small(UpdateRule::kCounting));
  const int64_t b = 3;
  for (int i = 0; i < 3; ++i) map.Integrate({b}, OneHot(4));
  map.Integrate({b}, OneHot(6));
  const auto d = map.Distribution(b);
  CHECK(d[4] == Approx(0.75));
  CHECK(d[6] == Approx(0.25));
  CHECK(d[0] == 0.f);
  for (float v : map.Distribution(4)) CHECK(v == Approx(0.125));
}

TEST_CASE("bins of boxes and points") {
  SemanticVoxelMap map(Small(UpdateRule::kThesis));
  CHECK(map.nx() == 10);
  CHECK(map.num_bins() == 1000);
  // Centres 0.05, 0.15, ...: the box [0.1, 0.32] x [0, 0.1] x [0.41, 0.5] holds x centres 0.15,
  // 0.25, y centre 0.05 and z centre 0.45; a box holding no centre falls back to its centre's bin.
  auto bins = map.BinsOfBox(Eigen::Vector3f(0.1f, 0.f, 0.41f), Eigen::Vector3f(0.32f, 0.1f, 0.5f));
  REQUIRE(bins.size() == 2);
  CHECK((map.BinCentre(bins[0]) - Eigen::Vector3f(0.15f, 0.05f, 0.45f)).norm() < 1e-5);
  CHECK((map.BinCentre(bins[1]) - Eigen::Vector3f(0.25f, 0.05f, 0.45f)).norm() < 1e-5);
  const auto tiny =
      map.BinsOfBox(Eigen::Vector3f(0.51f, 0.51f, 0.51f), Eigen::Vector3f(0.52f, 0.52f, 0.52f));
  REQUIRE(tiny.size() == 1);
  CHECK(tiny[0] == map.BinOf(Eigen::Vector3f(0.515f, 0.515f, 0.515f)));
  const float nan = std::nanf("");
  const auto pts = map.BinsOfPoints({{0.01f, 0.01f, 0.01f},
                                     {0.02f, 0.03f, 0.04f},
                                     {nan, 0, 0},
                                     {0.95f, 0.95f, 0.95f},
                                     {2.f, 0.f, 0.f}});
  REQUIRE(pts.size() == 2);
  CHECK(pts[0] == 0);
  CHECK(pts[1] == 999);
}

TEST_CASE("memory is the dense per-class grid") {
  SemanticVoxelMap map(Small(UpdateRule::kThesis));
  CHECK(map.MemoryBytes() >= 1000 * kNumClasses * sizeof(float) + 1000 * sizeof(uint32_t));
  VoxelMapOptions bad = Small(UpdateRule::kThesis);
  bad.alpha = 0;
  CHECK_THROWS_AS(SemanticVoxelMap(bad), hribench::Error);
  CHECK_THROWS_WITH(UpdateRuleFromName("bayes"), Catch::Contains("log_odds"));
  CHECK(UpdateRuleFromName("counting") == UpdateRule::kCounting);
}

TEST_CASE("Table 4.1 grouping accumulates probabilities") {
  const auto g = GroupLexicalProbabilities({"n03642806", "n03832673", "n07930864", "n99999999"},
                                           {0.3f, 0.2f, 0.4f, 0.1f});
  CHECK(g[static_cast<int>(SemanticClass::kLaptop)] == Approx(0.5));
  CHECK(g[static_cast<int>(SemanticClass::kCoffeeMug)] == Approx(0.4));
  CHECK(g[static_cast<int>(SemanticClass::kOther)] == Approx(0.1));
  CHECK(Table41Labels().size() == 16);
  CHECK(ClassFromName("couch") == SemanticClass::kCouch);
  CHECK_THROWS_WITH(ClassFromName("sofa"), Catch::Contains("couch"));
}
