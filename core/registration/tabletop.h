// Tabletop segmentation of thesis 8.2.2.2: the object to register is cut out of the robot's view
// before SBP matching. In the thesis's order: (1) the main horizontal plane by RANSAC (the surface
// the objects stand on), (2) the points on or below it removed, (3) the rest cropped to a box of
// 2.4 x 2.4 x 1.5 m (against noise such as the ceiling), (4) Euclidean clustering, (5) the cluster
// nearest the object's predicted position (from the object localisation of Chapter 4) kept.
//
// Decisions the thesis leaves open, taken here: the box is centred on the predicted position
// (2.4 m along the two horizontal axes, 1.5 m along `up`, from the plane upwards); "horizontal"
// means a plane normal within `max_plane_tilt_deg` of `up`, and "main" the one with most inliers,
// so a view in which the floor outweighs the table finds the floor (the thesis assumes a view of
// the table); "nearest" is the distance from the
// prediction to the cluster's closest point. PCL (SACSegmentation with a perpendicular-plane
// model, EuclideanClusterExtraction) runs only in pcl_tabletop.cpp; its RANSAC is seeded by PCL
// with a constant, so results do not depend on the run.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hribench::registration {

struct TabletopOptions {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // cloud frame direction of "up"
  double max_plane_tilt_deg = 10.0;               // plane normal vs up
  double plane_distance = 0.01;                   // m, RANSAC inlier distance
  int plane_max_iterations = 1000;
  double above_plane = 0.01;  // m, points closer to the plane than this (or below) are removed
  Eigen::Vector3d crop_size = Eigen::Vector3d(2.4, 2.4, 1.5);  // thesis 8.2.2.2 (m)
  double cluster_tolerance = 0.02;                             // m
  int min_cluster_points = 30;
  int max_cluster_points = 1000000;
  std::string Check() const;  // "" when valid
};

enum class TabletopStatus { kOk, kNoPlane, kNothingAbove, kNoCluster };
const char* TabletopStatusName(TabletopStatus s);  // "ok", "no_plane", "nothing_above", ...

struct TabletopResult {
  TabletopStatus status = TabletopStatus::kNoPlane;
  std::string why;                                  // for a failure: what was missing, with counts
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // n . p + d = 0, n towards up
  int plane_inliers = 0;
  int above = 0;                 // points above the plane and inside the crop box
  int clusters = 0;              // Euclidean clusters found among them
  std::vector<int> cluster;      // indices (into the input) of the chosen cluster, ascending
  double distance_to_prior = 0;  // m, from the prediction to the chosen cluster's nearest point
  double seconds = 0;            // wall time of the whole segmentation
};

// Never throws on data (failures are a status, so a run's table can show them per scene); throws
// hribench::Error on bad options.
TabletopResult SegmentTabletop(const std::vector<Eigen::Vector3f>& points,
                               const Eigen::Vector3d& predicted_position,
                               const TabletopOptions& options);

}  // namespace hribench::registration
