#include "core/semantic/segment.h"

#include <catch.hpp>
#include <cmath>
#include <limits>

#include "core/semantic/pcl_segment.h"
#include "core/synth/raycaster.h"

using namespace hribench;
using namespace hribench::semantic;

namespace {

// Closed box [lo, hi] as 12 triangles.
Mesh Box(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : q) {
    m.faces.push_back({f[0], f[1], f[2]});
    m.faces.push_back({f[0], f[2], f[3]});
  }
  return m;
}

// Floor (geometry 0) and two boxes (1, 2) seen from 1.2 m high, 2 m away, looking down 30 deg;
// noise-free depth. `instance` = geometry id - 1 (floor -1).
struct TestScene {
  PointCloud cloud;
  std::vector<int16_t> instance;
};
TestScene MakeScene() {
  synth::RayCaster rc;
  Mesh floor;
  floor.vertices = {{-3, -1, 0}, {3, -1, 0}, {3, 5, 0}, {-3, 5, 0}};
  floor.faces = {{0, 1, 2}, {0, 2, 3}};
  rc.AddMesh(floor);
  rc.AddMesh(Box({-0.6f, 1.8f, 0.f}, {-0.2f, 2.2f, 0.4f}));
  rc.AddMesh(Box({0.3f, 1.9f, 0.f}, {0.6f, 2.2f, 0.25f}));
  rc.Commit();
  synth::PinholeCamera cam;
  Rigid3d T = Rigid3d::Identity();
  const double p = 30 * 3.14159265358979 / 180;
  const Eigen::Vector3d f(0, std::cos(p), -std::sin(p)), r(1, 0, 0);
  T.linear().col(0) = r;
  T.linear().col(1) = f.cross(r);
  T.linear().col(2) = f;
  T.translation() = Eigen::Vector3d(0, 0, 1.2);
  const synth::ViewBuffers v = rc.Render(cam, T, 1);
  TestScene s;
  s.cloud.width = cam.width;
  s.cloud.height = cam.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const size_t i = static_cast<size_t>(y) * cam.width + x;
      const float z = v.depth[i];
      if (v.geom_id[i] < 0) {
        s.cloud.points.emplace_back(nan, nan, nan);
      } else {
        s.cloud.points.emplace_back(static_cast<float>((x - cam.cx) / cam.fx * z),
                                    static_cast<float>((y - cam.cy) / cam.fy * z), z);
      }
      s.instance.push_back(static_cast<int16_t>(v.geom_id[i] - 1));
    }
  return s;
}

// Every box is the majority instance of a segment holding most of its pixels (>= share), and the
// segments owned by a box are pure.
void CheckBoxesFound(const std::vector<Segment>& segs, const TestScene& s, double share) {
  for (int box = 0; box < 2; ++box) {
    size_t total = 0;
    for (int16_t id : s.instance) total += id == box;
    size_t covered = 0;
    for (const Segment& seg : segs) {
      const SegmentTruth t = TruthOfSegment(seg, s.instance);
      if (t.instance != box) continue;
      CHECK(t.purity > 0.9);
      covered += static_cast<size_t>(t.purity * seg.pixels.size() + 0.5);
    }
    INFO("box " << box << " covered " << covered << " of " << total);
    CHECK(static_cast<double>(covered) / total >= share);
  }
}

}  // namespace

TEST_CASE("sliding window gives 7x7 windows with central-part geometry") {
  const TestScene s = MakeScene();
  const auto segs = SlidingWindowSegments(s.cloud, SlidingWindowOptions{});
  // The camera sees floor or boxes everywhere below the horizon; the top rows look over the floor
  // (no hit), so only windows with a valid central part remain.
  REQUIRE(segs.size() <= 49);
  REQUIRE(segs.size() >= 21);
  CHECK(segs[0].width() == 160);
  CHECK(segs[0].height() == 120);
  for (const Segment& g : segs) {
    CHECK(g.x0 % 80 == 0);
    CHECK(g.y0 % 60 == 0);
    for (int i : g.pixels) {  // central half of the window only
      CHECK(i % 640 >= g.x0 + 40);
      CHECK(i % 640 < g.x1 - 39);
    }
    CHECK((g.centroid.array() >= g.bb_min.array()).all());
  }
  PointCloud full = s.cloud;
  for (auto& p : full.points) p = Eigen::Vector3f(0, 0, 1);
  CHECK(SlidingWindowSegments(full, SlidingWindowOptions{}).size() == 49);
}

TEST_CASE("region growing separates the boxes from the floor") {
  const TestScene s = MakeScene();
  const auto clusters = RegionGrowingClusters(s.cloud, RegionGrowingOptions{});
  const auto segs = ClustersToSegments(s.cloud, clusters, SubimageOptions{});
  REQUIRE(segs.size() >= 3);
  // Smoothness 3 deg: each box face is its own region and points near edges (normals blended over
  // 50 neighbours) join no region, so half of each box is required, all of it pure.
  CheckBoxesFound(segs, s, 0.5);
}

TEST_CASE("CPC separates the boxes from the floor") {
  const TestScene s = MakeScene();
  const auto clusters = CpcClusters(s.cloud, CpcOptions{});
  const auto segs = ClustersToSegments(s.cloud, clusters, SubimageOptions{});
  REQUIRE(segs.size() >= 3);
  CheckBoxesFound(segs, s, 0.6);
}

TEST_CASE("detector stand-in boxes are the visible instances' boxes") {
  const TestScene s = MakeScene();
  DetectorStandInOptions o;
  o.max_recall = 1.0;
  o.half_recall_pixels = 1e-6;
  o.box_jitter = 0;
  o.false_positives = 0;
  const auto segs = DetectorStandInSegments(s.cloud, s.instance, {true, true}, o, 1);
  REQUIRE(segs.size() == 2);
  for (int box = 0; box < 2; ++box) {
    int x0 = 640, x1 = -1;
    for (size_t i = 0; i < s.instance.size(); ++i)
      if (s.instance[i] == box)
        x0 = std::min(x0, static_cast<int>(i % 640)), x1 = std::max(x1, static_cast<int>(i % 640));
    CHECK(segs[static_cast<size_t>(box)].x0 == x0);
    CHECK(segs[static_cast<size_t>(box)].x1 == x1);
    CHECK(TruthOfSegment(segs[static_cast<size_t>(box)], s.instance).instance == box);
  }
  CHECK(DetectorStandInSegments(s.cloud, s.instance, {false, true}, o, 1).size() == 1);
  o.false_positives = 3;
  o.max_recall = 0.5;
  const auto a = DetectorStandInSegments(s.cloud, s.instance, {true, true}, o, 7);
  const auto b = DetectorStandInSegments(s.cloud, s.instance, {true, true}, o, 7);
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].pixels == b[i].pixels);
}

TEST_CASE("small clusters are discarded by the sub-image threshold") {
  const TestScene s = MakeScene();
  std::vector<std::vector<int>> clusters = {{0}, {}};
  for (int v = 300; v < 340; ++v)
    for (int u = 300; u < 310; ++u) clusters[1].push_back(v * 640 + u);  // 10 px wide
  SubimageOptions o;
  o.min_points = 1;
  CHECK(ClustersToSegments(s.cloud, clusters, o).empty());
  o.min_side = 10;
  const auto segs = ClustersToSegments(s.cloud, clusters, o);
  REQUIRE(segs.size() == 1);
  CHECK(segs[0].x0 == 299);  // padding 10% of 10 px
  CHECK(segs[0].y0 == 296);
}
