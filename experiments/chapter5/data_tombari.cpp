// `hribench data tombari --config configs/datasets/tombari.yaml [--out DIR] [key=value ...]`:
// the Tombari-style benchmark generator (core/synth/tombari.h, issue 3), and
// `hribench bench render`: a 640x480 Embree view of a 6-model scene (target < 100 ms).
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/cloud/io.h"
#include "core/synth/raycaster.h"
#include "core/synth/tombari.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using synth::TombariOptions;

// GCC 12 reports a false -Wmaybe-uninitialized inside std::variant's copy when Values are built
// from temporaries here (a known libstdc++/GCC 12 issue); the code is plain value construction.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::vector<ParamSpec> TombariSpecs() {
  const TombariOptions d;
  Value::List models, datasets, noise;
  for (const char* m : {"bunny00", "armadillo", "ChineseDragon-10kv", "man", "lion", "camel"})
    models.push_back(m);
  for (const auto& n : synth::TombariDatasetNames()) datasets.push_back(n);
  for (double n : d.noise_levels_mr) noise.push_back(n);
  std::vector<std::string> res_names = cloud::MeshResolutionMethodNames();
  const auto R = [](const char* key, double def, std::optional<double> lo, std::optional<double> hi,
                    const char* doc) {
    ParamSpec s;
    s.key = key;
    s.type = ParamType::kReal;
    s.default_value = def;
    s.min = lo;
    s.max = hi;
    s.doc = doc;
    return s;
  };
  const auto I = [](const char* key, int64_t def, std::optional<double> lo,
                    std::optional<double> hi, const char* doc) {
    ParamSpec s;
    s.key = key;
    s.type = ParamType::kInt;
    s.default_value = def;
    s.min = lo;
    s.max = hi;
    s.doc = doc;
    return s;
  };
  std::vector<ParamSpec> s;
  s.push_back({"meshes_dir",
               ParamType::kString,
               "data/meshes",
               {},
               {},
               {},
               "folder of the model meshes (scripts/fetch-meshes.sh fills data/meshes)"});
  s.push_back({"models",
               ParamType::kStringList,
               models,
               {},
               {},
               {},
               "model file stems in meshes_dir (.off or .ply); six like the real benchmark"});
  s.push_back(
      {"out", ParamType::kString, "data/tombari", {}, {}, {}, "output folder (--out overrides)"});
  s.push_back({"datasets",
               ParamType::kStringList,
               datasets,
               {},
               {},
               synth::TombariDatasetNames(),
               "which datasets to write"});
  s.push_back(R("model_diagonal", d.model_diagonal, 1e-4, {},
                "m, model bounding-box diagonal after normalisation"));
  s.push_back(I("max_model_vertices", 0, 0, {},
                "decimate models to at most this many vertices (0 = keep)"));
  s.push_back({"repair_models",
               ParamType::kBool,
               Value(d.repair_models),
               {},
               {},
               {},
               "before decimation: wind faces consistently, cap holes, closed parts outward "
               "(open scans such as the lion show the inside of their walls; issue 12)"});
  s.push_back(R("model_sample_spacing_mr", d.model_sample_spacing_mr, 0.0, 10.0,
                "Random Views / Kinect model files: 0 = the mesh; > 0 = an even surface sample "
                "(Poisson disk, this minimum distance in the mesh's mr) with face normals, like a "
                "model merged from scans (issue 12)"));
  s.push_back({"resolution_method",
               ParamType::kEnum,
               "mean_edge_length",
               {},
               {},
               res_names,
               "mesh resolution convention (thesis 5.1.4: mean edge length)"});
  s.push_back({"noise_levels_mr",
               ParamType::kRealList,
               noise,
               0.0,
               10.0,
               {},
               "Gaussian noise sigma in mesh resolutions (Tombari et al.: 0.1 0.3 0.5)"});
  s.push_back(I("retrieval.scenes_per_model", d.retrieval_scenes_per_model, 1, 1000,
                "Retrieval scenes per model"));
  s.push_back(I("random_views.scenes", d.random_views_scenes, 1, 10000, "Random Views placements"));
  s.push_back(
      I("random_views.views_per_scene", d.views_per_scene, 1, 100, "viewpoints per placement"));
  s.push_back(I("random_views.min_models", d.min_models_per_scene, 1, 100,
                "models per placement, lower bound"));
  s.push_back(I("random_views.max_models", d.max_models_per_scene, 1, 100,
                "models per placement, upper bound"));
  s.push_back(
      R("random_views.placement_gap", d.placement_gap, 0.0, {}, "m, gap between bounding spheres"));
  s.push_back(R("random_views.view_distance_min", d.view_distance_min, 0.01, {},
                "m, camera to placement centre"));
  s.push_back(R("random_views.view_distance_max", d.view_distance_max, 0.01, {}, "m"));
  s.push_back(I("random_views.supersample", d.random_views_supersample, 1, 8,
                "render Random Views at this many times the camera's width and height (same "
                "field of view); Kinect keeps the camera's resolution (issue 12)"));
  s.push_back(R("random_views.triangulation_max_edge", d.triangulation_max_edge, 1.0, {},
                "2.5D mesh edges longer than this many pixel footprints are cut"));
  s.push_back(I("random_views.min_visible_pixels", d.min_visible_pixels, 1, {},
                "instances seen on fewer pixels are not listed"));
  s.push_back(R("random_views.min_listed_overlap", d.min_listed_overlap, 0.0, 1.0,
                "instances overlapping their points less than this fraction are not listed"));
  s.push_back(I("camera.width", d.camera.width, 8, 8192, "px"));
  s.push_back(I("camera.height", d.camera.height, 8, 8192, "px"));
  s.push_back(R("camera.fx", d.camera.fx, 1.0, {}, "px"));
  s.push_back(R("camera.fy", d.camera.fy, 1.0, {}, "px"));
  s.push_back(R("camera.cx", d.camera.cx, 0.0, {}, "px"));
  s.push_back(R("camera.cy", d.camera.cy, 0.0, {}, "px"));
  s.push_back(R("kinect.sigma_coeff", d.kinect.sigma_coeff, 0.0, {},
                "1/m: sigma_z = coeff * z^2 (Khoshelham 2012)"));
  s.push_back(R("kinect.baseline", d.kinect.baseline, 1e-3, {}, "m"));
  s.push_back(
      R("kinect.disparity_step", d.kinect.disparity_step, 0.0, {}, "px (0 = no quantisation)"));
  s.push_back(R("kinect.max_incidence_deg", d.kinect.max_incidence_deg, 1.0, 90.0,
                "deg, no return beyond"));
  s.push_back(R("kinect.min_range", d.kinect.min_range, 0.0, {}, "m"));
  s.push_back(R("kinect.max_range", d.kinect.max_range, 0.0, {}, "m"));
  s.push_back(R("kinect.dropout", d.kinect.dropout, 0.0, 0.99, "probability of a missing return"));
  s.push_back({"scene_format",
               ParamType::kEnum,
               "binary_little_endian",
               {},
               {},
               {"ascii", "binary_little_endian", "binary_big_endian"},
               "PLY encoding of models and scenes"});
  s.push_back(I("previews", d.previews, 0, 1000, "depth-coloured PNGs per view dataset"));
  s.push_back(I("seed", 1, 0, {}, "generator seed (same seed -> byte-identical files)"));
  return s;
}
#pragma GCC diagnostic pop

std::string FindModel(const std::string& dir, const std::string& stem) {
  for (const char* ext : {".off", ".ply"}) {
    const std::string p = (fs::path(dir) / (stem + ext)).string();
    if (FileExists(p)) return p;
  }
  throw Error(StrCat("models: no ", stem, ".off or ", stem, ".ply in '", dir,
                     "' (run scripts/fetch-meshes.sh, or set meshes_dir)"));
}

int RunTombari(const DataCommandArgs& args) {
  const ConfigNode node =
      args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, TombariSpecs(), args.overrides);
  const auto real = [&](const char* k) { return p.at(k).as_real(); };
  const auto integer = [&](const char* k) { return static_cast<int>(p.at(k).as_int()); };
  TombariOptions o;
  const std::string mesh_dir = ResolveDataPath(p.at("meshes_dir").as_string());
  for (const auto& m : p.at("models").as_list())
    o.model_paths.push_back(FindModel(mesh_dir, m.as_string()));
  o.datasets.clear();
  for (const auto& d : p.at("datasets").as_list())
    o.datasets.push_back(synth::ParseTombariDataset(d.as_string()));
  o.model_diagonal = real("model_diagonal");
  o.max_model_vertices = static_cast<size_t>(p.at("max_model_vertices").as_int());
  o.repair_models = p.at("repair_models").as_bool();
  o.model_sample_spacing_mr = real("model_sample_spacing_mr");
  o.random_views_supersample = static_cast<int>(integer("random_views.supersample"));
  o.resolution_method = cloud::ParseMeshResolutionMethod(p.at("resolution_method").as_string());
  o.noise_levels_mr.clear();
  for (const auto& n : p.at("noise_levels_mr").as_list()) o.noise_levels_mr.push_back(n.as_real());
  o.retrieval_scenes_per_model = integer("retrieval.scenes_per_model");
  o.random_views_scenes = integer("random_views.scenes");
  o.views_per_scene = integer("random_views.views_per_scene");
  o.min_models_per_scene = integer("random_views.min_models");
  o.max_models_per_scene = integer("random_views.max_models");
  o.placement_gap = real("random_views.placement_gap");
  o.view_distance_min = real("random_views.view_distance_min");
  o.view_distance_max = real("random_views.view_distance_max");
  o.triangulation_max_edge = real("random_views.triangulation_max_edge");
  o.min_visible_pixels = integer("random_views.min_visible_pixels");
  o.min_listed_overlap = real("random_views.min_listed_overlap");
  o.camera.width = integer("camera.width");
  o.camera.height = integer("camera.height");
  o.camera.fx = real("camera.fx");
  o.camera.fy = real("camera.fy");
  o.camera.cx = real("camera.cx");
  o.camera.cy = real("camera.cy");
  o.kinect.sigma_coeff = real("kinect.sigma_coeff");
  o.kinect.baseline = real("kinect.baseline");
  o.kinect.disparity_step = real("kinect.disparity_step");
  o.kinect.max_incidence_deg = real("kinect.max_incidence_deg");
  o.kinect.min_range = real("kinect.min_range");
  o.kinect.max_range = real("kinect.max_range");
  o.kinect.dropout = real("kinect.dropout");
  o.scene_format = cloud::ParsePlyFormat(p.at("scene_format").as_string());
  o.previews = integer("previews");
  o.seed = static_cast<uint64_t>(p.at("seed").as_int());
  o.threads = args.threads;
  const std::string where = args.config_path.empty() ? "<defaults>" : args.config_path;
  const std::string err = o.Check();
  if (!err.empty()) throw ConfigError(StrCat(where, ": ", err));
  const std::string out = args.out_dir.empty() ? p.at("out").as_string() : args.out_dir;
  for (const auto& [k, v] : p) std::printf("%s=%s\n", k.c_str(), v.ToString().c_str());
  std::fflush(stdout);
  const synth::TombariSummary s = synth::GenerateTombari(o, out);
  // STYLE 5: the resolved config beside the data (no timings: the folder stays byte-identical).
  WriteFileAtomic((fs::path(out) / "resolved_config.txt").string(), CanonicalSerialise(p));
  std::printf("%s", s.ToString().c_str());
  std::printf("tombari: wrote %s\n", out.c_str());
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"tombari",
     "Tombari-style 3D keypoint benchmark (Retrieval, Random Views, Kinect) from data/meshes",
     RunTombari}));

// ------------------------------------------------------------------------------- bench render

// CPU time of the calling thread (ms): robust to other processes sharing the cores.
double ThreadCpuMs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

void RenderBench(BenchContext& ctx) {
  TombariOptions o;
  const std::string dir = ResolveDataPath("data/meshes");
  for (const char* m : {"bunny00", "armadillo", "ChineseDragon-10kv", "man", "lion", "camel"}) {
    o.model_paths.push_back(FindModel(dir, m));
  }
  Timer t;
  const std::vector<Mesh> models = synth::LoadTombariModels(o);
  ctx.Report("load_6_models", t.Millis(), "ms");
  Rng rng(7);
  const synth::Placement pl = synth::PlaceModels(models, 6, o.placement_gap, &rng);
  size_t tris = 0;
  t.Restart();
  synth::RayCaster rc;
  for (size_t i = 0; i < pl.models.size(); ++i) {
    Mesh m = models[pl.models[i]];
    for (auto& v : m.vertices) v = (pl.T_world_model[i] * v.cast<double>()).cast<float>();
    tris += m.faces.size();
    rc.AddMesh(m);
  }
  rc.Commit();
  ctx.Report("triangles", static_cast<double>(tris), "triangles");
  ctx.Report("bvh_build", t.Millis(), "ms");
  const double tan_half = std::min(o.camera.cx / o.camera.fx, o.camera.cy / o.camera.fy);
  const int reps = ctx.quick ? 5 : 30;
  for (int threads : {1, ctx.threads}) {
    std::vector<double> ms, cpu;
    size_t hits = 0;
    for (int r = 0; r < reps; ++r) {
      // Close enough that the models fill a good part of the frame (about a quarter of the rays
      // hit).
      const Rigid3d T = synth::RandomLookAt(pl.centre, 0.6 * pl.radius / tan_half, &rng);
      t.Restart();
      const double c0 = ThreadCpuMs();
      const synth::ViewBuffers vb = rc.Render(o.camera, T, threads);
      cpu.push_back(ThreadCpuMs() - c0);
      ms.push_back(t.Millis());
      for (int g : vb.geom_id) hits += g >= 0;
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu.begin(), cpu.end());
    ctx.Report(StrCat("render_640x480_median_", threads, "t"), ms[ms.size() / 2], "ms");
    if (threads == 1) ctx.Report("render_640x480_median_cpu_1t", cpu[cpu.size() / 2], "ms");
    ctx.Report(StrCat("render_640x480_max_", threads, "t"), ms.back(), "ms");
    ctx.Report(StrCat("hit_fraction_", threads, "t"),
               static_cast<double>(hits) / (reps * 640.0 * 480.0), "x");
    if (threads == ctx.threads) break;
  }
}

HRIBENCH_REGISTER(RegisterBench(
    {"render", "Embree ray cast of a 640x480 view of a 6-model scene (< 100 ms)", RenderBench}));

}  // namespace
}  // namespace hribench::exp
