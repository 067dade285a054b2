// Object registration from local-descriptor matches, thesis Chapter 8 (8.2.2.2) and issue 15.
//
// Conventions (STYLE 12): the model is registered into the view, so every pose is T_view_model
// (a model point p is T_view_model * p in the view). The view is the segmented partial view of
// the object (8.2.2.2: the cluster nearest the predicted position) or a whole scan.
//
// Pipeline: descriptor matches (eval::MatchHamming / MatchL2) -> Correspondences (ratio test and
// mutual nearest-neighbour filter) -> RansacUmeyama (3-point samples, Umeyama's closed form,
// seeded) -> refinement (PointToPlaneIcp here, or ceres_refine.h) -> Accept (the thesis's rule:
// the mean distance of the view's points to the model after the transformation is under a
// threshold).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/types.h"
#include "core/eval/matching.h"

namespace hribench::registration {

// One putative correspondence: model point index -> view point index (indices into the point
// arrays the matcher's descriptors were computed at), with the match's ratio d1/d2.
struct Correspondence {
  int model = -1;
  int view = -1;
  double ratio = 1.0;
};

struct CorrespondenceOptions {
  // Lowe's ratio test d1/d2 < max_ratio (eval::NearestPair::ratio; 1 keeps every match except
  // exact ties). Thesis 5.1.4.2 sweeps this threshold (Eq. 5.10).
  double max_ratio = 0.9;
  // Keep a match view j -> model i only when model i's nearest view descriptor is j.
  bool mutual = true;
  std::string Check() const;  // "" when valid
};

// Correspondences from the view->model matches `forward` (one per view descriptor) and the
// model->view matches `backward` (one per model descriptor; only read when options.mutual).
// Descriptors flagged invalid must be excluded by the caller (pass their matches with best = -1).
// Output sorted by view index: deterministic.
std::vector<Correspondence> FilterMatches(const std::vector<eval::NearestPair>& forward,
                                          const std::vector<eval::NearestPair>& backward,
                                          const CorrespondenceOptions& options);

struct RansacOptions {
  // Maximum number of 3-point hypotheses.
  int max_iterations = 20000;
  // A correspondence is an inlier when |T * model - view| <= inlier_distance (cloud units;
  // the experiment sets it in mesh resolutions).
  double inlier_distance = 0.0;
  // Prerejection of a sample (as PCL's SampleConsensusPrerejective): the three model-side and
  // view-side edge lengths must agree within this ratio (1 - r <= a/b <= 1/(1 - r)); 0 disables.
  double edge_similarity = 0.1;
  // Minimum model-side edge length of a sample (degenerate triangles give unstable poses).
  double min_sample_distance = 0.0;
  // Stop early once this confidence of having drawn an all-inlier sample is reached.
  double confidence = 0.999;
  // A pose needs at least this many inliers, else the result is not `ok`.
  int min_inliers = 3;
  // Seed of the sample sequence (STYLE 8: from the job seed).
  uint64_t seed = 1;
  std::string Check() const;
};

struct RansacResult {
  bool ok = false;
  Rigid3d T_view_model = Rigid3d::Identity();
  std::vector<int> inliers;  // indices into the correspondences
  int iterations = 0;        // hypotheses drawn (including prerejected ones)
  int evaluated = 0;         // hypotheses scored (passed prerejection)
  std::string message;       // why not ok ("fewer than 3 correspondences", ...)
  std::string Summary() const;
};

// Least-squares rigid transform (no scale) taking src[i] to dst[i] (Umeyama 1991, Eigen::umeyama).
// Needs >= 3 non-collinear pairs.
Rigid3d Umeyama(const std::vector<Eigen::Vector3f>& src, const std::vector<Eigen::Vector3f>& dst);

// Seeded RANSAC over correspondences; the final pose is Umeyama on all inliers of the best
// hypothesis (most inliers; ties: the earlier hypothesis).
RansacResult RansacUmeyama(const std::vector<Eigen::Vector3f>& model_points,
                           const std::vector<Eigen::Vector3f>& view_points,
                           const std::vector<Correspondence>& correspondences,
                           const RansacOptions& options);

struct IcpOptions {
  int max_iterations = 30;
  // Pairs (view point, nearest model point) farther apart than this are ignored (cloud units).
  double max_correspondence_distance = 0.0;
  // Converged when the update's rotation (rad) and translation (cloud units) are below these.
  double rotation_tolerance = 1e-6;
  double translation_tolerance = 1e-7;
  // At most this many view points (evenly strided) enter the solve; 0 = all.
  int max_points = 5000;
  std::string Check() const;
};

struct RefineResult {
  Rigid3d T_view_model = Rigid3d::Identity();
  int iterations = 0;
  int correspondences = 0;    // in the last iteration
  double initial_rms = 0.0;   // point-to-plane RMS over the pairs, first iteration
  double final_rms = 0.0;     // last iteration
  std::string report;         // one line (ICP) or ceres BriefReport per outer iteration
};

// Point-to-plane ICP (Chen and Medioni; linearised Gauss-Newton, one 6x6 solve per iteration):
// view points against the model's points and normals, starting from `initial`.
RefineResult PointToPlaneIcp(const std::vector<Eigen::Vector3f>& model_points,
                             const std::vector<Eigen::Vector3f>& model_normals,
                             const std::vector<Eigen::Vector3f>& view_points,
                             const Rigid3d& initial, const IcpOptions& options);

struct AcceptanceOptions {
  // Accept when the mean residual is below this (cloud units; thesis 8.2.2.2: "a given
  // threshold", value not stated; the experiment sets it in mesh resolutions).
  double max_mean_residual = 0.0;
  // Residuals are clipped at this distance before averaging (0 = plain mean, the thesis's rule).
  // For views that only partly overlap the model (scan pairs) the non-overlapping points would
  // otherwise dominate the mean.
  double clip_distance = 0.0;
  int max_points = 5000;  // evenly strided view points; 0 = all
  std::string Check() const;
};

struct Acceptance {
  bool accepted = false;
  double mean_residual = 0.0;  // cloud units
  std::string Summary() const;
};

// The thesis's acceptance rule: mean distance from each view point, mapped into the model frame
// by T_view_model^-1, to its nearest model point.
Acceptance Accept(const std::vector<Eigen::Vector3f>& model_points,
                  const std::vector<Eigen::Vector3f>& view_points, const Rigid3d& T_view_model,
                  const AcceptanceOptions& options);

// Rotation error in degrees: the angle of R_est^T R_gt.
double RotationErrorDeg(const Rigid3d& estimate, const Rigid3d& truth);
// Translation error at a reference point c of the model (its centroid): |T_est c - T_gt c|, so it
// does not depend on where the model's origin is.
double TranslationError(const Rigid3d& estimate, const Rigid3d& truth, const Eigen::Vector3f& c);

}  // namespace hribench::registration
