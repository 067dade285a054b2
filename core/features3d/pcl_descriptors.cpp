// PCL adapter: the only translation unit of features3d that includes PCL headers.
#include "core/features3d/pcl_descriptors.h"

#include <pcl/console/print.h>
#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/shot.h>
#include <pcl/features/spin_image.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <cmath>

#include "core/features3d/pcl_convert.h"
#include "core/util/error.h"

namespace hribench::features3d {

namespace {

using SpinImage153 = pcl::Histogram<153>;

void QuietPcl() { pcl::console::setVerbosityLevel(pcl::console::L_ERROR); }

// A descriptor is invalid when it has a non-finite value or when its keypoint's normal is not
// finite (PCL then returns finite but meaningless FPFH / SI histograms for isolated points).
template <typename Point, typename GetFn>
RealDescriptors Collect(const pcl::PointCloud<Point>& out, int length,
                        const std::vector<Eigen::Vector3f>& normals, const std::vector<int>& kp,
                        GetFn get) {
  RealDescriptors d;
  d.length = length;
  d.data.resize(out.size() * static_cast<size_t>(length));
  d.valid.resize(out.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const float* v = get(out[i]);
    bool ok = normals[kp[i]].allFinite();
    for (int j = 0; j < length; ++j) {
      ok = ok && std::isfinite(v[j]);
      d.data[i * length + j] = v[j];
    }
    d.valid[i] = ok;
    d.num_invalid += ok ? 0 : 1;
  }
  return d;
}

// Runs a PCL feature estimator that takes points, normals and a radius on the keypoint indices.
template <typename Signature, typename Estimator, typename CloudPtr, typename IndicesPtr,
          typename NormalsPtr, typename TreePtr, typename GetFn>
RealDescriptors RunEstimator(Estimator& est, const CloudPtr& cloud, const IndicesPtr& indices,
                             const NormalsPtr& nrm, const TreePtr& tree, double radius, int length,
                             const std::vector<Eigen::Vector3f>& normals,
                             const std::vector<int>& keypoints, GetFn get) {
  est.setInputCloud(cloud);
  est.setIndices(indices);
  est.setInputNormals(nrm);
  est.setSearchMethod(tree);
  est.setRadiusSearch(radius);
  pcl::PointCloud<Signature> out;
  est.compute(out);
  HRIBENCH_CHECK(out.size() == keypoints.size());
  return Collect(out, length, normals, keypoints, get);
}

}  // namespace

const char* PclDescriptorName(PclDescriptorType t) {
  switch (t) {
    case PclDescriptorType::kShot:
      return "shot";
    case PclDescriptorType::kFpfh:
      return "fpfh";
    case PclDescriptorType::kSpinImage:
      return "si";
  }
  return "?";
}

PclDescriptorType ParsePclDescriptorType(const std::string& name) {
  if (name == "shot") return PclDescriptorType::kShot;
  if (name == "fpfh") return PclDescriptorType::kFpfh;
  if (name == "si") return PclDescriptorType::kSpinImage;
  throw Error(StrCat("descriptor '", name, "': expected one of shot, fpfh, si"));
}

int PclDescriptorLength(PclDescriptorType t) {
  switch (t) {
    case PclDescriptorType::kShot:
      return 352;
    case PclDescriptorType::kFpfh:
      return 33;
    case PclDescriptorType::kSpinImage:
      return 153;
  }
  return 0;
}

std::string PclDescriptorOptions::Check() const {
  if (!(radius > 0.0) || !std::isfinite(radius))
    return StrCat("PclDescriptorOptions.radius: expected a finite support radius > 0, got ",
                  radius);
  if (!(si_support_angle_cos >= -1.0 && si_support_angle_cos <= 1.0))
    return StrCat("PclDescriptorOptions.si_support_angle_cos: expected in [-1, 1], got ",
                  si_support_angle_cos);
  if (si_min_neighbours < 0)
    return StrCat("PclDescriptorOptions.si_min_neighbours: expected >= 0, got ", si_min_neighbours);
  return "";
}

std::string PclNormalOptions::Check() const {
  if (!(radius > 0.0) || !std::isfinite(radius))
    return StrCat("PclNormalOptions.radius: expected a finite radius > 0, got ", radius);
  if (!viewpoint.allFinite()) return "PclNormalOptions.viewpoint: expected finite coordinates";
  return "";
}

std::string RealDescriptors::Summary() const {
  return StrCat(size(), " descriptors of ", length, " floats, ", num_invalid, " invalid");
}

std::vector<Eigen::Vector3f> ComputePclNormals(const std::vector<Eigen::Vector3f>& points,
                                               const PclNormalOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  QuietPcl();
  auto cloud = pcl_convert::ToPclXyz(points);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(cloud);
  ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  ne.setRadiusSearch(options.radius);
  ne.setViewPoint(options.viewpoint.x(), options.viewpoint.y(), options.viewpoint.z());
  pcl::PointCloud<pcl::Normal> out;
  ne.compute(out);
  HRIBENCH_CHECK(out.size() == points.size());
  std::vector<Eigen::Vector3f> n(points.size());
  for (size_t i = 0; i < out.size(); ++i)
    n[i] = Eigen::Vector3f(out[i].normal_x, out[i].normal_y, out[i].normal_z);
  return n;
}

std::vector<Eigen::Vector3f> ComputeOrientedNormals(const std::vector<Eigen::Vector3f>& points,
                                                    const std::vector<Eigen::Vector3i>& faces,
                                                    const PclNormalOptions& options,
                                                    const std::vector<Eigen::Vector3f>& reference) {
  const bool by_reference = faces.empty() && !reference.empty();
  if (by_reference && reference.size() != points.size())
    throw Error(StrCat("oriented normals: ", reference.size(), " reference normals for ",
                       points.size(), " points"));
  PclNormalOptions o = options;
  if (!faces.empty() || by_reference) o.viewpoint = Eigen::Vector3f::Zero();  // then flipped
  std::vector<Eigen::Vector3f> n = ComputePclNormals(points, o);
  if (by_reference) {
    for (size_t i = 0; i < n.size(); ++i)
      if (n[i].allFinite() && reference[i].dot(n[i]) < 0) n[i] = -n[i];
    return n;
  }
  if (faces.empty()) return n;
  std::vector<Eigen::Vector3f> fn(points.size(), Eigen::Vector3f::Zero());
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k)
      if (f[k] < 0 || static_cast<size_t>(f[k]) >= points.size())
        throw Error(StrCat("oriented normals: face index ", f[k], " out of range (", points.size(),
                           " points)"));
    const Eigen::Vector3f& a0 = points[f[0]];
    const Eigen::Vector3f w = (points[f[1]] - a0).cross(points[f[2]] - a0);
    for (int k = 0; k < 3; ++k) fn[f[k]] += w;
  }
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i].allFinite() && fn[i].dot(n[i]) < 0) n[i] = -n[i];
  return n;
}

RealDescriptors ComputePclDescriptors(const std::vector<Eigen::Vector3f>& points,
                                      const std::vector<Eigen::Vector3f>& normals,
                                      const std::vector<int>& keypoints,
                                      const PclDescriptorOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  if (normals.size() != points.size())
    throw Error(StrCat("ComputePclDescriptors: normals: expected one per point (", points.size(),
                       "), got ", normals.size()));
  QuietPcl();
  const int length = PclDescriptorLength(options.type);
  if (keypoints.empty()) {
    RealDescriptors d;
    d.length = length;
    return d;
  }
  auto indices = pcl::make_shared<pcl::Indices>();
  indices->reserve(keypoints.size());
  for (int k : keypoints) {
    if (k < 0 || static_cast<size_t>(k) >= points.size())
      throw Error(
          StrCat("ComputePclDescriptors: keypoint index ", k, " outside [0, ", points.size(), ")"));
    indices->push_back(k);
  }
  auto cloud = pcl_convert::ToPclXyz(points);
  auto nrm = pcl_convert::ToPclNormals(normals);
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  switch (options.type) {
    case PclDescriptorType::kShot: {
      pcl::SHOTEstimation<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> est;
      return RunEstimator<pcl::SHOT352>(est, cloud, indices, nrm, tree, options.radius, length,
                                        normals, keypoints,
                                        [](const pcl::SHOT352& s) { return s.descriptor; });
    }
    case PclDescriptorType::kFpfh: {
      pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> est;
      return RunEstimator<pcl::FPFHSignature33>(
          est, cloud, indices, nrm, tree, options.radius, length, normals, keypoints,
          [](const pcl::FPFHSignature33& s) { return s.histogram; });
    }
    case PclDescriptorType::kSpinImage: {
      pcl::SpinImageEstimation<pcl::PointXYZ, pcl::Normal, SpinImage153> est(
          8, options.si_support_angle_cos, static_cast<unsigned>(options.si_min_neighbours));
      est.setInputCloud(cloud);
      est.setIndices(indices);
      est.setInputNormals(nrm);
      est.setSearchMethod(tree);
      est.setRadiusSearch(options.radius);
      pcl::PointCloud<SpinImage153> out;
      est.compute(out);
      HRIBENCH_CHECK(out.size() == keypoints.size());
      return Collect(out, length, normals, keypoints,
                     [](const SpinImage153& s) { return s.histogram; });
    }
  }
  HRIBENCH_CHECK_MSG(false, "unhandled descriptor type");
  return {};
}

}  // namespace hribench::features3d
