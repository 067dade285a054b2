#include "experiments/chapter5/describe.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/kdtree.h"
#include "core/eval/matching.h"
#include "core/eval/repeatability.h"
#include "core/features3d/sbp.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter5/stages.h"

namespace hribench::exp::ch5 {

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
using json = nlohmann::json;
using Eigen::Vector3f;

// Pass 1 of a descriptor job: per scene, params.desc.points random scene points with a
// ground-truth model point within eps (nearest model vertex over the instances, after
// T_scene_model^-1), seeded by scene name and noise so the sample is method-independent; per model,
// the union of the vertices any scene needs. Builds the models' k-d trees and content hashes.
struct Sample {
  std::vector<int> scene_idx;           // sampled scene points, sorted
  std::vector<std::pair<int, int>> gt;  // their (instance, model vertex)
};
std::vector<Sample> SampleScenePoints(const cloud::BenchmarkDataset& ds, double eps,
                                      size_t n_points, uint64_t seed,
                                      std::vector<std::unique_ptr<cloud::KdTree>>* trees,
                                      std::vector<std::string>* hashes,
                                      std::vector<std::vector<int>>* needs) {
  auto& model_tree = *trees;
  auto& model_hash = *hashes;
  auto& model_need = *needs;
  std::vector<Sample> samples(ds.scenes.size());
  for (size_t si = 0; si < ds.scenes.size(); ++si) {
    const auto& scene = ds.scenes[si];
    const auto& sp = scene.cloud.points;
    // Ground-truth model point of a scene point: nearest model vertex over the instances, within
    // eps after T_scene_model^-1. The sample is method-independent (seeded by scene name).
    std::vector<Eigen::Isometry3f> T_model_scene;
    for (const auto& inst : scene.instances) {
      T_model_scene.push_back(inst.T_scene_model.inverse().cast<float>());
      const int m = inst.model_index;
      if (!model_tree[m]) {
        model_tree[m] = std::make_unique<cloud::KdTree>(ds.models[m].mesh.vertices);
        model_hash[m] = CloudHash(ds.models[m].mesh.vertices);
      }
    }
    std::vector<int> order(sp.size());
    for (size_t i = 0; i < sp.size(); ++i) order[i] = static_cast<int>(i);
    Rng rng(DeriveSeed(seed, StrCat(scene.name, "@", scene.noise_mr)));
    rng.Shuffle(order);
    std::vector<std::pair<int, std::pair<int, int>>> sample;  // (scene point, (instance, vertex))
    for (int i : order) {
      if (sample.size() >= n_points) break;
      int best_inst = -1, best_v = -1;
      float best_d = static_cast<float>(eps * eps);
      for (size_t k = 0; k < scene.instances.size(); ++k) {
        float d2 = 0;
        const int v =
            model_tree[scene.instances[k].model_index]->Nearest(T_model_scene[k] * sp[i], &d2);
        if (v >= 0 && d2 <= best_d) {
          best_d = d2;
          best_inst = static_cast<int>(k);
          best_v = v;
        }
      }
      if (best_inst >= 0) sample.push_back({i, {best_inst, best_v}});
    }
    std::sort(sample.begin(), sample.end());  // canonical order for the stage key
    for (const auto& [i, g] : sample) {
      samples[si].scene_idx.push_back(i);
      samples[si].gt.push_back(g);
      model_need[scene.instances[g.first].model_index].push_back(g.second);
    }
  }
  return samples;
}

json RunDescriptor(JobContext& ctx, const Chapter5Options& o, const cloud::BenchmarkDataset& ds) {
  const std::string& method = o.method;
  const double mr = ds.mesh_resolution;
  const double R = o.scale * mr;
  const double eps = o.eps_mr * mr;
  const double normal_radius = o.normals_radius_mr * mr;
  const int min_nb = o.sbp_min_neighbours;
  const size_t n_points = static_cast<size_t>(o.desc_points);
  const uint64_t seed = static_cast<uint64_t>(o.desc_seed);

  std::vector<std::unique_ptr<cloud::KdTree>> model_tree(ds.models.size());
  std::vector<std::string> model_hash(ds.models.size());
  std::vector<eval::MatchRecord> records;
  size_t correspondences = 0, invalid = 0;
  // Separation diagnostic: a query's descriptor distance to its ground-truth model point's
  // descriptor versus to another (seeded random) reference of the same instance. A ratio near 1
  // means the ground truth is hardly closer than any other model point, which bounds what any
  // matching can achieve (partial views: the model's descriptor sees surface the view does not).
  double sum_d_gt = 0, sum_d_other = 0;
  size_t n_sep = 0;
  Rng sep_rng(DeriveSeed(seed, "separation"));
  double seconds = 0;
  int length = method == "desc_sbp"
                   ? 64
                   : f3::PclDescriptorLength(f3::ParsePclDescriptorType(method.substr(5)));

  // Pass 1: the sampled scene points and their ground truth; the model vertices needed.
  std::vector<std::vector<int>> model_need(ds.models.size());
  const std::vector<Sample> samples =
      SampleScenePoints(ds, eps, n_points, seed, &model_tree, &model_hash, &model_need);
  // Model descriptors: one computation per model over the union of needed vertices (a point's
  // descriptor depends only on the surface, so this equals per-scene computation, but PCL's FPFH
  // computes its SPFH union once instead of once per scene).
  std::vector<Descriptors> model_desc(ds.models.size());
  std::vector<std::vector<int>> model_row(ds.models.size());  // vertex -> row, -1 if not needed
  for (size_t m = 0; m < ds.models.size(); ++m) {
    auto& need = model_need[m];
    if (need.empty()) continue;
    std::sort(need.begin(), need.end());
    need.erase(std::unique(need.begin(), need.end()), need.end());
    const auto& mverts = ds.models[m].mesh.vertices;
    const Cloud mc = ModelCloud(ds.models[m], model_hash[m]);
    model_desc[m] = StageDescriptors(ctx, mc, need, method, R, normal_radius, min_nb);
    seconds += model_desc[m].seconds;
    model_row[m].assign(mverts.size(), -1);
    for (size_t r = 0; r < need.size(); ++r) model_row[m][need[r]] = static_cast<int>(r);
  }

  // Pass 2: scene descriptors and matching per (scene, instance).
  for (size_t si = 0; si < ds.scenes.size(); ++si) {
    const auto& scene = ds.scenes[si];
    const auto& sp = scene.cloud.points;
    const auto& scene_idx = samples[si].scene_idx;
    const auto& gt = samples[si].gt;
    if (scene_idx.empty()) continue;
    const Cloud sc = SceneCloud(scene, CloudHash(sp));
    const Descriptors sd = StageDescriptors(ctx, sc, scene_idx, method, R, normal_radius, min_nb);
    seconds += sd.seconds;
    for (size_t k = 0; k < scene.instances.size(); ++k) {
      const int m = scene.instances[k].model_index;
      std::vector<int> rows, mv;  // scene rows of this instance; their model vertices
      for (size_t j = 0; j < scene_idx.size(); ++j)
        if (gt[j].first == static_cast<int>(k)) {
          rows.push_back(static_cast<int>(j));
          mv.push_back(gt[j].second);
        }
      if (rows.empty()) continue;
      correspondences += rows.size();
      std::sort(mv.begin(), mv.end());
      mv.erase(std::unique(mv.begin(), mv.end()), mv.end());
      const auto& mverts = ds.models[m].mesh.vertices;
      const Descriptors& md = model_desc[m];
      // Valid model descriptors of this scene's ground-truth vertices are the references.
      std::vector<int> ref_vertex;
      std::vector<uint64_t> ref_codes, q_codes;
      std::vector<float> ref_real, q_real;
      std::vector<int> q_rows;
      for (int v : mv) {
        const int r = model_row[m][v];
        HRIBENCH_CHECK(r >= 0);
        if (!md.valid[r]) continue;
        ref_vertex.push_back(v);
        if (method == "desc_sbp")
          ref_codes.push_back(md.codes[r]);
        else
          ref_real.insert(ref_real.end(), md.real.row(r), md.real.row(r) + md.real.length);
      }
      for (int j : rows) {
        if (!sd.valid[j]) {
          ++invalid;
          continue;
        }
        q_rows.push_back(j);
        if (method == "desc_sbp")
          q_codes.push_back(sd.codes[j]);
        else
          q_real.insert(q_real.end(), sd.real.row(j), sd.real.row(j) + sd.real.length);
      }
      if (ref_vertex.empty() || q_rows.empty()) continue;
      Timer t;
      const auto nn = method == "desc_sbp" ? eval::MatchHamming(q_codes, ref_codes, 1)
                                           : eval::MatchL2(q_real, ref_real, length, 1);
      seconds += t.Seconds();
      const auto distance = [&](size_t q, size_t r) {
        if (method == "desc_sbp") return static_cast<double>(f3::Hamming(q_codes[q], ref_codes[r]));
        double d2 = 0;
        for (int c = 0; c < length; ++c) {
          const double x = q_real[q * length + c] - ref_real[r * length + c];
          d2 += x * x;
        }
        return std::sqrt(d2);
      };
      for (size_t q = 0; q < q_rows.size() && ref_vertex.size() > 1; ++q) {
        const int v = gt[q_rows[q]].second;
        const auto it = std::lower_bound(ref_vertex.begin(), ref_vertex.end(), v);
        if (it == ref_vertex.end() || *it != v) continue;  // its model descriptor is invalid
        const size_t r_gt = static_cast<size_t>(it - ref_vertex.begin());
        size_t r_other = static_cast<size_t>(sep_rng.UniformInt(ref_vertex.size() - 1));
        if (r_other >= r_gt) ++r_other;
        sum_d_gt += distance(q, r_gt);
        sum_d_other += distance(q, r_other);
        ++n_sep;
      }
      const Eigen::Isometry3f T = scene.instances[k].T_scene_model.cast<float>();
      for (size_t q = 0; q < q_rows.size(); ++q) {
        eval::MatchRecord rec;
        rec.ratio = nn[q].ratio();
        const Vector3f p = T * mverts[ref_vertex[nn[q].best]];
        rec.correct = (p - sp[scene_idx[q_rows[q]]]).norm() <= eps;
        records.push_back(rec);
      }
    }
  }
  const eval::PrCurve curve =
      eval::PrecisionRecall(records, correspondences, eval::DefaultTaus(50));
  json out;
  out["kind"] = "descriptor";
  out["correspondences"] = correspondences;
  out["invalid"] = invalid;
  out["auc"] = curve.auc;
  out["length"] = length;
  out["type"] = method == "desc_sbp" ? "binary" : "real";
  out["bytes"] =
      method == "desc_sbp" ? sizeof(uint64_t) : static_cast<size_t>(length) * sizeof(float);
  out["tau"] = curve.tau;
  json prec = json::array();
  for (double p : curve.precision) prec.push_back(std::isfinite(p) ? json(p) : json(nullptr));
  out["precision"] = prec;
  out["recall"] = curve.recall;
  out["time_per_correspondence_ms"] =
      correspondences ? seconds / static_cast<double>(correspondences) * 1e3 : 0.0;
  out["separation_queries"] = n_sep;
  out["distance_to_gt"] = n_sep ? sum_d_gt / static_cast<double>(n_sep) : 0.0;
  out["distance_to_other"] = n_sep ? sum_d_other / static_cast<double>(n_sep) : 0.0;
  ctx.Log(StrCat(method, ": ", curve.Summary(), ", ", invalid, " invalid"));
  return out;
}

}  // namespace hribench::exp::ch5
