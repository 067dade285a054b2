// The cache and run-folder layout: the one place that spells these paths.
//
// Cache (shared between runs and jobs; safe for concurrent runners and Slurm tasks):
//   <cache>/jobs/<experiment>/<hh>/<hash>.json    one result record per job (atomic write)
//   <cache>/stages/<stage>/<hh>/<key>.bin         stage artifact bytes (atomic write)
//   <cache>/stages/<stage>/<hh>/<key>.json        its metadata, written after the bytes
//   <cache>/locks/job-<hash>.lock                 flock files: one computation per key
//   <cache>/locks/stage-<key>.lock
// Run folder:
//   <run>/logs/<hash12>.log                       one log per job
#pragma once

#include <string>

#include "experiments/harness/experiment.h"

namespace hribench::exp {

// The cache folder: the --cache flag, else $HRIBENCH_CACHE, else results/cache under the working
// directory (as Hydra and Snakemake default their outputs to the working directory).
std::string ResolveCacheDir(const std::string& flag);

// Path of a job's result record.
std::string JobResultPath(const std::string& cache_dir, const std::string& experiment,
                          const std::string& hash);
std::string JobLockPath(const std::string& cache_dir, const std::string& hash);

// Folder of a stage's artifact and its path without extension (".bin" bytes, ".json" metadata).
std::string StageDir(const std::string& cache_dir, const std::string& stage,
                     const std::string& key);
std::string StageBase(const std::string& cache_dir, const std::string& stage,
                      const std::string& key);
std::string StageLockPath(const std::string& cache_dir, const std::string& key);
// True when both files of the stage's artifact exist (not verified: reading verifies).
bool StageCached(const std::string& cache_dir, const StageSpec& spec);

// A job's log in a run folder, and the folder of all of them.
std::string JobLogPath(const std::string& run_dir, const std::string& hash);
std::string JobLogDir(const std::string& run_dir);

}  // namespace hribench::exp
