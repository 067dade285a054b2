#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/registration/tabletop.h"
#include "core/util/error.h"
#include "core/util/timer.h"

namespace hribench::registration {

std::string TabletopOptions::Check() const {
  if (!(up.norm() > 0)) return "up: expected a non-zero vector";
  if (!(max_plane_tilt_deg > 0 && max_plane_tilt_deg < 90)) return "max_plane_tilt_deg: (0, 90)";
  if (!(plane_distance > 0)) return "plane_distance: expected > 0";
  if (plane_max_iterations < 1) return "plane_max_iterations: expected >= 1";
  if (!(above_plane >= 0)) return "above_plane: expected >= 0";
  if (!(crop_size.minCoeff() > 0)) return "crop_size: expected three sizes > 0";
  if (!(cluster_tolerance > 0)) return "cluster_tolerance: expected > 0";
  if (min_cluster_points < 1 || max_cluster_points < min_cluster_points)
    return "min_cluster_points / max_cluster_points: expected 1 <= min <= max";
  return "";
}

const char* TabletopStatusName(TabletopStatus s) {
  switch (s) {
    case TabletopStatus::kOk:
      return "ok";
    case TabletopStatus::kNoPlane:
      return "no_plane";
    case TabletopStatus::kNothingAbove:
      return "nothing_above";
    case TabletopStatus::kNoCluster:
      return "no_cluster";
  }
  return "?";
}

TabletopResult SegmentTabletop(const std::vector<Eigen::Vector3f>& points,
                               const Eigen::Vector3d& prior, const TabletopOptions& o) {
  if (auto e = o.Check(); !e.empty()) throw Error("tabletop: " + e);
  Timer timer;
  TabletopResult r;
  const Eigen::Vector3d up = o.up.normalized();
  auto finish = [&](TabletopStatus s, std::string why) {
    r.status = s;
    r.why = std::move(why);
    r.seconds = timer.Seconds();
    return r;
  };
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> index;  // cloud point -> input index (non-finite inputs skipped)
  cloud->reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    cloud->push_back(pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z()));
    index.push_back(static_cast<int>(i));
  }
  if (cloud->size() < 3)
    return finish(TabletopStatus::kNoPlane, StrCat(cloud->size(), " finite points"));

  // (1) The main horizontal plane.
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setAxis(up.cast<float>());
  sac.setEpsAngle(o.max_plane_tilt_deg * M_PI / 180.0);
  sac.setDistanceThreshold(o.plane_distance);
  sac.setMaxIterations(o.plane_max_iterations);
  sac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coef;
  sac.segment(inliers, coef);
  if (inliers.indices.size() < 3 || coef.values.size() != 4)
    return finish(TabletopStatus::kNoPlane, StrCat("no plane within ", o.max_plane_tilt_deg,
                                                   " deg of up among ", cloud->size(), " points"));
  Eigen::Vector4d plane(coef.values[0], coef.values[1], coef.values[2], coef.values[3]);
  plane /= plane.head<3>().norm();
  if (plane.head<3>().dot(up) < 0) plane = -plane;
  r.plane = plane;
  r.plane_inliers = static_cast<int>(inliers.indices.size());

  // (2) + (3) Points above the plane, inside the box around the prediction.
  Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
  pcl::PointCloud<pcl::PointXYZ>::Ptr above(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int> above_index;
  for (size_t k = 0; k < cloud->size(); ++k) {
    const Eigen::Vector3d p = (*cloud)[k].getVector3fMap().cast<double>();
    const double height = plane.head<3>().dot(p) + plane.w();
    if (height <= o.above_plane) continue;
    const Eigen::Vector3d d = p - prior;
    if (std::fabs(d.dot(e1)) > 0.5 * o.crop_size.x() ||
        std::fabs(d.dot(e2)) > 0.5 * o.crop_size.y() || height > o.crop_size.z())
      continue;
    above->push_back((*cloud)[k]);
    above_index.push_back(index[k]);
  }
  r.above = static_cast<int>(above->size());
  if (above->empty())
    return finish(TabletopStatus::kNothingAbove,
                  StrCat("no point above the plane (", r.plane_inliers,
                         " plane inliers) inside the crop box"));

  // (4) Euclidean clusters.
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(above);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(o.cluster_tolerance);
  ec.setMinClusterSize(o.min_cluster_points);
  ec.setMaxClusterSize(o.max_cluster_points);
  ec.setSearchMethod(tree);
  ec.setInputCloud(above);
  std::vector<pcl::PointIndices> clusters;
  ec.extract(clusters);
  r.clusters = static_cast<int>(clusters.size());
  if (clusters.empty())
    return finish(
        TabletopStatus::kNoCluster,
        StrCat(r.above, " points above the plane, no cluster of at least ", o.min_cluster_points));

  // (5) The cluster nearest the prediction (ties: the one with the smallest input index).
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> chosen;
  for (const auto& c : clusters) {
    double d = std::numeric_limits<double>::infinity();
    std::vector<int> ids;
    for (int k : c.indices) {
      d = std::min(d, ((*above)[k].getVector3fMap().cast<double>() - prior).norm());
      ids.push_back(above_index[k]);
    }
    std::sort(ids.begin(), ids.end());
    if (d < best || (d == best && ids.front() < chosen.front())) {
      best = d;
      chosen = std::move(ids);
    }
  }
  r.cluster = std::move(chosen);
  r.distance_to_prior = best;
  return finish(TabletopStatus::kOk, "");
}

}  // namespace hribench::registration
