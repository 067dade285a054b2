// `hribench data inlida --config configs/datasets/inlida.yaml [--out DIR] [key=value ...]`:
// the simulated InLiDa-like sequences of Table 7.1 (core/synth/inlida.h, issue 17), and
// `hribench bench lidar`: per-frame cost of the VLP-16 simulator (instance update + scan).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/cloud/io.h"
#include "core/synth/inlida.h"
#include "core/synth/vlp16.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/timer.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using synth::InlidaOptions;

ParamSpec Real(const char* key, double def, std::optional<double> lo, std::optional<double> hi,
               const char* doc) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::kReal;
  s.default_value = def;
  s.min = lo;
  s.max = hi;
  s.doc = doc;
  return s;
}
ParamSpec Int(const char* key, int64_t def, std::optional<double> lo, std::optional<double> hi,
              const char* doc) {
  ParamSpec s = Real(key, 0, lo, hi, doc);
  s.type = ParamType::kInt;
  s.default_value = def;
  return s;
}
ParamSpec Str(const char* key, const char* def, const char* doc) {
  ParamSpec s;
  s.key = key;
  s.type = ParamType::kString;
  s.default_value = def;
  s.doc = doc;
  return s;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::vector<ParamSpec> InlidaSpecs() {
  const InlidaOptions d;
  Value::List seqs;
  for (int i = 1; i <= 6; ++i) seqs.push_back(i);
  std::vector<ParamSpec> s;
  s.push_back(
      Str("meshes_dir", "data/meshes", "folder of the CGAL meshes (scripts/fetch-meshes.sh)"));
  s.push_back(Str("person_mesh", "man", "person mesh file stem in meshes_dir (.off or .ply)"));
  s.push_back(Str("out", "data/inlida", "output folder (--out overrides)"));
  ParamSpec sq;
  sq.key = "sequences";
  sq.type = ParamType::kIntList;
  sq.default_value = seqs;
  sq.min = 1;
  sq.max = 6;
  sq.doc = "Table 7.1 sequences to generate (1..6)";
  s.push_back(sq);
  s.push_back(Int("max_frames", d.max_frames, 0, {},
                  "cap on frames per sequence (0 = Table 7.1's counts); rate and people per frame "
                  "are kept"));
  s.push_back(Real("background_seconds", d.background_seconds, 0.0, 600.0,
                   "s of agent-free scans per sequence (thesis 7.2.1.1: 20 s)"));
  s.push_back(Int("lidar.rings", d.lidar.rings, 1, 255, "VLP-16: 16"));
  s.push_back(Real("lidar.min_elevation_deg", d.lidar.min_elevation_deg, -89.0, 89.0, "deg"));
  s.push_back(Real("lidar.max_elevation_deg", d.lidar.max_elevation_deg, -89.0, 89.0, "deg"));
  s.push_back(Real("lidar.azimuth_step_deg", d.lidar.azimuth_step_deg, 0.01, 360.0,
                   "deg (VLP-16 at 10 Hz: 0.2)"));
  s.push_back(Real("lidar.rate_hz", d.lidar.rate_hz, 0.1, 100.0, "Hz, rotation rate"));
  s.push_back(Real("lidar.min_range", d.lidar.min_range, 0.0, {}, "m"));
  s.push_back(Real("lidar.max_range", d.lidar.max_range, 0.1, {}, "m"));
  s.push_back(Real("lidar.range_noise_sigma", d.lidar.range_noise_sigma, 0.0, 1.0,
                   "m, Gaussian range noise (VLP-16: 0.03)"));
  s.push_back(Real("lidar.dropout", d.lidar.dropout, 0.0, 0.99, "probability of a missing return"));
  s.push_back(Real("sensor_height", d.sensor_height, 0.1, 2.5, "m above the floor"));
  s.push_back(Real("person_height_min", d.person_height_min, 0.5, 2.5, "m"));
  s.push_back(Real("person_height_max", d.person_height_max, 0.5, 2.5, "m"));
  s.push_back(Real("walk_speed_min", d.walk_speed_min, 0.05, 3.0, "m/s"));
  s.push_back(Real("walk_speed_max", d.walk_speed_max, 0.05, 3.0, "m/s"));
  s.push_back(Int("seed", 1, 0, {}, "generator seed (same seed -> byte-identical files)"));
  return s;
}
#pragma GCC diagnostic pop

std::string FindDir(const std::string& dir) {
  if (fs::path(dir).is_absolute() || fs::is_directory(dir)) return dir;
  const std::string alt = (fs::path(HRIBENCH_SOURCE_DIR) / dir).string();
  return fs::is_directory(alt) ? alt : dir;
}

std::string FindMesh(const std::string& dir, const std::string& stem) {
  for (const char* ext : {".off", ".ply"}) {
    const std::string p = (fs::path(dir) / (stem + ext)).string();
    if (FileExists(p)) return p;
  }
  throw Error(StrCat("person_mesh: no ", stem, ".off or ", stem, ".ply in '", dir,
                     "' (run scripts/fetch-meshes.sh, or set meshes_dir)"));
}

int RunInlida(const DataCommandArgs& args) {
  const ConfigNode node =
      args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, InlidaSpecs(), args.overrides);
  const std::string where = args.config_path.empty() ? "<defaults>" : args.config_path;
  const auto real = [&](const char* k) { return p.at(k).as_real(); };
  InlidaOptions o;
  o.person_mesh_path =
      FindMesh(FindDir(p.at("meshes_dir").as_string()), p.at("person_mesh").as_string());
  const auto table = synth::InlidaTable71();
  o.sequences.clear();
  for (const auto& v : p.at("sequences").as_list()) {
    const int64_t id = v.as_int();
    if (std::any_of(o.sequences.begin(), o.sequences.end(),
                    [&](const synth::InlidaSequenceSpec& s) { return s.id == id; }))
      throw ConfigError(StrCat(where, ": sequences: ", id, " listed twice"));
    o.sequences.push_back(table.at(static_cast<size_t>(id - 1)));
  }
  o.max_frames = static_cast<int>(p.at("max_frames").as_int());
  o.background_seconds = real("background_seconds");
  o.lidar.rings = static_cast<int>(p.at("lidar.rings").as_int());
  o.lidar.min_elevation_deg = real("lidar.min_elevation_deg");
  o.lidar.max_elevation_deg = real("lidar.max_elevation_deg");
  o.lidar.azimuth_step_deg = real("lidar.azimuth_step_deg");
  o.lidar.rate_hz = real("lidar.rate_hz");
  o.lidar.min_range = real("lidar.min_range");
  o.lidar.max_range = real("lidar.max_range");
  o.lidar.range_noise_sigma = real("lidar.range_noise_sigma");
  o.lidar.dropout = real("lidar.dropout");
  o.sensor_height = real("sensor_height");
  o.person_height_min = real("person_height_min");
  o.person_height_max = real("person_height_max");
  o.walk_speed_min = real("walk_speed_min");
  o.walk_speed_max = real("walk_speed_max");
  o.seed = static_cast<uint64_t>(p.at("seed").as_int());
  o.threads = args.threads;
  if (const std::string err = o.Check(); !err.empty()) throw ConfigError(StrCat(where, ": ", err));
  const std::string out = args.out_dir.empty() ? p.at("out").as_string() : args.out_dir;
  for (const auto& [k, v] : p) std::printf("%s=%s\n", k.c_str(), v.ToString().c_str());
  std::fflush(stdout);
  const synth::InlidaSummary s = synth::GenerateInlida(o, out);
  WriteFileAtomic((fs::path(out) / "resolved_config.txt").string(), CanonicalSerialise(p));
  std::printf("%s", s.ToString().c_str());
  std::printf("inlida: wrote %s (simulated, not the real InLiDa)\n", out.c_str());
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"inlida", "simulated InLiDa-like VLP-16 sequences of Table 7.1 (people, robot, furniture)",
     RunInlida}));

// -------------------------------------------------------------------------------- bench lidar
// Per-frame cost of the simulator: instance transforms of 7 people + commit of the top level +
// one 16 x 1800 scan, against a full rebuild of the same scene with the people as plain meshes.
void LidarBench(BenchContext& ctx) {
  const std::string mesh = FindMesh(FindDir("data/meshes"), "man");
  Mesh man = cloud::ReadMesh(mesh).mesh;
  synth::LidarScene scene;
  scene.AddStaticMesh(synth::MakeBox({-8.2f, -6.2f, -0.2f}, {8.2f, 6.2f, 0.f}));
  scene.AddStaticMesh(synth::MakeBox({-8.2f, -6.2f, 4.f}, {8.2f, 6.2f, 4.2f}));
  scene.AddStaticMesh(synth::MakeBox({-8.2f, -6.2f, 0.f}, {-8.f, 6.2f, 4.f}));
  scene.AddStaticMesh(synth::MakeBox({8.f, -6.2f, 0.f}, {8.2f, 6.2f, 4.f}));
  scene.AddStaticMesh(synth::MakeBox({-8.f, -6.2f, 0.f}, {8.f, -6.f, 4.f}));
  scene.AddStaticMesh(synth::MakeBox({-8.f, 6.f, 0.f}, {8.f, 6.2f, 4.f}));
  const int proto = scene.AddPrototype(man);
  std::vector<int> inst;
  for (int i = 0; i < 7; ++i) inst.push_back(scene.AddInstance(proto));
  scene.Commit();
  synth::Vlp16Options o;
  Rigid3d T = Rigid3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 1);
  const int reps = ctx.quick ? 20 : 100;
  std::vector<double> update_ms, scan_ms;
  Rng rng(3);
  for (int r = 0; r < reps; ++r) {
    Timer t;
    for (int i = 0; i < 7; ++i) {
      Eigen::Affine3f A = Eigen::Affine3f::Identity();
      A.translate(Eigen::Vector3f(-6.f + 2.f * i, 0.1f * r - 3.f, 0.875f));
      A.scale(1.75f);
      scene.SetInstance(inst[i], A, true);
    }
    scene.Update();
    update_ms.push_back(t.Millis());
    t.Restart();
    scene.Scan(o, T, &rng);
    scan_ms.push_back(t.Millis());
  }
  std::sort(update_ms.begin(), update_ms.end());
  std::sort(scan_ms.begin(), scan_ms.end());
  ctx.Report("instance_update_median", update_ms[reps / 2], "ms");
  ctx.Report("scan_16x1800_median", scan_ms[reps / 2], "ms");
  ctx.Report("frame_median", update_ms[reps / 2] + scan_ms[reps / 2], "ms");
  ctx.Report("frames_per_second", 1000.0 / (update_ms[reps / 2] + scan_ms[reps / 2]), "fps");
}

HRIBENCH_REGISTER(
    RegisterBench({"lidar", "VLP-16 simulator: per-frame instance update + 16x1800 scan (issue 17)",
                   LidarBench}));

}  // namespace
}  // namespace hribench::exp
