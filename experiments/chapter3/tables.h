// Chapter 3.1's tables, plots and findings from one job's typed result: one function per thesis
// table or figure (Tables 3.1-3.8, Figs. 3.3-3.8), plus the selection rule run on the thesis's own
// Table 3.3 (results/reference/thesis/).
#pragma once

#include "core/eval/selection.h"
#include "experiments/chapter3/result.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

// Everything Aggregate shows for one finished job; `selection` are the job's selection options
// (for the check against the thesis's Table 3.4).
AggregateOutput BuildChapter3Output(const Chapter3Result& r,
                                    const eval::SelectionOptions& selection);

}  // namespace hribench::exp::ch3
