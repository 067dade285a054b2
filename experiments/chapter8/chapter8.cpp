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
#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "core/cloud/kdtree.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter5/dataset_layout.h"
#include "experiments/chapter8/options.h"
#include "experiments/chapter8/register.h"
#include "experiments/chapter8/segment.h"
#include "experiments/chapter8/stages.h"
#include "experiments/chapter8/tables.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

using ch8::Chapter8FromParams;
using ch8::Chapter8Options;
using ch8::CloudRef;
using json = nlohmann::json;
using Eigen::Vector3f;

class Chapter8 : public Experiment {
 public:
  std::string name() const override { return "chapter8"; }
  std::string description() const override {
    return "Thesis 8.2.2: object registration from SBP matches (RANSAC + Umeyama, ICP/Ceres "
           "refinement) vs PCL FPFH/SHOT pipelines";
  }
  std::vector<ParamSpec> params() const override { return ch8::Chapter8Schema(); }
  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    return ch8::AggregateChapter8(jobs);
  }
};

// The job's dataset, checked: scenes of the chosen noise level and a positive mesh resolution.
cloud::BenchmarkDataset LoadDataset(const Chapter8Options& o) {
  cloud::BenchmarkLayout layout;
  layout.root = o.root;
  layout.name = layout.root;
  ApplyBenchmarkLayoutParams(o.layout_params, &layout);
  const double noise = o.noise_mr;
  if (noise >= 0) layout.noise_levels_mr = {noise};
  layout.max_scenes = static_cast<size_t>(o.max_scenes);
  const std::string lerr = layout.Check();
  if (!lerr.empty()) throw Error("dataset: " + lerr);
  cloud::BenchmarkDataset ds = cloud::LoadBenchmark(layout);
  if (ds.scenes.empty())
    throw Error(StrCat("dataset.root ", layout.root, ": no scenes (dataset.noise_mr ", noise, ")"));
  if (!(ds.mesh_resolution > 0))
    throw Error(StrCat("dataset.root ", layout.root, ": mesh resolution not positive"));
  return ds;
}

// params.view = oracle: the scene points within `crop` of the model placed by the ground truth.
std::vector<Vector3f> OracleView(const CloudRef& model, const cloud::BenchmarkInstance& inst,
                                 const cloud::BenchmarkScene& scene, float crop) {
  std::vector<Vector3f> placed;
  for (const auto& p : model.points)
    placed.push_back((inst.T_scene_model * p.cast<double>()).cast<float>());
  const cloud::KdTree tree(placed);
  std::vector<Vector3f> view;
  for (const auto& p : scene.cloud.points)
    if (tree.AnyWithin(p, crop)) view.push_back(p);
  return view;
}

json Chapter8::RunJob(JobContext& ctx) const {
  const Chapter8Options o = Chapter8FromParams(ctx.params());
  const cloud::BenchmarkDataset ds = LoadDataset(o);
  const double mr = ds.mesh_resolution;
  ctx.Log(ds.Summary());
  const ch8::JobSetup setup = ch8::MakeJobSetup(o, mr);
  const bool oracle = o.view == "oracle";
  const bool segmented = o.view == "segmented";

  std::vector<CloudRef> models(ds.models.size());
  for (size_t m = 0; m < ds.models.size(); ++m) {
    models[m].points = ds.models[m].mesh.vertices;
    models[m].faces = ds.models[m].mesh.faces;
    models[m].viewpoint = ds.models[m].viewpoint;
    models[m].hash = ch8::CloudHash(models[m].points);
  }
  json rows = json::array();
  for (const auto& scene : ds.scenes) {
    const std::string scene_hash = segmented ? ch8::CloudHash(scene.cloud.points) : "";
    for (const auto& inst : scene.instances) {
      json row = {{"scene", scene.name}, {"model", inst.model}};
      const CloudRef& model = models[inst.model_index];
      Timer seg_t;
      CloudRef view;
      view.viewpoint = scene.viewpoint;
      if (oracle) {
        view.points = OracleView(model, inst, scene, static_cast<float>(o.view_crop_mr * mr));
      } else if (segmented) {
        const ch8::SegmentedView sv =
            ch8::SegmentInstance(ctx, scene, scene_hash, model, inst, o.prior_offset_m,
                                 DeriveSeed(static_cast<uint64_t>(o.ransac_seed),
                                            "prior/" + scene.name + "/" + inst.model),
                                 static_cast<float>(o.view_crop_mr * mr));
        row["segment_s"] = sv.seconds;
        row["prior_error_m"] = sv.prior_error;
        row["cluster_on_object"] = sv.on_object;
        ctx.Log(StrCat(scene.name, " / ", inst.model, ": ", sv.status, " (", sv.cluster.size(),
                       " cluster points, ", sv.seconds, " s)"));
        if (!sv.ok) {
          row["status"] = sv.status;
          rows.push_back(row);
          continue;
        }
        for (int i : sv.cluster) view.points.push_back(scene.cloud.points[i]);
      } else {
        view.points = scene.cloud.points;
        view.faces = scene.faces;
      }
      const double view_s = segmented ? row["segment_s"].get<double>() : seg_t.Seconds();
      view.hash = ch8::CloudHash(view.points);
      row["view_points"] = view.points.size();
      if (view.points.size() < 10) {
        row["status"] = "empty view";
        rows.push_back(row);
        continue;
      }
      ch8::RegisterInstance(ctx, setup, scene.name, inst, model, view, view_s, &row);
      rows.push_back(row);
    }
  }
  json out;
  std::string root = o.root;
  while (!root.empty() && root.back() == '/') root.pop_back();
  out["dataset"] = o.name.empty() ? root.substr(root.find_last_of('/') + 1) : o.name;
  out["noise_mr"] = o.noise_mr;
  out["method"] = o.method;
  out["refine"] = o.refine;
  if (o.view != "oracle") out["view"] = o.view;
  out["mr"] = mr;
  out["instances"] = rows;
  return out;
}

}  // namespace

HRIBENCH_REGISTER_EXPERIMENT(Chapter8);

}  // namespace hribench::exp
