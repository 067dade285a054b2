// Chapter 5's stages (thesis 5.1.3, 5.1.4): the expensive intermediates of a job, each cached by
// the harness keyed by the cloud's content hash and the parameters it depends on: SBP U_T
// candidates, PCL ISS3D / Harris3D keypoints, oriented normals and descriptors at cloud indices.
// The stage names, parameters, input hashes and code versions are the cache's addresses: changing
// any of them recomputes the stage (and every job that uses it).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/keypoints3d/sbp_detector.h"
#include "experiments/chapter5/options.h"
#include "experiments/harness/artifact_codec.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch5 {

// Stage artifacts: the shared codec, its errors labelled with this experiment's name.
using Writer = ArtifactWriter;
class Reader : public ArtifactReader {
 public:
  explicit Reader(const std::string& s) : ArtifactReader(s, "chapter5") {}
};

// Content hashes of a cloud's points and of a list of indices (stage inputs).
std::string CloudHash(const std::vector<Eigen::Vector3f>& pts);
std::string IndicesHash(const std::vector<int>& idx);

// A cloud the job works on: its points, faces and viewpoint (for normal orientation, issue 12:
// faces when there are any, else towards the viewpoint) and content hash.
struct Cloud {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  const std::vector<Eigen::Vector3i>* faces = nullptr;
  std::string hash;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  const std::vector<Eigen::Vector3f>* file_normals = nullptr;  // orient like these when no faces
};
Cloud SceneCloud(const cloud::BenchmarkScene& s, const std::string& hash);
Cloud ModelCloud(const cloud::BenchmarkModel& m, const std::string& hash);

// The points at `idx`.
std::vector<Eigen::Vector3f> Gather(const std::vector<Eigen::Vector3f>& pts,
                                    const std::vector<int>& idx);

// U_T candidates of an SBP detector variant on one cloud; *seconds = the time of its computation.
keypoints3d::SbpCandidates StageCandidates(JobContext& ctx, const Cloud& c,
                                           keypoints3d::SbpDetectorVariant v, double R, int min_nb,
                                           double* seconds);

// Keypoints (sorted cloud indices) of ISS3D (method det_iss) or Harris3D (det_harris) on one
// cloud, with the radii of o.iss / o.harris (fixed in mr, or following the scale).
std::vector<int> StagePclKeypoints(JobContext& ctx, const Chapter5Options& o, const Cloud& c,
                                   double mr, double* seconds);

// PCA normals (PCL) oriented like the mesh's area-weighted face normals when the cloud has faces,
// else like the file's normals, else towards the cloud's viewpoint (its sensor: the camera of a
// view in camera frame, a PCD's VIEWPOINT, a Stanford scanner, dataset.layout.viewpoint;
// cloud::NormalOrientation).
std::vector<Eigen::Vector3f> StageNormals(JobContext& ctx, const Cloud& c, double radius);

// Descriptors at cloud indices: SBP codes (bits in `codes`) or PCL real descriptors (`real`).
struct Descriptors {
  std::vector<uint64_t> codes;
  features3d::RealDescriptors real;
  std::vector<uint8_t> valid;
  double seconds = 0.0;
};
// The descriptors of `method` (desc_sbp, desc_shot, desc_fpfh, desc_si) at `idx`, support radius
// R; PCL descriptors use the normals of StageNormals(normal_radius), a stage of its own.
Descriptors StageDescriptors(JobContext& ctx, const Cloud& c, const std::vector<int>& idx,
                             const std::string& method, double R, double normal_radius, int min_nb);

}  // namespace hribench::exp::ch5
