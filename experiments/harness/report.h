// The run report: one Markdown and one self-contained HTML file per run folder. A reader sees, in
// this order: the thesis claims the run checks with their verdicts (one table), the data-sanity
// warnings, the failed jobs, the figures, every table beside the thesis table it reproduces, the
// other findings, and last the provenance and the resolved configuration.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/util/table.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {

struct ReportInput {
  std::string title;        // report heading, e.g. "Chapter 5: SBP descriptor"
  std::string experiment;   // registered experiment name
  std::string description;  // Experiment::description()
  std::string config_text;  // the resolved YAML, shown verbatim
  std::vector<Table> tables;
  std::vector<Plot> plots;  // already written to run_dir/plots/ (WritePlot)
  std::vector<Claim> claims;          // AggregateOutput::claims (the summary table)
  std::vector<std::string> warnings;  // AggregateOutput::warnings (Markdown paragraphs)
  std::vector<std::string> findings;  // Markdown paragraphs (shown as preformatted-free text in HTML)
  // Folder of the thesis's tables (results/reference/thesis); a table whose thesis_reference is
  // "table_5_1_best_selection" is shown beside <reference_dir>/table_5_1_best_selection.csv.
  std::string reference_dir;
  // Provenance record of the run (the runner's provenance.json). The summary shows these keys when
  // present (first found wins): commit "git_commit"|"commit", dirty "git_dirty"|"dirty", machine
  // "machine" (string or {"host","system","release","arch"})|"hostname", cores "cores", threads,
  // wall time "wall_seconds"|"wall_time_s", started "start", finished "end", version
  // "hribench_version", compiler, config, jobs. The record follows as JSON with the per-job lists
  // "seeds" and "job_times" shortened to a count.
  nlohmann::json provenance;
  std::vector<std::string> failed_jobs;  // "hash: message (log path)"
};

// Writes run_dir/report.md, run_dir/report.html and run_dir/claims.json (atomically; creates
// run_dir). claims.json = {"title", "claims": [{"section","claim","thesis","ours","verdict","why",
// "link"}], "warnings": [...], "failed_jobs": N}: what the run index (index.h) reads.
//  - Tables are referenced as tables/<name>.csv and plots as plots/<name>.png (and .svg), relative
//    to run_dir, where the runner writes them with WriteTable / WritePlot.
//  - For each table with a thesis_reference: "hribench (this run)" and "Thesis (reference)" side by
//    side in HTML (one after the other in Markdown). A missing or unreadable reference CSV gives a
//    visible note naming the file instead of a crash.
//  - HTML is self-contained (inline CSS, no scripts, no external assets) and every text from the
//    input is HTML-escaped. The Markdown findings are inserted as Markdown in report.md and as
//    escaped paragraphs in report.html (with **bold** and `code` rendered).
//  - The output depends only on `in` and the reference files: the same input gives the same bytes.
void WriteReport(const ReportInput& in, const std::string& run_dir);

// The two documents as strings (used by WriteReport; exposed for tests and `hribench report`).
std::string ReportMarkdown(const ReportInput& in);
std::string ReportHtml(const ReportInput& in);
nlohmann::json ClaimsJson(const ReportInput& in);

// Escapes & < > " ' for HTML text and attribute values.
std::string HtmlEscape(const std::string& s);

}  // namespace hribench::exp
