// Chapter 5's descriptor jobs (thesis 5.1.4.2): params.desc.points random scene points per scene
// with a ground-truth model point within eps, their descriptors and their model points', nearest /
// second-nearest model descriptor, 1-precision vs recall over the ratio threshold (Eq. 5.10-5.12)
// and its AUC, time per correspondence, and the separation diagnostic (distance to the
// ground-truth model point's descriptor vs another one's).
#pragma once

#include <nlohmann/json.hpp>

#include "core/cloud/benchmark.h"
#include "experiments/chapter5/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch5 {

// The descriptor part of a job's JSON record (kind "descriptor"). o.method starts with "desc_".
nlohmann::json RunDescriptor(JobContext& ctx, const Chapter5Options& o,
                             const cloud::BenchmarkDataset& ds);

}  // namespace hribench::exp::ch5
