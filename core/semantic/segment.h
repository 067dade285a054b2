// Segmenters of thesis 4.1.2: each turns one organised RGB-D frame into sub-images to classify,
// each with its subcloud's geometry (Eq. 4.1: centroid p_i, bounding cube bc_i..BC_i).
//
//  - Sliding window (4.1.2.1): windows of 1/4 x 1/4 of the image moved by 1/8 -> 7 x 7 = 49
//    sub-images (Fig. 4.2: 160x120 windows every 80x60 pixels on 640x480). The centroid and cube
//    use only the central part of the window; a window with no valid point there is dropped.
//  - Region growing (4.1.2.2, PCL RegionGrowing [134]) and CPC (PCL CPCSegmentation on
//    supervoxels [163]) in pcl_segment.h.
//  - Detector proposals (STAND-IN for YOLO [139], which no reachable package ships): boxes from
//    the ground-truth instance masks of the visible objects, detected with a probability rising
//    with their visible size, edges jittered, plus seeded false-positive boxes; the subcloud is
//    every valid point inside the box (YOLO's "background data or occlusions" included). The
//    labels still come from the labeller. Tables must say "detector stand-in".
//
// The 3D segmenters' sub-image is the pixel box of the cluster plus a padding (Fig. 4.4), and
// clusters whose sub-image is smaller than a minimum size are discarded (4.1.2.2).
// Points are in the camera frame (metres), as the organised cloud.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/types.h"

namespace hribench::semantic {

enum class SegmenterKind { kSlidingWindow, kRegionGrowing, kCpc, kDetector };
// "sliding_window", "region_growing", "cpc", "detector"; FromName throws listing valid names.
const char* SegmenterName(SegmenterKind k);
SegmenterKind SegmenterFromName(const std::string& name);
std::vector<std::string> SegmenterNames();

// One sub-image with its subcloud.
struct Segment {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // sub-image pixel box, inclusive
  std::vector<int> pixels;             // organised indices of the subcloud's valid points
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // p_i (camera frame)
  Eigen::Vector3f bb_min = Eigen::Vector3f::Zero(), bb_max = Eigen::Vector3f::Zero();
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// Fills centroid and cube from `pixels` (valid points of `cloud`); false if there are none.
bool ComputeGeometry(const PointCloud& cloud, Segment* s);

struct SlidingWindowOptions {
  int divisions = 4;              // window = image / divisions (thesis: 4x4)
  int steps = 7;                  // window positions per axis (thesis: up to 7x7 = 49)
  double central_fraction = 0.5;  // part of the window (per axis) whose points give p_i
  int min_points = 1;             // valid central points needed to keep a window
  std::string Check() const;
};
std::vector<Segment> SlidingWindowSegments(const PointCloud& cloud,
                                           const SlidingWindowOptions& options);

// Shared post-processing of the 3D segmenters (4.1.2.2).
struct SubimageOptions {
  double padding = 0.1;  // fraction of the cluster's pixel box added on each side (Fig. 4.4)
  int min_side = 32;     // px; smaller sub-images are discarded (the thesis's size threshold;
                         // its value is not given: a 224-px CNN input would be upsampled > 7x)
  int min_points = 50;   // clusters with fewer points are discarded
  std::string Check() const;
};
// Clusters (lists of organised indices) -> segments with padded sub-images, filtered.
std::vector<Segment> ClustersToSegments(const PointCloud& cloud,
                                        const std::vector<std::vector<int>>& clusters,
                                        const SubimageOptions& options);

// Detector stand-in (see above).
struct DetectorStandInOptions {
  double max_recall = 0.9;          // detection probability of a large, fully visible object
  double half_recall_pixels = 400;  // visible pixels at which the probability is max_recall / 2
  int min_pixels = 60;              // objects with fewer visible pixels are never detected
  double box_jitter = 0.08;         // std dev of each box edge, fraction of the box size
  double false_positives = 0.5;     // mean false-positive boxes per frame (Poisson)
  uint64_t seed = 1;
  std::string Check() const;
};
// `instance`: per-pixel ground-truth instance (-1 none); `detectable[id]`: whether instance id is
// of a class a detector would report (not "other"). `frame_seed` makes each frame's draws
// independent.
std::vector<Segment> DetectorStandInSegments(const PointCloud& cloud,
                                             const std::vector<int16_t>& instance,
                                             const std::vector<bool>& detectable,
                                             const DetectorStandInOptions& options,
                                             uint64_t frame_seed);

// Ground truth of a segment: the instance owning most of its subcloud's points (-1 if most are
// background) and that share (purity, 0..1).
struct SegmentTruth {
  int instance = -1;
  double purity = 0;
};
SegmentTruth TruthOfSegment(const Segment& s, const std::vector<int16_t>& instance);

}  // namespace hribench::semantic
