// One model instance registered in its view (thesis 8.2.2.2): keypoints and descriptors of the
// view (the model's are dense, precomputed as in 8.3), the coarse pose from matches (a stage shared
// by the refinements), the refinement, the thesis's acceptance rule and the errors against the
// ground truth. The result is one row of the job's "instances".
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/cloud/benchmark.h"
#include "core/registration/registration.h"
#include "experiments/chapter8/options.h"
#include "experiments/chapter8/stages.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch8 {

// What a job derives once from its options and dataset.
struct JobSetup {
  Chapter8Options o;
  double mr = 0;     // the dataset's mesh resolution
  std::string type;  // descriptor: the method's first word (sbp, fpfh, shot)
  double R = 0;      // descriptor support radius (scene units)
  double nr = 0;     // normal radius (scene units)
  registration::AcceptanceOptions accept;
};
JobSetup MakeJobSetup(const Chapter8Options& o, double mr);

// Registers `model` (instance `inst` of scene `scene`) in `view`; `row` already names the scene
// and model and gets status ("ok" or why there is no pose), counts, timings (`view_s`: time to
// build the view) and, with a pose, the errors, residual, acceptance and success.
void RegisterInstance(JobContext& ctx, const JobSetup& s, const std::string& scene,
                      const cloud::BenchmarkInstance& inst, const CloudRef& model,
                      const CloudRef& view, double view_s, nlohmann::json* row);

}  // namespace hribench::exp::ch8
