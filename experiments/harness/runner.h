// The sweep runner: config -> validated plan -> grid of jobs -> cached execution -> aggregation ->
// tables, plots, report and provenance in a run folder.
//
// Cache layout (shared between runs and jobs; safe for concurrent runners and Slurm tasks):
//   <cache>/jobs/<experiment>/<hh>/<hash>.json    one result record per job (atomic write)
//   <cache>/stages/<stage>/<hh>/<key>.bin         stage artifact bytes (atomic write)
//   <cache>/stages/<stage>/<hh>/<key>.json        its metadata, written after the bytes
//   <cache>/locks/...                             flock files: one computation per key
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {

struct RunOptions {
  std::string config_path;
  std::vector<std::string> overrides;  // "a.b=3" sets, "a.b=3,5,8" sweeps
  int jobs = 0;                        // local worker threads; <= 0: all cores
  std::string out_dir;                 // run folder; empty: results/runs/<config>/<timestamp>
  std::string cache_dir;               // empty: $HRIBENCH_CACHE or results/cache
  bool dry_run = false;                // print the jobs, run nothing
  bool force = false;                  // recompute jobs and stages even if cached
  bool fail_fast = false;              // stop scheduling after the first failure
  bool quiet = false;                  // no progress lines
};

// One point of the grid.
struct Job {
  size_t index = 0;                     // position in grid order
  ParamMap params;                      // resolved dataset.* and params.*
  std::string hash;                     // HashParams(params) with the experiment name
  uint64_t seed = 0;                    // derived from hash
  std::vector<std::string> swept_keys;  // the keys that vary across the grid (for progress)
};

struct OutputOptions {
  bool tables = true;
  bool plots = true;
  bool report = true;
  std::string title;
};

// A validated run: what `hribench run` will do.
struct Plan {
  std::string config_path;
  std::string config_name;  // file stem of the config
  std::unique_ptr<Experiment> experiment;
  ParamMap base;  // params before sweeping
  std::vector<std::string> sweep_keys;
  std::vector<Job> jobs;  // grid order, duplicates removed
  OutputOptions outputs;
  std::string resolved_yaml;  // the resolved config as YAML (written into the run folder)
};

// Loads and validates; throws ConfigError (FILE:LINE:COL: message) on any problem.
Plan MakePlan(const std::string& config_path, const std::vector<std::string>& overrides);

// The cache folder for options (flag, $HRIBENCH_CACHE, or <repo>/results/cache).
std::string ResolveCacheDir(const std::string& flag);

// Path of a job's result record in the cache.
std::string JobResultPath(const std::string& cache_dir, const std::string& experiment,
                          const std::string& hash);
// Reads and validates a job result record; false if missing or invalid (then it is recomputed):
// its checksum (a hand-edited or damaged record is warned about), its job hash, and the files
// the job read (stat first, rehashed only when size, mtime or inode changed). `why` receives the
// reason a present record is not used ("2 of its 14 input files changed (/abs/path)").
bool ReadJobResult(const std::string& path, const std::string& hash, nlohmann::json* record,
                   std::string* why = nullptr);

// Runs one job in this process (used by the local executor and by Slurm tasks). Writes the
// result record atomically; returns true on success. `log_path` receives the job's log.
struct JobRunInfo {
  bool ok = false;
  bool reused = false;
  double seconds = 0.0;
  std::string error;
  int stages_computed = 0, stages_reused = 0;
  size_t inputs = 0;           // files the job read (recorded in its result record)
  nlohmann::json stage_times;  // [{name, key, seconds, reused}]
};
JobRunInfo ExecuteJob(const Experiment& experiment, const Job& job, const std::string& cache_dir,
                      const std::string& log_path, const std::string& run_dir, int threads,
                      bool force);

// Aggregates whatever results exist for the plan's jobs and writes tables, plots, report and
// results.jsonl into run_dir. Returns the number of jobs without a valid result.
struct AggregateInfo {
  size_t missing = 0;
  std::vector<std::string> failed;  // "hash: message (log path)"
};
AggregateInfo AggregateRun(const Plan& plan, const std::string& cache_dir,
                           const std::string& run_dir, const nlohmann::json& provenance,
                           const std::vector<std::string>& failed_jobs);

// `hribench run`: returns the process exit code (0 ok, 1 some jobs failed, 2 config error).
int RunLocal(const RunOptions& options);

// Provenance common to every run folder: git commit/dirty, compiler, libraries, machine, cores.
nlohmann::json BaseProvenance();

// Creates results/runs/<name>/<timestamp> (or uses `out_dir`) and the `latest` symlink. A
// non-empty `out_dir` is used only if it holds a run of the same resolved config (a resume);
// otherwise ConfigError, so a run folder never mixes two runs' tables.
std::string MakeRunDir(const std::string& config_name, const std::string& out_dir,
                       const std::string& resolved_yaml);

}  // namespace hribench::exp
