// Chapter 3.1's tables, plots and findings from one job's typed result: one function per thesis
// table or figure (Tables 3.1-3.8, Figs. 3.3-3.8), plus the selection rule run on the thesis's own
// Table 3.3 (results/reference/thesis/).
#pragma once

#include <string>
#include <vector>

#include "core/eval/selection.h"
#include "experiments/chapter3/result.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

// Everything Aggregate shows for one finished job; `selection` are the job's selection options
// (for the check against the thesis's Table 3.4).
AggregateOutput BuildChapter3Output(const Chapter3Result& r,
                                    const eval::SelectionOptions& selection);

// One finished job of a sweep: the swept values ("params.oisvm.eta=0.5") and its result.
struct SweepJob {
  std::string swept;
  Chapter3Result result;
};
// "table_3_sweep": one row per job of a sweep (an eta or C sweep, two dictionaries...), each
// job's headline numbers side by side: best single descriptor and its CV accuracy, the mean CV
// accuracy of all descriptors, the best single and DLC test accuracies, the selection's size and,
// for oisvm_online, the basis of the continual table after the last training sequence.
Table SweepTable(const std::vector<SweepJob>& jobs);

}  // namespace hribench::exp::ch3
