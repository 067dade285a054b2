// "chapter8": thesis Chapter 8 (8.2.2.2, 8.3), issue 15: registering a known object model in a
// partial view from descriptor matches.
//
// One job = one (dataset, noise level, method, refinement). For every (scene, model instance):
//   view     params.view = oracle: the scene points within view_crop_mr of the model placed by
//            the ground truth (what the thesis's segmentation hands over: the object's cluster);
//            scene: the whole scene (a scan pair: the other scan).
//   keypoints  view: SBP detector (grid variant, params.keypoints.rule), at most
//            params.keypoints.max (evenly strided); model: dense (every point, strided to
//            params.keypoints.model_max), precomputed as in 8.3. Every descriptor uses them.
//   method   sbp_ransac  SBP codes, Hamming matches, ratio + mutual filter, our RANSAC + Umeyama
//            shot_ransac / fpfh_ransac  PCL SHOT / FPFH, L2 matches, the same filter and RANSAC
//            fpfh_prerejective  PCL FPFH + pcl::SampleConsensusPrerejective
//   refine   none | icp (our point-to-plane ICP) | ceres (robust point-to-plane, Ceres)
//   accept   the thesis's rule: mean residual of the view's points to the model < threshold.
//   metrics  rotation error (deg), translation error at the model centroid (mr); success =
//            rotation < eval.rot_deg and translation < eval.trans_mr.
// The coarse pose is a stage shared by the refinements (same seed: paired comparison); its
// RANSAC seed is DeriveSeed(params.ransac.seed, scene/model label). Timings go only to the timing
// table and plots.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/eval/matching.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/registration/ceres_refine.h"
#include "core/registration/pcl_prerejective.h"
#include "core/registration/registration.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter5/dataset_layout.h"
#include "experiments/chapter8/options.h"
#include "experiments/harness/artifact_codec.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kKeypointsStage{"ch8_keypoints", "1"};
const StageVersion kNormalsStage{"ch8_normals", "1"};
const StageVersion kDescriptorsStage{"ch8_descriptors", "1"};
const StageVersion kCoarseStage{"ch8_coarse", "1"};
}  // namespace
namespace {

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
namespace reg = hribench::registration;
using ch8::Chapter8FromParams;
using ch8::Chapter8Options;
using json = nlohmann::json;
using Eigen::Vector3f;

// Stage artifacts: the shared codec, its errors labelled with this experiment's name.
using Writer = ArtifactWriter;
class Reader : public ArtifactReader {
 public:
  explicit Reader(const std::string& s) : ArtifactReader(s, "chapter8") {}
};

std::string Hash(const void* p, size_t n) {
  Sha256 h;
  h.Update(p, n);
  return h.HexDigest();
}
std::string CloudHash(const std::vector<Vector3f>& v) {
  return Hash(v.data(), v.size() * sizeof(Vector3f));
}

// A cloud with what orients its normals (faces, else the viewpoint).
struct CloudRef {
  std::vector<Vector3f> points;
  std::vector<Eigen::Vector3i> faces;
  Vector3f viewpoint = Vector3f::Zero();
  std::string hash;
};

class Chapter8 : public Experiment {
 public:
  std::string name() const override { return "chapter8"; }
  std::string description() const override {
    return "Thesis 8.2.2: object registration from SBP matches (RANSAC + Umeyama, ICP/Ceres "
           "refinement) vs PCL FPFH/SHOT pipelines";
  }
  std::vector<ParamSpec> params() const override { return ch8::Chapter8Schema(); }
  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;
};

// SBP keypoints (grid variant), at most `max` evenly strided.
std::vector<int> StageKeypoints(JobContext& ctx, const CloudRef& c, double R,
                                const std::string& rule, int max, double* secs) {
  StageSpec spec{kKeypointsStage.name,
                 {{"radius", Value(R)}, {"rule", Value(rule)}, {"max", Value(max)}},
                 {c.hash},
                 kKeypointsStage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    Timer t;
    k3::SbpDetectorOptions o;
    o.radius = R;
    std::vector<int> kp =
        k3::DetectSbpKeypoints(c.points, o, k3::ParseSelectionRule(rule)).keypoints;
    if (static_cast<int>(kp.size()) > max) {
      std::vector<int> sub;
      for (int k = 0; k < max; ++k) sub.push_back(kp[static_cast<size_t>(k) * kp.size() / max]);
      kp = std::move(sub);
    }
    Writer w;
    w.Vec(kp);
    return StageOutput{std::move(w).str(), {t.Seconds()}};
  });
  *secs = a.timings.empty() ? 0 : a.timings[0];
  Reader r(a.data);
  return r.Vec<int>();
}

std::vector<Vector3f> StageNormals(JobContext& ctx, const CloudRef& c, double radius) {
  StageSpec spec{kNormalsStage.name,
                 {{"radius", Value(radius)},
                  {"viewpoint", Value(StrCat(c.viewpoint.transpose()))},
                  {"faces", Value(static_cast<int64_t>(c.faces.size()))}},
                 {c.hash},
                 kNormalsStage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    w.Vec(f3::ComputeOrientedNormals(c.points, c.faces, {radius, c.viewpoint}));
    return std::move(w).str();
  });
  Reader r(a.data);
  return r.Vec<Vector3f>();
}

struct Desc {
  std::vector<uint64_t> codes;  // SBP
  std::vector<float> real;      // SHOT/FPFH, row-major
  int dim = 0;
  std::vector<uint8_t> valid;
  double seconds = 0;
};

Desc StageDescriptors(JobContext& ctx, const CloudRef& c, const std::vector<int>& kp,
                      const std::string& type, double R, double normal_radius) {
  StageSpec spec{kDescriptorsStage.name,
                 {{"type", Value(type)}, {"radius", Value(R)}},
                 {c.hash, Hash(kp.data(), kp.size() * sizeof(int))},
                 kDescriptorsStage.version};
  if (type != "sbp") spec.params["normal_radius"] = Value(normal_radius);
  std::vector<Vector3f> normals;
  if (type != "sbp") normals = StageNormals(ctx, c, normal_radius);
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    Timer t;
    if (type == "sbp") {
      const f3::VoxelIndex index(c.points, {R});
      std::vector<Vector3f> q;
      for (int i : kp) q.push_back(c.points[i]);
      f3::SbpOptions o;
      o.radius = R;
      std::vector<uint64_t> bits;
      std::vector<uint8_t> valid;
      for (const auto& code : f3::ComputeSbpBatch(c.points, index, q, o, 1).codes) {
        bits.push_back(code.bits);
        valid.push_back(code.valid);
      }
      w.Pod<int32_t>(0);
      w.Vec(bits);
      w.Vec(valid);
    } else {
      f3::PclDescriptorOptions o;
      o.type = f3::ParsePclDescriptorType(type);
      o.radius = R;
      const f3::RealDescriptors d = f3::ComputePclDescriptors(c.points, normals, kp, o);
      w.Pod<int32_t>(d.length);
      w.Vec(d.data);
      w.Vec(d.valid);
    }
    const double secs = t.Seconds();
    return StageOutput{std::move(w).str(), {secs}};
  });
  Reader r(a.data);
  Desc d;
  d.dim = r.Pod<int32_t>();
  if (d.dim == 0) {
    d.codes = r.Vec<uint64_t>();
  } else {
    d.real = r.Vec<float>();
  }
  d.valid = r.Vec<uint8_t>();
  d.seconds = a.timings.empty() ? 0 : a.timings[0];
  return d;
}

// Nearest-pair matching with invalid descriptors on either side excluded.
std::vector<eval::NearestPair> Match(const Desc& q, const Desc& ref) {
  std::vector<int> qi, ri;
  for (size_t i = 0; i < q.valid.size(); ++i)
    if (q.valid[i]) qi.push_back(static_cast<int>(i));
  for (size_t i = 0; i < ref.valid.size(); ++i)
    if (ref.valid[i]) ri.push_back(static_cast<int>(i));
  std::vector<eval::NearestPair> sub;
  if (q.dim == 0) {
    std::vector<uint64_t> a, b;
    for (int i : qi) a.push_back(q.codes[i]);
    for (int i : ri) b.push_back(ref.codes[i]);
    sub = eval::MatchHamming(a, b);
  } else {
    std::vector<float> a, b;
    for (int i : qi)
      a.insert(a.end(), q.real.begin() + i * q.dim, q.real.begin() + (i + 1) * q.dim);
    for (int i : ri)
      b.insert(b.end(), ref.real.begin() + i * ref.dim, ref.real.begin() + (i + 1) * ref.dim);
    sub = eval::MatchL2(a, b, q.dim);
  }
  std::vector<eval::NearestPair> out(q.valid.size());
  for (size_t k = 0; k < qi.size(); ++k) {
    out[qi[k]] = sub[k];
    out[qi[k]].best = sub[k].best < 0 ? -1 : ri[sub[k].best];
  }
  return out;
}

Rigid3d ReadPose(Reader& r) {
  Rigid3d T = Rigid3d::Identity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) T.matrix()(i, j) = r.Pod<double>();
  return T;
}
void WritePose(Writer& w, const Rigid3d& T) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) w.Pod<double>(T.matrix()(i, j));
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

json Chapter8::RunJob(JobContext& ctx) const {
  const Chapter8Options o = Chapter8FromParams(ctx.params());
  cloud::BenchmarkLayout layout;
  layout.root = o.root;
  layout.name = layout.root;
  ApplyBenchmarkLayoutParams(o.layout_params, &layout);
  const double noise = o.noise_mr;
  if (noise >= 0) layout.noise_levels_mr = {noise};
  layout.max_scenes = static_cast<size_t>(o.max_scenes);
  const std::string lerr = layout.Check();
  if (!lerr.empty()) throw Error("dataset: " + lerr);
  const cloud::BenchmarkDataset ds = cloud::LoadBenchmark(layout);
  if (ds.scenes.empty())
    throw Error(StrCat("dataset.root ", layout.root, ": no scenes (dataset.noise_mr ", noise, ")"));
  const double mr = ds.mesh_resolution;
  if (!(mr > 0))
    throw Error(StrCat("dataset.root ", layout.root, ": mesh resolution not positive"));
  ctx.Log(ds.Summary());

  const std::string method = o.method;
  const std::string refine = o.refine;
  const std::string type = method.substr(0, method.find('_'));
  const double R = o.scale * mr;
  const double nr = o.normals_radius_mr * mr;
  const std::string rule = o.keypoints_rule;
  const int kmax = static_cast<int>(o.keypoints_max);
  const bool oracle = o.view == "oracle";
  const double rot_thr = o.eval_rot_deg;
  const double trans_thr = o.eval_trans_mr;

  reg::AcceptanceOptions ao;
  ao.max_mean_residual = o.accept_max_residual_mr * mr;
  ao.clip_distance = o.accept_clip_mr * mr;

  std::vector<CloudRef> models(ds.models.size());
  for (size_t m = 0; m < ds.models.size(); ++m) {
    models[m].points = ds.models[m].mesh.vertices;
    models[m].faces = ds.models[m].mesh.faces;
    models[m].viewpoint = ds.models[m].viewpoint;
    models[m].hash = CloudHash(models[m].points);
  }
  json rows = json::array();
  for (const auto& scene : ds.scenes) {
    for (const auto& inst : scene.instances) {
      json row = {{"scene", scene.name}, {"model", inst.model}};
      const CloudRef& model = models[inst.model_index];
      Timer seg_t;
      CloudRef view;
      view.viewpoint = scene.viewpoint;
      if (oracle) {
        std::vector<Vector3f> placed;
        for (const auto& p : model.points)
          placed.push_back((inst.T_scene_model * p.cast<double>()).cast<float>());
        const cloud::KdTree tree(placed);
        const float crop = static_cast<float>(o.view_crop_mr * mr);
        for (const auto& p : scene.cloud.points)
          if (tree.AnyWithin(p, crop)) view.points.push_back(p);
      } else {
        view.points = scene.cloud.points;
        view.faces = scene.faces;
      }
      const double view_s = seg_t.Seconds();
      view.hash = CloudHash(view.points);
      row["view_points"] = view.points.size();
      if (view.points.size() < 10) {
        row["status"] = "empty view";
        rows.push_back(row);
        continue;
      }
      double kp_s_v = 0;
      const int mmax = static_cast<int>(o.keypoints_model_max);
      std::vector<int> mkp;
      for (int k = 0, n = static_cast<int>(model.points.size()); k < std::min(n, mmax); ++k)
        mkp.push_back(n <= mmax ? k : static_cast<int>(static_cast<int64_t>(k) * n / mmax));
      const std::vector<int> vkp = StageKeypoints(ctx, view, R, rule, kmax, &kp_s_v);
      std::vector<Vector3f> mk, vk;
      for (int i : mkp) mk.push_back(model.points[i]);
      for (int i : vkp) vk.push_back(view.points[i]);
      const Desc md = StageDescriptors(ctx, model, mkp, type, R, nr);
      const Desc vd = StageDescriptors(ctx, view, vkp, type, R, nr);
      // Coarse pose: a stage shared by every refinement.
      const uint64_t seed =
          DeriveSeed(static_cast<uint64_t>(o.ransac_seed), scene.name + "/" + inst.model);
      StageSpec cs{kCoarseStage.name,
                   {{"method", Value(method)},
                    {"ratio", Value(o.match_ratio)},
                    {"mutual", Value(o.match_mutual)},
                    {"iterations", Value(o.ransac_iterations)},
                    {"inlier", Value(o.ransac_inlier_mr * mr)},
                    {"edge", Value(o.ransac_edge_similarity)},
                    {"seed", Value(static_cast<int64_t>(seed & 0x7fffffffffffULL))}},
                   {model.hash, view.hash, Hash(mkp.data(), mkp.size() * 4),
                    Hash(vkp.data(), vkp.size() * 4), StrCat(type, R)},
                   kCoarseStage.version};
      const Artifact ca = ctx.Stage(cs, [&] {
        Writer w;
        Timer t;
        int ok = 0, inliers = 0, corr_n = 0;
        Rigid3d T = Rigid3d::Identity();
        std::string msg;
        double match_s = 0;
        if (method == "fpfh_prerejective") {
          reg::PrerejectiveOptions po;
          po.max_iterations = static_cast<int>(o.ransac_iterations);
          po.inlier_distance = o.ransac_inlier_mr * mr;
          po.similarity_threshold = 1.0 - o.ransac_edge_similarity;
          po.seed = static_cast<unsigned>(seed & 0x7fffffff);
          const auto r = reg::FpfhPrerejective(mk, md.real, md.valid, vk, vd.real, vd.valid, po);
          ok = r.ok;
          inliers = r.inliers;
          T = r.T_view_model;
          msg = r.Summary();
        } else {
          const auto fwd = Match(vd, md);
          const auto bwd = Match(md, vd);
          reg::CorrespondenceOptions co;
          co.max_ratio = o.match_ratio;
          co.mutual = o.match_mutual;
          const auto corr = reg::FilterMatches(fwd, bwd, co);
          match_s = t.Seconds();
          t.Restart();
          corr_n = static_cast<int>(corr.size());
          reg::RansacOptions ro;
          ro.max_iterations = static_cast<int>(o.ransac_iterations);
          ro.inlier_distance = o.ransac_inlier_mr * mr;
          ro.edge_similarity = o.ransac_edge_similarity;
          ro.min_sample_distance = 2 * ro.inlier_distance;
          ro.seed = seed;
          const auto r = reg::RansacUmeyama(mk, vk, corr, ro);
          ok = r.ok;
          inliers = static_cast<int>(r.inliers.size());
          T = r.T_view_model;
          msg = r.Summary();
        }
        const double ransac_s = t.Seconds();
        w.Pod<int32_t>(ok);
        w.Pod<int32_t>(inliers);
        w.Pod<int32_t>(corr_n);
        WritePose(w, T);
        w.Vec(std::vector<char>(msg.begin(), msg.end()));
        return StageOutput{std::move(w).str(), {match_s, ransac_s}};
      });
      Reader cr(ca.data);
      const bool coarse_ok = cr.Pod<int32_t>() != 0;
      const int inliers = cr.Pod<int32_t>();
      const int corr_n = cr.Pod<int32_t>();
      Rigid3d T = ReadPose(cr);
      const std::vector<char> msgv = cr.Vec<char>();
      const std::string msg(msgv.begin(), msgv.end());
      ctx.Log(StrCat(scene.name, " / ", inst.model, ": ", view.points.size(), " view points, ",
                     mkp.size(), "/", vkp.size(), " keypoints, ", corr_n, " correspondences; ",
                     msg));
      row["keypoints_model"] = mkp.size();
      row["keypoints_view"] = vkp.size();
      row["correspondences"] = corr_n;
      row["inliers"] = inliers;
      json timing = {{"keypoints_s", kp_s_v},
                     {"descriptors_s", vd.seconds},
                     {"model_descriptors_s", md.seconds},
                     {"matching_s", ca.timings.size() > 0 ? ca.timings[0] : 0.0},
                     {"ransac_s", ca.timings.size() > 1 ? ca.timings[1] : 0.0},
                     {"view_s", view_s}};
      if (!coarse_ok) {
        row["status"] = msg;
        row["timing"] = timing;
        rows.push_back(row);
        continue;
      }
      Timer rt;
      if (refine != "none") {
        const std::vector<Vector3f> mn = StageNormals(ctx, model, nr);
        reg::RefineResult rr;
        if (refine == "icp") {
          reg::IcpOptions io;
          io.max_correspondence_distance = o.refine_max_distance_mr * mr;
          rr = reg::PointToPlaneIcp(model.points, mn, view.points, T, io);
        } else {
          reg::CeresRefineOptions co;
          co.loss = reg::ParseRobustLoss(o.refine_loss);
          co.loss_scale = o.refine_loss_scale_mr * mr;
          co.max_correspondence_distance = o.refine_max_distance_mr * mr;
          rr = reg::CeresPointToPlane(model.points, mn, view.points, T, co);
        }
        ctx.Log(rr.report);
        T = rr.T_view_model;
      }
      timing["refine_s"] = rt.Seconds();
      row["timing"] = timing;
      const reg::Acceptance acc = reg::Accept(model.points, view.points, T, ao);
      Vector3f centroid = Vector3f::Zero();
      for (const auto& p : model.points) centroid += p;
      centroid /= static_cast<float>(model.points.size());
      const double re = reg::RotationErrorDeg(T, inst.T_scene_model);
      const double te = reg::TranslationError(T, inst.T_scene_model, centroid) / mr;
      row["status"] = "ok";
      row["rot_err_deg"] = re;
      row["trans_err_mr"] = te;
      row["residual_mr"] = acc.mean_residual / mr;
      row["accepted"] = acc.accepted;
      row["success"] = re < rot_thr && te < trans_thr;
      ctx.Log(StrCat("  rot ", re, " deg, trans ", te, " mr, ", acc.Summary()));
      rows.push_back(row);
    }
  }
  json out;
  std::string root = o.root;
  while (!root.empty() && root.back() == '/') root.pop_back();
  out["dataset"] = o.name.empty() ? root.substr(root.find_last_of('/') + 1) : o.name;
  out["noise_mr"] = noise;
  out["method"] = method;
  out["refine"] = refine;
  out["mr"] = mr;
  out["instances"] = rows;
  return out;
}

double J(const json& j, const char* k, double def = std::nan("")) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : def;
}

AggregateOutput Chapter8::Aggregate(const std::vector<JobOutcome>& jobs) const {
  AggregateOutput out;
  Table acc;
  acc.name = "table_8_registration";
  acc.title = "Object registration: success rate and median errors per method and refinement";
  acc.notes =
      "Success: rotation error < params.eval.rot_deg (default 5 deg) and translation error "
      "of the model centroid < params.eval.trans_mr (default 10 mr). Accepted: the "
      "thesis's rule (8.2.2.2), mean residual of the view's points under "
      "params.accept.max_residual_mr. Medians over the instances with a pose "
      "(failed ones count as failures in the rates). Failures lists why poses are missing.";
  acc.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"method", "method", 0, ""},
                 {"refine", "refinement", 0, ""},
                 {"instances", "instances", 0, ""},
                 {"success_rate", "success", 1, "%"},
                 {"accepted_rate", "accepted", 1, "%"},
                 {"accepted_correct", "accepted and correct", 1, "%"},
                 {"median_rot_deg", "median rotation error", 3, "deg"},
                 {"median_trans_mr", "median translation error", 3, "mr"},
                 {"median_residual_mr", "median residual", 3, "mr"},
                 {"median_inliers", "median inliers", 1, ""},
                 {"failures", "no pose", 0, ""}};
  Table tim;
  tim.name = "table_8_3_timings";
  tim.title = "Time per stage (median per instance, this machine), thesis 8.3 beside";
  tim.timing = true;
  tim.thesis_reference = "table_8_3_registration_times";
  tim.notes =
      "view: building the view cloud (oracle crop; the thesis's segmentation took ~0.89 "
      "s). keypoints + descriptors + matching of the view: the thesis's 'extraction of "
      "descriptors and matching' (~0.14 s). Model descriptors are precomputed, as in "
      "the thesis. A stage read from the cache reports the time of its computation.";
  tim.columns = {
      {"dataset", "dataset", 0, ""},           {"method", "method", 0, ""},
      {"refine", "refinement", 0, ""},         {"view_s", "view (crop)", 4, "s"},
      {"keypoints_s", "keypoints", 4, "s"},    {"descriptors_s", "descriptors", 4, "s"},
      {"matching_s", "matching", 4, "s"},      {"extract_match_s", "descr. + matching", 4, "s"},
      {"ransac_s", "pose estimation", 4, "s"}, {"refine_s", "refinement", 4, "s"}};
  Table fails;
  fails.name = "table_8_failures";
  fails.title = "Instances without a pose, and why";
  fails.columns = {{"dataset", "dataset", 0, ""}, {"noise_mr", "noise", 2, "mr"},
                   {"method", "method", 0, ""},   {"refine", "refinement", 0, ""},
                   {"scene", "scene", 0, ""},     {"model", "model", 0, ""},
                   {"reason", "reason", 0, ""}};
  std::map<std::string, Plot> plots;
  for (const auto& j : jobs) {
    if (!j.ok) continue;
    const json& r = j.result;
    std::vector<double> rot, tr, res, inl;
    std::map<std::string, std::vector<double>> t;
    size_t n = 0, succ = 0, accd = 0, accc = 0, nopose = 0;
    for (const json& row : r["instances"]) {
      ++n;
      if (row.contains("timing"))
        for (auto it = row["timing"].begin(); it != row["timing"].end(); ++it)
          t[it.key()].push_back(it.value().get<double>());
      if (row["status"] != "ok") {
        ++nopose;
        if (fails.rows.size() < 200)
          fails.AddRow({r["dataset"].get<std::string>(), J(r, "noise_mr"),
                        r["method"].get<std::string>(), r["refine"].get<std::string>(),
                        row["scene"].get<std::string>(), row["model"].get<std::string>(),
                        row["status"].get<std::string>()});
        continue;
      }
      rot.push_back(J(row, "rot_err_deg"));
      tr.push_back(J(row, "trans_err_mr"));
      res.push_back(J(row, "residual_mr"));
      inl.push_back(J(row, "inliers"));
      succ += row["success"].get<bool>();
      accd += row["accepted"].get<bool>();
      accc += row["accepted"].get<bool>() && row["success"].get<bool>();
    }
    const double pct = n ? 100.0 / static_cast<double>(n) : std::nan("");
    acc.AddRow({r["dataset"].get<std::string>(), J(r, "noise_mr"), r["method"].get<std::string>(),
                r["refine"].get<std::string>(), n, succ * pct, accd * pct, accc * pct, Median(rot),
                Median(tr), Median(res), Median(inl), nopose});
    std::vector<double> em;
    for (size_t k = 0; k < t["keypoints_s"].size(); ++k)
      em.push_back(t["keypoints_s"][k] + t["descriptors_s"][k] + t["matching_s"][k]);
    tim.AddRow({r["dataset"].get<std::string>(), r["method"].get<std::string>(),
                r["refine"].get<std::string>(), Median(t["view_s"]), Median(t["keypoints_s"]),
                Median(t["descriptors_s"]), Median(t["matching_s"]), Median(em),
                Median(t["ransac_s"]), Median(t["refine_s"])});
    // Cumulative rotation-error curve per dataset (fraction of instances below x degrees).
    Plot& p = plots[r["dataset"].get<std::string>()];
    if (p.name.empty()) {
      std::string slug;
      for (char c : r["dataset"].get<std::string>())
        slug +=
            std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
      p.name = "figure_8_rotation_error_cdf_" + slug;
      p.title = "Fraction of instances registered within a rotation error, " +
                r["dataset"].get<std::string>();
      p.xlabel = "rotation error (deg)";
      p.ylabel = "fraction of instances";
    }
    PlotSeries s;
    s.label = r["method"].get<std::string>() + " + " + r["refine"].get<std::string>();
    s.style = "lines";
    for (double x : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 45.0, 90.0, 180.0}) {
      size_t k = 0;
      for (double e : rot) k += e <= x;
      s.x.push_back(x);
      s.y.push_back(n ? static_cast<double>(k) / static_cast<double>(n) : 0.0);
    }
    p.series.push_back(s);
  }
  out.tables = {acc, fails, tim};
  for (auto& kv : plots) out.plots.push_back(kv.second);
  // Finding: SBP vs the best FPFH pipeline per dataset (issue 15's accuracy target).
  std::map<std::string, std::map<std::string, double>> best;
  for (const auto& row : acc.rows) {
    const std::string d = row[0].text, m = row[2].text;
    best[d][m] = std::max(best[d].count(m) ? best[d][m] : 0.0, row[5].real);
  }
  for (const auto& [d, m] : best) {
    std::string line = StrCat("**", d, "**: best success rate per method (any refinement):");
    for (const auto& [k, v] : m) line += StrCat(" ", k, " ", FormatReal(v, 1), "%;");
    if (m.count("sbp_ransac") && (m.count("fpfh_ransac") || m.count("fpfh_prerejective"))) {
      const double f = std::max(m.count("fpfh_ransac") ? m.at("fpfh_ransac") : 0.0,
                                m.count("fpfh_prerejective") ? m.at("fpfh_prerejective") : 0.0);
      const double gap = f - m.at("sbp_ransac");
      line += gap <= 10.0
                  ? StrCat(" SBP is within 10 points of FPFH (gap ", FormatReal(gap, 1), ").")
                  : StrCat(" SBP trails FPFH by ", FormatReal(gap, 1),
                           " points (issue 15's target: within 10).");
    }
    out.findings.push_back(line);
  }
  {
    // Claim of 8.3: SBP descriptors + matching of a segmented view take around 0.14 s.
    Claim c;
    c.section = "8.3";
    c.claim = "Both the extraction of descriptors and matching takes around 0.14 s";
    c.thesis = "0.14 s (SBP, one object view, thesis's robot)";
    c.link = "table_8_3_timings";
    double worst = -1;
    std::string list;
    for (const auto& row : tim.rows) {
      if (row[1].text != "sbp_ransac" || row[7].kind != Cell::Kind::kReal) continue;
      worst = std::max(worst, row[7].real);
      list += StrCat(list.empty() ? "" : ", ", row[0].text, " ", row[2].text, " ",
                     FormatReal(row[7].real, 4), " s");
    }
    if (worst >= 0) {
      c.ours = "median descr. + matching per instance: " + list;
      c.verdict = worst <= 0.14 ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why = "every SBP configuration at most 0.14 s; measured on this machine, oracle crop views";
    } else {
      c.why = "the sweep has no sbp_ransac job";
    }
    out.claims.push_back(c);
  }
  return out;
}

}  // namespace

HRIBENCH_REGISTER_EXPERIMENT(Chapter8);

}  // namespace hribench::exp
