// Robust point-to-plane refinement with Ceres Solver (issue 15): the pose of the view in the model
// frame as angle-axis + translation (6 parameters), residual r_i = n_m . (R v_i + t - m) for each
// view point v_i and its nearest model point m (normal n_m) within max_correspondence_distance,
// under a robust loss (Huber or Cauchy, scale loss_scale), auto-diff Jacobians. Correspondences are
// re-found `outer_iterations` times (each a Ceres solve); each solve's
// ceres::Solver::Summary::BriefReport() is kept in RefineResult::report.
#pragma once

#include <string>
#include <vector>

#include "core/registration/registration.h"

namespace hribench::registration {

enum class RobustLoss { kHuber, kCauchy, kNone };
const char* RobustLossName(RobustLoss l);  // "huber", "cauchy", "none"
// Throws hribench::Error listing "huber, cauchy, none" for an unknown name.
RobustLoss ParseRobustLoss(const std::string& name);

struct CeresRefineOptions {
  RobustLoss loss = RobustLoss::kHuber;
  // Loss scale (cloud units): residuals beyond it are down-weighted.
  double loss_scale = 0.0;
  // Pairs farther apart than this are not in the problem (cloud units).
  double max_correspondence_distance = 0.0;
  int outer_iterations = 5;   // correspondence searches (one Ceres solve each)
  int max_solver_iterations = 20;  // Levenberg-Marquardt iterations per solve
  int max_points = 3000;      // evenly strided view points; 0 = all
  std::string Check() const;  // "" when valid
};

// Refines `initial` (T_view_model); view points against the model's points and normals.
RefineResult CeresPointToPlane(const std::vector<Eigen::Vector3f>& model_points,
                               const std::vector<Eigen::Vector3f>& model_normals,
                               const std::vector<Eigen::Vector3f>& view_points,
                               const Rigid3d& initial, const CeresRefineOptions& options);

}  // namespace hribench::registration
