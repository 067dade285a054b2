// Real-valued baseline descriptors of thesis 5.1.4.2 through PCL 1.13: SHOT (352 floats),
// FPFH (33), Spin Images (153 = (8+1) x (2x8+1) for image width 8). Only pcl_descriptors.cpp
// includes PCL; this header speaks our own types.
//
// All three take the same keypoints and support radius as SBP (issue 4) and all three use surface
// normals: SHOT's LRF does not, but its histogram bins each neighbour's normal against the LRF's z
// axis (PCL shot.hpp), so SHOT, FPFH and Spin Images all fall to chance when scene and model
// normals are oriented inconsistently (issue 12: ComputeOrientedNormals orients them).
// ComputePclNormals estimates them once per cloud. Descriptors containing a
// non-finite value (SHOT and SI on sparse neighbourhoods) or computed at a keypoint whose normal
// is not finite (too few neighbours for PCA: PCL then returns finite but meaningless FPFH/SI
// histograms) are flagged invalid and counted, never silently used.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hribench::features3d {

enum class PclDescriptorType { kShot, kFpfh, kSpinImage };
// "shot", "fpfh", "si".
const char* PclDescriptorName(PclDescriptorType t);
// Throws hribench::Error listing "shot, fpfh, si" for unknown names.
PclDescriptorType ParsePclDescriptorType(const std::string& name);
// Descriptor length in floats (352, 33, 153).
int PclDescriptorLength(PclDescriptorType t);

struct PclDescriptorOptions {
  PclDescriptorType type = PclDescriptorType::kShot;
  // Support radius in cloud units (= scale x mesh resolution, same as SBP's R).
  double radius = 0.0;
  // Spin Images: cosine of the support angle (PCL default 0 = no angle restriction) and the
  // minimum number of neighbours (PCL default 0; fewer -> NaN image).
  double si_support_angle_cos = 0.0;
  int si_min_neighbours = 0;
  std::string Check() const;
};

// n descriptors of `length` floats, row-major.
struct RealDescriptors {
  int length = 0;
  std::vector<float> data;     // n * length
  std::vector<uint8_t> valid;  // n flags
  size_t num_invalid = 0;
  size_t size() const { return valid.size(); }
  const float* row(size_t i) const { return data.data() + i * static_cast<size_t>(length); }
  // Bytes of one stored descriptor (Table 5.2): length x sizeof(float).
  size_t bytes_per_descriptor() const { return static_cast<size_t>(length) * sizeof(float); }
  std::string Summary() const;
};

struct PclNormalOptions {
  // Neighbourhood radius for the PCA normal, cloud units (issue 4 default: 5 mr).
  double radius = 0.0;
  // Normals are flipped towards this viewpoint (PCL's convention; scenes are seen from the
  // origin).
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::string Check() const;
};

// PCA normals of every point via pcl::NormalEstimation (one thread). Points with too few
// neighbours get NaN normals (PCL's behaviour); descriptors then flag them invalid.
std::vector<Eigen::Vector3f> ComputePclNormals(const std::vector<Eigen::Vector3f>& points,
                                               const PclNormalOptions& options);

// PCA normals (ComputePclNormals) oriented consistently (issue 12): like the mesh's area-weighted
// face normals at each vertex when `faces` is non-empty (meshes keep their orientation), else
// towards `options.viewpoint` (the cloud's sensor). What every Chapter 5 descriptor and the data
// sanity check use.
// Without faces but with `reference` normals (one per point, e.g. a file's), like the reference.
std::vector<Eigen::Vector3f> ComputeOrientedNormals(
    const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3i>& faces,
    const PclNormalOptions& options, const std::vector<Eigen::Vector3f>& reference = {});

// Descriptors at the cloud points `keypoints` (indices into points; PCL's setIndices, the whole
// cloud is the search surface). `normals` are the cloud's (ComputePclNormals). One thread.
// Throws hribench::Error on an out-of-range index or mismatched normals.
RealDescriptors ComputePclDescriptors(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<Eigen::Vector3f>& normals,
                                      const std::vector<int>& keypoints,
                                      const PclDescriptorOptions& options);

}  // namespace hribench::features3d
