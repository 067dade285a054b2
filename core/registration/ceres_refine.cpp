#include "core/registration/ceres_refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/cloud/kdtree.h"
#include "core/util/error.h"

namespace hribench::registration {
namespace {

struct PointToPlane {
  PointToPlane(const Eigen::Vector3d& v, const Eigen::Vector3d& m, const Eigen::Vector3d& n)
      : v_(v), m_(m), n_(n) {}
  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    const T v[3] = {T(v_.x()), T(v_.y()), T(v_.z())};
    T p[3];
    ceres::AngleAxisRotatePoint(pose, v, p);
    residual[0] = (p[0] + pose[3] - T(m_.x())) * T(n_.x()) +
                  (p[1] + pose[4] - T(m_.y())) * T(n_.y()) +
                  (p[2] + pose[5] - T(m_.z())) * T(n_.z());
    return true;
  }
  Eigen::Vector3d v_, m_, n_;
};

}  // namespace

const char* RobustLossName(RobustLoss l) {
  switch (l) {
    case RobustLoss::kHuber: return "huber";
    case RobustLoss::kCauchy: return "cauchy";
    case RobustLoss::kNone: return "none";
  }
  return "?";
}

RobustLoss ParseRobustLoss(const std::string& name) {
  for (RobustLoss l : {RobustLoss::kHuber, RobustLoss::kCauchy, RobustLoss::kNone})
    if (name == RobustLossName(l)) return l;
  throw Error(StrCat("robust loss: expected one of huber, cauchy, none, got '", name, "'"));
}

std::string CeresRefineOptions::Check() const {
  if (loss != RobustLoss::kNone && !(loss_scale > 0))
    return StrCat("CeresRefineOptions.loss_scale: expected > 0, got ", loss_scale);
  if (!(max_correspondence_distance > 0))
    return StrCat("CeresRefineOptions.max_correspondence_distance: expected > 0, got ",
                  max_correspondence_distance);
  if (outer_iterations < 1)
    return StrCat("CeresRefineOptions.outer_iterations: expected >= 1, got ", outer_iterations);
  if (max_solver_iterations < 1)
    return StrCat("CeresRefineOptions.max_solver_iterations: expected >= 1, got ",
                  max_solver_iterations);
  if (max_points < 0) return StrCat("CeresRefineOptions.max_points: expected >= 0, got ", max_points);
  return "";
}

RefineResult CeresPointToPlane(const std::vector<Eigen::Vector3f>& model_points,
                               const std::vector<Eigen::Vector3f>& model_normals,
                               const std::vector<Eigen::Vector3f>& view_points,
                               const Rigid3d& initial, const CeresRefineOptions& o) {
  const std::string err = o.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  HRIBENCH_CHECK(model_points.size() == model_normals.size());
  RefineResult res;
  res.T_view_model = initial;
  if (model_points.empty() || view_points.empty()) {
    res.report = "Ceres: empty cloud";
    return res;
  }
  const cloud::KdTree tree(model_points);
  const size_t n = view_points.size();
  const size_t m = (o.max_points <= 0 || n <= static_cast<size_t>(o.max_points))
                       ? n
                       : static_cast<size_t>(o.max_points);
  const float max_d2 =
      static_cast<float>(o.max_correspondence_distance * o.max_correspondence_distance);
  // pose = T_model_view as angle-axis (0..2) and translation (3..5).
  const Rigid3d T0 = initial.inverse();
  double pose[6];
  {
    const Eigen::AngleAxisd aa(T0.linear());
    const Eigen::Vector3d w = aa.axis() * aa.angle();
    for (int k = 0; k < 3; ++k) {
      pose[k] = w[k];
      pose[3 + k] = T0.translation()[k];
    }
  }
  auto current = [&] {
    Rigid3d T = Rigid3d::Identity();
    const Eigen::Vector3d w(pose[0], pose[1], pose[2]);
    const double a = w.norm();
    if (a > 0) T.linear() = Eigen::AngleAxisd(a, w / a).toRotationMatrix();
    T.translation() = Eigen::Vector3d(pose[3], pose[4], pose[5]);
    return T;
  };
  for (int outer = 0; outer < o.outer_iterations; ++outer) {
    const Rigid3d T = current();
    ceres::Problem problem;
    int pairs = 0;
    for (size_t k = 0; k < m; ++k) {
      const size_t i = m == n ? k : k * n / m;
      const Eigen::Vector3d v = view_points[i].cast<double>();
      float d2 = 0;
      const int j = tree.Nearest((T * v).cast<float>(), &d2);
      if (j < 0 || d2 > max_d2) continue;
      const Eigen::Vector3d nrm = model_normals[j].cast<double>();
      if (!nrm.allFinite() || nrm.squaredNorm() < 0.5) continue;
      ceres::LossFunction* loss = nullptr;
      if (o.loss == RobustLoss::kHuber) loss = new ceres::HuberLoss(o.loss_scale);
      if (o.loss == RobustLoss::kCauchy) loss = new ceres::CauchyLoss(o.loss_scale);
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointToPlane, 1, 6>(
                                   new PointToPlane(v, model_points[j].cast<double>(), nrm)),
                               loss, pose);
      ++pairs;
    }
    if (pairs < 6) {
      res.report += StrCat(res.report.empty() ? "" : "\n", "outer ", outer, ": only ", pairs,
                           " pairs, stopped");
      break;
    }
    ceres::Solver::Options so;
    so.linear_solver_type = ceres::DENSE_QR;
    so.max_num_iterations = o.max_solver_iterations;
    so.num_threads = 1;
    so.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (outer == 0) res.initial_rms = std::sqrt(2.0 * summary.initial_cost / pairs);
    res.final_rms = std::sqrt(2.0 * summary.final_cost / pairs);
    res.correspondences = pairs;
    res.iterations = outer + 1;
    res.report += StrCat(res.report.empty() ? "" : "\n", "outer ", outer, " (", pairs,
                         " pairs): ", summary.BriefReport());
  }
  res.T_view_model = current().inverse();
  return res;
}

}  // namespace hribench::registration
