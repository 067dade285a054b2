#include "experiments/harness/runner.h"

#include <sys/utsname.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <unordered_map>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/log.h"
#include "core/util/parallel.h"
#include "core/util/timer.h"
#include "experiments/harness/cache.h"
#include "experiments/harness/execute.h"
#include "experiments/harness/home.h"
#include "experiments/harness/index.h"
#include "experiments/harness/inputs.h"
#include "experiments/harness/outputs.h"
#include "experiments/harness/report.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

namespace fs = std::filesystem;

AggregateInfo AggregateRun(const Plan& plan, const std::string& cache_dir,
                           const std::string& run_dir, const nlohmann::json& provenance,
                           const std::vector<std::string>& failed_jobs) {
  AggregateInfo info;
  info.failed = failed_jobs;
  std::vector<JobOutcome> outcomes;
  std::string jsonl;
  for (const Job& job : plan.jobs) {
    JobOutcome o;
    o.params = job.params;
    o.swept_keys = job.swept_keys;
    o.hash = job.hash;
    nlohmann::json rec;
    if (ReadJobResult(JobResultPath(cache_dir, plan.experiment->name(), job.hash), job.hash,
                      &rec)) {
      o.ok = true;
      o.result = rec["result"];
    } else {
      o.error = "no result";
      ++info.missing;
    }
    nlohmann::json line = {
        {"index", job.index}, {"hash", job.hash}, {"params", ParamsJson(job.params)}, {"ok", o.ok}};
    if (o.ok) line["result"] = o.result;
    jsonl += line.dump() + "\n";
    outcomes.push_back(std::move(o));
  }
  WriteFileAtomic(run_dir + "/results.jsonl", jsonl);
  AggregateOutput agg = plan.experiment->Aggregate(outcomes);
  if (plan.outputs.tables)
    for (const auto& t : agg.tables) WriteTable(t, run_dir + "/tables");
  for (const auto& [rel, bytes] : agg.files) {
    const fs::path dst = fs::path(run_dir) / rel;
    if (fs::path(rel).is_absolute() || rel.find("..") != std::string::npos)
      throw Error(StrCat(plan.experiment->name(), ": run-folder file '", rel,
                         "' must be a relative path inside the run folder"));
    MakeDirs(dst.parent_path().string());
    WriteFileAtomic(dst.string(), bytes);
  }
  if (plan.outputs.plots)
    for (const auto& p : agg.plots) WritePlot(p, run_dir + "/plots");
  if (plan.outputs.report) {
    ReportInput in;
    in.title = plan.outputs.title.empty() ? plan.config_name : plan.outputs.title;
    in.experiment = plan.experiment->name();
    in.description = plan.experiment->description();
    in.config_text = plan.resolved_yaml;
    in.tables = agg.tables;
    in.plots = plan.outputs.plots ? agg.plots : std::vector<Plot>{};
    in.claims = agg.claims;
    in.warnings = agg.warnings;
    in.findings = agg.findings;
    in.reference_dir = ReferenceDir();
    in.provenance = provenance;
    in.failed_jobs = info.failed;
    WriteReport(in, run_dir);
  }
  return info;
}

namespace {

class Progress {
 public:
  Progress(size_t total, size_t reused, bool quiet)
      : total_(total),
        done_(reused),
        start_done_(reused),
        quiet_(quiet),
        tty_(::isatty(STDERR_FILENO)) {}
  // A job starts: on a terminal the status line shows it; in logs, at most one line per 2 s.
  void Start(const Job& job) {
    std::lock_guard<std::mutex> lock(mu_);
    if (quiet_) return;
    const double el = timer_.Seconds();
    if (!tty_ && el - last_print_ < 2.0) return;
    last_print_ = el;
    const size_t computed = done_ - start_done_;
    const double eta = computed ? el / computed * (total_ - done_) : -1;
    const std::string line = StrCat("[", done_, "/", total_, "] running ", Hex12(job.hash), " ",
                                    SweptText(job.params, job.swept_keys), " elapsed ",
                                    FormatDuration(el), " eta ", FormatDuration(eta));
    std::fprintf(stderr, tty_ ? "\r\033[K%s" : "%s\n", line.c_str());
    std::fflush(stderr);
  }
  void Update(const Job& job, const JobRunInfo& info) {
    std::lock_guard<std::mutex> lock(mu_);
    ++done_;
    if (!info.ok) ++failed_;
    if (quiet_) return;
    const double el = timer_.Seconds();
    const size_t computed = done_ - start_done_;
    const double eta = computed ? el / computed * (total_ - done_) : -1;
    const bool last = done_ == total_;
    if (!tty_ && !last && el - last_print_ < 2.0 && info.ok) return;
    last_print_ = el;
    std::string line =
        StrCat("[", done_, "/", total_, "] ", info.ok ? "" : "FAILED ", Hex12(job.hash), " ",
               SweptText(job.params, job.swept_keys), " (", FormatDuration(info.seconds),
               ") elapsed ", FormatDuration(el), " eta ", FormatDuration(eta),
               failed_ ? StrCat(" failed ", failed_) : "");
    if (tty_) {
      std::fprintf(stderr, "\r\033[K%s%s", line.c_str(), last || !info.ok ? "\n" : "");
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
  }

 private:
  std::mutex mu_;
  size_t total_, done_, start_done_, failed_ = 0;
  bool quiet_, tty_;
  double last_print_ = -10;
  Timer timer_;
};

}  // namespace

int RunLocal(const RunOptions& options) {
  Plan plan;
  try {
    plan = MakePlan(options.config_path, options.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const std::string name = plan.experiment->name();
  if (options.dry_run) {
    std::printf("experiment %s: %zu jobs\n", name.c_str(), plan.jobs.size());
    for (const Job& j : plan.jobs)
      std::printf("  %4zu %s %s\n", j.index, Hex12(j.hash).c_str(),
                  SweptText(j.params, j.swept_keys).c_str());
    return 0;
  }
  const std::string cache = ResolveCacheDir(options.cache_dir);
  MakeDirs(cache);
  std::string run_dir;
  try {
    run_dir = MakeRunDir(plan.config_name, options.out_dir, plan.resolved_yaml);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  WriteFileAtomic(run_dir + "/config.resolved.yaml", plan.resolved_yaml);
  const auto start = std::chrono::system_clock::now();
  Timer wall;

  // Jobs already in the cache are reused without scheduling: their records are verified and the
  // files they read re-validated (one stat per file while it is unchanged).
  std::vector<const Job*> pending;
  std::vector<std::string> invalidated;  // jobs whose inputs changed since they were cached
  size_t reused = 0;
  nlohmann::json record;
  for (const Job& j : plan.jobs) {
    std::string why;
    if (!options.force &&
        ReadJobResult(JobResultPath(cache, name, j.hash), j.hash, &record, &why)) {
      ++reused;
    } else {
      if (!why.empty())
        invalidated.push_back(
            StrCat(Hex12(j.hash), " ", SweptText(j.params, j.swept_keys), ": ", why));
      pending.push_back(&j);
    }
  }
  const double validate_seconds = wall.Seconds();
  const int threads = options.jobs > 0 ? options.jobs : HardwareThreads();
  const std::set<std::string> changed_inputs = ProcessInputHashes(cache).changed_paths();
  if (!options.quiet) {
    std::fprintf(stderr,
                 "hribench run %s: experiment %s, %zu jobs (%zu cached, %zu to run) on %d "
                 "threads\nrun folder: %s\ncache: %s\n",
                 options.config_path.c_str(), name.c_str(), plan.jobs.size(), reused,
                 pending.size(), threads, run_dir.c_str(), cache.c_str());
    if (!changed_inputs.empty() || !invalidated.empty()) {
      std::fprintf(stderr, "inputs: %zu changed since cached; %zu cached jobs invalidated\n",
                   changed_inputs.size(), invalidated.size());
      size_t shown = 0;
      for (const auto& p : changed_inputs)
        if (shown++ < 10) std::fprintf(stderr, "  changed: %s\n", p.c_str());
      shown = 0;
      for (const auto& j : invalidated)
        if (shown++ < 10) std::fprintf(stderr, "  invalidated job %s\n", j.c_str());
      if (invalidated.size() > 10) std::fprintf(stderr, "  ... (all in provenance.json)\n");
    }
  }
  Progress progress(plan.jobs.size(), reused, options.quiet);
  std::vector<JobRunInfo> infos(plan.jobs.size());
  std::atomic<bool> stop{false};
  std::mutex sync_mu;
  Timer since_sync;
  {
    ThreadPool pool(std::min<int>(threads, std::max<size_t>(1, pending.size())));
    // Each job may use the threads left idle by the pool (inner ParallelFor).
    const int inner =
        std::max(1, threads / std::max<int>(1, std::min<int>(threads, pending.size())));
    for (const Job* j : pending) {
      pool.Submit([&, j] {
        if (stop) return;
        const std::string log = JobLogPath(run_dir, j->hash);
        progress.Start(*j);
        JobRunInfo info;
        try {
          info = ExecuteJob(*plan.experiment, *j, cache, log, run_dir, inner, options.force);
        } catch (const std::exception& e) {
          info.ok = false;
          info.error = e.what();
        }
        if (!info.ok && options.fail_fast) stop = true;
        {  // checkpoint: make deferred result writes durable every 10 s
          std::lock_guard<std::mutex> lock(sync_mu);
          if (since_sync.Seconds() > 10.0) {
            SyncFilesystem(cache);
            since_sync.Restart();
          }
        }
        infos[j->index] = info;
        progress.Update(*j, info);
      });
    }
  }
  std::vector<std::string> failed;
  std::vector<std::pair<std::string, std::vector<const Job*>>> by_error;  // first-seen order
  int stages_computed = 0, stages_reused = 0, jobs_computed = 0, jobs_reused_late = 0;
  nlohmann::json job_times = nlohmann::json::array();
  for (const Job* j : pending) {
    const JobRunInfo& i = infos[j->index];
    stages_computed += i.stages_computed;
    stages_reused += i.stages_reused;
    if (i.ok && i.reused) ++jobs_reused_late;
    if (i.ok && !i.reused) ++jobs_computed;
    if (!i.ok && !i.error.empty()) {
      failed.push_back(StrCat(Hex12(j->hash), " ", SweptText(j->params, j->swept_keys), ": ",
                              i.error, " (log ", JobLogPath(run_dir, j->hash), ")"));
      auto g = std::find_if(by_error.begin(), by_error.end(),
                            [&](const auto& e) { return e.first == i.error; });
      if (g == by_error.end()) g = by_error.insert(by_error.end(), {i.error, {}});
      g->second.push_back(j);
    }
    if (!i.reused && (i.ok || !i.error.empty()))
      job_times.push_back(
          {{"hash", j->hash}, {"seconds", i.seconds}, {"ok", i.ok}, {"stages", i.stage_times}});
  }
  SyncFilesystem(cache);  // deferred job-result writes become durable here
  const size_t skipped = pending.size() - jobs_computed - jobs_reused_late - failed.size();

  nlohmann::json prov = BaseProvenance();
  prov["config"] = options.config_path;
  prov["overrides"] = options.overrides;
  prov["experiment"] = name;
  prov["threads"] = threads;
  prov["start"] = IsoTime(start);
  prov["end"] = IsoTime(std::chrono::system_clock::now());
  prov["wall_seconds"] = wall.Seconds();
  prov["jobs"] = {{"total", plan.jobs.size()},
                  {"computed", jobs_computed},
                  {"reused", reused + jobs_reused_late},
                  {"failed", failed.size()},
                  {"skipped", skipped}};
  prov["stages"] = {{"computed", stages_computed}, {"reused", stages_reused}};
  nlohmann::json seeds = nlohmann::json::object();
  for (const Job& j : plan.jobs) seeds[j.hash] = j.seed;
  prov["seeds"] = seeds;
  prov["job_times"] = job_times;
  prov["cache"] = cache;
  {
    StageState& st = ProcessStageState();
    std::lock_guard<std::mutex> lock(st.mu);
    prov["inputs"] = {{"changed", changed_inputs},
                      {"jobs_invalidated", invalidated},
                      {"stages_invalidated", st.invalidated},
                      {"validation_seconds", validate_seconds}};
  }
  prov["failed"] = failed;

  // Failures are listed and logged before anything else can go wrong (aggregation, a full disk),
  // and also under --quiet. A cause shared by many jobs (a dataset pattern matching no file) is
  // printed once with the number of jobs.
  auto print_failures = [&] {
    for (const auto& [error, jobs] : by_error) {
      const Job& j0 = *jobs.front();
      const std::string log0 = JobLogPath(run_dir, j0.hash);
      if (jobs.size() == 1) {
        std::fprintf(stderr, "  failed: %s %s: %s (log %s)\n", Hex12(j0.hash).c_str(),
                     SweptText(j0.params, j0.swept_keys).c_str(), error.c_str(), log0.c_str());
      } else {
        std::fprintf(stderr, "  failed: %zu jobs: %s (logs %s/, e.g. %s)\n", jobs.size(),
                     error.c_str(), JobLogDir(run_dir).c_str(), log0.c_str());
      }
    }
  };
  if (!failed.empty()) {
    std::string text;
    for (const auto& f : failed) text += f + "\n";
    try {
      WriteFileAtomic(run_dir + "/failed.txt", text);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: cannot write %s/failed.txt: %s\n", run_dir.c_str(), e.what());
    }
    std::fprintf(stderr, "%zu of %zu jobs failed:\n", failed.size(), plan.jobs.size());
    print_failures();
  }

  AggregateInfo agg;
  try {
    agg = AggregateRun(plan, cache, run_dir, prov, failed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: aggregation failed: %s\n", e.what());
    if (!failed.empty()) {
      std::fprintf(stderr, "(with %zu failed jobs, listed above and in %s/failed.txt)\n",
                   failed.size(), run_dir.c_str());
    }
    try {
      WriteFileAtomic(run_dir + "/provenance.json", prov.dump(2) + "\n");
    } catch (const std::exception&) {
    }
    UpdateRunIndexFor(run_dir);
    return 1;
  }
  prov["end"] = IsoTime(std::chrono::system_clock::now());
  prov["wall_seconds"] = wall.Seconds();
  WriteFileAtomic(run_dir + "/provenance.json", prov.dump(2) + "\n");
  UpdateRunIndexFor(run_dir);  // results/index.html

  if (!options.quiet) {
    std::fprintf(stderr,
                 "done: %zu jobs: %d computed, %zu reused, %zu failed%s; stages: %d computed, %d "
                 "reused; %.2f s\n",
                 plan.jobs.size(), jobs_computed, reused + jobs_reused_late, failed.size(),
                 skipped ? StrCat(", ", skipped, " skipped (--fail-fast)").c_str() : "",
                 stages_computed, stages_reused, wall.Seconds());
    const auto& stale = prov["inputs"]["stages_invalidated"];
    if (!stale.empty()) {
      std::fprintf(stderr, "stages recomputed because their inputs changed: %zu\n", stale.size());
      for (size_t k = 0; k < stale.size() && k < 10; ++k)
        std::fprintf(stderr, "  %s\n", stale[k].get<std::string>().c_str());
    }
    if (!failed.empty())
      std::fprintf(stderr, "%zu failed jobs are listed above and in %s/failed.txt\n", failed.size(),
                   run_dir.c_str());
    std::fprintf(stderr, "results: %s\n", run_dir.c_str());
  }
  return failed.empty() && skipped == 0 ? 0 : 1;
}

}  // namespace hribench::exp
