#include "experiments/chapter8/options.h"

#include "experiments/chapter5/dataset_layout.h"

namespace hribench::exp::ch8 {
namespace {

const std::vector<std::string> kMethods = {"sbp_ransac", "shot_ransac", "fpfh_ransac",
                                           "fpfh_prerejective"};
const std::vector<std::string> kRefine = {"none", "icp", "ceres"};

}  // namespace

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter8Options(ParamBinder& b, Chapter8Options* o) {
  b.RequiredStr(
      "dataset.root", &o->root,
      "benchmark dataset folder (Chapter 5 layout, or dataset.layout.mode=stanford scans)");
  b.Str("dataset.name", &o->name, "label in tables; empty: root");
  b.Real("dataset.noise_mr", &o->noise_mr, -1.0, 100.0,
         "only scenes of this noise level (mr); -1: all");
  b.Int("dataset.max_scenes", &o->max_scenes, 0, 1e9, "0: all scenes, else first N");
  BindBenchmarkLayoutParams(b, &o->layout_params);
  b.Choice("params.method", &o->method, kMethods,
           "descriptor + estimator: sbp_ransac, shot_ransac, fpfh_ransac, fpfh_prerejective");
  b.Choice("params.refine", &o->refine, kRefine,
           "refinement: none, icp (point-to-plane), ceres (robust point-to-plane)");
  b.Choice("params.view", &o->view, {"oracle", "scene", "segmented"},
           "oracle: scene points within view_crop_mr of the ground-truth model (the segmented "
           "cluster of 8.2.2.2); scene: the whole scene; segmented: the tabletop segmentation's "
           "cluster nearest the predicted position (scenes with +z up: data tabletop)");
  b.Real("params.view_crop_mr", &o->view_crop_mr, 0.1, 100.0,
         "oracle view: distance to the placed model (mr); segmented: a cluster with less than "
         "half its points this close to the placed model is the wrong cluster");
  b.Real("params.prior_offset_m", &o->prior_offset_m, 0.0, 100.0,
         "segmented view: predicted position = ground-truth position + this offset (m) in a "
         "seeded random horizontal direction (DeriveSeed(ransac.seed, prior/scene/model))");
  b.HashOnlyWhenSet("params.prior_offset_m");
  b.Real("params.scale", &o->scale, 1.0, 100.0,
         "descriptor support radius R in mr (SBP, SHOT, FPFH; thesis 5.1.4)");
  b.Str("params.keypoints.rule", &o->keypoints_rule,
        "SBP detector selection rule (5.1.3.2; grid variant)");
  b.Int("params.keypoints.max", &o->keypoints_max, 10, 1e7,
        "at most this many keypoints per cloud (evenly strided over the detector's)");
  b.Int("params.keypoints.model_max", &o->keypoints_model_max, 10, 1e7,
        "model descriptors are dense (precomputed, thesis 8.3): every model point, evenly "
        "strided to at most this many (the grid detector is axis-aligned, so detector keypoints "
        "on model and rotated view are different surface points)");
  b.Real("params.normals.radius_mr", &o->normals_radius_mr, 0.5, 100.0,
         "PCA normal radius (mr) for SHOT/FPFH and refinement");
  b.Real("params.match.ratio", &o->match_ratio, 0.01, 1.0,
         "ratio test d1/d2 < ratio (1: no test, only exact ties dropped)");
  b.Bool("params.match.mutual", &o->match_mutual, "mutual nearest filter");
  b.Int("params.ransac.iterations", &o->ransac_iterations, 1, 1e8, "max hypotheses");
  b.Real("params.ransac.inlier_mr", &o->ransac_inlier_mr, 0.1, 100.0, "inlier distance (mr)");
  b.Real("params.ransac.edge_similarity", &o->ransac_edge_similarity, 0.0, 0.99,
         "sample prerejection by edge-length ratio (0: off)");
  b.Int("params.ransac.seed", &o->ransac_seed, 0, 1e15,
        "RANSAC seed; per instance DeriveSeed(seed, scene/model); shared by refinements");
  b.Choice("params.refine.loss", &o->refine_loss, {"huber", "cauchy", "none"},
           "Ceres robust loss: huber, cauchy, none");
  b.Real("params.refine.loss_scale_mr", &o->refine_loss_scale_mr, 0.01, 100.0,
         "Ceres loss scale (mr)");
  b.Real("params.refine.max_distance_mr", &o->refine_max_distance_mr, 0.1, 1000.0,
         "refinement correspondence distance (mr)");
  b.Real("params.accept.max_residual_mr", &o->accept_max_residual_mr, 0.01, 1000.0,
         "acceptance: mean residual of the view's points below this (mr; thesis: 'a threshold')");
  b.Real("params.accept.clip_mr", &o->accept_clip_mr, 0.0, 1000.0,
         "residuals clipped at this (mr) before the mean; 0: plain mean (thesis)");
  b.Real("params.eval.rot_deg", &o->eval_rot_deg, 0.01, 180.0,
         "success: rotation error below this (deg)");
  b.Real("params.eval.trans_mr", &o->eval_trans_mr, 0.01, 1e6,
         "success: translation error at the model centroid below this (mr)");
}

Chapter8Options Chapter8FromParams(const ParamMap& params) {
  Chapter8Options o;
  ParamBinder b;
  BindChapter8Options(b, &o);
  b.Apply(params);
  return o;
}

std::vector<ParamSpec> Chapter8Schema() {
  Chapter8Options o;
  ParamBinder b;
  BindChapter8Options(b, &o);
  return b.Specs();
}

}  // namespace hribench::exp::ch8
