// Per-process state of job execution (execute.cpp), shared with the local executor that
// reports on it (runner.cpp). Not for chapters: they see only JobContext.
#pragma once

#include <mutex>
#include <set>
#include <string>

#include "experiments/harness/inputs.h"

namespace hribench::exp {

// State shared by all jobs of one runner process.
struct StageState {
  bool force = false;
  std::mutex mu;
  std::set<std::string> forced;  // keys recomputed in this process under --force
  // "name key12" of stages recomputed because an input they read changed (for the run summary).
  std::set<std::string> invalidated;
};
StageState& ProcessStageState();

// One hash cache and validation memo per cache folder for the whole process.
InputHashes& ProcessInputHashes(const std::string& cache_dir);

}  // namespace hribench::exp
