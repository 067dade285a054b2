// `hribench data home --config configs/datasets/home.yaml [--out DIR] [key=value ...]`: writes the
// SYNTHETIC home's tour (core/synth/home.h) to disk for inspection or for other tools: per frame
// RGB (PNG), Kinect depth (16-bit PNG, mm), the ground-truth instance mask (16-bit PNG, instance
// id + 1, 0 = shell or nothing) and, optionally, the organised XYZRGB cloud (binary PCD, camera
// frame); poses.csv (time, room, T_world_camera row-major) and objects.csv (instances, classes,
// centroids, boxes) per visit. Visit 2 (visits: 2) is the home after a seeded HomeVariant (objects
// moved/removed; changes.csv). The chapter4 experiment renders the same frames on the fly.
#include <cstdio>
#include <filesystem>

#include "core/cloud/io.h"
#include "core/image/imageclef.h"
#include "core/synth/home.h"
#include "core/synth/kinect.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;

std::vector<ParamSpec> HomeSpecs() {
  std::vector<ParamSpec> s;
  const auto add = [&](const char* key, ParamType t, Value def, std::optional<double> lo,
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
  add("out", ParamType::kString, Value("data/home"), {}, {}, "output folder (--out overrides)");
  add("seed", ParamType::kInt, Value(1), 0, 1e9, "layout seed (chapter4's dataset.seed)");
  add("appearance_seed", ParamType::kInt, Value(1), 0, 1e9, "colours (dataset.appearance_seed)");
  add("frames", ParamType::kInt, Value(531), 2, 100000, "frames of the tour (thesis: 531)");
  add("fps", ParamType::kReal, Value(3.0), 0.1, 100.0, "timestamps t = index / fps");
  add("image_scale", ParamType::kReal, Value(1.0), 0.25, 1.0, "1: 640x480");
  add("visits", ParamType::kInt, Value(1), 1, 2, "2: also the tour of the changed home");
  add("move_prob", ParamType::kReal, Value(0.3), 0.0, 1.0, "visit 2: move probability");
  add("remove_prob", ParamType::kReal, Value(0.15), 0.0, 1.0, "visit 2: remove probability");
  add("min_changes", ParamType::kInt, Value(3), 0, 8, "visit 2: changes at least");
  add("pcd", ParamType::kBool, Value(false), {}, {}, "also write organised PCD clouds (large)");
  return s;
}

void WriteVisit(const synth::HomeScene& scene, const synth::TourOptions& tour, bool pcd,
                const std::string& dir, uint64_t seed, int threads) {
  for (const char* d : {"rgb", "depth", "instance", "cloud"})
    if (std::string(d) != "cloud" || pcd) fs::create_directories(fs::path(dir) / d);
  const synth::HomeRenderer R(scene);
  const auto poses = synth::PlanHomeTour(scene.layout, tour);
  std::vector<std::string> rows(poses.size());
  ParallelFor(poses.size(), threads, [&](size_t f) {
    const synth::HomeFrame fr = R.Render(poses[f].T_world_camera, tour.kinect, tour.exposure_gain,
                                         DeriveSeed(seed, static_cast<uint64_t>(f)));
    char name[32];
    std::snprintf(name, sizeof(name), "%06zu", f);
    imageclef::WritePng((fs::path(dir) / "rgb" / (std::string(name) + ".png")).string(), fr.rgb);
    imageclef::WritePng16((fs::path(dir) / "depth" / (std::string(name) + ".png")).string(),
                          fr.depth_mm);
    ImageU16 inst(fr.rgb.width, fr.rgb.height, 1);
    for (size_t i = 0; i < fr.instance.size(); ++i)
      inst.data[i] = static_cast<uint16_t>(fr.instance[i] + 1);
    imageclef::WritePng16((fs::path(dir) / "instance" / (std::string(name) + ".png")).string(),
                          inst);
    if (pcd)
      cloud::WritePcd((fs::path(dir) / "cloud" / (std::string(name) + ".pcd")).string(),
                      synth::DepthToOrganisedCloud(fr.depth_mm, fr.rgb, tour.kinect.camera));
    const Eigen::Matrix4d T = poses[f].T_world_camera.matrix();
    std::string row = StrCat(f, ",", FormatReal(poses[f].time, 4), ",", poses[f].room);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) row += "," + FormatReal(T(r, c), 6);
    rows[f] = row + "\n";
  });
  std::string csv = "frame,time_s,room,r00,r01,r02,tx,r10,r11,r12,ty,r20,r21,r22,tz\n";
  for (const auto& r : rows) csv += r;
  WriteFileAtomic((fs::path(dir) / "poses.csv").string(), csv);
  std::string obj = "id,name,class,room,present,cx,cy,cz,min_x,min_y,min_z,max_x,max_y,max_z\n";
  for (const auto& t : scene.truth) {
    obj += StrCat(t.id, ",", t.name, ",", static_cast<int>(t.cls), ",", t.room, ",",
                  t.present ? 1 : 0);
    for (const Eigen::Vector3f* v : {&t.centroid, &t.bb_min, &t.bb_max})
      for (int k = 0; k < 3; ++k) obj += "," + FormatReal((*v)[k], 4);
    obj += "\n";
  }
  WriteFileAtomic((fs::path(dir) / "objects.csv").string(), obj);
}

int RunHome(const DataCommandArgs& args) {
  const ConfigNode node =
      args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, HomeSpecs(), args.overrides);
  const std::string where = args.config_path.empty() ? "<defaults>" : args.config_path;
  synth::HomeOptions ho;
  ho.seed = static_cast<uint64_t>(p.at("seed").as_int());
  synth::TourOptions tour;
  tour.frames = static_cast<int>(p.at("frames").as_int());
  tour.fps = p.at("fps").as_real();
  const double scale = p.at("image_scale").as_real();
  synth::PinholeCamera& cam = tour.kinect.camera;
  cam.width = static_cast<int>(std::lround(cam.width * scale));
  cam.height = static_cast<int>(std::lround(cam.height * scale));
  cam.fx *= scale;
  cam.fy *= scale;
  cam.cx = (cam.width - 1) / 2.0;
  cam.cy = (cam.height - 1) / 2.0;
  synth::HomeVariant v;
  v.seed = DeriveSeed(ho.seed, "data_home_variant");
  v.move_prob = p.at("move_prob").as_real();
  v.remove_prob = p.at("remove_prob").as_real();
  v.min_changes = static_cast<int>(p.at("min_changes").as_int());
  for (const std::string& e : {ho.Check(), tour.Check(), v.Check()})
    if (!e.empty()) throw ConfigError(StrCat(where, ": ", e));
  const std::string out = args.out_dir.empty() ? p.at("out").as_string() : args.out_dir;
  for (const auto& [k, val] : p) std::printf("%s=%s\n", k.c_str(), val.ToString().c_str());
  std::fflush(stdout);
  const uint64_t app = static_cast<uint64_t>(p.at("appearance_seed").as_int());
  const synth::HomeLayout base = synth::MakeHomeLayout(ho);
  const bool pcd = p.at("pcd").as_bool();
  WriteVisit(synth::BuildHomeScene(base, app), tour, pcd, (fs::path(out) / "visit_1").string(),
             DeriveSeed(ho.seed, "visit1"), args.threads);
  if (p.at("visits").as_int() == 2) {
    std::vector<synth::HomeChange> ch;
    const synth::HomeLayout changed = synth::ApplyVariant(base, v, &ch);
    const std::string dir = (fs::path(out) / "visit_2").string();
    WriteVisit(synth::BuildHomeScene(changed, app), tour, pcd, dir, DeriveSeed(ho.seed, "visit2"),
               args.threads);
    std::string csv = "object,name,change,from_surface,to_surface\n";
    for (const auto& c : ch)
      csv += StrCat(c.object, ",", base.objects[static_cast<size_t>(c.object)].name, ",",
                    c.removed ? "removed" : "moved", ",", c.from_surface, ",", c.to_surface, "\n");
    WriteFileAtomic((fs::path(dir) / "changes.csv").string(), csv);
  }
  WriteFileAtomic((fs::path(out) / "resolved_config.txt").string(), CanonicalSerialise(p));
  std::printf("home: wrote %s (SYNTHETIC home, %d frames per visit)\n", out.c_str(), tour.frames);
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"home", "SYNTHETIC home tour of Chapter 4 (RGB, depth, instance masks, poses, objects)",
     RunHome}));

}  // namespace
}  // namespace hribench::exp
