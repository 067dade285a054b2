// Parameters and aggregation (tables, plots, findings) of the chapter4 experiment.
#pragma once

#include <vector>

#include "experiments/harness/experiment.h"

namespace hribench::exp::ch4 {

std::vector<ParamSpec> ParamSpecs();
AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs);

}  // namespace hribench::exp::ch4
