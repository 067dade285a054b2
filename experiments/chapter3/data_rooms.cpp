// `hribench data rooms --config configs/datasets/imageclef2012-synth.yaml [--out DIR] [k=v ...]`:
// the synthetic RobotVision@ImageCLEF 2012/2013 sequences (core/synth/rooms.h, issue 5; thesis
// 2.1.3.1) written in the real datasets' layouts (core/image/imageclef.h), and
// `hribench bench rooms`: frames/s of 640x480 RGB-D generation (issue 5 target: >= 30 on 2 cores).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <malloc.h>
#include <map>
#include <mutex>
#include <string>

#include "core/cloud/io.h"
#include "core/image/imageclef.h"
#include "core/synth/kinect.h"
#include "core/synth/rooms.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using synth::DatasetLayout;

const std::vector<std::string>& AllSequenceNames() {
  static const std::vector<std::string> n = {"training1", "training2", "training3", "test1", "test2", "test"};
  return n;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
std::vector<ParamSpec> RoomsSpecs() {
  const synth::KinectOptions k;
  const synth::SequenceOptions sq;
  const auto R = [](std::string key, double def, std::optional<double> lo, std::optional<double> hi,
                    std::string doc) {
    ParamSpec s;
    s.key = std::move(key);
    s.type = ParamType::kReal;
    s.default_value = def;
    s.min = lo;
    s.max = hi;
    s.doc = std::move(doc);
    return s;
  };
  const auto I = [](std::string key, int64_t def, std::optional<double> lo, std::optional<double> hi,
                    std::string doc) {
    ParamSpec s;
    s.key = std::move(key);
    s.type = ParamType::kInt;
    s.default_value = def;
    s.min = lo;
    s.max = hi;
    s.doc = std::move(doc);
    return s;
  };
  const auto B = [](std::string key, bool def, std::string doc) {
    ParamSpec s;
    s.key = std::move(key);
    s.type = ParamType::kBool;
    s.default_value = def;
    s.doc = std::move(doc);
    return s;
  };
  std::vector<ParamSpec> s;
  s.push_back({"layout", ParamType::kEnum, "imageclef2012", {}, {}, {"imageclef2012", "imageclef2013"},
               "which dataset to imitate: 2012 (visual + depth images, Table 2.1) or 2013 (PCD, Table 2.2)"});
  s.push_back({"out", ParamType::kString, "data/imageclef2012-synth", {}, {}, {}, "output folder (--out overrides)"});
  Value::List all;
  for (const auto& n : AllSequenceNames()) all.push_back(n);
  s.push_back({"sequences", ParamType::kStringList, Value::List{}, {}, {}, AllSequenceNames(),
               "sequences to write (empty = all of the layout: 2012 training1-3 test1 test2; 2013 training1 training2 test)"});
  s.push_back(R("frame_scale", 1.0, 1e-4, 1.0,
                "frames per category and sequence = round(Table 2.1/2.2 count x frame_scale); 1 = exact counts"));
  s.push_back(I("min_frames", 1, 0, 1000, "lower bound of every scaled per-category count"));
  s.push_back(I("building_seed", 1, 0, {}, "floor plan and base furniture (the same building every day)"));
  s.push_back(I("seed", 1, 0, {}, "trajectories, days and sensor noise (same seeds -> byte-identical files)"));
  s.push_back({"meshes_dir", ParamType::kString, "data/meshes", {}, {}, {},
               "folder of real scanned meshes (scripts/fetch-meshes.sh); missing = primitives only"});
  s.push_back({"decor_meshes", ParamType::kStringList, Value::List{Value("cow"), Value("elephant"), Value("dino")}, {}, {}, {},
               "mesh stems in meshes_dir placed as decoration on desks, shelves, in halls"});
  s.push_back(I("decor_max_faces", 20000, 0, {}, "skip decor meshes with more faces (render speed)"));
  s.push_back(I("jpeg_quality", 90, 1, 100, "visual image JPEG quality"));
  s.push_back(B("write_raw_depth", true, "2012: also write 16-bit depth PNGs (mm)"));
  s.push_back(B("pcd_compressed", true, "2013: PCL binary_compressed PCD (else binary)"));
  s.push_back(B("contact_sheet", true, "write contact_<seq>.png (RGB + depth per category)"));
  s.push_back(R("camera_height", sq.camera_height, 0.3, 2.2, "m, robot-mounted Kinect above the floor"));
  s.push_back(R("kinect.disparity_noise", k.disparity_noise, 0.0, 5.0, "raw disparity noise (1/8 px units)"));
  s.push_back(R("kinect.edge_dropout", k.edge_dropout, 0.0, 1.0, "probability of a missing reading at depth edges"));
  s.push_back(R("kinect.read_noise", k.read_noise, 0.0, 0.2, "RGB additive noise (linear units)"));
  s.push_back(R("kinect.shot_noise", k.shot_noise, 0.0, 0.2, "RGB shot noise factor"));
  s.push_back(R("kinect.gain_max", k.gain_max, 0.1, 64.0, "auto-exposure gain limit (dark rooms get noisy)"));
  for (const std::string& n : AllSequenceNames()) {
    const std::string p = "sequence." + n + ".";
    s.push_back({p + "lighting", ParamType::kEnum, "day", {}, {}, {"day", "sunny", "evening", "night"},
                 "lighting condition of the sequence's day"});
    s.push_back(R(p + "lights_off", 0.0, 0.0, 1.0, "fraction of rooms (not the corridor) with lights off"));
    s.push_back(R(p + "light_scale", 1.0, 0.05, 10.0, "artificial light power factor"));
    s.push_back(R(p + "glare", 0.0, 0.0, 20.0, "extra window radiance on the sun (south) side"));
    s.push_back(R(p + "exposure_bias", 0.0, -3.0, 3.0, "EV offset of the auto-exposure"));
    s.push_back(R(p + "furniture_shift", 0.08, 0.0, 0.5, "m, std dev of movable-furniture moves"));
    s.push_back(I(p + "clutter", 2, 0, 10, "max people-sized clutter items per room"));
    s.push_back(B(p + "reverse", false, "tour the corridor from its east end"));
  }
  return s;
}
#pragma GCC diagnostic pop

std::string FindDir(const std::string& dir) {
  if (fs::path(dir).is_absolute() || fs::is_directory(dir)) return dir;
  const std::string alt = (fs::path(HRIBENCH_SOURCE_DIR) / dir).string();
  return fs::is_directory(alt) ? alt : dir;
}

// Sequence options for sequence `name` (index k in the layout) from the resolved parameters.
synth::SequenceOptions MakeSequence(const ParamMap& p, DatasetLayout layout, const std::string& name,
                                    size_t k, uint64_t seed) {
  synth::SequenceOptions s;
  s.name = name;
  const auto cats = synth::LayoutCategories(layout);
  for (const auto& sc : synth::LayoutSequences(layout)) {
    if (sc.name != name) continue;
    for (size_t c = 0; c < cats.size(); ++c) {
      s.frames.emplace_back(cats[c].label,
                            synth::ScaleFrames(sc.frames[c], p.at("frame_scale").as_real(),
                                               static_cast<int>(p.at("min_frames").as_int())));
    }
  }
  const std::string q = "sequence." + name + ".";
  s.seed = DeriveSeed(seed, name);
  s.day.seed = DeriveSeed(seed, StrCat("day-", name));
  s.day.furniture_shift_m = p.at(q + "furniture_shift").as_real();
  s.day.clutter_per_room = static_cast<int>(p.at(q + "clutter").as_int());
  s.lighting.condition = synth::LightingConditionFromName(p.at(q + "lighting").as_string());
  s.lighting.lights_off_fraction = p.at(q + "lights_off").as_real();
  s.lighting.light_scale = p.at(q + "light_scale").as_real();
  s.lighting.glare = p.at(q + "glare").as_real();
  s.lighting.seed = DeriveSeed(seed, StrCat("light-", name));
  s.kinect.exposure_bias = p.at(q + "exposure_bias").as_real();
  s.kinect.disparity_noise = p.at("kinect.disparity_noise").as_real();
  s.kinect.edge_dropout = p.at("kinect.edge_dropout").as_real();
  s.kinect.read_noise = p.at("kinect.read_noise").as_real();
  s.kinect.shot_noise = p.at("kinect.shot_noise").as_real();
  s.kinect.gain_max = std::max(s.kinect.gain_min, p.at("kinect.gain_max").as_real());
  s.camera_height = p.at("camera_height").as_real();
  s.reverse = p.at(q + "reverse").as_bool();
  (void)k;
  return s;
}

std::vector<Mesh> LoadDecor(const ParamMap& p, std::vector<std::string>* used) {
  std::vector<Mesh> out;
  const std::string dir = FindDir(p.at("meshes_dir").as_string());
  const size_t max_faces = static_cast<size_t>(p.at("decor_max_faces").as_int());
  for (const Value& v : p.at("decor_meshes").as_list()) {
    const std::string path = (fs::path(dir) / (v.as_string() + ".off")).string();
    if (!FileExists(path)) continue;  // primitives only when the meshes are not installed
    cloud::MeshReadResult r = cloud::ReadOff(path);
    if (r.mesh.faces.empty() || (max_faces > 0 && r.mesh.faces.size() > max_faces)) continue;
    used->push_back(v.as_string());
    out.push_back(std::move(r.mesh));
  }
  return out;
}

struct SequenceResult {
  size_t frames = 0;
  std::map<std::string, int> per_label;
  double seconds = 0;
};

SequenceResult WriteSequence(const synth::SequenceGenerator& gen, DatasetLayout layout,
                             const std::string& out, const imageclef::LayoutPatterns& pat,
                             const ParamMap& p, int threads) {
  const std::string& seq = gen.options().name;
  const int q = static_cast<int>(p.at("jpeg_quality").as_int());
  const bool raw = p.at("write_raw_depth").as_bool();
  const bool compressed = p.at("pcd_compressed").as_bool();
  const auto join = [&](const std::string& rel) { return (fs::path(out) / rel).string(); };
  const size_t n = gen.size();
  std::vector<std::pair<std::string, std::string>> gt(n);
  std::vector<std::string> pose_lines(n);
  // Contact sheet: the middle frame of each label's first visit.
  std::map<std::string, size_t> sheet_frame;
  {
    std::map<std::string, std::pair<size_t, size_t>> first_run;  // label -> [begin, end)
    for (size_t i = 0; i < n; ++i) {
      const std::string& l = gen.poses()[i].label;
      auto it = first_run.find(l);
      if (it == first_run.end()) first_run[l] = {i, i + 1};
      else if (it->second.second == i) it->second.second = i + 1;
    }
    for (const auto& [l, r] : first_run) sheet_frame[l] = (r.first + r.second) / 2;
  }
  std::mutex mu;
  std::map<std::string, imageclef::SheetRow> sheet;
  Timer t;
  gen.Run(threads, [&](const synth::RgbdFrame& f) {
    const int num = static_cast<int>(f.index) + 1;
    const std::string visual = imageclef::ExpandPattern(pat.visual, seq, num, pat.digits);
    imageclef::WriteJpeg(join(visual), f.rgb, q);
    ImageU8 colour;
    if (layout == DatasetLayout::kImageClef2012) {
      colour = synth::ColourCodeDepth(f.depth_mm);
      imageclef::WritePng(join(imageclef::ExpandPattern(pat.depth, seq, num, pat.digits)), colour);
      if (raw && !pat.raw_depth.empty())
        imageclef::WritePng16(join(imageclef::ExpandPattern(pat.raw_depth, seq, num, pat.digits)), f.depth_mm);
    } else {
      const PointCloud c = synth::DepthToOrganisedCloud(f.depth_mm, f.rgb, gen.options().kinect.camera);
      imageclef::WriteCloud2013(join(imageclef::ExpandPattern(pat.cloud, seq, num, pat.digits)), c, compressed);
    }
    gt[f.index] = {fs::path(visual).filename().string(), f.label};
    const Eigen::Vector3d tr = f.T_world_camera.translation();
    const Eigen::Vector3d fwd = f.T_world_camera.linear().col(2);
    char line[256];
    std::snprintf(line, sizeof line, "%05d %s %.3f %.3f %.3f %.2f %.4f\n", num, f.label.c_str(), tr.x(),
                  tr.y(), tr.z(), std::atan2(fwd.y(), fwd.x()) * 180.0 / 3.14159265358979, f.exposure_gain);
    pose_lines[f.index] = line;
    const auto it = sheet_frame.find(f.label);
    if (p.at("contact_sheet").as_bool() && it != sheet_frame.end() && it->second == f.index) {
      imageclef::SheetRow row{f.label, f.rgb, colour.empty() ? synth::ColourCodeDepth(f.depth_mm) : colour};
      std::lock_guard<std::mutex> lock(mu);
      sheet[f.label] = std::move(row);
    }
  });
  SequenceResult r;
  r.seconds = t.Seconds();
  r.frames = n;
  for (const auto& [img, label] : gt) ++r.per_label[label];
  WriteFileAtomic(join(imageclef::ExpandPattern(pat.labels, seq, 0, pat.digits)),
                  imageclef::FormatGroundTruth(gt));
  std::string poses = "# frame label x y z yaw_deg exposure_gain (world: x east, y north, z up, m)\n";
  for (const auto& l : pose_lines) poses += l;
  WriteFileAtomic(join(seq + "/poses.txt"), poses);
  if (p.at("contact_sheet").as_bool()) {
    std::vector<imageclef::SheetRow> rows;
    for (const auto& c : synth::LayoutCategories(layout)) {
      const auto it = sheet.find(c.label);
      if (it != sheet.end()) rows.push_back(it->second);
    }
    imageclef::WriteContactSheet(join("contact_" + seq + ".png"),
                                 StrCat(synth::DatasetLayoutName(layout), " synthetic, ", seq,
                                        " (", synth::LightingConditionName(gen.options().lighting.condition), ")"),
                                 rows);
  }
  return r;
}

// Frame buffers (a few MB each) are allocated per frame; keep freed memory in the heap instead of
// returning it to the kernel, which otherwise costs ~20% of the time in page faults (glibc).
void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

int RunRooms(const DataCommandArgs& args) {
  KeepFreedMemory();
  const ConfigNode node = args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, RoomsSpecs(), args.overrides);
  const std::string where = args.config_path.empty() ? "<defaults>" : args.config_path;
  const DatasetLayout layout = synth::DatasetLayoutFromName(p.at("layout").as_string());
  const imageclef::Edition edition =
      layout == DatasetLayout::kImageClef2012 ? imageclef::Edition::k2012 : imageclef::Edition::k2013;
  std::vector<std::string> seqs;
  for (const Value& v : p.at("sequences").as_list()) seqs.push_back(v.as_string());
  std::vector<std::string> layout_seqs;
  for (const auto& sc : synth::LayoutSequences(layout)) layout_seqs.push_back(sc.name);
  if (seqs.empty()) seqs = layout_seqs;
  for (const auto& s : seqs) {
    if (std::find(layout_seqs.begin(), layout_seqs.end(), s) == layout_seqs.end()) {
      std::string valid;
      for (const auto& v : layout_seqs) valid += " " + v;
      throw ConfigError(StrCat(where, ": sequences: '", s, "' is not a sequence of ",
                               p.at("layout").as_string(), "; expected one of", valid));
    }
  }
  const std::string out = args.out_dir.empty() ? p.at("out").as_string() : args.out_dir;
  for (const auto& [k, v] : p) std::printf("%s=%s\n", k.c_str(), v.ToString().c_str());
  std::fflush(stdout);
  std::vector<std::string> decor_used;
  synth::BuildingOptions building =
      synth::LayoutBuilding(layout, static_cast<uint64_t>(p.at("building_seed").as_int()));
  building.decor_meshes = LoadDecor(p, &decor_used);
  {
    const std::string err = building.Check();
    if (!err.empty()) throw ConfigError(StrCat(where, ": ", err));
  }
  const uint64_t seed = static_cast<uint64_t>(p.at("seed").as_int());
  const imageclef::LayoutPatterns pat = imageclef::DefaultPatterns(edition);
  const int threads = args.threads > 0 ? args.threads : HardwareThreads();
  std::string summary = "sequence,category,frames\n";
  Timer total;
  size_t total_frames = 0;
  for (size_t k = 0; k < seqs.size(); ++k) {
    const synth::SequenceOptions so = MakeSequence(p, layout, seqs[k], k, seed);
    {
      const std::string err = so.Check();
      if (!err.empty()) throw ConfigError(StrCat(where, ": ", err));
    }
    synth::SequenceGenerator gen(building, so);
    const SequenceResult r = WriteSequence(gen, layout, out, pat, p, threads);
    total_frames += r.frames;
    for (const auto& c : synth::LayoutCategories(layout)) {
      const auto it = r.per_label.find(c.label);
      summary += StrCat(seqs[k], ",", c.label, ",", it == r.per_label.end() ? 0 : it->second, "\n");
    }
    std::printf("rooms: %s: %zu frames (%s, %zu triangles) in %.1f s, %.1f frames/s\n", seqs[k].c_str(),
                r.frames, synth::LightingConditionName(so.lighting.condition),
                gen.scene().triangle_count(), r.seconds, r.frames / std::max(1e-9, r.seconds));
    std::fflush(stdout);
  }
  // STYLE 5: the resolved config beside the data (no timings: the folder stays byte-identical).
  WriteFileAtomic((fs::path(out) / "resolved_config.txt").string(),
                  CanonicalSerialise(p) + "decor_meshes_used=" +
                      [&] {
                        std::string s;
                        for (const auto& d : decor_used) s += (s.empty() ? "" : ",") + d;
                        return s;
                      }() +
                      "\n");
  WriteFileAtomic((fs::path(out) / "frames.csv").string(), summary);
  std::printf("rooms: wrote %zu frames to %s in %.1f s\n", total_frames, out.c_str(), total.Seconds());
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"rooms", "synthetic RobotVision@ImageCLEF 2012/2013 RGB-D sequences (configs/datasets/imageclef201*-synth*.yaml)",
     RunRooms}));

// ------------------------------------------------------------------------------- bench rooms

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

void RoomsBench(BenchContext& ctx) {
  KeepFreedMemory();
  const DatasetLayout layout = DatasetLayout::kImageClef2012;
  synth::BuildingOptions b = synth::LayoutBuilding(layout, 1);
  synth::SequenceOptions s;
  s.name = "bench";
  const auto cats = synth::LayoutCategories(layout);
  const auto seqs = synth::LayoutSequences(layout);
  const double scale = ctx.quick ? 0.004 : 0.012;
  for (size_t c = 0; c < cats.size(); ++c)
    s.frames.emplace_back(cats[c].label, synth::ScaleFrames(seqs[0].frames[c], scale, 1));
  Timer t;
  synth::SequenceGenerator gen(b, s);
  ctx.Report("scene_build", t.Millis(), "ms");
  ctx.Report("triangles", static_cast<double>(gen.scene().triangle_count()), "triangles");
  const int threads = std::max(1, ctx.threads);
  // 1) Generation in memory (render + shade + Kinect model), the frames/s figure.
  size_t frames = 0;
  t.Restart();
  double c0 = CpuSeconds();
  gen.Run(threads, [&](const synth::RgbdFrame&) {});
  double wall = t.Seconds(), cpu = CpuSeconds() - c0;
  frames = gen.size();
  ctx.Report(StrCat("rgbd_frames_per_s_", threads, "t"), frames / wall, "frames/s");
  ctx.Report("cpu_ms_per_frame", 1e3 * cpu / frames, "ms");
  // Throughput 2 idle cores would reach (CPU time is not inflated by other processes' load).
  ctx.Report("cpu_bound_frames_per_s_2_cores", 2.0 * frames / cpu, "frames/s");
  // 2) Stages of one frame on one thread.
  {
    const size_t i = gen.size() / 2;
    const int reps = ctx.quick ? 2 : 5;
    synth::RayCaster rc;
    for (const auto& m : gen.scene().meshes) rc.AddMesh(m);
    rc.Commit();
    c0 = CpuSeconds();
    for (int r = 0; r < reps; ++r) rc.Render(s.kinect.camera, gen.poses()[i].T_world_camera, 1);
    const double render = (CpuSeconds() - c0) / reps;
    c0 = CpuSeconds();
    synth::LinearFrame lin;
    for (int r = 0; r < reps; ++r) lin = gen.RenderLinear(i, 1);
    const double linear = (CpuSeconds() - c0) / reps;
    c0 = CpuSeconds();
    synth::RgbdFrame f;
    for (int r = 0; r < reps; ++r) f = gen.Finish(i, lin, 1.0);
    const double finish = (CpuSeconds() - c0) / reps;
    c0 = CpuSeconds();
    for (int r = 0; r < reps; ++r) {
      (void)imageclef::EncodeJpeg(f.rgb, 90);
      (void)imageclef::EncodePng(synth::ColourCodeDepth(f.depth_mm));
      (void)imageclef::EncodePng16(f.depth_mm);
    }
    const double encode = (CpuSeconds() - c0) / reps;
    ctx.Report("cpu_ms_raycast", 1e3 * render, "ms");
    ctx.Report("cpu_ms_shading", 1e3 * (linear - render), "ms");
    ctx.Report("cpu_ms_kinect_model", 1e3 * finish, "ms");
    ctx.Report("cpu_ms_encode_2012_files", 1e3 * encode, "ms");
  }
}

HRIBENCH_REGISTER(RegisterBench({"rooms",
                                 "640x480 RGB-D frames/s of the ImageCLEF-style generator (target >= 30 on 2 cores)",
                                 RoomsBench}));

}  // namespace
}  // namespace hribench::exp
