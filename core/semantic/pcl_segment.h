// The 3D segmenters of thesis 4.1.2.2 through PCL (the only translation unit that includes PCL):
//  - Region growing segmentation (RGS, Rabbani et al. [134]; pcl::RegionGrowing) on normals from
//    pcl::NormalEstimation (k nearest neighbours), the parameters of PCL's region growing tutorial
//    (the thesis gives none);
//  - Constrained planar cuts (CPC, Schoeler et al. [163]; pcl::CPCSegmentation) on the supervoxel
//    adjacency graph of pcl::SupervoxelClustering [125].
// Input: an organised cloud (camera frame, NaN = no reading). Output: clusters as lists of
// organised indices, to be turned into sub-images by ClustersToSegments (segment.h).
#pragma once

#include <string>
#include <vector>

#include "core/cloud/types.h"

namespace hribench::semantic {

struct RegionGrowingOptions {
  int normal_k = 50;            // neighbours of the normal estimation (PCL tutorial: 50)
  int neighbours = 30;          // neighbours of the region growing (PCL tutorial: 30)
  double smoothness_deg = 3.0;  // max normal deviation between neighbours (PCL tutorial: 3)
  double curvature = 1.0;       // curvature threshold of seeds (PCL tutorial: 1.0)
  int min_cluster = 50;         // points (PCL tutorial: 50)
  int max_cluster = 1000000;    // points (PCL tutorial: 1e6)
  std::string Check() const;
};
std::vector<std::vector<int>> RegionGrowingClusters(const PointCloud& cloud,
                                                    const RegionGrowingOptions& options);

// CPC parameters chosen from the thesis's description (4.1.2.2: over-segment into supervoxels,
// cut at local concavities, drop small pieces) and the sensor, not from PCL's tabletop example
// (voxel 0.0075 m, seed 0.03 m) and not towards the thesis's time:
//  - voxel_resolution 0.015 m ~ the Kinect v1's depth step at 2 m (1.2 cm): finer voxels only
//    resolve noise at the room-scale distances of a robot tour (1-4 m);
//  - seed_resolution 0.06 m, below the smallest object of interest (a mug, ~8.5 cm), so each
//    object gets its own supervoxels;
//  - locally constrained, directed cutting on: the configuration of the CPC paper (Schoeler et al.
//    2015) that cuts at local concavities; PCL's example leaves both off unless asked (-lc -dc);
//  - the remaining CPC/LCCP values are PCL's example defaults.
struct CpcOptions {
  double voxel_resolution = 0.015;        // m
  double seed_resolution = 0.06;          // m
  double color_importance = 0.0;          // PCL example: 0
  double spatial_importance = 1.0;        // PCL example: 1
  double normal_importance = 4.0;         // PCL example: 4
  double concavity_tolerance_deg = 10.0;  // LCCP concavity tolerance (PCL example: 10)
  double smoothness_threshold = 0.1;      // LCCP smoothness (PCL example: 0.1)
  int min_segment_size = 0;               // supervoxels; smaller segments merged (PCL example: 0)
  int max_cuts = 25;                      // CPC cuts (PCL example: 25)
  int cutting_min_segments = 400;         // points a segment needs to be cut (PCL example: 400)
  double min_cut_score = 0.16;            // PCL example: 0.16
  int ransac_iterations = 10000;          // PCL example: 10000
  bool locally_constrained = true;        // CPC paper's locally constrained cuts
  bool directed_cutting = true;           // CPC paper's directed edge weights
  std::string Check() const;
};
std::vector<std::vector<int>> CpcClusters(const PointCloud& cloud, const CpcOptions& options);

}  // namespace hribench::semantic
