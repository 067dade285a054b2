#include "core/registration/tabletop.h"

#include <catch.hpp>
#include <cmath>
#include <set>

#include "core/util/error.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::registration;

namespace {
// A table top (z = 0.75 m, 1.2 x 0.8 m, 1 cm grid, 2 mm noise), a mug (cylinder r 4 cm, h 10 cm)
// and a box (6 x 6 x 15 cm) standing on it. Index ranges of the two objects are returned.
struct Scene {
  std::vector<Eigen::Vector3f> points;
  std::set<int> mug, box;
};
Scene Tabletop(uint64_t seed) {
  Rng rng(seed);
  Scene s;
  auto n = [&] { return static_cast<float>(rng.Normal(0, 0.002)); };
  for (int i = 0; i <= 120; ++i)
    for (int j = 0; j <= 80; ++j)
      s.points.emplace_back(-0.6f + 0.01f * i, -0.4f + 0.01f * j, 0.75f + n());
  for (int k = 0; k < 40; ++k)
    for (int a = 0; a < 36; ++a) {
      const float t = static_cast<float>(a * M_PI / 18);
      s.mug.insert(static_cast<int>(s.points.size()));
      s.points.emplace_back(0.2f + 0.04f * std::cos(t) + n(), 0.1f + 0.04f * std::sin(t) + n(),
                            0.752f + 0.0025f * k);
    }
  for (int k = 0; k < 50; ++k)
    for (int a = 0; a < 24; ++a) {
      const float u = -0.03f + 0.06f * (a % 6) / 5.0f;
      const int side = a / 6;
      const float x = side < 2 ? (side == 0 ? -0.03f : 0.03f) : u;
      const float y = side < 2 ? u : (side == 2 ? -0.03f : 0.03f);
      s.box.insert(static_cast<int>(s.points.size()));
      s.points.emplace_back(-0.3f + x + n(), -0.2f + y + n(), 0.752f + 0.003f * k);
    }
  return s;
}
// Precision and recall of a chosen cluster against an object's points. The object's lowest
// points (within TabletopOptions::above_plane of the table) are removed with the plane.
std::pair<double, double> Overlap(const std::vector<int>& got, const std::set<int>& want) {
  int in = 0;
  for (int i : got) in += want.count(i) > 0;
  if (got.empty()) return {0.0, 0.0};
  return {static_cast<double>(in) / got.size(), static_cast<double>(in) / want.size()};
}
}  // namespace

TEST_CASE("tabletop: plane, crop, clusters, and the cluster nearest the prediction") {
  const Scene s = Tabletop(3);
  TabletopOptions o;
  const TabletopResult mug = SegmentTabletop(s.points, {0.25, 0.1, 0.8}, o);
  INFO(mug.why);
  REQUIRE(mug.status == TabletopStatus::kOk);
  CHECK(mug.plane.head<3>().dot(Eigen::Vector3d::UnitZ()) > 0.99);
  CHECK(std::fabs(-mug.plane.w() - 0.75) < 0.005);  // n = +z, so d = -0.75
  CHECK(mug.plane_inliers > 9000);
  CHECK(mug.clusters == 2);
  CHECK(Overlap(mug.cluster, s.mug).first == 1.0);  // no table or box point in it
  CHECK(Overlap(mug.cluster, s.mug).second > 0.85);
  const TabletopResult box = SegmentTabletop(s.points, {-0.35, -0.25, 0.9}, o);
  REQUIRE(box.status == TabletopStatus::kOk);
  CHECK(Overlap(box.cluster, s.box).first == 1.0);
  CHECK(Overlap(box.cluster, s.box).second > 0.85);
  CHECK(box.distance_to_prior > 0.0);
  // Deterministic.
  const TabletopResult again = SegmentTabletop(s.points, {0.25, 0.1, 0.8}, o);
  CHECK(again.cluster == mug.cluster);
  CHECK(again.plane == mug.plane);
  // The crop box: a prediction 2 m away leaves both objects outside.
  const TabletopResult far = SegmentTabletop(s.points, {2.5, 0.0, 0.8}, o);
  CHECK(far.status == TabletopStatus::kNothingAbove);
}

TEST_CASE("tabletop: failures are a status with the reason, bad options an error") {
  TabletopOptions o;
  std::vector<Eigen::Vector3f> wall;  // vertical only: no horizontal plane
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) wall.emplace_back(1.0f, 0.02f * i, 0.02f * j);
  const TabletopResult a = SegmentTabletop(wall, {1, 0.5, 0.5}, o);
  CHECK(a.status == TabletopStatus::kNoPlane);
  CHECK_THAT(a.why, Catch::Contains("no plane within 10 deg of up"));
  Scene s = Tabletop(4);
  std::vector<Eigen::Vector3f> plane_only(s.points.begin(), s.points.begin() + 121 * 81);
  CHECK(SegmentTabletop(plane_only, {0, 0, 0.8}, o).status == TabletopStatus::kNothingAbove);
  plane_only.emplace_back(0.f, 0.f, 0.9f);  // three stray points: too few for a cluster
  plane_only.emplace_back(0.f, 0.01f, 0.9f);
  plane_only.emplace_back(0.01f, 0.f, 0.9f);
  const TabletopResult c = SegmentTabletop(plane_only, {0, 0, 0.8}, o);
  CHECK(c.status == TabletopStatus::kNoCluster);
  CHECK(c.above == 3);
  CHECK(SegmentTabletop({}, {0, 0, 0}, o).status == TabletopStatus::kNoPlane);
  TabletopOptions bad;
  bad.cluster_tolerance = 0;
  CHECK_THROWS_WITH(SegmentTabletop(s.points, {0, 0, 0}, bad),
                    Catch::Contains("cluster_tolerance"));
  CHECK(std::string(TabletopStatusName(TabletopStatus::kNoCluster)) == "no_cluster");
}
