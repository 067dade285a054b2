// Chapter 5's tables (thesis 5.1.4): one function per table, from the jobs' records.
#pragma once

#include <string>
#include <vector>

#include "experiments/chapter5/results.h"

namespace hribench::exp::ch5 {

// table_5_data_sanity (per dataset and noise level) and table_5_data_sanity_flagged (issue 12);
// returns the flags per dataset and the report's warnings.
SanitySummary AddDataSanityTables(const Ch5Jobs& jobs, AggregateOutput* out);
// table_5_repeatability: r_abs, r_rel per (dataset, noise, scale, detector).
void AddRepeatabilityTable(const Ch5Jobs& jobs, AggregateOutput* out);

// The selection rules of a dataset's det_sbp jobs, averaged over noise levels and scales, with
// their normalised values and rscore (Eq. 5.9): Table 5.1 and Fig. 5.6.
struct RuleScores {
  std::string dataset;
  std::vector<std::string> rules;  // in the jobs' order
  std::vector<double> rabs, rrel, n_abs, n_rel, rscore;
  int best = -1;  // index of the best finite rscore, -1 if none
};
std::vector<RuleScores> ScoreSelectionRules(const Ch5Jobs& jobs);
// table_5_1_all_configurations and table_5_1_best_selection (Table 5.1).
void AddTable51(const std::vector<RuleScores>& scores, AggregateOutput* out);

// table_5_matching_auc: AUC per (dataset, noise, scale, descriptor).
void AddMatchingAucTable(const Ch5Jobs& jobs, AggregateOutput* out);
// table_5_descriptor_separation and its finding.
void AddSeparationTable(const Ch5Jobs& jobs, AggregateOutput* out);
// table_5_2_descriptor_sizes (Table 5.2).
void AddTable52(const DescriptorSizes& sizes, AggregateOutput* out);

}  // namespace hribench::exp::ch5
