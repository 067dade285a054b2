#include "experiments/chapter8/register.h"

#include <algorithm>
#include <vector>

#include "core/registration/ceres_refine.h"
#include "core/registration/pcl_prerejective.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"

namespace hribench::exp::ch8 {
namespace {

namespace reg = hribench::registration;
using json = nlohmann::json;
using Eigen::Vector3f;

// The coarse pose of one instance, as the stage stores it.
struct Coarse {
  bool ok = false;
  int inliers = 0;
  int correspondences = 0;
  Rigid3d T = Rigid3d::Identity();
  std::string summary;
  double matching_s = 0, ransac_s = 0;
};

// Coarse pose from the descriptors' matches: a stage shared by every refinement.
Coarse StageCoarse(JobContext& ctx, const JobSetup& s, uint64_t seed, const CloudRef& model,
                   const CloudRef& view, const std::vector<int>& mkp, const std::vector<int>& vkp,
                   const Desc& md, const Desc& vd) {
  const Chapter8Options& o = s.o;
  const double mr = s.mr;
  const std::string& method = o.method;
  std::vector<Vector3f> mk, vk;
  for (int i : mkp) mk.push_back(model.points[i]);
  for (int i : vkp) vk.push_back(view.points[i]);
  StageSpec cs{CoarseStage().name,
               {{"method", Value(method)},
                {"ratio", Value(o.match_ratio)},
                {"mutual", Value(o.match_mutual)},
                {"iterations", Value(o.ransac_iterations)},
                {"inlier", Value(o.ransac_inlier_mr * mr)},
                {"edge", Value(o.ransac_edge_similarity)},
                {"seed", Value(static_cast<int64_t>(seed & 0x7fffffffffffULL))}},
               {model.hash, view.hash, Hash(mkp.data(), mkp.size() * 4),
                Hash(vkp.data(), vkp.size() * 4), StrCat(s.type, s.R)},
               CoarseStage().version};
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
  Coarse c;
  c.ok = cr.Pod<int32_t>() != 0;
  c.inliers = cr.Pod<int32_t>();
  c.correspondences = cr.Pod<int32_t>();
  c.T = ReadPose(cr);
  const std::vector<char> msgv = cr.Vec<char>();
  c.summary.assign(msgv.begin(), msgv.end());
  c.matching_s = ca.timings.size() > 0 ? ca.timings[0] : 0.0;
  c.ransac_s = ca.timings.size() > 1 ? ca.timings[1] : 0.0;
  return c;
}

// The refined pose (params.refine = icp or ceres) from the coarse one.
Rigid3d Refine(JobContext& ctx, const JobSetup& s, const CloudRef& model, const CloudRef& view,
               const Rigid3d& T) {
  const Chapter8Options& o = s.o;
  const std::vector<Vector3f> mn = StageNormals(ctx, model, s.nr);
  reg::RefineResult rr;
  if (o.refine == "icp") {
    reg::IcpOptions io;
    io.max_correspondence_distance = o.refine_max_distance_mr * s.mr;
    rr = reg::PointToPlaneIcp(model.points, mn, view.points, T, io);
  } else {
    reg::CeresRefineOptions co;
    co.loss = reg::ParseRobustLoss(o.refine_loss);
    co.loss_scale = o.refine_loss_scale_mr * s.mr;
    co.max_correspondence_distance = o.refine_max_distance_mr * s.mr;
    rr = reg::CeresPointToPlane(model.points, mn, view.points, T, co);
  }
  ctx.Log(rr.report);
  return rr.T_view_model;
}

// Errors of pose T against the ground truth, the acceptance rule and success, into `row`.
void Evaluate(JobContext& ctx, const JobSetup& s, const cloud::BenchmarkInstance& inst,
              const CloudRef& model, const CloudRef& view, const Rigid3d& T, json* row) {
  const reg::Acceptance acc = reg::Accept(model.points, view.points, T, s.accept);
  Vector3f centroid = Vector3f::Zero();
  for (const auto& p : model.points) centroid += p;
  centroid /= static_cast<float>(model.points.size());
  const double re = reg::RotationErrorDeg(T, inst.T_scene_model);
  const double te = reg::TranslationError(T, inst.T_scene_model, centroid) / s.mr;
  (*row)["status"] = "ok";
  (*row)["rot_err_deg"] = re;
  (*row)["trans_err_mr"] = te;
  (*row)["residual_mr"] = acc.mean_residual / s.mr;
  (*row)["accepted"] = acc.accepted;
  (*row)["success"] = re < s.o.eval_rot_deg && te < s.o.eval_trans_mr;
  ctx.Log(StrCat("  rot ", re, " deg, trans ", te, " mr, ", acc.Summary()));
}

}  // namespace

JobSetup MakeJobSetup(const Chapter8Options& o, double mr) {
  JobSetup s;
  s.o = o;
  s.mr = mr;
  s.type = o.method.substr(0, o.method.find('_'));
  s.R = o.scale * mr;
  s.nr = o.normals_radius_mr * mr;
  s.accept.max_mean_residual = o.accept_max_residual_mr * mr;
  s.accept.clip_distance = o.accept_clip_mr * mr;
  return s;
}

void RegisterInstance(JobContext& ctx, const JobSetup& s, const std::string& scene,
                      const cloud::BenchmarkInstance& inst, const CloudRef& model,
                      const CloudRef& view, double view_s, json* row) {
  const Chapter8Options& o = s.o;
  double kp_s_v = 0;
  const int mmax = static_cast<int>(o.keypoints_model_max);
  std::vector<int> mkp;
  for (int k = 0, n = static_cast<int>(model.points.size()); k < std::min(n, mmax); ++k)
    mkp.push_back(n <= mmax ? k : static_cast<int>(static_cast<int64_t>(k) * n / mmax));
  const std::vector<int> vkp =
      StageKeypoints(ctx, view, s.R, o.keypoints_rule, static_cast<int>(o.keypoints_max), &kp_s_v);
  const Desc md = StageDescriptors(ctx, model, mkp, s.type, s.R, s.nr);
  const Desc vd = StageDescriptors(ctx, view, vkp, s.type, s.R, s.nr);
  const uint64_t seed = DeriveSeed(static_cast<uint64_t>(o.ransac_seed), scene + "/" + inst.model);
  const Coarse c = StageCoarse(ctx, s, seed, model, view, mkp, vkp, md, vd);
  ctx.Log(StrCat(scene, " / ", inst.model, ": ", view.points.size(), " view points, ", mkp.size(),
                 "/", vkp.size(), " keypoints, ", c.correspondences, " correspondences; ",
                 c.summary));
  (*row)["keypoints_model"] = mkp.size();
  (*row)["keypoints_view"] = vkp.size();
  (*row)["correspondences"] = c.correspondences;
  (*row)["inliers"] = c.inliers;
  json timing = {{"keypoints_s", kp_s_v},
                 {"descriptors_s", vd.seconds},
                 {"model_descriptors_s", md.seconds},
                 {"matching_s", c.matching_s},
                 {"ransac_s", c.ransac_s},
                 {"view_s", view_s}};
  if (!c.ok) {
    (*row)["status"] = c.summary;
    (*row)["timing"] = timing;
    return;
  }
  Timer rt;
  Rigid3d T = c.T;
  if (o.refine != "none") T = Refine(ctx, s, model, view, T);
  timing["refine_s"] = rt.Seconds();
  (*row)["timing"] = timing;
  Evaluate(ctx, s, inst, model, view, T, row);
}

}  // namespace hribench::exp::ch8
