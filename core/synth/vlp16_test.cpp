#include "core/synth/vlp16.h"

#include <catch.hpp>
#include <cmath>

using namespace hribench;
using namespace hribench::synth;

namespace {
// A closed 10 x 8 x 3 m room (inside faces seen from the inside: boxes as walls).
void AddRoom(LidarScene& s) {
  s.AddStaticMesh(MakeBox({-5.1f, -4.1f, -0.1f}, {5.1f, 4.1f, 0.0f}));  // floor
  s.AddStaticMesh(MakeBox({-5.1f, -4.1f, 3.0f}, {5.1f, 4.1f, 3.1f}));   // ceiling
  s.AddStaticMesh(MakeBox({5.0f, -4.1f, 0.0f}, {5.1f, 4.1f, 3.0f}));
  s.AddStaticMesh(MakeBox({-5.1f, -4.1f, 0.0f}, {-5.0f, 4.1f, 3.0f}));
  s.AddStaticMesh(MakeBox({-5.1f, 4.0f, 0.0f}, {5.1f, 4.1f, 3.0f}));
  s.AddStaticMesh(MakeBox({-5.1f, -4.1f, 0.0f}, {5.1f, -4.0f, 3.0f}));
}
Rigid3d SensorAt(double z) {
  Rigid3d T = Rigid3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, z);
  return T;
}
}  // namespace

TEST_CASE("vlp16: ring pattern, exact ranges without noise, labels of instances", "[synth]") {
  LidarScene scene;
  AddRoom(scene);
  const int proto = scene.AddPrototype(MakeCylinder(0.25f, 1.8f));
  const int a = scene.AddInstance(proto);
  const int b = scene.AddInstance(proto);
  scene.Commit();
  Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
  T.translation() = Eigen::Vector3f(2.0f, 0.0f, 0.0f);
  scene.SetInstance(a, T, true);
  scene.SetInstance(b, T, false);
  scene.Update();
  Vlp16Options o;
  o.range_noise_sigma = 0.0;
  o.dropout = 0.0;
  REQUIRE(o.azimuth_steps() == 1800);
  Rng rng(1);
  const LidarScan scan = scene.Scan(o, SensorAt(1.0), &rng);
  // A closed room: every ray returns.
  REQUIRE(scan.points.size() == 16u * 1800u);
  int on_a = 0, on_b = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (scan.label[i] == a) ++on_a;
    if (scan.label[i] == b) ++on_b;
    // The cylinder's hits are on its surface (a 24-gon of circumradius 0.25 m around (2, 0)).
    if (scan.label[i] == a) {
      const float r = (scan.points[i].head<2>() - Eigen::Vector2f(2.f, 0.f)).norm();
      CHECK((r > 0.245f && r < 0.2505f));
    }
  }
  CHECK(on_a > 50);
  CHECK(on_b == 0);
  // Azimuth 180 deg, ring 8 (+1 deg): the wall at x = -5 (sensor frame = world here).
  for (size_t i = 0; i < scan.points.size(); ++i)
    if (scan.ring[i] == 8 && std::abs(scan.azimuth_deg[i] - 180.f) < 1e-3f)
      CHECK(scan.points[i].x() == Catch::Detail::Approx(-5.0).margin(1e-3));
  // Moving the instance moves its hits; hiding it removes them.
  T.translation() = Eigen::Vector3f(-2.0f, 1.0f, 0.0f);
  scene.SetInstance(a, T, false);
  scene.SetInstance(b, T, true);
  scene.Update();
  const LidarScan scan2 = scene.Scan(o, SensorAt(1.0), &rng);
  int a2 = 0, b2 = 0;
  for (size_t i = 0; i < scan2.points.size(); ++i) {
    a2 += scan2.label[i] == a;
    if (scan2.label[i] == b) {
      ++b2;
      CHECK(scan2.points[i].x() < -1.5f);
    }
  }
  CHECK(a2 == 0);
  CHECK(b2 > 50);
}

TEST_CASE("vlp16: noise and dropout are seeded", "[synth]") {
  LidarScene scene;
  AddRoom(scene);
  scene.Commit();
  Vlp16Options o;
  o.dropout = 0.1;
  Rng r1(5), r2(5), r3(6);
  const LidarScan s1 = scene.Scan(o, SensorAt(1.2), &r1);
  const LidarScan s2 = scene.Scan(o, SensorAt(1.2), &r2);
  const LidarScan s3 = scene.Scan(o, SensorAt(1.2), &r3);
  CHECK(s1.points == s2.points);
  CHECK(s1.points != s3.points);
  const double kept = static_cast<double>(s1.points.size()) / (16 * 1800);
  CHECK(kept == Catch::Detail::Approx(0.9).margin(0.01));
  CHECK_FALSE(Vlp16Options{0}.Check().empty());
}
