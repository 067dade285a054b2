// Chapter 8's options (thesis 8.2.2), bound once to the config keys (experiments/harness/params.h):
// every field is defaulted here, and `hribench list`'s chapter8 schema is read off the binding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/harness/params.h"

namespace hribench::exp::ch8 {

// The options of a job, bound once to the config keys (experiments/harness/params.h).
struct Chapter8Options {
  std::string root;  // required
  std::string name;
  double noise_mr = -1.0;
  int64_t max_scenes = 0;
  ParamMap layout_params;  // dataset.layout.* (experiments/chapter5/dataset_layout.h)
  std::string method = "sbp_ransac";
  std::string refine = "none";
  std::string view = "oracle";
  double view_crop_mr = 2.0;
  double prior_offset_m = 0.1;  // segmented view: prediction = truth + this, random direction
  double scale = 10.0;
  std::string keypoints_rule = "N40";
  int64_t keypoints_max = 800;
  int64_t keypoints_model_max = 3000;
  double normals_radius_mr = 5.0;
  // Defaults off: against a dense model the nearest and second-nearest model descriptors are
  // usually neighbouring surface points with near-identical descriptors, so the ratio test and
  // the mutual check discard most correct matches (measured on chapter8-small: FPFH + RANSAC
  // 0% -> 14-36% success with them off).
  double match_ratio = 1.0;
  bool match_mutual = false;
  int64_t ransac_iterations = 20000;
  double ransac_inlier_mr = 3.0;
  double ransac_edge_similarity = 0.1;
  int64_t ransac_seed = 1;
  std::string refine_loss = "huber";
  double refine_loss_scale_mr = 1.0;
  double refine_max_distance_mr = 5.0;
  double accept_max_residual_mr = 1.5;
  double accept_clip_mr = 0.0;
  double eval_rot_deg = 5.0;
  double eval_trans_mr = 10.0;
};

// Binds every chapter8 key to its field of `o`.
void BindChapter8Options(ParamBinder& b, Chapter8Options* o);
std::vector<ParamSpec> Chapter8Schema();
// The options of a job's resolved parameters. Throws hribench::Error naming a bad key.
Chapter8Options Chapter8FromParams(const ParamMap& params);

}  // namespace hribench::exp::ch8
