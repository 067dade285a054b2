#include "core/semantic/pcl_segment.h"

#include <pcl/console/print.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/cpc_segmentation.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <cmath>
#include <map>

#include "core/util/error.h"

namespace hribench::semantic {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Valid points of an organised cloud as a dense PCL cloud; `index[k]` is the organised index of
// point k.
template <typename P>
typename pcl::PointCloud<P>::Ptr Dense(const PointCloud& cloud, std::vector<int>* index) {
  typename pcl::PointCloud<P>::Ptr out(new pcl::PointCloud<P>);
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!std::isfinite(p.z())) continue;
    P q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    if constexpr (std::is_same_v<P, pcl::PointXYZRGBA>) {
      const Rgb c = cloud.has_colors() ? cloud.colors[i] : Rgb(128, 128, 128);
      q.r = c[0];
      q.g = c[1];
      q.b = c[2];
      q.a = 255;
    }
    out->push_back(q);
    index->push_back(static_cast<int>(i));
  }
  out->width = static_cast<uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;
  return out;
}

}  // namespace

std::string RegionGrowingOptions::Check() const {
  if (normal_k < 3 || neighbours < 3) return "normal_k, neighbours: expected >= 3";
  if (!(smoothness_deg > 0 && smoothness_deg < 90)) return "smoothness_deg: expected in (0, 90)";
  if (!(curvature > 0)) return "curvature: expected > 0";
  if (min_cluster < 1 || max_cluster < min_cluster)
    return "min_cluster, max_cluster: expected 1 <= min <= max";
  return "";
}

std::vector<std::vector<int>> RegionGrowingClusters(const PointCloud& cloud,
                                                    const RegionGrowingOptions& o) {
  const std::string err = o.Check();
  if (!err.empty()) throw Error("RegionGrowingOptions: " + err);
  std::vector<int> index;
  auto pc = Dense<pcl::PointXYZ>(cloud, &index);
  if (pc->size() < static_cast<size_t>(o.normal_k)) return {};
  pcl::search::Search<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setSearchMethod(tree);
  ne.setInputCloud(pc);
  ne.setKSearch(o.normal_k);
  ne.compute(*normals);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
  rg.setMinClusterSize(o.min_cluster);
  rg.setMaxClusterSize(o.max_cluster);
  rg.setSearchMethod(tree);
  rg.setNumberOfNeighbours(o.neighbours);
  rg.setInputCloud(pc);
  rg.setInputNormals(normals);
  rg.setSmoothnessThreshold(static_cast<float>(o.smoothness_deg * kPi / 180.0));
  rg.setCurvatureThreshold(static_cast<float>(o.curvature));
  std::vector<pcl::PointIndices> clusters;
  rg.extract(clusters);
  std::vector<std::vector<int>> out;
  for (const auto& c : clusters) {
    std::vector<int> v;
    v.reserve(c.indices.size());
    for (int k : c.indices) v.push_back(index[static_cast<size_t>(k)]);
    out.push_back(std::move(v));
  }
  return out;
}

std::string CpcOptions::Check() const {
  if (!(voxel_resolution > 0 && seed_resolution > voxel_resolution))
    return "voxel_resolution, seed_resolution: expected 0 < voxel < seed";
  if (!(concavity_tolerance_deg > 0)) return "concavity_tolerance_deg: expected > 0";
  if (max_cuts < 0 || cutting_min_segments < 0 || min_segment_size < 0 || ransac_iterations < 1)
    return "max_cuts, cutting_min_segments, min_segment_size, ransac_iterations: expected >= 0";
  return "";
}

std::vector<std::vector<int>> CpcClusters(const PointCloud& cloud, const CpcOptions& o) {
  const std::string err = o.Check();
  if (!err.empty()) throw Error("CpcOptions: " + err);
  std::vector<int> index;
  auto pc = Dense<pcl::PointXYZRGBA>(cloud, &index);
  if (pc->size() < 10) return {};
  pcl::SupervoxelClustering<pcl::PointXYZRGBA> super(static_cast<float>(o.voxel_resolution),
                                                     static_cast<float>(o.seed_resolution));
  // Camera-frame Kinect cloud: the single-camera transform compensates depth-dependent density.
  super.setUseSingleCameraTransform(true);
  super.setInputCloud(pc);
  super.setColorImportance(static_cast<float>(o.color_importance));
  super.setSpatialImportance(static_cast<float>(o.spatial_importance));
  super.setNormalImportance(static_cast<float>(o.normal_importance));
  std::map<uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> clusters;
  super.extract(clusters);
  std::multimap<uint32_t, uint32_t> adjacency;
  super.getSupervoxelAdjacency(adjacency);
  pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = super.getLabeledCloud();
  // CPC reports its cut levels through print_info and degenerate RANSAC samples of tiny segments
  // through print_error (the segment is then simply not cut); the core never prints (STYLE 10).
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::CPCSegmentation<pcl::PointXYZRGBA> cpc;
  cpc.setConcavityToleranceThreshold(static_cast<float>(o.concavity_tolerance_deg));
  cpc.setSanityCheck(false);
  cpc.setCutting(static_cast<uint32_t>(o.max_cuts), static_cast<uint32_t>(o.cutting_min_segments),
                 static_cast<float>(o.min_cut_score), o.locally_constrained, o.directed_cutting,
                 /*clean_cutting=*/false);
  cpc.setRANSACIterations(static_cast<uint32_t>(o.ransac_iterations));
  cpc.setSmoothnessCheck(true, static_cast<float>(o.voxel_resolution),
                         static_cast<float>(o.seed_resolution),
                         static_cast<float>(o.smoothness_threshold));
  cpc.setKFactor(0);
  cpc.setMinSegmentSize(static_cast<uint32_t>(o.min_segment_size));
  cpc.setInputSupervoxels(clusters, adjacency);
  cpc.segment();
  cpc.relabelCloud(*labelled);
  std::map<uint32_t, std::vector<int>> by_label;  // ordered: deterministic
  for (size_t k = 0; k < labelled->size(); ++k) {
    const uint32_t l = (*labelled)[k].label;
    if (l == 0) continue;  // unlabelled
    by_label[l].push_back(index[k]);
  }
  std::vector<std::vector<int>> out;
  for (auto& [l, v] : by_label) out.push_back(std::move(v));
  return out;
}

}  // namespace hribench::semantic
