// Data sanity measures (issue 12) on an analytic surface with exact normals: a correct instance
// passes; a wrong viewpoint (flipped scene normals) and a wrong ground truth are flagged.
#include "core/eval/sanity.h"

#include <catch.hpp>
#include <cmath>

using namespace hribench;
using namespace hribench::eval;
using Catch::Contains;

namespace {
struct Surface {
  std::vector<Eigen::Vector3f> points, normals;
};
// z = h(x, y) on a jittered grid of step `h`, normals towards +z.
Surface Bumps(double step, double phase) {
  Surface s;
  const int n = static_cast<int>(0.1 / step);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = -0.05 + (c + 0.5 + 0.3 * std::sin(r * 1.7 + phase)) * step;
      const double y = -0.05 + (r + 0.5 + 0.3 * std::cos(c * 2.3 + phase)) * step;
      const double a = 0.01, kx = 60, ky = 45;
      const double z = a * std::sin(kx * x) * std::cos(ky * y);
      const Eigen::Vector3d g(-a * kx * std::cos(kx * x) * std::cos(ky * y),
                              a * ky * std::sin(kx * x) * std::sin(ky * y), 1.0);
      s.points.emplace_back(x, y, z);
      s.normals.push_back(g.normalized().cast<float>());
    }
  return s;
}
}  // namespace

TEST_CASE("MeasureInstanceSanity: a correct instance passes, broken ones are flagged") {
  const double step = 0.001;
  const Surface model = Bumps(step, 0.0);
  Surface scene_local = Bumps(step, 1.3);  // same surface, other samples
  Rigid3d T = Rigid3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.3, -0.1, 0.8);
  Surface scene;
  for (size_t i = 0; i < scene_local.points.size(); ++i) {
    scene.points.push_back((T * scene_local.points[i].cast<double>()).cast<float>());
    scene.normals.push_back(T.linear().cast<float>() * scene_local.normals[i]);
  }
  InstanceSanityOptions o;
  o.mesh_resolution = step;

  const InstanceSanity ok =
      MeasureInstanceSanity(scene.points, scene.normals, model.points, model.normals, T, o);
  CHECK_FALSE(ok.flagged);
  CHECK(ok.median_distance_mr < 0.6);
  CHECK(ok.overlap > 0.95);
  CHECK(ok.normal_agreement > 0.99);
  CHECK(ok.correspondences > 1000);

  // Wrong viewpoint: the scene's normals oriented away from its sensor.
  std::vector<Eigen::Vector3f> flipped = scene.normals;
  for (auto& n : flipped) n = -n;
  const InstanceSanity vp =
      MeasureInstanceSanity(scene.points, flipped, model.points, model.normals, T, o);
  CHECK(vp.flagged);
  CHECK(vp.normal_agreement < 0.01);
  CHECK_THAT(vp.reason, Contains("normals agree"));

  // Wrong ground truth: 2.2 mr off along the surface normal-ish direction.
  Rigid3d bad = T;
  bad.translation() += T.linear() * Eigen::Vector3d(0.0, 0.0, 2.2 * step);
  const InstanceSanity gt =
      MeasureInstanceSanity(scene.points, scene.normals, model.points, model.normals, bad, o);
  CHECK(gt.flagged);
  CHECK(gt.median_distance_mr > 1.5);
  CHECK_THAT(gt.reason, Contains("median scene-to-model distance"));
  // Far off: no overlap left.
  bad.translation() += T.linear() * Eigen::Vector3d(0.0, 0.0, 20 * step);
  const InstanceSanity far =
      MeasureInstanceSanity(scene.points, scene.normals, model.points, model.normals, bad, o);
  CHECK(far.flagged);
  CHECK(far.overlap < 0.05);
  CHECK_THAT(far.reason, Contains("no scene point near the placed model"));

  // No normals: distance and overlap only.
  const InstanceSanity nn = MeasureInstanceSanity(scene.points, {}, model.points, {}, T, o);
  CHECK_FALSE(nn.flagged);
  CHECK(nn.correspondences == 0);

  o.mesh_resolution = 0;
  CHECK_THROWS_WITH(MeasureInstanceSanity(scene.points, {}, model.points, {}, T, o),
                    Contains("mesh_resolution: expected > 0"));
}
