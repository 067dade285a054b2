// Data sanity of a 3D benchmark instance (issue 12): does a scene agree with a model placed by its
// ground truth, in what the descriptors see? Measured for every (scene, model instance) before any
// detector or descriptor runs, so that a wrong viewpoint, a wrong pose convention or a wrong ground
// truth is flagged instead of turning into a wrong verdict.
//
//  - median_distance_mr: median, over the scene points inside the placed model's bounding box
//    (grown by box_margin_mr) that have a placed model point within overlap_mr (the overlapping
//    part: scene surface the model does not cover, by self-occlusion or clutter, is left out), of
//    the distance to the nearest placed model point, in mesh resolutions. A correct ground truth
//    on real scans gives about 0.5 mr (scan noise and the sampling); a pose off by 1.5-3 mr gives
//    that much; one off by more loses the overlap ("no scene point near the placed model").
//  - overlap: fraction of (evenly strided) model points with a scene point within overlap_mr
//    after the ground truth (the loader's InstanceOverlap).
//  - normal_agreement: over scene points with a placed model point within correspondence_mr and a
//    finite normal at both, the fraction whose scene normal and rotated model normal agree
//    (dot > 0). Consistently oriented normals give 90-100% on real scans; normals oriented
//    towards a point behind the surface give under 20% (SHOT, FPFH and Spin Images then match at
//    chance).
// Flags: median_distance_mr > max_median_mr (1 mr) or normal_agreement < min_normal_agreement
// (80%), or no scene point in the box at all.
#pragma once

#include <string>
#include <vector>

#include "core/cloud/types.h"

namespace hribench::eval {

struct InstanceSanityOptions {
  double mesh_resolution = 0.0;  // mr, scene units (> 0)
  double box_margin_mr = 2.0;
  double overlap_mr = 3.0;
  double correspondence_mr = 1.0;
  size_t max_samples = 4000;  // evenly strided scene / model points measured (deterministic)
  double max_median_mr = 1.0;
  double min_normal_agreement = 0.8;
  std::string Check() const;  // "" or "FIELD: expected ..."
};

struct InstanceSanity {
  size_t scene_points_in_box = 0;  // of the samples
  double median_distance_mr = 0.0;
  double overlap = 0.0;
  size_t correspondences = 0;  // with finite normals at both ends
  double normal_agreement = 0.0;
  bool flagged = false;
  std::string reason;  // why flagged ("" if not): "median distance 3.2 mr > 1 mr; ..."
};

// `scene_normals` / `model_normals` one per point (NaN allowed: skipped) or empty (normal
// agreement then not measured: correspondences 0, not flagged for it).
InstanceSanity MeasureInstanceSanity(const std::vector<Eigen::Vector3f>& scene_points,
                                     const std::vector<Eigen::Vector3f>& scene_normals,
                                     const std::vector<Eigen::Vector3f>& model_points,
                                     const std::vector<Eigen::Vector3f>& model_normals,
                                     const Rigid3d& T_scene_model,
                                     const InstanceSanityOptions& options);

}  // namespace hribench::eval
