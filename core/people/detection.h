// People detection in lidar scans, the pipeline of thesis 7.2.1 (Fig. 7.2):
//  1. background extraction: the structural elements, learnt from scans without moving agents,
//     are mapped to a background representation (here a world-frame voxel occupancy grid) and the
//     returns that fall into it are removed; isolated returns (outliers) are dropped;
//  2. clustering: what remains is projected onto the ground plane and clustered by Euclidean
//     distance (Rusu 2009, [156] of the thesis), which "avoids the detection of different clusters
//     based on the separation of the beams" (ClusteringMode::k3D is the ablation that clusters in
//     3D instead);
//  3. the robot's cluster is discarded by comparing its centroid with the robot pose.
// Points are in the world frame (floor at z = 0), metres.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace hribench::people {

struct BackgroundModelOptions {
  double voxel_size = 0.15;  // m, edge of the background voxels
  int min_hits = 1;          // background frames that must hit a voxel to make it background
  int dilation = 1;          // voxels around a background voxel that also count (noise margin)
  std::string Check() const;
};

class BackgroundModel {
 public:
  explicit BackgroundModel(BackgroundModelOptions options = {});
  // Adds one agent-free scan (thesis 7.2.1.1: a 20 s sub-sequence per sequence).
  void AddFrame(const std::vector<Eigen::Vector3f>& points_world);
  // Finalises the model (applies min_hits and dilation). Call after the last AddFrame.
  void Build();
  bool IsBackground(const Eigen::Vector3f& p) const;
  size_t num_voxels() const { return background_.size(); }

 private:
  int64_t Key(int x, int y, int z) const;
  BackgroundModelOptions options_;
  std::unordered_map<int64_t, int> hits_;
  std::unordered_set<int64_t> background_;
  bool built_ = false;
};

enum class ClusteringMode { kGround2D, k3D };
const char* ClusteringModeName(ClusteringMode m);             // "ground2d", "3d"
ClusteringMode ParseClusteringMode(const std::string& name);  // throws listing valid names
std::vector<std::string> ClusteringModeNames();

struct DetectorOptions {
  BackgroundModelOptions background;
  // Outlier removal: a foreground return is kept when at least `outlier_min_neighbors` other
  // foreground returns lie within `outlier_radius` (m).
  double outlier_radius = 0.3;
  int outlier_min_neighbors = 3;
  ClusteringMode clustering = ClusteringMode::kGround2D;
  double cluster_tolerance = 0.3;  // m, Euclidean clustering distance (ground plane or 3D)
  int min_cluster_points = 10;     // smaller clusters are noise
  int max_cluster_points = 20000;  // larger clusters are not a person
  double robot_radius = 0.6;       // m, clusters this close to the robot pose are the robot
  std::string Check() const;
};

struct Detection {
  Eigen::Vector2d position;  // ground-plane centroid of the cluster (m)
  float min_z = 0, max_z = 0;
  int num_points = 0;
};

struct DetectionResult {
  std::vector<Detection> detections;
  size_t foreground_points = 0;  // after background removal
  size_t kept_points = 0;        // after outlier removal
  int robot_clusters = 0;        // clusters discarded as the robot
  // Wall time of the stages (ms): background, outliers, clustering.
  double background_ms = 0, outlier_ms = 0, clustering_ms = 0;
};

// What the pipeline did to each return of one scan, for figures like the thesis's Fig. 7.2
// (DetectPeople fills it only when asked; the detections and timings do not depend on it).
enum class ClusterFate { kDetection, kRobot, kTooSmall, kTooLarge };
const char* ClusterFateName(ClusterFate f);  // "detection", "robot", "too_small", "too_large"
struct DetectionTrace {
  std::vector<Eigen::Vector3f> foreground;  // the returns left after background removal (world)
  // Per foreground return: -1 = dropped as an outlier, else its cluster's index in `clusters`.
  std::vector<int> cluster_of;
  std::vector<ClusterFate> clusters;  // per cluster (EuclideanClusters order)
  // Per cluster: its index in DetectionResult::detections (-1 unless kDetection).
  std::vector<int> detection_of;
};

// Euclidean clustering of points (2D: x, y only; 3D: x, y, z): two points are joined when they lie
// in neighbouring cells of edge `tolerance` and their (float) distance is <= tolerance; returns the
// clusters' point indices, each sorted, clusters ordered by their smallest index.
std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3f>& points,
                                                double tolerance, bool use_z);
// The algorithm EuclideanClusters replaced (issue 17): every point tests every point of the 3x3
// (3x3x3) neighbouring cells, quadratic in the points of a cell. Same output; kept as the
// reference of the tests and of `hribench bench people-clustering`.
std::vector<std::vector<int>> EuclideanClustersReference(const std::vector<Eigen::Vector3f>& points,
                                                         double tolerance, bool use_z);

// The whole pipeline on one scan. `robot_xy` (nullptr if no robot) is the robot's pose. `trace`
// (optional) receives what became of every return.
DetectionResult DetectPeople(const std::vector<Eigen::Vector3f>& points_world,
                             const BackgroundModel& background, const DetectorOptions& options,
                             const Eigen::Vector2d* robot_xy, DetectionTrace* trace = nullptr);

}  // namespace hribench::people
