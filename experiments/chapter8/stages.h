// Chapter 8's cached stages (experiments/harness/experiment.h JobContext::Stage) and the small
// helpers they share: keypoints, normals and descriptors of a cloud, descriptor matching, the pose
// codec. Stage names and versions are declared in stages.cpp (a bump reruns the jobs using them).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/types.h"
#include "core/eval/matching.h"
#include "experiments/harness/artifact_codec.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch8 {

// Stage artifacts: the shared codec, its errors labelled with this experiment's name.
using Writer = ArtifactWriter;
class Reader : public ArtifactReader {
 public:
  explicit Reader(const std::string& s) : ArtifactReader(s, "chapter8") {}
};

std::string Hash(const void* p, size_t n);
std::string CloudHash(const std::vector<Eigen::Vector3f>& v);

// A cloud with what orients its normals (faces, else the viewpoint).
struct CloudRef {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3i> faces;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::string hash;
};

// Descriptors of a cloud's keypoints: SBP codes (dim 0) or real vectors (SHOT/FPFH).
struct Desc {
  std::vector<uint64_t> codes;  // SBP
  std::vector<float> real;      // SHOT/FPFH, row-major
  int dim = 0;
  std::vector<uint8_t> valid;
  double seconds = 0;
};

// SBP keypoints (grid variant), at most `max` evenly strided; *secs = time of the computation.
std::vector<int> StageKeypoints(JobContext& ctx, const CloudRef& c, double R,
                                const std::string& rule, int max, double* secs);
// PCA normals of radius `radius`, oriented by the faces or the viewpoint.
std::vector<Eigen::Vector3f> StageNormals(JobContext& ctx, const CloudRef& c, double radius);
// Descriptors of `type` (sbp, shot, fpfh) of support radius R at the keypoints `kp`.
Desc StageDescriptors(JobContext& ctx, const CloudRef& c, const std::vector<int>& kp,
                      const std::string& type, double R, double normal_radius);

// Nearest-pair matching with invalid descriptors on either side excluded.
std::vector<eval::NearestPair> Match(const Desc& q, const Desc& ref);

// The name and version of the coarse-pose stage (registration.cpp builds its spec).
const StageVersion& CoarseStage();

Rigid3d ReadPose(Reader& r);
void WritePose(Writer& w, const Rigid3d& T);
double Median(std::vector<double> v);

}  // namespace hribench::exp::ch8
