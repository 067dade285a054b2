// Chapter 5's figures (thesis 5.1.4): one function per figure or figure family, from the jobs'
// records. Timings (Figs. 5.3, 5.8, 5.11, 5.13, 5.16) appear only here, never in tables.
#pragma once

#include <vector>

#include "experiments/chapter5/results.h"
#include "experiments/chapter5/tables.h"

namespace hribench::exp::ch5 {

// Fig. 5.6: normalised r_abs vs r_rel per selection rule, the best rscore highlighted.
void AddFigure56(const std::vector<RuleScores>& scores, AggregateOutput* out);
// Fig. 5.5 (agreement of SBP (b) with (a) by scale) and Fig. 5.3 (time of (a) vs cloud size).
void AddFigures53And55(const Ch5Jobs& jobs, AggregateOutput* out);
// Figs. 5.7/5.9/5.10 (r_abs, r_rel by scale) and 5.8/5.11 (detection time per point), per dataset.
void AddRepeatabilityFigures(const Ch5Jobs& jobs, AggregateOutput* out);
// Figs. 5.12/5.14/5.15 (precision-recall panels per noise and scale) and 5.13/5.16 (time per
// correspondence), per dataset.
void AddMatchingFigures(const Ch5Jobs& jobs, AggregateOutput* out);

}  // namespace hribench::exp::ch5
