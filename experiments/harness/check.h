// Regression check of a run's tables against golden tables (`hribench check RUN --against DIR`)
// and blessing of new golden tables (`hribench golden RUN --into DIR`, `make golden`).
//
// A golden folder holds <name>.csv files (copies of a run's tables/<name>.csv) and tolerances.yaml:
//
//   default: {abs: 0, rel: 0}          # optional; applies to every numeric column
//   tables:                            # optional; per table, per column
//     table_3_3_descriptor_cv_accuracy:
//       default: {abs: 0.1}            # optional; this table's default (overrides the global one)
//       accuracy: {abs: 0.5}           # column "accuracy"
//       std: {abs: 1.0, rel: 0.05}
//
// A tolerance spec has keys abs and/or rel (non-negative numbers; a missing key is 0). A numeric
// cell passes when |golden - run| <= abs OR |golden - run| <= rel * |golden|. Text cells, empty
// cells and nan/inf must match exactly (a 1e-9 relative slack absorbs decimal-text rounding).
// A missing tolerances.yaml means exact comparison. "default" inside a table is reserved (it is
// the table's default, not a column).
// Unknown keys (top level, tolerance spec), tables without a golden CSV and columns absent from the
// golden table are errors naming tolerances.yaml:LINE.
#pragma once

#include <string>
#include <vector>

namespace hribench::exp {

struct CheckOptions {
  std::string run_dir;     // run folder; its tables are read from run_dir/tables/<name>.csv
  std::string golden_dir;  // folder of golden <name>.csv files and tolerances.yaml
};

struct CheckReport {
  int tables_compared = 0;  // golden tables found in the run with matching shape
  int cells_compared = 0;
  // One line per cell outside tolerance:
  // "TABLE row R (key=K) column C: golden X, run Y, |diff| D > tol T" (R counts data rows from 1,
  // K is the golden row's first-column value, T = max(abs, rel*|X|)); text cells end in
  // "text differs" instead of the numeric part.
  std::vector<std::string> differences;
  // Structural problems: unreadable/malformed files, bad tolerances.yaml, a golden table missing
  // from the run, a run table (other than a timing table) missing from the golden folder, a
  // missing or extra column, a row count mismatch, no golden tables at all.
  std::vector<std::string> errors;
  bool ok() const { return differences.empty() && errors.empty(); }
};

// Compares every golden <name>.csv with run_dir/tables/<name>.csv, cell by cell (columns matched by
// name). Never throws for bad input: every problem is reported in the CheckReport.
CheckReport CheckAgainstGolden(const CheckOptions& options);

// Copies run_dir/tables/*.csv into golden_dir (atomically, creating it), removes golden *.csv that
// the run no longer produces, keeps an existing tolerances.yaml and writes a commented default one
// (exact comparison) if absent. Throws hribench::Error when run_dir/tables has no CSV.
void WriteGolden(const std::string& run_dir, const std::string& golden_dir);

}  // namespace hribench::exp
