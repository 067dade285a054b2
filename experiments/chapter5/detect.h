// Chapter 5's detector jobs (thesis 5.1.4.1): keypoints of the job's detector on every model and
// scene, their repeatability (Eq. 5.7-5.8) per (scene, model instance), and for det_sbp every
// selection rule of params.sbp.rules from the same cached U_T patterns (Table 5.1, Fig. 5.6);
// det_sbp_frame adds the agreement of variant (b) with (a) (Fig. 5.5) and its time per cloud
// size (Fig. 5.3).
#pragma once

#include <nlohmann/json.hpp>

#include "core/cloud/benchmark.h"
#include "experiments/chapter5/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch5 {

// The detector part of a job's JSON record (kind "detector"). o.method starts with "det_".
nlohmann::json RunDetector(JobContext& ctx, const Chapter5Options& o,
                           const cloud::BenchmarkDataset& ds);

}  // namespace hribench::exp::ch5
