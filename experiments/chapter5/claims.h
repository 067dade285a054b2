// Chapter 5's claims: the thesis's quantitative statements of 5.1.4 checked on the run's data,
// each with the test applied in its "why", "not checked" when its data failed the data sanity gate
// (issue 12) or the sweep lacks the jobs it needs.
#pragma once

#include "experiments/chapter5/results.h"

namespace hribench::exp::ch5 {

void AddChapter5Claims(const Ch5Jobs& jobs, const SanitySummary& sanity,
                       const DescriptorSizes& sizes, AggregateOutput* out);

}  // namespace hribench::exp::ch5
