// Chapter 6's claims and findings: the thesis's statements of 6.3 checked on the run's jobs, each
// with the test applied in its "why", "not checked" when the sweep lacks the jobs it needs.
#pragma once

#include "experiments/chapter6/results.h"

namespace hribench::exp::ch6 {

// The bars on gold transcriptions as findings, the AcC claim of Table 6.3 and the LU4R
// claim (not checked), and what is not reproduced.
void AddGoldClaims(const Ch6Jobs& g, AggregateOutput* out);

}  // namespace hribench::exp::ch6
