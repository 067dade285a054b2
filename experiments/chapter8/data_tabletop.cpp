// `hribench data tabletop --config configs/datasets/tabletop.yaml [--out DIR] [key=value ...]`:
// SYNTHETIC tabletop scenes with ground-truth poses for Chapter 8's segmented view
// (core/synth/tabletop_scenes.h): the Chapter 5 meshes and distractors on a table, seen by a
// Kinect-like sensor through the Tombari generator's ray caster and Kinect profile.
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/synth/tabletop_scenes.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"
#include "experiments/harness/params.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using synth::TabletopScenesOptions;

struct TabletopArgs {
  std::string meshes_dir = "data/meshes";
  std::vector<std::string> models = {"bunny00", "armadillo", "ChineseDragon-10kv",
                                     "man",     "lion",      "camel"};
  std::string out = "data/tabletop";
  int64_t max_model_vertices = 0;
  int64_t seed = 1;
  TabletopScenesOptions o;
};

void Bind(ParamBinder& b, TabletopArgs* a) {
  TabletopScenesOptions& o = a->o;
  b.Str("meshes_dir", &a->meshes_dir, "folder of the model meshes (scripts/fetch-meshes.sh)");
  b.StrList("models", &a->models, {}, "model file stems in meshes_dir (.off or .ply)");
  b.Str("out", &a->out, "output folder (--out overrides)");
  b.Real("model_diagonal", &o.model_diagonal, 1e-3, 10.0, "m, model bounding-box diagonal");
  b.Int("max_model_vertices", &a->max_model_vertices, 0, 1e9,
        "decimate models to at most this many vertices (0 = keep)");
  b.Int("scenes", &o.scenes, 1, 10000, "scenes (one Kinect view of one table each)");
  b.Int("min_models", &o.min_models, 1, 100, "models per scene, lower bound");
  b.Int("max_models", &o.max_models, 1, 100, "models per scene, upper bound");
  b.Int("max_distractors", &o.max_distractors, 0, 100,
        "procedural boxes/cylinders per scene, 0..this");
  b.Real("table.height", &o.table_height, 0.1, 2.0, "m, table top above the floor");
  b.Real("table.width", &o.table_width, 0.1, 10.0, "m, along x");
  b.Real("table.depth", &o.table_depth, 0.1, 10.0, "m, along y");
  b.Real("table.margin", &o.table_margin, 0.0, 1.0, "m, objects keep this far from the edges");
  b.Bool("wall", &o.wall, "a wall behind the table");
  b.Real("wall_distance", &o.wall_distance, 0.0, 5.0, "m, table's far edge to the wall");
  b.Real("object_gap", &o.object_gap, 0.0, 1.0, "m between object footprints");
  b.Real("camera_pose.height_min", &o.camera_height_min, 0.2, 3.0, "m, camera above the floor");
  b.Real("camera_pose.height_max", &o.camera_height_max, 0.2, 3.0, "m");
  b.Real("camera_pose.distance_min", &o.camera_distance_min, 0.1, 5.0,
         "m, horizontal distance to the objects' centre");
  b.Real("camera_pose.distance_max", &o.camera_distance_max, 0.1, 5.0, "m");
  b.Real("camera_pose.yaw_max_deg", &o.camera_yaw_max_deg, 0.0, 80.0,
         "deg, view direction around the table's front normal");
  b.Int("min_visible_pixels", &o.min_visible_pixels, 1, 1e7,
        "instances seen on fewer pixels are not listed");
  b.Real("min_listed_overlap", &o.min_listed_overlap, 0.0, 1.0,
         "instances overlapping their points less than this fraction are not listed");
  b.Int("camera.width", &o.camera.width, 8, 8192, "px");
  b.Int("camera.height", &o.camera.height, 8, 8192, "px");
  b.Real("camera.fx", &o.camera.fx, 1.0, {}, "px");
  b.Real("camera.fy", &o.camera.fy, 1.0, {}, "px");
  b.Real("camera.cx", &o.camera.cx, 0.0, {}, "px");
  b.Real("camera.cy", &o.camera.cy, 0.0, {}, "px");
  b.Real("kinect.sigma_coeff", &o.kinect.sigma_coeff, 0.0, {}, "1/m: sigma_z = coeff * z^2");
  b.Real("kinect.dropout", &o.kinect.dropout, 0.0, 0.99, "probability of a missing return");
  b.Int("seed", &a->seed, 0, 1e15, "generator seed (same seed -> byte-identical files)");
}

std::vector<ParamSpec> Specs() {
  TabletopArgs a;
  ParamBinder b;
  Bind(b, &a);
  return b.Specs();
}

int RunTabletop(const DataCommandArgs& args) {
  const ConfigNode node =
      args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, Specs(), args.overrides);
  TabletopArgs a;
  ParamBinder b;
  Bind(b, &a);
  b.Apply(p);
  TabletopScenesOptions o = a.o;
  const std::string mesh_dir = ResolveDataPath(a.meshes_dir);
  for (const auto& m : a.models) {
    std::string path;
    for (const char* ext : {".off", ".ply"})
      if (path.empty() && FileExists((fs::path(mesh_dir) / (m + ext)).string()))
        path = (fs::path(mesh_dir) / (m + ext)).string();
    if (path.empty())
      throw Error(StrCat("models: no ", m, ".off or ", m, ".ply in '", mesh_dir,
                         "' (run scripts/fetch-meshes.sh, or set meshes_dir)"));
    o.model_paths.push_back(path);
  }
  o.max_model_vertices = static_cast<size_t>(a.max_model_vertices);
  o.seed = static_cast<uint64_t>(a.seed);
  o.threads = args.threads;
  const std::string where = args.config_path.empty() ? "<defaults>" : args.config_path;
  const std::string err = o.Check();
  if (!err.empty()) throw ConfigError(StrCat(where, ": ", err));
  const std::string out = args.out_dir.empty() ? a.out : args.out_dir;
  for (const auto& [k, v] : p) std::printf("%s=%s\n", k.c_str(), v.ToString().c_str());
  std::fflush(stdout);
  const synth::TabletopScenesSummary s = synth::GenerateTabletopScenes(o, out);
  WriteFileAtomic((fs::path(out) / "resolved_config.txt").string(), CanonicalSerialise(p));
  std::printf("%s", s.ToString().c_str());
  std::printf("tabletop: wrote %s\n", out.c_str());
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"tabletop",
     "SYNTHETIC tabletop scenes (Chapter 5 meshes + distractors on a table, Kinect view, ground "
     "truth) for Chapter 8",
     RunTabletop}));

}  // namespace
}  // namespace hribench::exp
