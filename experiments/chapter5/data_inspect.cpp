// `hribench data inspect [DIR] [--config DATASET.yaml] [key=value ...]`: the data sanity check of
// Chapter 5 (issue 12) alone, on any benchmark dataset folder, in seconds: for every (scene, model
// instance) the median scene-to-model distance after the ground truth (mr), the overlap, and the
// agreement of scene and model normals at ground-truth correspondences (eval/sanity.h), with the
// normals oriented as the experiment orients them. Prints one line per instance, a summary, and
// exits 1 when any instance is flagged (0 when all pass, 2 on bad input).
//   hribench data inspect data/tombari/random_views
//   hribench data inspect --config configs/datasets/stanford-dragon.yaml dataset.root=/data/scans
// DIR is dataset.root; --config is a dataset fragment with a `dataset:` section (the same keys as
// the chapter5 experiment: root, noise_mr, max_scenes, layout.*) plus normals.radius_mr.
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "core/eval/sanity.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/timer.h"
#include "experiments/harness/config.h"
#include "experiments/chapter5/dataset_layout.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

std::vector<ParamSpec> InspectSpecs() {
  std::vector<ParamSpec> s;
  auto add = [&](const char* key, ParamType t, Value def, std::optional<double> lo,
                 std::optional<double> hi, const char* doc) {
    ParamSpec p;
    p.key = key;
    p.type = t;
    p.default_value = std::move(def);
    p.min = lo;
    p.max = hi;
    p.doc = doc;
    s.push_back(std::move(p));
  };
  add("dataset.root", ParamType::kString, Value(), {}, {}, "dataset folder (or give it as DIR)");
  add("dataset.name", ParamType::kString, Value(""), {}, {}, "label (unused here)");
  add("dataset.noise_mr", ParamType::kReal, Value(-1.0), -1.0, 100.0,
      "only scenes of this noise level (mr); -1: all");
  add("dataset.max_scenes", ParamType::kInt, Value(0), 0, 1e9, "0: all scenes, else the first N");
  add("normals.radius_mr", ParamType::kReal, Value(5.0), 0.5, 100.0,
      "PCA normal radius (mr), as params.normals.radius_mr of chapter5");
  for (ParamSpec& p : BenchmarkLayoutParams()) s.push_back(std::move(p));
  return s;
}

int RunInspect(const DataCommandArgs& args) {
  std::vector<std::string> overrides;
  for (const std::string& o : args.overrides) {
    // A bare argument is the dataset folder.
    overrides.push_back(o.find('=') == std::string::npos ? "dataset.root=" + o : o);
  }
  const ConfigNode node = args.config_path.empty() ? ParseConfigString("{}", "<no config>")
                                                   : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, InspectSpecs(), overrides);
  cloud::BenchmarkLayout layout;
  layout.root = p.at("dataset.root").as_string();
  layout.name = layout.root;
  ApplyBenchmarkLayoutParams(p, &layout);
  const double noise = p.at("dataset.noise_mr").as_real();
  if (noise >= 0) layout.noise_levels_mr = {noise};
  layout.max_scenes = static_cast<size_t>(p.at("dataset.max_scenes").as_int());
  layout.threads = args.threads;
  const std::string err = layout.Check();
  if (!err.empty()) throw ConfigError("dataset: " + err);

  Timer t;
  const cloud::BenchmarkDataset ds = cloud::LoadBenchmark(layout);
  std::printf("%s (loaded in %.1f s)\n", ds.Summary().c_str(), t.Seconds());
  if (ds.scenes.empty()) throw Error(StrCat(layout.root, ": no scenes"));
  const double radius = p.at("normals.radius_mr").as_real() * ds.mesh_resolution;
  eval::InstanceSanityOptions o;
  o.mesh_resolution = ds.mesh_resolution;

  auto normals = [&](const std::vector<Eigen::Vector3f>& pts,
                     const std::vector<Eigen::Vector3i>& faces, const Eigen::Vector3f& vp,
                     const std::vector<Eigen::Vector3f>& file_normals) {
    return features3d::ComputeOrientedNormals(pts, faces, {radius, vp}, file_normals);
  };
  std::vector<std::vector<Eigen::Vector3f>> model_normals(ds.models.size());
  ParallelFor(ds.models.size(), args.threads, [&](size_t m) {
    model_normals[m] = normals(ds.models[m].mesh.vertices, ds.models[m].mesh.faces,
                               ds.models[m].viewpoint, ds.models[m].normals);
  });
  struct Row {
    std::string scene, model, normals;
    eval::InstanceSanity r;
  };
  std::vector<std::vector<Row>> rows(ds.scenes.size());
  ParallelFor(ds.scenes.size(), args.threads, [&](size_t si) {
    const auto& sc = ds.scenes[si];
    const auto sn = normals(sc.cloud.points, sc.faces, sc.viewpoint, sc.cloud.normals);
    for (const auto& inst : sc.instances) {
      const auto& m = ds.models[inst.model_index];
      rows[si].push_back(
          {sc.name, inst.model,
           StrCat(cloud::NormalOrientationName(sc.normal_orientation), "/",
                  cloud::NormalOrientationName(m.normal_orientation)),
           eval::MeasureInstanceSanity(sc.cloud.points, sn, m.mesh.vertices,
                                       model_normals[inst.model_index], inst.T_scene_model, o)});
    }
  });
  std::printf("%-32s %-24s %9s %8s %9s  %-28s %s\n", "scene", "model", "median_mr", "overlap",
              "normals_ok", "normals (scene/model)", "flag");
  size_t n = 0, flagged = 0;
  for (const auto& rs : rows)
    for (const Row& r : rs) {
      ++n;
      flagged += r.r.flagged ? 1 : 0;
      std::printf("%-32s %-24s %9.3f %8.3f %9.1f%%  %-28s %s\n", r.scene.c_str(), r.model.c_str(),
                  r.r.median_distance_mr, r.r.overlap, 100.0 * r.r.normal_agreement,
                  r.normals.c_str(), r.r.flagged ? ("FLAGGED: " + r.r.reason).c_str() : "ok");
    }
  std::printf(
      "data sanity: %zu instances, %zu flagged (median distance > %.3g mr or normal "
      "agreement < %.0f%%); mr %.6g (%s); %.1f s\n",
      n, flagged, o.max_median_mr, 100.0 * o.min_normal_agreement, ds.mesh_resolution,
      ds.ResolutionUsed().c_str(), t.Seconds());
  if (flagged) {
    std::fprintf(stderr,
                 "WARNING: %zu of %zu instances failed the data sanity check: SHOT, FPFH and Spin "
                 "Images results on this dataset would not be meaningful. Check the viewpoint "
                 "(dataset.layout.viewpoint), the pose convention and the ground truth.\n",
                 flagged, n);
    return 1;
  }
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"inspect",
     "data sanity of a benchmark dataset folder (DIR or --config): scene-to-model distance, "
     "overlap and normal agreement per instance; exit 1 if any is flagged",
     RunInspect}));

}  // namespace
}  // namespace hribench::exp
