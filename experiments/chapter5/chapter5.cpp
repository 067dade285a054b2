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
//
// The steps live in stage modules joined by one options struct (options.h, bound once to the
// config keys):
//   options.h    the parameters (Chapter5Options, BindChapter5Options)
//   dataset.h    loading at a noise level, the data sanity stage, the data's origin
//   stages.h     the cached stages: U_T candidates, PCL keypoints, normals, descriptors
//   detect.h     detector jobs: repeatability, selection rules, variant agreement (5.1.4.1)
//   describe.h   descriptor jobs: sampling, matching, precision-recall, separation (5.1.4.2)
//   results.h    aggregation's view of the job records
//   tables.h     one function per table; figures.h one per figure; claims.h the claims
#include <string>
#include <vector>

#include "experiments/chapter5/claims.h"
#include "experiments/chapter5/dataset.h"
#include "experiments/chapter5/describe.h"
#include "experiments/chapter5/detect.h"
#include "experiments/chapter5/figures.h"
#include "experiments/chapter5/options.h"
#include "experiments/chapter5/results.h"
#include "experiments/chapter5/tables.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

using json = nlohmann::json;

class Chapter5 : public Experiment {
 public:
  std::string name() const override { return "chapter5"; }
  std::string description() const override {
    return "Thesis 5.1: SBP keypoint detector and descriptor vs ISS3D, Harris3D, SHOT, FPFH, SI";
  }
  std::vector<ParamSpec> params() const override { return ch5::Chapter5Schema(); }
  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;
};

// One job: load the dataset at its noise level, check the data, run the detector or descriptor.
json Chapter5::RunJob(JobContext& ctx) const {
  using namespace ch5;
  const Chapter5Options o = Chapter5FromParams(ctx.params());
  double noise = 0;
  const cloud::BenchmarkDataset ds = LoadDataset(o, &noise);
  ctx.Log(ds.Summary());
  for (const auto& sc : ds.scenes) {
    std::string line =
        StrCat("scene ", sc.name, " noise ", sc.noise_mr, ": ", sc.cloud.size(), " points;");
    for (const auto& inst : sc.instances)
      line += StrCat(" ", inst.model, " overlap ", inst.overlap);
    ctx.Log(line);
  }
  // Data sanity first (issue 12): every (scene, instance), before any detector or descriptor.
  json sanity = CheckDataSanity(ctx, o, ds);
  json out = o.is_detector() ? RunDetector(ctx, o, ds)     // 5.1.4.1
                             : RunDescriptor(ctx, o, ds);  // 5.1.4.2
  out["sanity"] = std::move(sanity);
  out["normal_orientation"] = NormalRules(ds);
  out["resolution_used"] = ds.ResolutionUsed();
  out["method"] = o.method;
  out["dataset"] = o.DatasetName();
  out["noise_mr"] = noise;
  out["scale"] = o.scale;
  out["mesh_resolution"] = ds.mesh_resolution;
  out["scenes"] = ds.scenes.size();
  return out;
}

// One function per table and figure, in the order of the report.
AggregateOutput Chapter5::Aggregate(const std::vector<JobOutcome>& outcomes) const {
  using namespace ch5;
  AggregateOutput out;
  const Ch5Jobs jobs = CollectJobs(outcomes);
  const SanitySummary sanity = AddDataSanityTables(jobs, &out);
  AddRepeatabilityTable(jobs, &out);
  const std::vector<RuleScores> rules = ScoreSelectionRules(jobs);
  AddTable51(rules, &out);              // Table 5.1
  AddFigure56(rules, &out);             // Fig. 5.6
  AddFigures53And55(jobs, &out);        // Figs. 5.3, 5.5
  AddRepeatabilityFigures(jobs, &out);  // Figs. 5.7-5.11
  AddMatchingAucTable(jobs, &out);
  AddSeparationTable(jobs, &out);
  const DescriptorSizes sizes = MeasureDescriptorSizes(jobs);
  AddTable52(sizes, &out);         // Table 5.2
  AddMatchingFigures(jobs, &out);  // Figs. 5.12-5.16
  AddChapter5Claims(jobs, sanity, sizes, &out);
  if (jobs.failed) out.findings.push_back(StrCat(jobs.failed, " job(s) failed; see the run log."));
  out.warnings = sanity.warnings;
  bool synthetic = false;
  for (const auto& o : jobs.origin) synthetic |= o.second.kind == DataOrigin::Kind::kSynthetic;
  if (synthetic)
    out.warnings.push_back(
        "SYNTHETIC data: how hribench's generated Random Views compare with real range scans in "
        "the same protocol (a view against a full model), as measured on 2026-12-15 by `make "
        "compare-real-scans` (docs/datasets.md; not recomputed by this run): SHOT and FPFH AUCs "
        "within 2x of the real Stanford dragon scans' at 10 and 15 mr; Spin Images 2-5.5x higher "
        "on the synthetic views than on the real scans; SBP near chance on the real scans (AUC at "
        "most 0.015). Verdicts on synthetic data are about the generator.");
  return out;
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter5);

}  // namespace
}  // namespace hribench::exp
