// `hribench bench sbp`: the Performance targets of issue 4, measured in one run on one thread so
// that the reported ratios are robust to machine load:
//   - SBP descriptor per keypoint vs PCL SHOT, FPFH and Spin Images at R = 10 mr, neighbour
//     search included on both sides (SBP builds its voxel index, PCL its kd-tree, inside the
//     timed region). PCL's normals (needed as input, 5 mr) are timed separately and NOT charged
//     to PCL's descriptors, which favours PCL.
//   - SBP detector variant (b) per input point vs PCL ISS3D (salient 6 mr, non-max 4 mr, the
//     defaults of the chapter 5 config); variant (a) and Harris3D (6 mr) for reference.
//   - Exhaustive Hamming matching of 1,000 x 10,000 SBP codes (nearest + second nearest).
// The cloud is a deterministic bumpy sphere sampled on a Fibonacci lattice (near-uniform spacing
// like a mesh's vertices); mr = mean nearest-neighbour distance.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/cloud/resolution.h"
#include "core/eval/matching.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/pcl_detectors.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;

std::vector<Eigen::Vector3f> BumpySphere(size_t n) {
  std::vector<Eigen::Vector3f> p(n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = golden * i;
    const Eigen::Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    const double theta = std::acos(z);
    const double radius = 0.1 * (1.0 + 0.15 * std::sin(5 * theta) * std::cos(4 * phi) +
                                 0.05 * std::sin(13 * theta + 2 * phi));
    p[i] = (radius * u).cast<float>();
  }
  return p;
}

// Best of `reps` runs of fn (seconds).
template <typename Fn>
double BestOf(int reps, Fn fn) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    Timer t;
    fn();
    best = std::min(best, t.Seconds());
  }
  return best;
}

void SbpBench(BenchContext& ctx) {
  const size_t n_points = ctx.quick ? 30000 : 100000;
  const size_t n_kp = ctx.quick ? 200 : 1000;
  const auto pts = BumpySphere(n_points);
  const double mr = cloud::MeanNearestNeighbourDistance(pts);
  const double R = 10 * mr;
  Rng rng(20260101);
  std::vector<int> kp_idx;
  for (size_t i = 0; i < n_kp; ++i) kp_idx.push_back(static_cast<int>(rng.UniformInt(n_points)));
  std::vector<Eigen::Vector3f> kp;
  for (int i : kp_idx) kp.push_back(pts[i]);
  ctx.Report("cloud_points", static_cast<double>(n_points), "points");
  ctx.Report("keypoints", static_cast<double>(n_kp), "keypoints");
  ctx.Report("mesh_resolution", mr * 1e3, "mm");

  // --- descriptors, per keypoint -------------------------------------------------------------
  f3::SbpOptions so;
  so.radius = R;
  size_t sbp_invalid = 0;
  const double t_sbp = BestOf(5, [&] {
    const f3::VoxelIndex index(pts, {R});
    sbp_invalid = f3::ComputeSbpBatch(pts, index, kp, so, 1).num_invalid;
  });
  std::vector<Eigen::Vector3f> normals;
  Timer tn;
  normals = f3::ComputePclNormals(pts, {5 * mr, Eigen::Vector3f::Zero()});
  const double t_normals = tn.Seconds();
  auto pcl_time = [&](f3::PclDescriptorType type, int reps) {
    f3::PclDescriptorOptions o;
    o.type = type;
    o.radius = R;
    size_t invalid = 0;
    const double t = BestOf(reps, [&] {
      invalid = f3::ComputePclDescriptors(pts, normals, kp_idx, o).num_invalid;
    });
    ctx.Report(std::string(f3::PclDescriptorName(type)) + "_invalid", static_cast<double>(invalid),
               "descriptors");
    return t;
  };
  const double t_shot = pcl_time(f3::PclDescriptorType::kShot, 3);
  const double t_si = pcl_time(f3::PclDescriptorType::kSpinImage, 3);
  const double t_fpfh = pcl_time(f3::PclDescriptorType::kFpfh, 1);
  const double per = 1e3 / static_cast<double>(n_kp);
  ctx.Report("sbp_invalid", static_cast<double>(sbp_invalid), "descriptors");
  ctx.Report("sbp_per_keypoint", t_sbp * per, "ms");
  ctx.Report("shot_per_keypoint", t_shot * per, "ms");
  ctx.Report("fpfh_per_keypoint", t_fpfh * per, "ms");
  ctx.Report("si_per_keypoint", t_si * per, "ms");
  ctx.Report("pcl_normals_per_point_not_charged", t_normals / n_points * 1e6, "us");
  ctx.Report("ratio_shot_over_sbp", t_shot / t_sbp, "x (target >= 10)");
  ctx.Report("ratio_fpfh_over_sbp", t_fpfh / t_sbp, "x (target >= 50)");
  ctx.Report("ratio_si_over_sbp", t_si / t_sbp, "x (target >= 2)");

  // --- detectors, per input point ------------------------------------------------------------
  k3::SbpDetectorOptions grid;
  grid.variant = k3::SbpDetectorVariant::kGrid;
  grid.radius = R;
  const k3::SelectionRule rule = k3::ParseSelectionRule("N30");
  size_t n_grid = 0;
  const double t_grid =
      BestOf(5, [&] { n_grid = k3::DetectSbpKeypoints(pts, grid, rule).keypoints.size(); });
  k3::SbpDetectorOptions frame = grid;
  frame.variant = k3::SbpDetectorVariant::kFrame;
  size_t n_frame = 0;
  const double t_frame =
      BestOf(1, [&] { n_frame = k3::DetectSbpKeypoints(pts, frame, rule).keypoints.size(); });
  k3::IssOptions iss;
  iss.salient_radius = 6 * mr;
  iss.non_max_radius = 4 * mr;
  size_t n_iss = 0;
  const double t_iss = BestOf(1, [&] { n_iss = k3::DetectIss3d(pts, iss).size(); });
  k3::Harris3dOptions harris;
  harris.radius = 6 * mr;
  size_t n_harris = 0;
  const double t_harris = BestOf(1, [&] { n_harris = k3::DetectHarris3d(pts, harris).size(); });
  const double pp = 1e6 / static_cast<double>(n_points);
  ctx.Report("sbp_grid_detector_per_point", t_grid * pp, "us");
  ctx.Report("sbp_frame_detector_per_point", t_frame * pp, "us");
  ctx.Report("iss3d_per_point", t_iss * pp, "us");
  ctx.Report("harris3d_per_point", t_harris * pp, "us");
  ctx.Report("sbp_grid_keypoints", static_cast<double>(n_grid), "keypoints");
  ctx.Report("sbp_frame_keypoints", static_cast<double>(n_frame), "keypoints");
  ctx.Report("iss3d_keypoints", static_cast<double>(n_iss), "keypoints");
  ctx.Report("harris3d_keypoints", static_cast<double>(n_harris), "keypoints");
  ctx.Report("ratio_iss3d_over_sbp_grid", t_iss / t_grid, "x (target >= 10)");
  ctx.Report("ratio_harris3d_over_sbp_grid", t_harris / t_grid, "x");

  // --- matching 1,000 x 10,000 codes ---------------------------------------------------------
  std::vector<Eigen::Vector3f> model_q, scene_q;
  for (size_t i = 0; i < 10000; ++i) model_q.push_back(pts[(i * 7919) % n_points]);
  for (size_t i = 0; i < 1000; ++i) scene_q.push_back(pts[(i * 104729 + 13) % n_points]);
  const f3::VoxelIndex index(pts, {R});
  std::vector<uint64_t> model_codes, scene_codes;
  for (const auto& c : f3::ComputeSbpBatch(pts, index, model_q, so, 1).codes)
    model_codes.push_back(c.bits);
  for (const auto& c : f3::ComputeSbpBatch(pts, index, scene_q, so, 1).codes)
    scene_codes.push_back(c.bits);
  double checksum = 0;
  const double t_match = BestOf(5, [&] {
    const auto m = eval::MatchHamming(scene_codes, model_codes, 1);
    checksum = 0;
    for (const auto& p : m) checksum += p.d1;
  });
  ctx.Report("match_1000x10000_sbp", t_match * 1e3, "ms (target < 20)");
  ctx.Report("match_mean_nearest_hamming", checksum / 1000.0, "bits");
}

HRIBENCH_REGISTER(RegisterBench(
    {"sbp",
     "SBP vs PCL SHOT/FPFH/SI per keypoint, SBP detector (b) vs ISS3D per point, 1k x 10k matching",
     SbpBench}));

}  // namespace
}  // namespace hribench::exp
