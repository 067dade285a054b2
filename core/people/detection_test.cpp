#include "core/people/detection.h"

#include <catch.hpp>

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
