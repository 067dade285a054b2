// The run index: results/index.html, one page that lists every run of every chapter (every run
// folder results/runs/<config>/<time>/), newest first, with its config, profile, date, commit,
// status and the verdicts of the thesis claims it checks, each linking to the run's report.html.
// Rebuilt after every run (runner) and by `hribench report`.
#pragma once

#include <string>
#include <vector>

namespace hribench::exp {

// What the index shows of one run folder, read from provenance.json, claims.json (report.h),
// failed.txt and the folder's name.
struct RunSummary {
  std::string config;      // the folder under runs/, e.g. "chapter5-small"
  std::string folder;      // the run folder's name, e.g. "20261215-132229"
  std::string profile;     // "small", "full" or "default" (from the config name's suffix)
  std::string experiment;  // provenance "experiment"
  std::string title;       // report title (claims.json), "" when there is no report
  std::string start;       // provenance "start" (ISO 8601, UTC), else the folder name
  std::string commit;      // first 10 hex digits of provenance "git_commit" ("+dirty" appended)
  std::string status;      // "ok", "N failed jobs", "no report (aggregation failed?)", "running?"
  bool ok = false;         // a report exists and no job failed
  int holds = 0, fails = 0, unchecked = 0;  // claim verdicts
  int warnings = 0;                         // data-sanity warnings
  std::vector<std::string> claim_lines;     // "holds: <claim> (<section>)" per claim
};

// Every run folder under results_dir/runs/*/* (the "latest" links skipped), newest first (by
// start time, then config name). Unreadable or missing files give a status, never a throw.
std::vector<RunSummary> ScanRuns(const std::string& results_dir);

// The page (self-contained HTML, links relative to results_dir).
std::string RunIndexHtml(const std::vector<RunSummary>& runs);

// Writes results_dir/index.html (atomically); returns its path.
std::string WriteRunIndex(const std::string& results_dir);

// When run_dir is <results>/runs/<config>/<time>, rebuilds <results>/index.html and returns its
// path; else (a run written with --out elsewhere) returns "". Never throws: a failure is printed
// as a warning on stderr, since the run itself succeeded.
std::string UpdateRunIndexFor(const std::string& run_dir);

// `hribench report [RESULTS] [--check] [--run DIR]... [--screenshots DIR]`.
struct ReportCommandOptions {
  std::string results_dir = "results";
  // Render in headless Chromium (browser_check.h): index.html, the newest report of every config
  // (runs/<config>/<time>/) and each run_dirs report; a screenshot of the top of each report is
  // written to <run>/screenshot.png. Exit 1 when any page has a problem.
  bool check = false;
  std::vector<std::string> run_dirs;
  // Also copy each checked report's screenshot to <screenshots_dir>/<config>.png, the profile
  // suffix dropped ("chapter5-small" -> chapter5.png): docs/screenshots/.
  std::string screenshots_dir;
  std::string chromium;  // "" = $HRIBENCH_CHROMIUM or chromium
};
int ReportCommand(const ReportCommandOptions& o);

}  // namespace hribench::exp
