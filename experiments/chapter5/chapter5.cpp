// "chapter5": thesis section 5.1 — the SBP keypoint detector and descriptor against PCL's ISS3D,
// Harris3D, SHOT, FPFH and Spin Images on Tombari-style benchmark datasets (issue 4).
//
// One job = one (dataset, noise level, scale, method). `params.method` names the task and the
// algorithm:
//   det_sbp        SBP detector variant (b) (grid, real time): r_abs / r_rel (Eq. 5.7-5.8) of
//                  `params.sbp.rule`, plus every rule of `params.sbp.rules` from the same cached
//                  U_T patterns (Table 5.1, Fig. 5.6).
//   det_sbp_frame  SBP detector variant (a) (RF at every point): its repeatability, its agreement
//                  with variant (b) within eps (Fig. 5.5) and its time per cloud size (Fig. 5.3).
//   det_iss        PCL ISS3D; det_harris PCL Harris3D (refine off).
//   desc_sbp, desc_shot, desc_fpfh, desc_si
//                  descriptor matching (5.1.4.2): `params.desc.points` random scene points per
//                  scene with a ground-truth model point within eps, their model points, nearest /
//                  second-nearest model descriptor, 1-precision vs recall over the ratio
//                  threshold (Eq. 5.10-5.12) and its AUC, time per correspondence.
// Support radius R = scale x mr for SBP and all descriptors. ISS (salient 6 mr, non-max 4 mr) and
// Harris3D (6 mr) use fixed radii by default (issue 4), so their detections are shared by every
// scale of a sweep; `params.iss.follow_scale` / `params.harris.follow_scale` make them follow the
// scale instead (x 1 and x 2/3, and x 1).
// Every expensive intermediate is a stage: U_T patterns, keypoints, normals, descriptors (keyed by
// the cloud's content hash), so a sweep over selection rules or a rerun recomputes nothing.
// Timings (Figures 5.3, 5.8, 5.11, 5.13, 5.16) go to plots only, never to tables (they would break
// byte-identical reruns); a stage's time is the time of its original computation.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "core/cloud/benchmark.h"
#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/eval/matching.h"
#include "core/eval/repeatability.h"
#include "core/eval/sanity.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/pcl_detectors.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter5/dataset_layout.h"
#include "experiments/harness/artifact_codec.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
using json = nlohmann::json;
using Eigen::Vector3f;

const std::vector<std::string> kMethods = {"det_sbp",  "det_sbp_frame", "det_iss",   "det_harris",
                                           "desc_sbp", "desc_shot",     "desc_fpfh", "desc_si"};

// ---- byte serialisation of stage artifacts ------------------------------------------------------
// Stage artifacts: the shared codec, its errors labelled with this experiment's name.
using Writer = ArtifactWriter;
class Reader : public ArtifactReader {
 public:
  explicit Reader(const std::string& s) : ArtifactReader(s, "chapter5") {}
};

std::string CloudHash(const std::vector<Vector3f>& pts) {
  Sha256 h;
  h.Update(pts.data(), pts.size() * sizeof(Vector3f));
  return h.HexDigest();
}
std::string IndicesHash(const std::vector<int>& idx) {
  Sha256 h;
  h.Update(idx.data(), idx.size() * sizeof(int));
  return h.HexDigest();
}

// A cloud the job works on: its points, faces and viewpoint (for normal orientation, issue 12:
// faces when there are any, else towards the viewpoint) and content hash.
struct Cloud {
  const std::vector<Vector3f>* points = nullptr;
  const std::vector<Eigen::Vector3i>* faces = nullptr;
  std::string hash;
  Vector3f viewpoint = Vector3f::Zero();
  const std::vector<Vector3f>* file_normals = nullptr;  // orient like these when no faces
};
Cloud SceneCloud(const cloud::BenchmarkScene& s, const std::string& hash) {
  return {&s.cloud.points, &s.faces, hash, s.viewpoint, &s.cloud.normals};
}
Cloud ModelCloud(const cloud::BenchmarkModel& m, const std::string& hash) {
  return {&m.mesh.vertices, &m.mesh.faces, hash, m.viewpoint, &m.normals};
}

// ---- the experiment -----------------------------------------------------------------------------
class Chapter5 : public Experiment {
 public:
  std::string name() const override { return "chapter5"; }
  std::string description() const override {
    return "Thesis 5.1: SBP keypoint detector and descriptor vs ISS3D, Harris3D, SHOT, FPFH, SI";
  }

  std::vector<ParamSpec> params() const override {
    Value::List rules;
    for (const char* r : {"F5", "F10", "F20", "F30", "m20", "m26", "m32", "m38", "m44", "N10",
                          "N20", "N26", "N30", "N32", "N40", "M100", "M300", "M1000"})
      rules.push_back(r);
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
    add("dataset.root", ParamType::kString, Value(), {}, {},
        "folder of one benchmark dataset (index.json + models/scenes/gt/configs), "
        "e.g. data/tombari/random_views; with dataset.layout.mode=patterns the folder the "
        "patterns are relative to (a copy of the real benchmark: configs/datasets/tombari-real*)");
    s.back().is_path = true;
    add("dataset.name", ParamType::kString, Value(""), {}, {},
        "dataset label in tables; empty: from the root's last folder (random_views -> Random "
        "Views, the thesis's Table 5.1 names)");
    add("dataset.noise_mr", ParamType::kReal, Value(-1.0), -1.0, 100.0,
        "load only scenes of this noise level (sigma in mr); -1: all levels. A dataset with a "
        "single other level (Kinect) is loaded whole");
    add("dataset.max_scenes", ParamType::kInt, Value(0), 0, 1e9, "0: all scenes, else the first N");
    // dataset.layout.*: where the files are (cloud::BenchmarkLayoutFields).
    for (ParamSpec& p : BenchmarkLayoutParams()) s.push_back(std::move(p));
    {
      ParamSpec p;
      p.key = "params.method";
      p.type = ParamType::kEnum;
      p.default_value = Value("det_sbp");
      p.choices = kMethods;
      p.doc = "task_algorithm: det_{sbp,sbp_frame,iss,harris} or desc_{sbp,shot,fpfh,si}";
      s.push_back(p);
    }
    add("params.scale", ParamType::kReal, Value(6.0), 1.0, 100.0,
        "support radius R in mesh resolutions (thesis 5.1.4: the scale)");
    add("params.sbp.rule", ParamType::kString, Value("N30"), {}, {},
        "selection rule of the SBP detector in comparisons (thesis: N30, Table 5.1)");
    add("params.sbp.rules", ParamType::kStringList, Value(rules), {}, {},
        "selection rules evaluated by det_sbp jobs for Table 5.1 / Fig. 5.6 (Fn, mn, Nn, Mm)");
    add("params.sbp.min_neighbours", ParamType::kInt, Value(5), 3, 1000,
        "minimum neighbours for a valid SBP (issue 4: 5)");
    add("params.eval.visibility_mr", ParamType::kReal, Value(2.0), 0.1, 100.0,
        "a model keypoint is visible if a scene point is this close (mr) after the ground truth");
    add("params.eval.eps_mr", ParamType::kReal, Value(2.0), 0.1, 100.0,
        "repeatability / correct-match threshold eps (mr; thesis 2 mr)");
    add("params.iss.follow_scale", ParamType::kBool, Value(false), {}, {},
        "ISS radii follow the scale (salient = scale, non-max = 2/3 scale); default false: the "
        "fixed salient_mr / nonmax_mr of issue 4 (6 / 4 mr), one detection shared by all scales");
    add("params.iss.salient_mr", ParamType::kReal, Value(6.0), 0.1, 100.0,
        "ISS salient radius (mr) when follow_scale is false");
    add("params.iss.nonmax_mr", ParamType::kReal, Value(4.0), 0.1, 100.0,
        "ISS non-maximum radius (mr) when follow_scale is false");
    add("params.iss.gamma_21", ParamType::kReal, Value(0.975), 0.0, 1.0, "ISS lambda2/lambda1");
    add("params.iss.gamma_32", ParamType::kReal, Value(0.975), 0.0, 1.0, "ISS lambda3/lambda2");
    add("params.iss.min_neighbours", ParamType::kInt, Value(5), 1, 1000, "ISS min neighbours");
    add("params.harris.follow_scale", ParamType::kBool, Value(false), {}, {},
        "Harris3D radius = scale; default false: the fixed harris.radius_mr (6 mr)");
    add("params.harris.radius_mr", ParamType::kReal, Value(6.0), 0.1, 100.0,
        "Harris3D radius (mr) when follow_scale is false");
    add("params.harris.threshold", ParamType::kReal, Value(0.0), 0.0, 1e9,
        "Harris3D minimum response (PCL default 0)");
    add("params.normals.radius_mr", ParamType::kReal, Value(5.0), 0.5, 100.0,
        "PCA normal radius (mr) for SHOT/FPFH/SI");
    add("params.desc.points", ParamType::kInt, Value(1000), 1, 1e7,
        "random scene points per scene for descriptor matching (thesis: 1000)");
    add("params.desc.seed", ParamType::kInt, Value(1), 0, 1e15,
        "seed of the scene point sample (shared by all descriptors for a fair comparison)");
    return s;
  }

  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;

 private:
  json RunDetector(JobContext& ctx, const cloud::BenchmarkDataset& ds, const std::string& method,
                   double mr) const;
  json RunDescriptor(JobContext& ctx, const cloud::BenchmarkDataset& ds, const std::string& method,
                     double mr) const;
};

// ---- stages -------------------------------------------------------------------------------------

// U_T candidates of an SBP detector variant on one cloud.
k3::SbpCandidates StageCandidates(JobContext& ctx, const Cloud& c, k3::SbpDetectorVariant v,
                                  double R, int min_nb, double* seconds) {
  StageSpec spec{"sbp_candidates",
                 {{"variant", Value(k3::SbpDetectorVariantName(v))},
                  {"radius", Value(R)},
                  {"min_neighbours", Value(min_nb)}},
                 {c.hash},
                 "1"};
  const Artifact a = ctx.Stage(spec, [&] {
    k3::SbpDetectorOptions o;
    o.variant = v;
    o.radius = R;
    o.min_neighbours = min_nb;
    o.threads = 1;  // timing per point is reported; jobs run in parallel instead
    Timer t;
    const k3::SbpCandidates cand = k3::ComputeSbpCandidates(*c.points, o);
    Writer w;
    w.Pod<double>(t.Seconds());
    w.Vec(cand.point);
    w.Vec(cand.u);
    return std::move(w).str();
  });
  Reader r(a.data);
  *seconds = r.Pod<double>();
  k3::SbpCandidates cand;
  cand.point = r.Vec<int>();
  cand.u = r.Vec<uint8_t>();
  return cand;
}

// Keypoints (sorted cloud indices) of ISS3D or Harris3D on one cloud.
std::vector<int> StagePclKeypoints(JobContext& ctx, const Cloud& c, const std::string& method,
                                   double mr, double scale, double* seconds) {
  ParamMap p;
  k3::IssOptions iss;
  k3::Harris3dOptions harris;
  if (method == "det_iss") {
    const bool follow = ctx.Bool("params.iss.follow_scale");
    iss.salient_radius = (follow ? scale : ctx.Real("params.iss.salient_mr")) * mr;
    iss.non_max_radius = (follow ? scale * 2.0 / 3.0 : ctx.Real("params.iss.nonmax_mr")) * mr;
    iss.gamma_21 = ctx.Real("params.iss.gamma_21");
    iss.gamma_32 = ctx.Real("params.iss.gamma_32");
    iss.min_neighbours = static_cast<int>(ctx.Int("params.iss.min_neighbours"));
    p = {{"salient", Value(iss.salient_radius)},
         {"nonmax", Value(iss.non_max_radius)},
         {"g21", Value(iss.gamma_21)},
         {"g32", Value(iss.gamma_32)},
         {"min_nb", Value(iss.min_neighbours)}};
  } else {
    const bool follow = ctx.Bool("params.harris.follow_scale");
    harris.radius = (follow ? scale : ctx.Real("params.harris.radius_mr")) * mr;
    harris.threshold = ctx.Real("params.harris.threshold");
    p = {{"radius", Value(harris.radius)}, {"threshold", Value(harris.threshold)}};
  }
  StageSpec spec{method == "det_iss" ? "iss3d_keypoints" : "harris3d_keypoints", p, {c.hash}, "1"};
  const Artifact a = ctx.Stage(spec, [&] {
    Timer t;
    const std::vector<int> kp = method == "det_iss" ? k3::DetectIss3d(*c.points, iss)
                                                    : k3::DetectHarris3d(*c.points, harris);
    Writer w;
    w.Pod<double>(t.Seconds());
    w.Vec(kp);
    return std::move(w).str();
  });
  Reader r(a.data);
  *seconds = r.Pod<double>();
  return r.Vec<int>();
}

// PCA normals (PCL) oriented like the mesh's area-weighted face normals when the cloud has faces,
// else towards the cloud's viewpoint (its sensor: the camera of a view in camera frame, a PCD's
// VIEWPOINT, a Stanford scanner, dataset.layout.viewpoint; cloud::NormalOrientation).
std::vector<Vector3f> StageNormals(JobContext& ctx, const Cloud& c, double radius) {
  const bool faces = c.faces && !c.faces->empty();
  StageSpec spec{"normals", {{"radius", Value(radius)}}, {c.hash}, "1"};
  const bool by_file = !faces && c.file_normals && !c.file_normals->empty();
  if (faces) {
    spec.input_hashes.push_back(StrCat("faces", c.faces->size()));
  } else if (by_file) {
    Sha256 h;
    h.Update(c.file_normals->data(), c.file_normals->size() * sizeof(Vector3f));
    spec.input_hashes.push_back("file_normals:" + h.HexDigest());
    spec.code_version = "2";
  } else {  // the viewpoint is part of the key (a cloud re-oriented is another artifact)
    spec.params["viewpoint"] = Value(Value::List{Value(static_cast<double>(c.viewpoint.x())),
                                                 Value(static_cast<double>(c.viewpoint.y())),
                                                 Value(static_cast<double>(c.viewpoint.z()))});
    spec.code_version = "2";
  }
  const Artifact a = ctx.Stage(spec, [&] {
    const std::vector<Vector3f> n = f3::ComputeOrientedNormals(
        *c.points, c.faces ? *c.faces : std::vector<Eigen::Vector3i>{}, {radius, c.viewpoint},
        by_file ? *c.file_normals : std::vector<Vector3f>{});
    Writer w;
    w.Vec(n);
    return std::move(w).str();
  });
  Reader r(a.data);
  return r.Vec<Vector3f>();
}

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
  StageSpec spec{"data_sanity",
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
                 "1"};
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

// Descriptors at cloud indices: SBP codes (bits in `codes`) or PCL real descriptors (`real`).
struct Descriptors {
  std::vector<uint64_t> codes;
  f3::RealDescriptors real;
  std::vector<uint8_t> valid;
  double seconds = 0.0;
};

Descriptors StageDescriptors(JobContext& ctx, const Cloud& c, const std::vector<int>& idx,
                             const std::string& method, double R, double normal_radius,
                             int min_nb) {
  std::vector<Vector3f> normals;  // PCL descriptors only; a stage of its own (not nested)
  if (method != "desc_sbp") normals = StageNormals(ctx, c, normal_radius);
  StageSpec spec{"descriptors",
                 {{"method", Value(method)}, {"radius", Value(R)}, {"min_nb", Value(min_nb)}},
                 {c.hash, IndicesHash(idx)},
                 "1"};
  if (method != "desc_sbp") spec.params["normal_radius"] = Value(normal_radius);
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    if (method == "desc_sbp") {
      Timer t;
      const f3::VoxelIndex index(*c.points, {R});
      std::vector<Vector3f> q;
      q.reserve(idx.size());
      for (int i : idx) q.push_back((*c.points)[i]);
      f3::SbpOptions o;
      o.radius = R;
      o.min_neighbours = min_nb;
      const auto res = f3::ComputeSbpBatch(*c.points, index, q, o, 1);
      const double secs = t.Seconds();
      std::vector<uint64_t> bits;
      std::vector<uint8_t> valid;
      for (const auto& code : res.codes) {
        bits.push_back(code.bits);
        valid.push_back(code.valid);
      }
      w.Pod<double>(secs);
      w.Vec(bits);
      w.Vec(valid);
    } else {
      f3::PclDescriptorOptions o;
      o.type = f3::ParsePclDescriptorType(method.substr(5));
      o.radius = R;
      Timer t;
      const f3::RealDescriptors d = f3::ComputePclDescriptors(*c.points, normals, idx, o);
      w.Pod<double>(t.Seconds());
      w.Pod<int32_t>(d.length);
      w.Vec(d.data);
      w.Vec(d.valid);
    }
    return std::move(w).str();
  });
  Reader r(a.data);
  Descriptors d;
  d.seconds = r.Pod<double>();
  if (method == "desc_sbp") {
    d.codes = r.Vec<uint64_t>();
    d.valid = r.Vec<uint8_t>();
  } else {
    d.real.length = r.Pod<int32_t>();
    d.real.data = r.Vec<float>();
    d.real.valid = r.Vec<uint8_t>();
    d.valid = d.real.valid;
  }
  return d;
}

// ---- jobs ---------------------------------------------------------------------------------------

// Loads the dataset's scenes of the job's noise level. A dataset not organised by noise levels
// (its index lists no noise_levels_mr, e.g. Kinect: per-scene sensor noise), or recorded at a
// single other level, is loaded whole; its results carry the scenes' mean level (2 decimals), and
// aggregation keeps one result per (dataset, level, scale, method). A pattern layout (a copy of
// the real benchmark, dataset.layout.mode=patterns) has no index: it is filtered by level, and a
// dataset found at a single other level (real sensor data, dataset.layout.noise_mr) is loaded
// whole the same way.
cloud::BenchmarkDataset LoadDataset(const JobContext& ctx, double* actual_noise) {
  cloud::BenchmarkLayout layout;
  layout.root = ctx.Str("dataset.root");
  layout.name = layout.root;
  ApplyBenchmarkLayoutParams(ctx.params(), &layout);
  const double noise = ctx.Real("dataset.noise_mr");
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
  layout.max_scenes = static_cast<size_t>(ctx.Int("dataset.max_scenes"));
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

// Thesis-style dataset label ("Random Views") from the index's name ("random_views").
std::string DatasetLabel(const std::string& name) {
  std::string out;
  bool up = true;
  for (char c : name) {
    if (c == '_' || c == '-' || c == ' ') {
      out += ' ';
      up = true;
    } else {
      out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      up = false;
    }
  }
  return out;
}

std::vector<Vector3f> Gather(const std::vector<Vector3f>& pts, const std::vector<int>& idx) {
  std::vector<Vector3f> out;
  out.reserve(idx.size());
  for (int i : idx) out.push_back(pts[i]);
  return out;
}

json Chapter5::RunJob(JobContext& ctx) const {
  const std::string method = ctx.Str("params.method");
  double noise = 0;
  const cloud::BenchmarkDataset ds = LoadDataset(ctx, &noise);
  ctx.Log(ds.Summary());
  for (const auto& sc : ds.scenes) {
    std::string line =
        StrCat("scene ", sc.name, " noise ", sc.noise_mr, ": ", sc.cloud.size(), " points;");
    for (const auto& inst : sc.instances)
      line += StrCat(" ", inst.model, " overlap ", inst.overlap);
    ctx.Log(line);
  }
  const double mr = ds.mesh_resolution;
  // Data sanity first (issue 12): every (scene, instance), before any detector or descriptor.
  json sanity = json::array();
  {
    const double normal_radius = ctx.Real("params.normals.radius_mr") * mr;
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
  }
  json out = method.rfind("det_", 0) == 0 ? RunDetector(ctx, ds, method, mr)
                                          : RunDescriptor(ctx, ds, method, mr);
  out["sanity"] = std::move(sanity);
  out["normal_orientation"] = NormalRules(ds);
  out["resolution_used"] = ds.ResolutionUsed();
  out["method"] = method;
  std::string root = ctx.Str("dataset.root");
  while (!root.empty() && root.back() == '/') root.pop_back();
  out["dataset"] = ctx.Str("dataset.name").empty()
                       ? DatasetLabel(root.substr(root.find_last_of('/') + 1))
                       : ctx.Str("dataset.name");
  out["noise_mr"] = noise;
  out["scale"] = ctx.Real("params.scale");
  out["mesh_resolution"] = mr;
  out["scenes"] = ds.scenes.size();
  return out;
}

json Chapter5::RunDetector(JobContext& ctx, const cloud::BenchmarkDataset& ds,
                           const std::string& method, double mr) const {
  const double scale = ctx.Real("params.scale");
  const double R = scale * mr;
  const int min_nb = static_cast<int>(ctx.Int("params.sbp.min_neighbours"));
  auto parse = [](const char* key, const std::string& text) {
    try {
      return k3::ParseSelectionRule(text);
    } catch (const Error& e) {
      throw Error(StrCat(key, ": ", e.what()));
    }
  };
  const k3::SelectionRule main_rule = parse("params.sbp.rule", ctx.Str("params.sbp.rule"));
  std::vector<k3::SelectionRule> rules;
  if (method == "det_sbp")
    for (const auto& r : ctx.StrList("params.sbp.rules"))
      rules.push_back(parse("params.sbp.rules", r));
  eval::RepeatabilityOptions ro;
  ro.mesh_resolution = mr;
  ro.visibility_radius_mr = ctx.Real("params.eval.visibility_mr");
  ro.eps_mr = ctx.Real("params.eval.eps_mr");

  // Keypoints of a cloud under the job's method and a rule; candidates cached per cloud.
  struct Detected {
    k3::SbpCandidates cand;  // SBP only
    std::vector<int> kp;     // main keypoints
    double seconds = 0;
  };
  auto detect = [&](const Cloud& c) {
    Detected d;
    if (method == "det_sbp" || method == "det_sbp_frame") {
      d.cand = StageCandidates(
          ctx, c,
          method == "det_sbp" ? k3::SbpDetectorVariant::kGrid : k3::SbpDetectorVariant::kFrame, R,
          min_nb, &d.seconds);
      d.kp = k3::SelectSbpKeypoints(d.cand, main_rule);
    } else {
      d.kp = StagePclKeypoints(ctx, c, method, mr, scale, &d.seconds);
    }
    return d;
  };

  std::vector<std::string> model_hash(ds.models.size());
  std::vector<std::unique_ptr<Detected>> model_det(ds.models.size());
  auto model = [&](int m) -> const Detected& {
    if (!model_det[m]) {
      model_hash[m] = CloudHash(ds.models[m].mesh.vertices);
      model_det[m] = std::make_unique<Detected>(detect(ModelCloud(ds.models[m], model_hash[m])));
    }
    return *model_det[m];
  };

  double sum_rabs = 0, sum_rrel = 0, sum_scene_kp = 0, scene_seconds = 0, scene_points = 0;
  size_t pairs = 0, pairs_rel = 0;
  std::vector<double> rule_rabs(rules.size(), 0), rule_rrel(rules.size(), 0);
  std::vector<size_t> rule_rel_n(rules.size(), 0);
  double agree_sum = 0;
  size_t agree_n = 0;
  json cloud_times = json::array();
  std::vector<std::vector<std::vector<int>>> model_rule_kp(ds.models.size());  // [model][rule]
  for (const auto& scene : ds.scenes) {
    const std::string sh = CloudHash(scene.cloud.points);
    const Cloud sc = SceneCloud(scene, sh);
    const Detected sd = detect(sc);
    scene_seconds += sd.seconds;
    scene_points += static_cast<double>(scene.cloud.size());
    sum_scene_kp += static_cast<double>(sd.kp.size());
    cloud_times.push_back({scene.cloud.size(), sd.seconds});
    const auto scene_kp_pos = Gather(scene.cloud.points, sd.kp);
    const cloud::KdTree scene_tree(scene.cloud.points);
    std::vector<std::vector<Vector3f>> scene_rule_kp;
    for (const auto& rule : rules)
      scene_rule_kp.push_back(Gather(scene.cloud.points, k3::SelectSbpKeypoints(sd.cand, rule)));
    for (const auto& inst : scene.instances) {
      auto& mk = model_rule_kp[inst.model_index];
      if (!mk.empty() || rules.empty()) continue;
      const Detected& md = model(inst.model_index);
      for (const auto& rule : rules) mk.push_back(k3::SelectSbpKeypoints(md.cand, rule));
    }
    if (method == "det_sbp_frame") {
      // Fig. 5.5: keypoints of (a) matched by keypoints of (b) within eps, same rule.
      double sec_b = 0;
      const auto cand_b =
          StageCandidates(ctx, sc, k3::SbpDetectorVariant::kGrid, R, min_nb, &sec_b);
      const auto kp_b = Gather(scene.cloud.points, k3::SelectSbpKeypoints(cand_b, main_rule));
      const double a = eval::KeypointAgreement(scene_kp_pos, kp_b, ro.eps_mr * mr);
      if (std::isfinite(a)) {
        agree_sum += a;
        ++agree_n;
      }
    }
    for (const auto& inst : scene.instances) {
      const Detected& md = model(inst.model_index);
      const auto& mv = ds.models[inst.model_index].mesh.vertices;
      const auto r = eval::ComputeRepeatability(Gather(mv, md.kp), scene_tree, scene_kp_pos,
                                                inst.T_scene_model, ro);
      ++pairs;
      sum_rabs += r.absolute();
      if (std::isfinite(r.relative())) {
        sum_rrel += r.relative();
        ++pairs_rel;
      }
      for (size_t k = 0; k < rules.size(); ++k) {
        const auto rk =
            eval::ComputeRepeatability(Gather(mv, model_rule_kp[inst.model_index][k]), scene_tree,
                                       scene_rule_kp[k], inst.T_scene_model, ro);
        rule_rabs[k] += rk.absolute();
        if (std::isfinite(rk.relative())) {
          rule_rrel[k] += rk.relative();
          ++rule_rel_n[k];
        }
      }
    }
  }
  // A mean over no pairs is undefined: JSON null (what aggregation reads as "no value"), never a
  // NaN, which the runner rejects as a broken result.
  auto mean_or_null = [](double sum, size_t n) { return n ? json(sum / n) : json(nullptr); };
  json out;
  out["kind"] = "detector";
  out["pairs"] = pairs;
  out["rabs"] = pairs ? sum_rabs / pairs : 0.0;
  out["rrel"] = mean_or_null(sum_rrel, pairs_rel);
  out["scene_keypoints_mean"] = sum_scene_kp / static_cast<double>(ds.scenes.size());
  out["visibility_radius_mr"] = ro.visibility_radius_mr;
  out["eps_mr"] = ro.eps_mr;
  out["rule"] = main_rule.ToString();
  // Timing: for plots only.
  out["time_per_point_us"] = scene_points > 0 ? scene_seconds / scene_points * 1e6 : 0.0;
  out["cloud_times"] = cloud_times;
  if (method == "det_sbp_frame") out["agreement_b_vs_a"] = mean_or_null(agree_sum, agree_n);
  json rj = json::array();
  for (size_t k = 0; k < rules.size(); ++k)
    rj.push_back({{"rule", rules[k].ToString()},
                  {"rabs", pairs ? rule_rabs[k] / pairs : 0.0},
                  {"rrel", mean_or_null(rule_rrel[k], rule_rel_n[k])}});
  out["rules"] = rj;
  ctx.Log(StrCat(method, ": ", pairs, " pairs, rabs ", out["rabs"].get<double>(), ", rrel ",
                 pairs_rel ? sum_rrel / pairs_rel : std::nan("")));
  return out;
}

json Chapter5::RunDescriptor(JobContext& ctx, const cloud::BenchmarkDataset& ds,
                             const std::string& method, double mr) const {
  const double scale = ctx.Real("params.scale");
  const double R = scale * mr;
  const double eps = ctx.Real("params.eval.eps_mr") * mr;
  const double normal_radius = ctx.Real("params.normals.radius_mr") * mr;
  const int min_nb = static_cast<int>(ctx.Int("params.sbp.min_neighbours"));
  const size_t n_points = static_cast<size_t>(ctx.Int("params.desc.points"));
  const uint64_t seed = static_cast<uint64_t>(ctx.Int("params.desc.seed"));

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

  // Pass 1: per scene, the sampled scene points and their ground-truth (instance, model vertex);
  // per model, the union of the vertices any scene needs.
  struct Sample {
    std::vector<int> scene_idx;           // sampled scene points, sorted
    std::vector<std::pair<int, int>> gt;  // their (instance, model vertex)
  };
  std::vector<Sample> samples(ds.scenes.size());
  std::vector<std::vector<int>> model_need(ds.models.size());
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

// ---- aggregation --------------------------------------------------------------------------------

Plot MakePlot(std::string name, std::string title, std::string xlabel, std::string ylabel) {
  Plot p;
  p.name = std::move(name);
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  return p;
}

std::string Slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(c) : '_';
  return o;
}
double J(const json& j, const char* k) {
  if (!j.contains(k) || j[k].is_null()) return std::nan("");
  return j[k].get<double>();
}
std::string MethodLabel(const std::string& m) {
  static const std::map<std::string, std::string> names = {
      {"det_sbp", "SBP"},    {"det_sbp_frame", "SBP (RF)"},
      {"det_iss", "ISS"},    {"det_harris", "Harris3D"},
      {"desc_sbp", "SBP"},   {"desc_shot", "SHOT"},
      {"desc_fpfh", "FPFH"}, {"desc_si", "SI"}};
  auto it = names.find(m);
  return it == names.end() ? m : it->second;
}
// Figure numbers of the thesis by dataset: repeatability, detector time, PR, descriptor time.
struct FigNums {
  const char *rep, *det_time, *pr, *desc_time;
};
FigNums FiguresFor(const std::string& dataset) {
  const std::string s = Slug(dataset);
  if (s.find("random") != std::string::npos) return {"5_7", "5_8", "5_12", "5_13"};
  if (s.find("retrieval") != std::string::npos) return {"5_9", "5_11", "5_14", "5_16"};
  return {"5_10", "5_11", "5_15", "5_16"};
}

AggregateOutput Chapter5::Aggregate(const std::vector<JobOutcome>& jobs) const {
  AggregateOutput out;
  std::vector<const json*> det, desc;
  size_t failed = 0;
  std::set<std::string> seen;  // (dataset, actual noise, scale, method): first job wins
  for (const auto& j : jobs) {
    if (!j.ok) {
      ++failed;
      continue;
    }
    const std::string key =
        StrCat(j.result["dataset"].get<std::string>(), "|", J(j.result, "noise_mr"), "|",
               J(j.result, "scale"), "|", j.result["method"].get<std::string>());
    if (!seen.insert(key).second) continue;
    (j.result.value("kind", "") == "detector" ? det : desc).push_back(&j.result);
  }
  std::vector<std::string> datasets;
  for (const auto* r : det)
    if (std::find(datasets.begin(), datasets.end(), (*r)["dataset"]) == datasets.end())
      datasets.push_back((*r)["dataset"]);
  for (const auto* r : desc)
    if (std::find(datasets.begin(), datasets.end(), (*r)["dataset"]) == datasets.end())
      datasets.push_back((*r)["dataset"]);

  // Data sanity (issue 12): one summary row per (dataset, noise level), the flagged instances in
  // detail, a loud finding per dataset with flags. Claims measured on a dataset where at least
  // kSanityGate of the instances are flagged are "not checked" (their numbers would be a verdict
  // about broken data); below that they carry a caveat.
  constexpr double kSanityGate = 0.2;
  std::map<std::string, std::pair<size_t, size_t>> sanity_by_dataset;  // (flagged, instances)
  std::vector<std::string> sanity_warnings;
  {
    Table sum;
    sum.name = "table_5_data_sanity";
    sum.title =
        "Data sanity per dataset and noise level: does each scene agree with its models "
        "placed by the ground truth?";
    sum.notes =
        "Per (scene, model instance), before any detector or descriptor runs: median "
        "distance of the scene points in the placed model's box to the nearest model "
        "point (mr), over the points with a model point within 3 mr (the overlapping "
        "part), overlap (model points with a scene point within 3 mr) and normal "
        "agreement (scene vs rotated model normal, dot > 0, at correspondences within "
        "1 mr; the normals the descriptors use). Flagged: median > 1 mr or agreement < "
        "80%. normals: the rule that oriented them (faces; towards a PCD VIEWPOINT, the "
        "Stanford scanner, dataset.layout.viewpoint, or the origin).";
    sum.columns = {{"dataset", "dataset", 0, ""},
                   {"noise_mr", "noise", 2, "mr"},
                   {"instances", "instances", 0, ""},
                   {"flagged", "flagged", 0, ""},
                   {"median_distance_mr", "median distance (median)", 3, "mr"},
                   {"max_median_distance_mr", "median distance (max)", 3, "mr"},
                   {"overlap", "overlap (median)", 3, ""},
                   {"normal_agreement", "normal agreement (median)", 3, ""},
                   {"min_normal_agreement", "normal agreement (min)", 3, ""},
                   {"normals", "normals", 0, ""},
                   {"resolution", "mr convention", 0, ""}};
    Table bad;
    bad.name = "table_5_data_sanity_flagged";
    bad.title = "Data sanity: flagged instances (first 40 per dataset)";
    bad.notes = "Instances that failed the data sanity check, with the reason.";
    bad.columns = {{"dataset", "dataset", 0, ""},
                   {"noise_mr", "noise", 2, "mr"},
                   {"scene", "scene", 0, ""},
                   {"model", "model", 0, ""},
                   {"median_distance_mr", "median distance", 3, "mr"},
                   {"overlap", "overlap", 3, ""},
                   {"normal_agreement", "normal agreement", 3, ""},
                   {"reason", "reason", 0, ""}};
    std::set<std::string> done;
    auto median = [](std::vector<double> v) {
      if (v.empty()) return std::nan("");
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::map<std::string, size_t> bad_rows;
    for (const auto* list : {&det, &desc})
      for (const json* r : *list) {
        if (!r->contains("sanity")) continue;
        const std::string d = (*r)["dataset"].get<std::string>();
        const std::string key = StrCat(d, "|", J(*r, "noise_mr"));
        if (!done.insert(key).second) continue;
        std::vector<double> med, ov, agr;
        size_t flagged = 0;
        for (const json& row : (*r)["sanity"]) {
          med.push_back(J(row, "median_distance_mr"));
          ov.push_back(J(row, "overlap"));
          if (row["correspondences"].get<int64_t>() > 0) agr.push_back(J(row, "normal_agreement"));
          if (!row["flagged"].get<bool>()) continue;
          ++flagged;
          if (bad_rows[d]++ < 40)
            bad.AddRow({d, J(*r, "noise_mr"), row["scene"].get<std::string>(),
                        row["model"].get<std::string>(), J(row, "median_distance_mr"),
                        J(row, "overlap"), J(row, "normal_agreement"),
                        row["reason"].get<std::string>()});
        }
        const size_t n = (*r)["sanity"].size();
        sum.AddRow({d, J(*r, "noise_mr"), static_cast<int64_t>(n), static_cast<int64_t>(flagged),
                    median(med),
                    med.empty() ? std::nan("") : *std::max_element(med.begin(), med.end()),
                    median(ov), median(agr),
                    agr.empty() ? std::nan("") : *std::min_element(agr.begin(), agr.end()),
                    r->value("normal_orientation", ""), r->value("resolution_used", "")});
        auto& acc = sanity_by_dataset[d];
        acc.first += flagged;
        acc.second += n;
      }
    if (!sum.rows.empty()) out.tables.push_back(sum);
    if (!bad.rows.empty()) out.tables.push_back(bad);
    for (const auto& [d, acc] : sanity_by_dataset) {
      if (acc.first == 0) continue;
      sanity_warnings.push_back(StrCat(
          "**WARNING: data sanity failed on ", d, "**: ", acc.first, " of ", acc.second,
          " (scene, model) instances disagree with their ground truth (median distance > 1 mr or "
          "normal agreement < 80%; table_5_data_sanity_flagged). ",
          static_cast<double>(acc.first) >= kSanityGate * static_cast<double>(acc.second)
              ? "Claims measured on this dataset are not checked."
              : "Claims measured on it carry this caveat."));
    }
  }
  // "not checked" reason when a claim's data failed the sanity gate, else "" (and a caveat).
  auto sanity_gate = [&](const std::vector<const json*>& rs, std::string* caveat) {
    std::set<std::string> ds_names;
    for (const auto* r : rs) ds_names.insert((*r)["dataset"].get<std::string>());
    std::string gate, flagged;
    for (const auto& d : ds_names) {
      const auto it = sanity_by_dataset.find(d);
      if (it == sanity_by_dataset.end() || it->second.first == 0) continue;
      const double frac =
          static_cast<double>(it->second.first) / static_cast<double>(it->second.second);
      const std::string what =
          StrCat(d, ": ", it->second.first, " of ", it->second.second, " instances flagged");
      if (frac >= kSanityGate)
        gate += (gate.empty() ? "" : "; ") + what;
      else
        flagged += (flagged.empty() ? "" : ", ") + what;
    }
    if (caveat && !flagged.empty()) *caveat += "; caveat: data sanity, " + flagged;
    return gate.empty() ? gate : "not checked: data sanity failed (" + gate + ")";
  };

  // Table: repeatability per configuration.
  Table rep;
  rep.name = "table_5_repeatability";
  rep.title = "Keypoint repeatability (Eq. 5.7-5.8) by dataset, noise, scale and detector";
  rep.notes =
      "rabs = mean repeatable keypoints per model-scene pair; rrel = mean over pairs with "
      "visible keypoints; visibility and eps radii in mr as recorded; SBP = variant (b) "
      "with the rule shown.";
  rep.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "detector", 0, ""},
                 {"rule", "rule", 0, ""},
                 {"pairs", "pairs", 0, ""},
                 {"scene_keypoints", "scene keypoints", 1, ""},
                 {"rabs", "r_abs", 2, ""},
                 {"rrel", "r_rel", 4, ""}};
  for (const auto* r : det) {
    const std::string m = (*r)["method"];
    rep.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel(m), m.rfind("det_sbp", 0) == 0 ? (*r)["rule"].get<std::string>() : "",
                (*r)["pairs"].get<int64_t>(), J(*r, "scene_keypoints_mean"), J(*r, "rabs"),
                J(*r, "rrel")});
  }
  if (!rep.rows.empty()) out.tables.push_back(rep);

  // Table 5.1 and Fig. 5.6: rules per dataset, averaged over the dataset's det_sbp jobs.
  Table all;
  all.name = "table_5_1_all_configurations";
  all.title = "SBP selection rules: mean r_abs, r_rel, normalised values and rscore (Eq. 5.9)";
  all.notes =
      "Normalisation (min-max) over all rules of a dataset; values averaged over the "
      "dataset's noise levels and scales.";
  all.columns = {{"dataset", "dataset", 0, ""}, {"configuration", "rule", 0, ""},
                 {"rabs", "r_abs", 2, ""},      {"rrel", "r_rel", 4, ""},
                 {"n_abs", "n(r_abs)", 4, ""},  {"n_rel", "n(r_rel)", 4, ""},
                 {"rscore", "rscore", 6, ""}};
  Table best;
  best.name = "table_5_1_best_selection";
  best.thesis_reference = "table_5_1_best_selection";
  best.title = "Best selection method and its score by dataset (Table 5.1)";
  best.notes =
      "Best rule by rscore (Eq. 5.9) among the rules of params.sbp.rules, SBP detector "
      "variant (b).";
  best.columns = {{"dataset", "Dataset", 0, ""},
                  {"best_configuration", "Best configuration", 0, ""},
                  {"rscore", "rscore", 6, ""}};
  Plot fig6;
  fig6.name = "figure_5_6_normalised_repeatability";
  fig6.title = "Normalised r_abs vs r_rel per selection rule (highlight: best rscore)";
  fig6.xlabel = "n(r_abs)";
  fig6.ylabel = "n(r_rel)";
  fig6.xmin = fig6.ymin = 0;
  fig6.xmax = fig6.ymax = 1;
  for (const auto& dname : datasets) {
    std::map<std::string, std::pair<double, double>> sum;  // rule -> (rabs, rrel)
    std::map<std::string, std::pair<int, int>> cnt;
    std::vector<std::string> order;
    for (const auto* r : det) {
      if ((*r)["dataset"] != dname || (*r)["method"] != "det_sbp") continue;
      for (const auto& x : (*r)["rules"]) {
        const std::string rule = x["rule"];
        if (!sum.count(rule)) order.push_back(rule);
        sum[rule].first += J(x, "rabs");
        cnt[rule].first++;
        if (std::isfinite(J(x, "rrel"))) {
          sum[rule].second += J(x, "rrel");
          cnt[rule].second++;
        }
      }
    }
    if (order.empty()) continue;
    std::vector<double> rabs, rrel;
    for (const auto& rule : order) {
      rabs.push_back(sum[rule].first / cnt[rule].first);
      rrel.push_back(cnt[rule].second ? sum[rule].second / cnt[rule].second : std::nan(""));
    }
    const auto na = eval::MinMaxNormalise(rabs), nr = eval::MinMaxNormalise(rrel);
    int bi = -1;
    double bs = -1;
    PlotSeries pts{dname, {}, {}, {}, "points"};
    for (size_t i = 0; i < order.size(); ++i) {
      const double s = eval::RepeatabilityScore(na[i], nr[i]);
      all.AddRow({dname, order[i], rabs[i], rrel[i], na[i], nr[i], s});
      if (std::isfinite(s) && s > bs) {
        bs = s;
        bi = static_cast<int>(i);
      }
      if (std::isfinite(na[i]) && std::isfinite(nr[i])) {
        pts.x.push_back(na[i]);
        pts.y.push_back(nr[i]);
      }
    }
    if (!pts.x.empty()) fig6.series.push_back(pts);
    if (bi >= 0) {
      best.AddRow({dname, order[bi], bs});
      PlotSeries b{dname + " best (" + order[bi] + ")", {na[bi]}, {nr[bi]}, {}, "points"};
      b.color_key = dname;  // the dataset's colour, another marker
      b.dash = 1;
      fig6.series.push_back(b);
    }
  }
  if (!all.rows.empty()) out.tables.push_back(all);
  if (!best.rows.empty()) out.tables.push_back(best);
  if (!fig6.series.empty()) out.plots.push_back(fig6);

  // Fig. 5.5 (agreement of (b) with (a) by scale) and Fig. 5.3 (time of (a) vs cloud size).
  Plot fig5 = MakePlot("figure_5_5_relative_repeatability_b_vs_a",
                       "Relative repeatability of SBP without RF (b) against SBP with RF (a)",
                       "scale (mr)", "r_rel (b vs a)");
  fig5.ymin = 0;
  fig5.ymax = 1;
  Plot fig3 = MakePlot("figure_5_3_detector_time_vs_cloud_size",
                       "SBP keypoint detection with RF at every point: time vs cloud size",
                       "points", "time (s)");
  for (const auto& dname : datasets) {
    std::map<double, std::pair<double, int>> by_scale;
    PlotSeries t3{dname, {}, {}, {}, "points"};
    for (const auto* r : det) {
      if ((*r)["dataset"] != dname || (*r)["method"] != "det_sbp_frame") continue;
      if (std::isfinite(J(*r, "agreement_b_vs_a"))) {
        by_scale[J(*r, "scale")].first += J(*r, "agreement_b_vs_a");
        by_scale[J(*r, "scale")].second++;
      }
      for (const auto& ct : (*r)["cloud_times"]) {
        t3.x.push_back(ct[0].get<double>());
        t3.y.push_back(ct[1].get<double>());
      }
    }
    PlotSeries s5{dname, {}, {}, {}, "linespoints"};
    for (const auto& [sc, v] : by_scale) {
      s5.x.push_back(sc);
      s5.y.push_back(v.first / v.second);
    }
    if (!s5.x.empty()) fig5.series.push_back(s5);
    if (!t3.x.empty()) fig3.series.push_back(t3);
  }
  if (!fig5.series.empty()) out.plots.push_back(fig5);
  if (!fig3.series.empty()) out.plots.push_back(fig3);

  // Figs. 5.7/5.9/5.10 (r_abs, r_rel by scale) and 5.8/5.11 (time per point), per dataset.
  for (const auto& dname : datasets) {
    const FigNums f = FiguresFor(dname);
    Plot pa = MakePlot(StrCat("figure_", f.rep, "_rabs_", Slug(dname)),
                       dname + ": absolute repeatability", "scale (mr)", "r_abs");
    Plot pr = MakePlot(StrCat("figure_", f.rep, "_rrel_", Slug(dname)),
                       dname + ": relative repeatability", "scale (mr)", "r_rel");
    Plot pt =
        MakePlot(StrCat("figure_", f.det_time, "_detector_time_", Slug(dname)),
                 dname + ": detection time per input point", "scale (mr)", "time per point (us)");
    pt.logy = true;
    pa.ymin = 0;
    pr.ymin = 0;
    pr.ymax = 1;
    std::map<std::string, PlotSeries> sa, sr, st;
    std::vector<double> noises;  // the secondary variable: one line type per noise level
    for (const auto* r : det)
      if ((*r)["dataset"] == dname) noises.push_back(J(*r, "noise_mr"));
    std::sort(noises.begin(), noises.end());
    noises.erase(std::unique(noises.begin(), noises.end()), noises.end());
    for (const auto* r : det) {
      if ((*r)["dataset"] != dname) continue;
      const std::string m = (*r)["method"];
      if (m == "det_sbp_frame") continue;
      const std::string label = StrCat(MethodLabel(m), " noise ", J(*r, "noise_mr"));
      for (auto* s : {&sa[label], &sr[label], &st[label]}) {
        s->label = label;
        s->color_key = MethodLabel(m);
        s->dash = static_cast<int>(
            std::lower_bound(noises.begin(), noises.end(), J(*r, "noise_mr")) - noises.begin());
      }
      sa[label].x.push_back(J(*r, "scale"));
      sa[label].y.push_back(J(*r, "rabs"));
      if (std::isfinite(J(*r, "rrel"))) {
        sr[label].x.push_back(J(*r, "scale"));
        sr[label].y.push_back(J(*r, "rrel"));
      }
      st[label].x.push_back(J(*r, "scale"));
      st[label].y.push_back(std::max(1e-3, J(*r, "time_per_point_us")));
    }
    for (auto& [l, s] : sa) pa.series.push_back(s);
    for (auto& [l, s] : sr)
      if (!s.x.empty()) pr.series.push_back(s);
    for (auto& [l, s] : st) pt.series.push_back(s);
    if (!pa.series.empty()) out.plots.push_back(pa);
    if (!pr.series.empty()) out.plots.push_back(pr);
    if (!pt.series.empty()) out.plots.push_back(pt);
  }

  // Descriptor matching: AUC table, PR figures, time per correspondence, Table 5.2.
  Table auc;
  auc.name = "table_5_matching_auc";
  auc.title = "Descriptor matching: area under the precision-recall curve";
  auc.notes =
      "AUC = integral of precision d(recall) over the ratio threshold (Eq. 5.10-5.12); "
      "invalid = scene keypoints whose descriptor was NaN or degenerate (counted as "
      "correspondences, never matched).";
  auc.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "descriptor", 0, ""},
                 {"correspondences", "correspondences", 0, ""},
                 {"invalid", "invalid", 0, ""},
                 {"auc", "AUC", 4, ""}};
  std::map<std::string, std::pair<int64_t, int64_t>> sizes;  // label -> (length, bytes)
  std::map<std::string, std::string> types;
  for (const auto* r : desc) {
    const std::string m = (*r)["method"];
    auc.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel(m), (*r)["correspondences"].get<int64_t>(),
                (*r)["invalid"].get<int64_t>(), J(*r, "auc")});
    sizes[MethodLabel(m)] = {(*r)["length"].get<int64_t>(), (*r)["bytes"].get<int64_t>()};
    types[MethodLabel(m)] = (*r)["type"];
  }
  if (!auc.rows.empty()) out.tables.push_back(auc);

  // Why matching is hard on views: how much closer a scene descriptor is to its ground-truth
  // model point's descriptor than to another model point's (mean distances; ratio 1 = no better).
  Table sep;
  sep.name = "table_5_descriptor_separation";
  sep.title = "Descriptor separation: distance to the ground-truth model point vs another one";
  sep.notes =
      "Mean over the sampled scene points of the descriptor distance (Hamming bits for "
      "SBP, L2 for the others) to the descriptor of the ground-truth model point and to "
      "that of a random other reference point of the same instance; ratio = gt / other. "
      "Full-model descriptors see surface that a 2.5D view does not, so on views the "
      "ratio approaches 1 and every descriptor's AUC falls.";
  sep.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "descriptor", 0, ""},
                 {"queries", "queries", 0, ""},
                 {"distance_to_gt", "d(gt)", 4, ""},
                 {"distance_to_other", "d(other)", 4, ""},
                 {"ratio", "ratio", 3, ""}};
  std::map<std::string, std::pair<double, int>> sep_by_dataset;  // dataset -> (sum ratio, n)
  for (const auto* r : desc) {
    if (!r->contains("separation_queries") || (*r)["separation_queries"].get<int64_t>() == 0)
      continue;
    const double ratio = J(*r, "distance_to_gt") / std::max(1e-12, J(*r, "distance_to_other"));
    sep.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel((*r)["method"]), (*r)["separation_queries"].get<int64_t>(),
                J(*r, "distance_to_gt"), J(*r, "distance_to_other"), ratio});
    auto& acc = sep_by_dataset[(*r)["dataset"].get<std::string>()];
    acc.first += ratio;
    acc.second++;
  }
  if (!sep.rows.empty()) {
    out.tables.push_back(sep);
    std::string line =
        "Descriptor separation (mean d(gt)/d(other) over descriptors, scales and "
        "noise levels; 1 = the ground truth is no closer than any model point):";
    for (const auto& [d, acc] : sep_by_dataset)
      line += StrCat(" ", d, " ", FormatReal(acc.first / acc.second, 3), ";");
    out.findings.push_back(line);
  }
  if (!sizes.empty()) {
    Table t52;
    t52.name = "table_5_2_descriptor_sizes";
    t52.thesis_reference = "table_5_2_descriptor_sizes";
    t52.title = "Length and size in bytes of the descriptors (Table 5.2)";
    t52.notes =
        "Measured from the stored types: SBP one uint64_t word (64 bins), the others "
        "float arrays.";
    t52.columns = {{"descriptor", "descriptor", 0, ""},
                   {"type", "type", 0, ""},
                   {"length", "length", 0, ""},
                   {"bytes", "bytes", 0, ""}};
    for (const char* d : {"SBP", "FPFH", "SHOT", "SI"})
      if (sizes.count(d)) t52.AddRow({std::string(d), types[d], sizes[d].first, sizes[d].second});
    out.tables.push_back(t52);
  }
  for (const auto& dname : datasets) {
    const FigNums f = FiguresFor(dname);
    // One panel per (noise, scale) like the thesis's Figs. 5.12/5.14/5.15: rows = noise levels,
    // columns = scales, one colour per descriptor, both axes [0, 1].
    Plot pp = MakePlot(StrCat("figure_", f.pr, "_precision_recall_", Slug(dname)),
                       dname + ": matching recall vs 1 - precision, per noise level and scale",
                       "1 - precision", "recall");
    pp.xmin = pp.ymin = 0;
    pp.xmax = pp.ymax = 1;
    Plot ptc = MakePlot(StrCat("figure_", f.desc_time, "_time_per_correspondence_", Slug(dname)),
                        dname + ": description + matching time per correspondence", "scale (mr)",
                        "time (ms)");
    ptc.logy = true;
    std::map<std::string, PlotSeries> stc;
    std::vector<double> noises, scales;
    for (const auto* r : desc)
      if ((*r)["dataset"] == dname) {
        noises.push_back(J(*r, "noise_mr"));
        scales.push_back(J(*r, "scale"));
      }
    for (auto* v : {&noises, &scales}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    auto index_of = [](const std::vector<double>& v, double x) {
      return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
    };
    pp.panel_columns = static_cast<int>(scales.size());
    std::vector<std::pair<std::tuple<int, int, int>, PlotSeries>> panels;
    for (const auto* r : desc) {
      if ((*r)["dataset"] != dname) continue;
      const std::string m = (*r)["method"];
      PlotSeries s{MethodLabel(m), {}, {}, {}, "lines"};
      s.panel = StrCat("noise ", FormatReal(J(*r, "noise_mr"), 2), " mr, scale ",
                       FormatReal(J(*r, "scale"), 1), " mr");
      const auto& prec = (*r)["precision"];
      const auto& rec = (*r)["recall"];
      for (size_t i = 0; i < prec.size(); ++i) {
        if (prec[i].is_null()) continue;
        s.x.push_back(1.0 - prec[i].get<double>());
        s.y.push_back(rec[i].get<double>());
      }
      static const std::vector<std::string> kOrder = {"desc_sbp", "desc_shot", "desc_fpfh",
                                                      "desc_si"};
      const int mi = static_cast<int>(std::find(kOrder.begin(), kOrder.end(), m) - kOrder.begin());
      if (!s.x.empty())
        panels.push_back(
            {{index_of(noises, J(*r, "noise_mr")), index_of(scales, J(*r, "scale")), mi},
             std::move(s)});
      const std::string label = StrCat(MethodLabel(m), " noise ", J(*r, "noise_mr"));
      stc[label].label = label;
      stc[label].color_key = MethodLabel(m);
      stc[label].dash = index_of(noises, J(*r, "noise_mr"));
      stc[label].x.push_back(J(*r, "scale"));
      stc[label].y.push_back(std::max(1e-6, J(*r, "time_per_correspondence_ms")));
    }
    std::stable_sort(panels.begin(), panels.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& ps : panels) pp.series.push_back(std::move(ps.second));
    for (auto& [l, s] : stc) ptc.series.push_back(s);
    if (!pp.series.empty()) out.plots.push_back(pp);
    if (!ptc.series.empty()) out.plots.push_back(ptc);
  }

  // Claims: the thesis's quantitative statements of 5.1.4 checked on our data.
  auto mean_of = [](const std::vector<const json*>& rs, const std::string& method,
                    const char* key) {
    double s = 0;
    int n = 0;
    for (const auto* r : rs)
      if ((*r)["method"] == method && std::isfinite(J(*r, key))) {
        s += J(*r, key);
        ++n;
      }
    return n ? s / n : std::nan("");
  };
  // A claim whose data failed the sanity gate is "not checked" with the gate as the reason.
  auto add_claim = [&](Claim c, bool holds, const std::string& gate, const std::string& caveat) {
    if (!gate.empty()) {
      c.verdict = Verdict::kNotChecked;
      c.why = gate + (c.why.empty() ? "" : "; test: " + c.why);
    } else {
      c.verdict = holds ? Verdict::kHolds : Verdict::kDoesNotHold;
    }
    c.why += caveat;
    out.claims.push_back(std::move(c));
  };
  auto not_checked = [&](Claim c, const std::string& why) {
    c.verdict = Verdict::kNotChecked;
    c.why = why;
    out.claims.push_back(std::move(c));
  };
  const double rr_sbp = mean_of(det, "det_sbp", "rrel"), rr_iss = mean_of(det, "det_iss", "rrel"),
               rr_har = mean_of(det, "det_harris", "rrel");
  std::string det_caveat;
  const std::string det_gate = sanity_gate(det, &det_caveat);
  {
    Claim c;
    c.section = "5.1.4.1, Figs. 5.7-5.10";
    c.claim = "SBP has similar relative repeatability to ISS and Harris 3D";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_repeatability";
    if (std::isfinite(rr_sbp) && std::isfinite(rr_iss) && std::isfinite(rr_har)) {
      const double lo = std::min(rr_iss, rr_har) - 0.1, hi = std::max(rr_iss, rr_har) + 0.1;
      c.ours = StrCat("mean r_rel SBP ", FormatReal(rr_sbp, 3), ", ISS ", FormatReal(rr_iss, 3),
                      ", Harris3D ", FormatReal(rr_har, 3));
      c.why = StrCat("similar = within 0.1 of the ISS-Harris3D range",
                     rr_sbp > hi ? " (SBP is better)" : "");
      add_claim(c, rr_sbp >= lo, det_gate, det_caveat);
      const double ra_sbp = mean_of(det, "det_sbp", "rabs"),
                   ra_iss = mean_of(det, "det_iss", "rabs"),
                   ra_har = mean_of(det, "det_harris", "rabs");
      out.findings.push_back(StrCat("Mean r_abs (keypoints repeatable per pair): SBP ",
                                    FormatReal(ra_sbp, 1), ", ISS ", FormatReal(ra_iss, 1),
                                    ", Harris3D ", FormatReal(ra_har, 1), "."));
    } else {
      not_checked(c, "the sweep has no SBP, ISS and Harris3D detector jobs");
    }
  }
  const double tp_sbp = mean_of(det, "det_sbp", "time_per_point_us"),
               tp_iss = mean_of(det, "det_iss", "time_per_point_us"),
               tp_har = mean_of(det, "det_harris", "time_per_point_us");
  {
    Claim c;
    c.section = "5.1.4.1, Figs. 5.8, 5.11";
    c.claim =
        "The SBP keypoint detector offers a uniform detection time which is always lower than for "
        "the real-value detectors";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_repeatability";
    if (std::isfinite(tp_sbp) && (std::isfinite(tp_iss) || std::isfinite(tp_har))) {
      c.ours = StrCat("mean time per input point: SBP ", FormatReal(tp_sbp, 3), " us, ISS ",
                      FormatReal(tp_iss, 3), " us, Harris3D ", FormatReal(tp_har, 3), " us");
      c.why = "means over the sweep; measured on this machine";
      add_claim(c, !(tp_iss <= tp_sbp) && !(tp_har <= tp_sbp), "", "");
    } else {
      not_checked(c, "the sweep has no SBP and real-valued detector jobs");
    }
  }
  std::map<std::string, double> mean_auc, mean_time;
  // The thesis states its precision-recall claims for Random Views (5.1.4.2, Fig. 5.12): check
  // them there when that dataset was run, else over every dataset (and say which).
  std::vector<const json*> desc_pr;
  for (const auto* r : desc)
    if ((*r)["dataset"] == "Random Views") desc_pr.push_back(r);
  const std::string pr_scope = desc_pr.empty() ? "over all datasets" : "on Random Views";
  const std::string pr_link =
      desc_pr.empty() ? "table_5_matching_auc" : "figure_5_12_precision_recall_random_views";
  if (desc_pr.empty()) desc_pr = desc;
  for (const char* m : {"desc_sbp", "desc_shot", "desc_fpfh", "desc_si"}) {
    const double a = mean_of(desc_pr, m, "auc");
    if (std::isfinite(a)) mean_auc[MethodLabel(m)] = a;
    const double t = mean_of(desc, m, "time_per_correspondence_ms");
    if (std::isfinite(t)) mean_time[MethodLabel(m)] = t;
  }
  std::string pr_caveat;
  const std::string pr_gate = sanity_gate(desc_pr, &pr_caveat);
  {
    Claim si;
    si.section = "5.1.4.2, Fig. 5.12";
    si.claim = "The best results are obtained with SI";
    si.thesis = "figure only: SI best precision-recall on Random Views";
    si.link = pr_link;
    Claim sbp;
    sbp.section = "5.1.4.2, Fig. 5.12";
    sbp.claim = "SBP outperforms FPFH and SHOT, which usually have a low recall";
    sbp.thesis = "figure only: SBP above FPFH and SHOT";
    sbp.link = pr_link;
    if (mean_auc.size() >= 2) {
      std::string best_d, list;
      double best_a = -1;
      for (const auto& [d, a] : mean_auc) {
        list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(a, 3));
        if (a > best_a) best_a = a, best_d = d;
      }
      si.ours = sbp.ours = "mean AUC " + pr_scope + ": " + list;
      si.why = "best mean area under the precision-recall curve" +
               (best_d == "SI" ? std::string() : " (best: " + best_d + ")");
      add_claim(si, best_d == "SI", pr_gate, pr_caveat);
      if (mean_auc.count("SBP") && mean_auc.count("SHOT") && mean_auc.count("FPFH")) {
        sbp.why = "SBP's mean AUC above both";
        add_claim(sbp, mean_auc["SBP"] > mean_auc["SHOT"] && mean_auc["SBP"] > mean_auc["FPFH"],
                  pr_gate, pr_caveat);
      } else {
        not_checked(sbp, "the sweep lacks SBP, SHOT or FPFH descriptor jobs");
      }
    } else {
      not_checked(si, "the sweep has fewer than two descriptors");
      not_checked(sbp, "the sweep has fewer than two descriptors");
    }
  }
  {
    Claim c;
    c.section = "5.1.4.2, Figs. 5.13, 5.16";
    c.claim =
        "The stable generation and matching computational time of the SBP descriptor clearly "
        "improves real-value descriptors";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_matching_auc";
    if (mean_time.count("SBP") && mean_time.size() >= 2) {
      bool faster = true;
      std::string list;
      for (const auto& [d, t] : mean_time) {
        if (d != "SBP" && t <= mean_time["SBP"]) faster = false;
        list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(t, 4), " ms");
      }
      c.ours = "mean time per correspondence: " + list;
      c.why = "SBP below every other descriptor; measured on this machine";
      add_claim(c, faster, "", "");
    } else {
      not_checked(c, "the sweep lacks SBP or a real-valued descriptor");
    }
  }
  {
    Claim c;
    c.section = "5.1.4.2, Table 5.2";
    c.claim = "The SBP descriptor is 16 times smaller than FPFH";
    c.thesis = "SBP 8 bytes, FPFH 132 bytes (16.5x)";
    c.link = "table_5_2_descriptor_sizes";
    if (sizes.count("SBP") && sizes.count("FPFH") && sizes["SBP"].second > 0) {
      const double ratio =
          static_cast<double>(sizes["FPFH"].second) / static_cast<double>(sizes["SBP"].second);
      c.ours = StrCat("SBP ", sizes["SBP"].second, " bytes, FPFH ", sizes["FPFH"].second,
                      " bytes (", FormatReal(ratio, 1), "x)");
      c.why = "ratio of the stored sizes >= 16";
      add_claim(c, ratio >= 16.0, "", "");
    } else {
      not_checked(c, "the sweep lacks the SBP or FPFH descriptor");
    }
  }
  if (failed) out.findings.push_back(StrCat(failed, " job(s) failed; see the run log."));
  out.warnings = sanity_warnings;
  return out;
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter5);

}  // namespace
}  // namespace hribench::exp
