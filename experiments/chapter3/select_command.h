// `hribench select --table FILE.csv [--out SELECTED.csv]`: the descriptor-selection rule of the
// thesis (Sect. 3.1.4.3, Eq. 3.4, Algorithm 1; core/eval/selection.h) on any accuracy table.
//
// Accepted tables:
//  - long form: columns `descriptor,size,accuracy` (other columns ignored); an optional `group`
//    (or `modality`) column makes the rule run per group, as the thesis does for visual and depth;
//  - the thesis's Table 3.3 form (results/reference/thesis/table_3_3_descriptor_cv_accuracy.csv):
//    `division,level,dictionary_size,descriptor_size` plus `<group>_mean` columns (visual_mean,
//    depth_mean); each `<group>_mean` column is one group.
// Prints the selected rows (group, descriptor, size, accuracy, interval, weight) and, with --out,
// writes them as CSV with those columns.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/eval/selection.h"
#include "core/util/table.h"

namespace hribench::exp {

// Candidates of an accuracy table in either accepted form (names as "<group> |D|=<d> L=<l> S=<s>"
// for the Table 3.3 form). Throws hribench::Error naming `path` and the expected columns.
std::vector<eval::SelectionCandidate> ReadSelectionCandidates(const Table& table, const std::string& path);

// Returns 0 on success, 1 when the table cannot be read or lacks the needed columns (message on
// `err`, naming the file and the expected columns). Default intervals [0,150), [150,350), [350,inf)
// and ratio 0.95.
int RunSelectCommand(const std::string& table_csv, const std::string& out_csv, std::ostream& out,
                     std::ostream& err);
int RunSelectCommand(const std::string& table_csv, const std::string& out_csv,
                     const eval::SelectionOptions& options, std::ostream& out, std::ostream& err);

}  // namespace hribench::exp
