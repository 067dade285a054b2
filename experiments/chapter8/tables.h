// Chapter 8's tables, plots, findings and claims, built from the jobs' results (RunJob's
// "instances" rows): registration success and errors, failures with their reasons, per-stage
// timings beside thesis 8.3, the rotation-error CDF per dataset.
#pragma once

#include <vector>

#include "experiments/harness/experiment.h"

namespace hribench::exp::ch8 {

AggregateOutput AggregateChapter8(const std::vector<JobOutcome>& jobs);

}  // namespace hribench::exp::ch8
