#include "core/features3d/pcl_mls.h"

#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

#include <cmath>

#include "core/features3d/pcl_convert.h"
#include "core/util/error.h"

namespace hribench::features3d {

MlsResult MlsProject(const std::vector<Eigen::Vector3f>& points,
                     const std::vector<Eigen::Vector3f>& reference_normals,
                     const std::vector<int>& queries, const MlsOptions& options) {
  if (!(options.radius > 0) || !std::isfinite(options.radius))
    throw Error(StrCat("MlsProject: radius ", options.radius, ": expected a positive number"));
  if (reference_normals.size() != points.size())
    throw Error(StrCat("MlsProject: ", reference_normals.size(), " reference normals for ",
                       points.size(), " points"));
  for (int q : queries)
    if (q < 0 || static_cast<size_t>(q) >= points.size())
      throw Error(StrCat("MlsProject: query index ", q, " out of range [0, ", points.size(), ")"));
  MlsResult out;
  if (queries.empty()) return out;
  const auto cloud = pcl_convert::ToPclXyz(points);
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  mls.setInputCloud(cloud);
  mls.setIndices(pcl::make_shared<pcl::Indices>(queries.begin(), queries.end()));
  mls.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  mls.setSearchRadius(options.radius);
  mls.setPolynomialOrder(options.polynomial_order);
  mls.setComputeNormals(true);
  mls.setNumberOfThreads(1);
  pcl::PointCloud<pcl::PointNormal> projected;
  mls.process(projected);
  const pcl::PointIndicesPtr corr = mls.getCorrespondingIndices();
  if (!corr || corr->indices.size() != projected.size())
    throw Error("MlsProject: PCL returned no corresponding indices");
  out.points.reserve(projected.size());
  for (size_t i = 0; i < projected.size(); ++i) {
    const auto& p = projected[i];
    Eigen::Vector3f n(p.normal_x, p.normal_y, p.normal_z);
    if (!p.getVector3fMap().allFinite() || !n.allFinite()) continue;
    const int src = corr->indices[i];  // index into the input cloud
    if (n.dot(reference_normals[static_cast<size_t>(src)]) < 0) n = -n;
    out.points.push_back(p.getVector3fMap());
    out.normals.push_back(n.normalized());
    out.source.push_back(src);
  }
  return out;
}

}  // namespace hribench::features3d
