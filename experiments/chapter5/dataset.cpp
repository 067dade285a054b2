#include "experiments/chapter5/dataset.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/cloud/io.h"
#include "core/eval/sanity.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/chapter5/stages.h"

namespace hribench::exp::ch5 {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kDataSanityStage{"data_sanity", "1"};
}  // namespace
namespace {

using json = nlohmann::json;
using Eigen::Vector3f;

// Data sanity (issue 12) of every instance of a scene: median scene-to-model distance, overlap and
// normal agreement at ground-truth correspondences (eval::MeasureInstanceSanity), with the normals
// the descriptors use. One stage per scene, keyed by the clouds' content, viewpoints and poses; the
// normals stages it needs run inside it (only when it is computed). JSON rows, one per instance.
json StageSanity(JobContext& ctx, const cloud::BenchmarkDataset& ds, size_t si,
                 const std::string& scene_hash, std::vector<std::string>* model_hash,
                 double normal_radius) {
  const cloud::BenchmarkScene& scene = ds.scenes[si];
  eval::InstanceSanityOptions o;
  o.mesh_resolution = ds.mesh_resolution;
  StageSpec spec{kDataSanityStage.name,
                 {{"normal_radius", Value(normal_radius)},
                  {"box_margin_mr", Value(o.box_margin_mr)},
                  {"overlap_mr", Value(o.overlap_mr)},
                  {"correspondence_mr", Value(o.correspondence_mr)},
                  {"max_samples", Value(static_cast<int64_t>(o.max_samples))},
                  {"max_median_mr", Value(o.max_median_mr)},
                  {"min_normal_agreement", Value(o.min_normal_agreement)},
                  {"mr", Value(o.mesh_resolution)}},
                 {scene_hash, StrCat(scene.faces.size(), " ", scene.cloud.normals.size(), " ",
                                     scene.viewpoint.transpose())},
                 kDataSanityStage.version};
  for (const auto& inst : scene.instances) {
    const int m = inst.model_index;
    if ((*model_hash)[m].empty()) (*model_hash)[m] = CloudHash(ds.models[m].mesh.vertices);
    spec.input_hashes.push_back((*model_hash)[m]);
    spec.input_hashes.push_back(
        StrCat(ds.models[m].mesh.faces.size(), " ", ds.models[m].normals.size(), " ",
               ds.models[m].viewpoint.transpose(), " ", cloud::FormatXf(inst.T_scene_model)));
  }
  const Artifact a = ctx.Stage(spec, [&] {
    const std::vector<Vector3f> sn =
        StageNormals(ctx, SceneCloud(scene, scene_hash), normal_radius);
    json rows = json::array();
    for (const auto& inst : scene.instances) {
      const auto& model = ds.models[inst.model_index];
      const std::vector<Vector3f> mn =
          StageNormals(ctx, ModelCloud(model, (*model_hash)[inst.model_index]), normal_radius);
      const eval::InstanceSanity r = eval::MeasureInstanceSanity(
          scene.cloud.points, sn, model.mesh.vertices, mn, inst.T_scene_model, o);
      rows.push_back({{"scene", scene.name},
                      {"model", inst.model},
                      {"points_in_box", r.scene_points_in_box},
                      {"median_distance_mr", r.median_distance_mr},
                      {"overlap", r.overlap},
                      {"correspondences", r.correspondences},
                      {"normal_agreement", r.normal_agreement},
                      {"flagged", r.flagged},
                      {"reason", r.reason}});
    }
    return rows.dump();
  });
  return json::parse(a.data);
}

}  // namespace

cloud::BenchmarkDataset LoadDataset(const Chapter5Options& o, double* actual_noise) {
  cloud::BenchmarkLayout layout = o.Layout();
  const double noise = o.noise_mr;
  bool by_level = true;
  const std::string index_path = layout.root + "/" + layout.index_file;
  if (noise >= 0 && !layout.use_patterns && std::filesystem::exists(index_path)) {
    try {
      const json index = json::parse(ReadFile(index_path));
      by_level = index.contains("noise_levels_mr") && index["noise_levels_mr"].is_array() &&
                 !index["noise_levels_mr"].empty();
    } catch (const json::exception& e) {
      throw Error(StrCat(index_path, ": invalid JSON: ", e.what()));
    }
  }
  if (noise >= 0 && by_level) layout.noise_levels_mr = {noise};
  layout.max_scenes = static_cast<size_t>(o.max_scenes);
  const std::string err = layout.Check();
  if (!err.empty()) throw Error("dataset: " + err);
  cloud::BenchmarkDataset ds = cloud::LoadBenchmark(layout);
  *actual_noise = noise;
  if (ds.scenes.empty() && noise >= 0 && by_level) {
    layout.noise_levels_mr.clear();
    ds = cloud::LoadBenchmark(layout);
    std::set<double> levels;
    for (const auto& sc : ds.scenes) levels.insert(sc.noise_mr);
    if (levels.size() != 1)
      throw Error(StrCat("dataset.root ", layout.root, ": no scenes with noise_mr ", noise,
                         " (dataset.noise_mr)"));
  }
  if (ds.scenes.empty()) throw Error(StrCat("dataset.root ", layout.root, ": no scenes"));
  std::set<double> found;
  for (const auto& sc : ds.scenes) found.insert(sc.noise_mr);
  if (noise < 0 && found.size() == 1) *actual_noise = *found.begin();  // e.g. real scans: 0
  if (noise >= 0 && (!by_level || layout.noise_levels_mr.empty())) {
    double sum = 0;
    for (const auto& sc : ds.scenes) sum += sc.noise_mr;
    *actual_noise = std::round(sum / static_cast<double>(ds.scenes.size()) * 100.0) / 100.0;
  }
  if (!(ds.mesh_resolution > 0))
    throw Error(StrCat("dataset.root ", layout.root, ": mesh resolution is not positive"));
  return ds;
}

// Which rule oriented the normals of a dataset's scenes and models, e.g. "scenes: faces; models:
// faces" (cloud::NormalOrientation names).
std::string NormalRules(const cloud::BenchmarkDataset& ds) {
  std::set<std::string> sr, mr;
  for (const auto& s : ds.scenes) sr.insert(cloud::NormalOrientationName(s.normal_orientation));
  for (const auto& m : ds.models) mr.insert(cloud::NormalOrientationName(m.normal_orientation));
  auto join = [](const std::set<std::string>& v) {
    std::string o;
    for (const auto& x : v) o += (o.empty() ? "" : "+") + x;
    return o;
  };
  return StrCat("scenes: ", join(sr), "; models: ", join(mr));
}

json CheckDataSanity(JobContext& ctx, const Chapter5Options& o, const cloud::BenchmarkDataset& ds) {
  json sanity = json::array();
  const double normal_radius = o.normals_radius_mr * ds.mesh_resolution;
  std::vector<std::string> model_hash(ds.models.size());
  size_t flagged = 0;
  for (size_t si = 0; si < ds.scenes.size(); ++si) {
    for (json& row : StageSanity(ctx, ds, si, CloudHash(ds.scenes[si].cloud.points), &model_hash,
                                 normal_radius)) {
      if (row["flagged"].get<bool>()) {
        ++flagged;
        ctx.Log(StrCat("WARNING data sanity: scene ", row["scene"].get<std::string>(), " model ",
                       row["model"].get<std::string>(), ": ", row["reason"].get<std::string>()));
      }
      sanity.push_back(std::move(row));
    }
  }
  ctx.Log(StrCat("data sanity: ", sanity.size(), " instances, ", flagged, " flagged; normals ",
                 NormalRules(ds), "; mr ", ds.ResolutionUsed()));
  return sanity;
}

DataOrigin DataOriginOf(const Chapter5Options& o) {
  using K = DataOrigin::Kind;
  const auto it = o.layout_params.find("dataset.layout.mode");
  const std::string mode =
      it != o.layout_params.end() && it->second.is_string() ? it->second.as_string() : "hribench";
  if (mode == "stanford") return {K::kReal, "Stanford range scans, dataset.layout.mode=stanford"};
  if (mode == "patterns")
    return {K::kReal, "a copy of the published benchmark, dataset.layout.mode=patterns"};
  // The generator writes index.json with its format name (core/synth/tombari.cpp).
  std::string index_file = "index.json";
  const auto ii = o.layout_params.find("dataset.layout.index_file");
  if (ii != o.layout_params.end() && ii->second.is_string()) index_file = ii->second.as_string();
  const std::string path = o.root + "/" + index_file;
  std::error_code ec;
  if (!index_file.empty() && std::filesystem::is_regular_file(path, ec)) {
    try {
      const json index = json::parse(ReadFile(path));
      const std::string format = index.value("format", "");
      if (format.rfind("hribench-tombari", 0) == 0)
        return {K::kSynthetic, "generated by hribench data tombari"};
    } catch (const std::exception&) {
      // unreadable index: origin unknown
    }
  }
  return {K::kUnknown, "origin unknown: no generator index in " + o.root};
}

std::string DataScope(const std::vector<std::pair<std::string, DataOrigin>>& datasets) {
  using K = DataOrigin::Kind;
  // kind -> how -> dataset labels, in first-seen order of the labels.
  std::map<K, std::map<std::string, std::vector<std::string>>> by;
  for (const auto& [label, origin] : datasets) {
    auto& v = by[origin.kind][origin.how];
    if (std::find(v.begin(), v.end(), label) == v.end()) v.push_back(label);
  }
  std::string out;
  for (const auto& [kind, hows] : by) {
    for (const auto& [how, labels] : hows) {
      std::string names;
      for (const auto& l : labels) names += (names.empty() ? "" : ", ") + l;
      std::string part;
      if (kind == K::kSynthetic)
        part = StrCat("on SYNTHETIC data (", how, ": ", names,
                      "; not the thesis's datasets of these names)");
      else if (kind == K::kReal)
        part = StrCat("on real scans (", how, ": ", names, ")");
      else
        part = StrCat("on data of unknown origin (", how, ": ", names, ")");
      out += (out.empty() ? "" : " and ") + part;
    }
  }
  return out;
}

}  // namespace hribench::exp::ch5
