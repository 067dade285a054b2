#include "core/registration/pcl_prerejective.h"

#include <pcl/features/fpfh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>

#include <cstdlib>
#include <cstring>
#include <mutex>

#include "core/util/error.h"

namespace hribench::registration {
namespace {
std::mutex& RandMutex() {
  static std::mutex m;
  return m;
}
constexpr int kFpfh = 33;

void Fill(const std::vector<Eigen::Vector3f>& pts, const std::vector<float>& f,
          const std::vector<uint8_t>& valid, pcl::PointCloud<pcl::PointXYZ>* cloud,
          pcl::PointCloud<pcl::FPFHSignature33>* feat) {
  HRIBENCH_CHECK(f.size() == pts.size() * kFpfh && valid.size() == pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    if (!valid[i]) continue;
    cloud->push_back(pcl::PointXYZ(pts[i].x(), pts[i].y(), pts[i].z()));
    pcl::FPFHSignature33 s;
    std::memcpy(s.histogram, f.data() + i * kFpfh, sizeof(float) * kFpfh);
    feat->push_back(s);
  }
}
}  // namespace

std::string PrerejectiveOptions::Check() const {
  if (max_iterations < 1)
    return StrCat("PrerejectiveOptions.max_iterations: expected >= 1, got ", max_iterations);
  if (correspondence_randomness < 1)
    return StrCat("PrerejectiveOptions.correspondence_randomness: expected >= 1, got ",
                  correspondence_randomness);
  if (!(similarity_threshold >= 0 && similarity_threshold < 1))
    return StrCat("PrerejectiveOptions.similarity_threshold: expected in [0, 1), got ",
                  similarity_threshold);
  if (!(inlier_distance > 0))
    return StrCat("PrerejectiveOptions.inlier_distance: expected > 0, got ", inlier_distance);
  if (!(inlier_fraction >= 0 && inlier_fraction <= 1))
    return StrCat("PrerejectiveOptions.inlier_fraction: expected in [0, 1], got ", inlier_fraction);
  return "";
}

std::string PrerejectiveResult::Summary() const {
  return ok ? StrCat("PCL prerejective: ", inliers, " inliers")
            : "PCL prerejective failed: " + message;
}

PrerejectiveResult FpfhPrerejective(const std::vector<Eigen::Vector3f>& model_points,
                                    const std::vector<float>& model_fpfh,
                                    const std::vector<uint8_t>& model_valid,
                                    const std::vector<Eigen::Vector3f>& view_points,
                                    const std::vector<float>& view_fpfh,
                                    const std::vector<uint8_t>& view_valid,
                                    const PrerejectiveOptions& o) {
  const std::string err = o.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  PrerejectiveResult res;
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>),
      tgt(new pcl::PointCloud<pcl::PointXYZ>), out(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::FPFHSignature33>::Ptr sf(new pcl::PointCloud<pcl::FPFHSignature33>),
      tf(new pcl::PointCloud<pcl::FPFHSignature33>);
  Fill(model_points, model_fpfh, model_valid, src.get(), sf.get());
  Fill(view_points, view_fpfh, view_valid, tgt.get(), tf.get());
  if (src->size() < 3 || tgt->size() < 3) {
    res.message = StrCat("fewer than 3 valid descriptors (model ", src->size(), ", view ",
                         tgt->size(), ")");
    return res;
  }
  pcl::SampleConsensusPrerejective<pcl::PointXYZ, pcl::PointXYZ, pcl::FPFHSignature33> align;
  align.setInputSource(src);
  align.setSourceFeatures(sf);
  align.setInputTarget(tgt);
  align.setTargetFeatures(tf);
  align.setMaximumIterations(o.max_iterations);
  align.setNumberOfSamples(3);
  align.setCorrespondenceRandomness(o.correspondence_randomness);
  align.setSimilarityThreshold(static_cast<float>(o.similarity_threshold));
  align.setMaxCorrespondenceDistance(o.inlier_distance);
  align.setInlierFraction(static_cast<float>(o.inlier_fraction));
  {
    std::lock_guard<std::mutex> lock(RandMutex());
    std::srand(o.seed);
    align.align(*out);
  }
  res.ok = align.hasConverged();
  res.inliers = static_cast<int>(align.getInliers().size());
  res.T_view_model.matrix() = align.getFinalTransformation().cast<double>();
  if (!res.ok) res.message = StrCat("not converged (", res.inliers, " inliers)");
  return res;
}

}  // namespace hribench::registration
