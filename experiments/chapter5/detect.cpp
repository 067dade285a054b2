#include "experiments/chapter5/detect.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/kdtree.h"
#include "core/eval/matching.h"
#include "core/eval/repeatability.h"
#include "core/features3d/sbp.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter5/stages.h"

namespace hribench::exp::ch5 {

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
using json = nlohmann::json;
using Eigen::Vector3f;

json RunDetector(JobContext& ctx, const Chapter5Options& o, const cloud::BenchmarkDataset& ds) {
  const std::string& method = o.method;
  const double mr = ds.mesh_resolution;
  const double scale = o.scale;
  const double R = scale * mr;
  const int min_nb = o.sbp_min_neighbours;
  auto parse = [](const char* key, const std::string& text) {
    try {
      return k3::ParseSelectionRule(text);
    } catch (const Error& e) {
      throw Error(StrCat(key, ": ", e.what()));
    }
  };
  const k3::SelectionRule main_rule = parse("params.sbp.rule", o.sbp_rule);
  std::vector<k3::SelectionRule> rules;
  if (method == "det_sbp")
    for (const auto& r : o.sbp_rules) rules.push_back(parse("params.sbp.rules", r));
  eval::RepeatabilityOptions ro;
  ro.mesh_resolution = mr;
  ro.visibility_radius_mr = o.visibility_mr;
  ro.eps_mr = o.eps_mr;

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
      d.kp = StagePclKeypoints(ctx, o, c, mr, &d.seconds);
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

}  // namespace hribench::exp::ch5
