// The one way the harness runs another program (Slurm's clients, gnuplot, git and dpkg-query
// for provenance): argv with PATH lookup, never a shell, so no value of ours is ever parsed as
// shell syntax. stdin is /dev/null; stdout and stderr are captured separately.
#pragma once

#include <string>
#include <vector>

namespace hribench::exp {

struct ProcessOptions {
  std::string cwd;             // run the program in this folder (empty: ours)
  bool capture_stdout = true;  // false: stdout goes to /dev/null
};

struct ProcessResult {
  int code = -1;  // exit status; 127 when the program could not be started; 128+N on signal N
  std::string out, err;
};

// Runs argv[0] with arguments argv[1..]. Safe to call from a multi-threaded process: everything
// the child needs is prepared before fork, and between fork and exec the child calls only
// async-signal-safe functions. Throws hribench::Error only when no child can be created.
ProcessResult RunProcess(const std::vector<std::string>& argv, const ProcessOptions& options = {});

}  // namespace hribench::exp
