#include "core/people/detection.h"

#include <algorithm>
#include <catch.hpp>
#include <cmath>
#include <limits>
#include <random>

using namespace hribench::people;

namespace {
// Floor (z = 0) and a wall (x = 5) sampled every 5 cm.
std::vector<Eigen::Vector3f> Room() {
  std::vector<Eigen::Vector3f> p;
  for (float x = -5; x <= 5; x += 0.05f)
    for (float y = -3; y <= 3; y += 0.05f) p.emplace_back(x, y, 0.f);
  for (float y = -3; y <= 3; y += 0.05f)
    for (float z = 0; z <= 2.5f; z += 0.05f) p.emplace_back(5.f, y, z);
  return p;
}
// A person-sized column of points: 4 scan lines (rings) 0.4 m apart, as a VLP-16 sees a person
// at ~10 m (2 degree ring spacing).
void AddPerson(std::vector<Eigen::Vector3f>* p, float x, float y) {
  for (float z : {0.3f, 0.7f, 1.1f, 1.5f})
    for (float a = -0.2f; a <= 0.2f; a += 0.02f) p->emplace_back(x + 0.1f * (a * a), y + a, z);
}
}  // namespace

TEST_CASE("clustering on the ground plane joins a person's rings; 3D splits them", "[people]") {
  std::vector<Eigen::Vector3f> pts;
  AddPerson(&pts, 1.f, 0.f);
  AddPerson(&pts, 3.f, 0.f);
  const auto c2 = EuclideanClusters(pts, 0.3, false);
  const auto c3 = EuclideanClusters(pts, 0.3, true);
  CHECK(c2.size() == 2);
  CHECK(c3.size() == 8);  // four rings per person, 0.4 m apart > 0.3 m tolerance
  for (const auto& c : c2) CHECK(c.size() == pts.size() / 2);
}

TEST_CASE("background removal, outliers, robot exclusion", "[people]") {
  BackgroundModel bg;
  bg.AddFrame(Room());
  bg.Build();
  CHECK(bg.IsBackground({0.f, 0.f, 0.02f}));
  CHECK(bg.IsBackground({4.95f, 1.f, 1.f}));
  CHECK_FALSE(bg.IsBackground({1.f, 0.f, 1.f}));
  std::vector<Eigen::Vector3f> frame = Room();
  AddPerson(&frame, 1.f, 0.5f);
  AddPerson(&frame, -2.f, -1.f);       // the robot
  frame.emplace_back(0.f, 2.f, 1.5f);  // an isolated return
  DetectorOptions o;
  const Eigen::Vector2d robot(-2.0, -1.0);
  const DetectionResult r = DetectPeople(frame, bg, o, &robot);
  REQUIRE(r.detections.size() == 1);
  CHECK(r.detections[0].position.x() == Approx(1.0).margin(0.02));
  CHECK(r.detections[0].position.y() == Approx(0.5).margin(0.02));
  CHECK(r.robot_clusters == 1);
  CHECK(r.foreground_points == 2 * 4 * 21 + 1);
  CHECK(r.kept_points == 2 * 4 * 21);
  // The 3D ablation: each ring is its own cluster (min_cluster_points permitting).
  o.clustering = ClusteringMode::k3D;
  const DetectionResult r3 = DetectPeople(frame, bg, o, &robot);
  CHECK(r3.detections.size() == 4);
  CHECK(ParseClusteringMode("3d") == ClusteringMode::k3D);
  CHECK_THROWS_WITH(ParseClusteringMode("2d"), Catch::Contains("ground2d, 3d"));
}

TEST_CASE("the trace accounts for every foreground return without changing the result",
          "[people]") {
  BackgroundModel bg;
  bg.AddFrame(Room());
  bg.Build();
  std::vector<Eigen::Vector3f> frame = Room();
  AddPerson(&frame, 1.f, 0.5f);
  AddPerson(&frame, -2.f, -1.f);       // the robot
  frame.emplace_back(0.f, 2.f, 1.5f);  // an isolated return
  DetectorOptions o;
  o.min_cluster_points = 30;
  const Eigen::Vector2d robot(-2.0, -1.0);
  DetectionTrace trace;
  const DetectionResult plain = DetectPeople(frame, bg, o, &robot);
  const DetectionResult r = DetectPeople(frame, bg, o, &robot, &trace);
  REQUIRE(r.detections.size() == plain.detections.size());
  CHECK(r.detections[0].position == plain.detections[0].position);
  REQUIRE(trace.foreground.size() == r.foreground_points);
  REQUIRE(trace.cluster_of.size() == trace.foreground.size());
  // The isolated return is the only outlier; the two people are two clusters.
  int outliers = 0;
  for (size_t i = 0; i < trace.cluster_of.size(); ++i)
    if (trace.cluster_of[i] < 0) {
      ++outliers;
      CHECK(trace.foreground[i].y() == Approx(2.f));
    }
  CHECK(outliers == 1);
  REQUIRE(trace.clusters.size() == 2);
  int detections = 0, robots = 0;
  for (size_t k = 0; k < trace.clusters.size(); ++k) {
    detections += trace.clusters[k] == ClusterFate::kDetection;
    robots += trace.clusters[k] == ClusterFate::kRobot;
    CHECK((trace.detection_of[k] >= 0) == (trace.clusters[k] == ClusterFate::kDetection));
  }
  CHECK(detections == 1);
  CHECK(robots == 1);
  // 3D: the rings (21 returns each) fall below min_cluster_points.
  o.clustering = ClusteringMode::k3D;
  const DetectionResult r3 = DetectPeople(frame, bg, o, &robot, &trace);
  CHECK(r3.detections.empty());
  CHECK(trace.clusters.size() == 8);
  for (const auto f : trace.clusters) CHECK(f == ClusterFate::kTooSmall);
  CHECK(std::string(ClusterFateName(ClusterFate::kTooSmall)) == "too_small");
}

namespace {
// Points uniform in a box, on a lattice of step `q` (many exact ties at the tolerance when the
// tolerance is a multiple of q) or continuous (q = 0).
std::vector<Eigen::Vector3f> RandomPoints(std::mt19937* rng, int n, float lo, float hi, float q) {
  std::uniform_real_distribution<float> u(lo, hi);
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3f v(u(*rng), u(*rng), u(*rng));
    if (q > 0) v = (v / q).array().round().matrix() * q;
    p.push_back(v);
  }
  return p;
}
}  // namespace

TEST_CASE("EuclideanClusters equals the reference algorithm (random, dense, ties)", "[people]") {
  std::mt19937 rng(17);
  int cases = 0, multi = 0;
  for (int round = 0; round < 60; ++round) {
    for (bool use_z : {false, true}) {
      const double tol = round % 3 == 0 ? 0.3 : (round % 3 == 1 ? 0.25 : 0.1);
      // Sparse (many small clusters), dense (people near the sensor), lattice (ties).
      const int n = 50 + static_cast<int>(rng() % 1500);
      const float span = round % 4 == 0 ? 0.6f : (round % 4 == 1 ? 3.f : 12.f);
      const float q = round % 5 == 0 ? 0.05f : (round % 5 == 1 ? 0.1f : 0.f);
      auto pts = RandomPoints(&rng, n, -span, span, q);
      if (round % 7 == 0)  // offset far from the origin: cells of negative and large indices
        for (auto& v : pts) v += Eigen::Vector3f(-1234.5f, 987.25f, 3.f);
      const auto want = EuclideanClustersReference(pts, tol, use_z);
      const auto got = EuclideanClusters(pts, tol, use_z);
      REQUIRE(got == want);
      ++cases;
      multi += want.size() > 1 && want.size() < pts.size();
    }
  }
  CHECK(cases == 120);
  CHECK(multi > 60);  // most inputs have non-trivial clusterings
}

TEST_CASE("EuclideanClusters: exact ties at the tolerance, chains, recorded-like scans",
          "[people]") {
  // Pairs exactly `tol` apart (exact in float: multiples of 1/8) along x, y, the 3-4-5 diagonal
  // and z, and pairs just beyond.
  const double tol = 0.625;
  std::vector<Eigen::Vector3f> pts = {
      {0.f, 0.f, 0.f},       {0.625f, 0.f, 0.f},      {0.625f, 0.625f, 0.f}, {1.f, 1.125f, 0.f},
      {5.f, 5.f, 0.f},       {5.375f, 5.50001f, 0.f}, {-2.f, -2.f, 0.f},     {-2.f, -2.f, 0.625f},
      {-2.f, -2.f, 1.2501f}, {10.f, 10.f, 0.f}};
  for (bool use_z : {false, true}) {
    const auto want = EuclideanClustersReference(pts, tol, use_z);
    CHECK(EuclideanClusters(pts, tol, use_z) == want);
  }
  CHECK(EuclideanClusters(pts, tol, true)[0] == std::vector<int>{0, 1, 2, 3});
  // A long chain of points ~0.3 m apart (float steps around the tolerance), and 0.3001 m apart.
  std::vector<Eigen::Vector3f> chain, broken;
  for (int i = 0; i < 200; ++i) {
    chain.emplace_back(0.3f * static_cast<float>(i), 0.f, 0.f);
    broken.emplace_back(0.3001f * static_cast<float>(i), 0.f, 0.f);
  }
  CHECK(EuclideanClusters(chain, 0.3, false) == EuclideanClustersReference(chain, 0.3, false));
  CHECK(EuclideanClusters(broken, 0.3, false).size() == 200);
  // Scan-like: people as VLP-16 ring columns near and far, interleaved indices as a scan orders
  // them, plus noise returns.
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0.f, 0.01f);
  std::vector<Eigen::Vector3f> scan;
  for (int ring = 0; ring < 16; ++ring)
    for (int person = 0; person < 7; ++person) {
      const float x = 0.6f + 0.45f * static_cast<float>(person), y = 0.3f * person;
      for (float a = -0.25f; a <= 0.25f; a += 0.005f)
        scan.emplace_back(x + g(rng), y + a + g(rng), 0.1f * static_cast<float>(ring));
    }
  for (auto& v : RandomPoints(&rng, 300, -8.f, 8.f, 0.f)) scan.push_back(v);
  for (bool use_z : {false, true}) {
    const auto want = EuclideanClustersReference(scan, 0.3, use_z);
    CHECK(EuclideanClusters(scan, 0.3, use_z) == want);
  }
  // A NaN height is ignored on the ground plane (as in the reference); a NaN x is a cluster of
  // its own (the reference's cell of a NaN is undefined behaviour, so it is not compared).
  auto odd = scan;
  odd[10].z() = std::numeric_limits<float>::quiet_NaN();
  CHECK(EuclideanClusters(odd, 0.3, false) == EuclideanClustersReference(odd, 0.3, false));
  odd[3] = Eigen::Vector3f(std::nanf(""), 0.f, 0.f);
  const auto with_nan = EuclideanClusters(odd, 0.3, false);
  CHECK(std::count(with_nan.begin(), with_nan.end(), std::vector<int>{3}) == 1);
}
