// `hribench bench runner`: runner overhead on N trivial jobs (toy experiment, mode=direct), and a
// fully cached rerun of the same jobs. Targets (issue 2): < 2 ms per job, cached rerun < 2 s for
// 10,000 jobs.
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/runner.h"

namespace hribench::exp {
namespace {

void RunnerBench(BenchContext& ctx) {
  const int n = ctx.quick ? 1000 : 10000;
  const std::string tmp = (std::filesystem::temp_directory_path() /
                           ("hribench-bench-runner-" + std::to_string(getpid())))
                              .string();
  std::filesystem::remove_all(tmp);
  MakeDirs(tmp);
  const std::string cfg = tmp + "/bench.yaml";
  WriteFileAtomic(
      cfg, "experiment: toy\nparams:\n  mode: direct\nsweep:\n  x: [" + [n] {
        std::string s;
        for (int i = 0; i < n; ++i) s += (i ? "," : "") + std::to_string(i);
        return s;
      }() + "]\noutputs:\n  plots: false\n  report: false\n");
  RunOptions o;
  o.config_path = cfg;
  o.cache_dir = tmp + "/cache";
  o.out_dir = tmp + "/run1";
  o.quiet = true;
  o.jobs = ctx.threads;
  Timer t;
  if (RunLocal(o) != 0) throw Error("bench runner: first run failed");
  const double first = t.Seconds();
  o.out_dir = tmp + "/run2";
  t.Restart();
  if (RunLocal(o) != 0) throw Error("bench runner: cached rerun failed");
  const double cached = t.Seconds();
  std::filesystem::remove_all(tmp);
  ctx.Report("jobs", n, "jobs");
  ctx.Report("first_run_total", first, "s");
  ctx.Report("overhead_per_job", first / n * 1e3, "ms");
  ctx.Report("cached_rerun_total", cached, "s");
  ctx.Report("cached_rerun_per_job", cached / n * 1e3, "ms");
  ctx.Report("target_per_job_ratio", (first / n * 1e3) / 2.0, "x of 2 ms budget");
}

HRIBENCH_REGISTER(RegisterBench(
    {"runner", "runner overhead: 10,000 trivial jobs, then cached rerun", RunnerBench}));

}  // namespace
}  // namespace hribench::exp
