#include "core/eval/sanity.h"

#include <algorithm>
#include <cmath>

#include "core/cloud/kdtree.h"
#include "core/util/error.h"

namespace hribench::eval {

std::string InstanceSanityOptions::Check() const {
  if (!(mesh_resolution > 0) || !std::isfinite(mesh_resolution))
    return StrCat("mesh_resolution: expected > 0, got ", mesh_resolution);
  if (!(box_margin_mr >= 0)) return StrCat("box_margin_mr: expected >= 0, got ", box_margin_mr);
  if (!(overlap_mr > 0)) return StrCat("overlap_mr: expected > 0, got ", overlap_mr);
  if (!(correspondence_mr > 0))
    return StrCat("correspondence_mr: expected > 0, got ", correspondence_mr);
  if (max_samples == 0) return "max_samples: expected > 0";
  return "";
}

InstanceSanity MeasureInstanceSanity(const std::vector<Eigen::Vector3f>& scene_points,
                                     const std::vector<Eigen::Vector3f>& scene_normals,
                                     const std::vector<Eigen::Vector3f>& model_points,
                                     const std::vector<Eigen::Vector3f>& model_normals,
                                     const Rigid3d& T_scene_model, const InstanceSanityOptions& o) {
  const std::string err = o.Check();
  if (!err.empty()) throw Error("instance sanity: " + err);
  HRIBENCH_CHECK(scene_normals.empty() || scene_normals.size() == scene_points.size());
  HRIBENCH_CHECK(model_normals.empty() || model_normals.size() == model_points.size());
  InstanceSanity out;
  if (scene_points.empty() || model_points.empty()) {
    out.flagged = true;
    out.reason = "empty scene or model";
    return out;
  }
  const double mr = o.mesh_resolution;
  // The placed model, its box and tree.
  std::vector<Eigen::Vector3f> placed(model_points.size());
  Eigen::AlignedBox3f box;
  for (size_t i = 0; i < model_points.size(); ++i) {
    placed[i] = (T_scene_model * model_points[i].cast<double>()).cast<float>();
    box.extend(placed[i]);
  }
  const float margin = static_cast<float>(o.box_margin_mr * mr);
  box.min().array() -= margin;
  box.max().array() += margin;
  const cloud::KdTree model_tree(placed);
  const cloud::KdTree scene_tree(scene_points);
  const Eigen::Matrix3f R = T_scene_model.linear().cast<float>();

  // Scene side: distances and normal agreement, over an even stride of the scene points in box.
  std::vector<int> in_box;
  for (size_t i = 0; i < scene_points.size(); ++i)
    if (box.contains(scene_points[i])) in_box.push_back(static_cast<int>(i));
  std::vector<double> dist;
  const size_t n = std::min(o.max_samples, in_box.size());
  const float corr2 = static_cast<float>(o.correspondence_mr * mr * o.correspondence_mr * mr);
  const float near2 = static_cast<float>(o.overlap_mr * mr * o.overlap_mr * mr);
  size_t agree = 0;
  for (size_t k = 0; k < n; ++k) {
    const int i = in_box[k * in_box.size() / n];
    float d2 = 0;
    const int m = model_tree.Nearest(scene_points[i], &d2);
    if (m < 0) continue;
    if (d2 > near2) continue;  // not on the overlapping part (self-occlusion, clutter)
    dist.push_back(std::sqrt(static_cast<double>(d2)) / mr);
    if (d2 > corr2 || scene_normals.empty() || model_normals.empty()) continue;
    const Eigen::Vector3f& ns = scene_normals[i];
    const Eigen::Vector3f nm = R * model_normals[m];
    if (!ns.allFinite() || !nm.allFinite() || ns.squaredNorm() == 0 || nm.squaredNorm() == 0)
      continue;
    ++out.correspondences;
    if (ns.dot(nm) > 0) ++agree;
  }
  out.scene_points_in_box = dist.size();
  if (!dist.empty()) {
    const size_t mid = dist.size() / 2;
    std::nth_element(dist.begin(), dist.begin() + mid, dist.end());
    out.median_distance_mr = dist[mid];
  }
  if (out.correspondences > 0)
    out.normal_agreement = static_cast<double>(agree) / static_cast<double>(out.correspondences);

  // Model side: overlap.
  const size_t nm = std::min(o.max_samples, placed.size());
  size_t hit = 0;
  const float r = static_cast<float>(o.overlap_mr * mr);
  for (size_t k = 0; k < nm; ++k)
    if (scene_tree.AnyWithin(placed[k * placed.size() / nm], r)) ++hit;
  out.overlap = static_cast<double>(hit) / static_cast<double>(nm);

  std::string why;
  if (dist.empty()) {
    why = "no scene point near the placed model";
  } else if (out.median_distance_mr > o.max_median_mr) {
    why = StrCat("median scene-to-model distance ", out.median_distance_mr, " mr > ",
                 o.max_median_mr, " mr");
  }
  if (out.correspondences > 0 && out.normal_agreement < o.min_normal_agreement) {
    if (!why.empty()) why += "; ";
    why += StrCat("normals agree at ", out.normal_agreement * 100.0, "% of correspondences < ",
                  o.min_normal_agreement * 100.0, "%");
  }
  out.flagged = !why.empty();
  out.reason = why;
  return out;
}

}  // namespace hribench::eval
