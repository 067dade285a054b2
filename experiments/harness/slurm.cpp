#include "experiments/harness/slurm.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <regex>
#include <set>
#include <thread>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "experiments/harness/cache.h"
#include "experiments/harness/index.h"
#include "experiments/harness/json_fields.h"
#include "experiments/harness/process.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

std::string Absolute(const std::string& p) { return fs::absolute(p).lexically_normal().string(); }

// Runs a Slurm client command; throws naming the command and its stderr when it fails.
std::string SlurmCommand(const std::vector<std::string>& argv) {
  const ProcessResult r = RunProcess(argv);
  if (r.code == 127)
    throw Error(StrCat(argv[0],
                       " not found: is this a Slurm submit host? (scripts/setup.sh "
                       "--slurm installs the client; scripts/slurm-local.sh start runs a "
                       "one-node cluster)"));
  if (r.code != 0)
    throw Error(StrCat("'", Join(argv, " "), "' failed (exit ", r.code, "): ", Trim(r.err)));
  return r.out;
}

std::string SlurmDir(const std::string& run_dir) { return run_dir + "/slurm"; }

// The plan a task rebuilds from the resolved config; checked against the manifest. Enters the
// manifest's working folder first (sbatch --chdir does too; this covers running a task by hand).
Plan LoadManifestPlan(const SlurmManifest& m) {
  if (::chdir(m.workdir.c_str()) != 0)
    throw Error(StrCat(m.path, ": field 'workdir': cannot enter ", m.workdir, ": ",
                       std::strerror(errno), " (is it on a file system this node sees?)"));
  if (!FileExists(m.resolved_config))
    throw Error(StrCat(m.path, ": field 'resolved_config': ", m.resolved_config,
                       " does not exist (is the run folder on a file system this node sees?)"));
  if (Sha256File(m.resolved_config) != m.resolved_sha256)
    throw Error(StrCat(m.resolved_config, ": changed since submission (sha256 differs from ",
                       m.path, " field 'resolved_sha256'); resubmit the sweep"));
  Plan plan = MakePlan(m.resolved_config, {});
  plan.config_path = m.config;
  plan.config_name = m.config_name;
  if (plan.experiment->name() != m.experiment)
    throw Error(StrCat(m.path, ": field 'experiment' is '", m.experiment, "' but ",
                       m.resolved_config, " names '", plan.experiment->name(), "'"));
  bool same = plan.jobs.size() == m.all_jobs.size();
  for (size_t i = 0; same && i < plan.jobs.size(); ++i) same = plan.jobs[i].hash == m.all_jobs[i];
  if (!same)
    throw Error(StrCat(m.path, ": the ", plan.jobs.size(), " jobs rebuilt from ", m.resolved_config,
                       " differ from the manifest's ", m.all_jobs.size(),
                       " (field 'all_jobs'): was hribench rebuilt since submission?"));
  return plan;
}

// --- submissions -------------------------------------------------------------------------------

struct SubmittedArray {
  ArrayChunk chunk;
  std::string job_id;
  std::string log;  // sbatch --output pattern (%A job id, %a array index)
};
struct Submission {
  std::string manifest;
  std::string submitted_at;
  std::vector<SubmittedArray> arrays;
  std::string aggregate_id;  // "" when aggregated without Slurm (nothing was pending)
  std::string aggregate_log;
};

nlohmann::json SubmissionToJson(const Submission& s) {
  nlohmann::json arrays = nlohmann::json::array();
  for (const auto& a : s.arrays)
    arrays.push_back({{"kind", SlurmTaskKindName(a.chunk.kind)},
                      {"chunk", a.chunk.chunk},
                      {"offset", a.chunk.offset},
                      {"count", a.chunk.count},
                      {"job_id", a.job_id},
                      {"log", a.log}});
  return {{"manifest", s.manifest},
          {"submitted_at", s.submitted_at},
          {"arrays", arrays},
          {"aggregate_id", s.aggregate_id},
          {"aggregate_log", s.aggregate_log}};
}

Submission ReadSubmission(const std::string& path) {
  if (!FileExists(path))
    throw Error(StrCat(path, ": not found: the run folder was not submitted with --backend slurm"));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(StrCat(path, ": not valid JSON: ", e.what()));
  }
  Submission s;
  s.manifest = StrField(j, "manifest", path);
  s.submitted_at = StrField(j, "submitted_at", path);
  s.aggregate_id = StrField(j, "aggregate_id", path);
  s.aggregate_log = StrField(j, "aggregate_log", path);
  const auto& arrays = Field(j, "arrays", path);
  if (!arrays.is_array()) throw Error(StrCat(path, ": field 'arrays': expected a list"));
  for (size_t i = 0; i < arrays.size(); ++i) {
    const std::string where = StrCat(path, ": arrays[", i, "]");
    SubmittedArray a;
    const std::string kind = StrField(arrays[i], "kind", where);
    if (kind != "stage" && kind != "job")
      throw Error(StrCat(where, ": field 'kind': expected stage or job, got '", kind, "'"));
    a.chunk.kind = kind == "stage" ? SlurmTask::Kind::kStage : SlurmTask::Kind::kJob;
    a.chunk.chunk = static_cast<int>(UIntField(arrays[i], "chunk", where));
    a.chunk.offset = UIntField(arrays[i], "offset", where);
    a.chunk.count = UIntField(arrays[i], "count", where);
    a.job_id = StrField(arrays[i], "job_id", where);
    a.log = StrField(arrays[i], "log", where);
    s.arrays.push_back(a);
  }
  return s;
}

std::string ExpandLog(const std::string& pattern, const std::string& job_id, size_t task) {
  std::string out;
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '%' && i + 1 < pattern.size()) {
      const char c = pattern[i + 1];
      if (c == 'A' || c == 'j') {
        out += job_id;
        ++i;
        continue;
      }
      if (c == 'a') {
        out += std::to_string(task);
        ++i;
        continue;
      }
    }
    out += pattern[i];
  }
  return out;
}

// Active jobs among `ids` (squeue shows pending, running, completing, suspended jobs only).
// Throws when squeue fails for another reason than the jobs having left the controller.
std::map<std::string, std::string> QueryQueue(const std::vector<std::string>& ids) {
  if (ids.empty()) return {};
  const ProcessResult r = RunProcess({"squeue", "-h", "-r", "-o", "%i %T", "-j", Join(ids, ",")});
  if (r.code == 0) return ParseSqueue(r.out);
  if (r.err.find("Invalid job id") != std::string::npos) return ParseSqueue(r.out);
  if (r.code == 127) throw Error("squeue not found: is this a Slurm submit host?");
  throw Error(StrCat("squeue failed (exit ", r.code, "): ", Trim(r.err)));
}

std::vector<std::string> SubmittedIds(const Submission& s) {
  std::vector<std::string> ids;
  for (const auto& a : s.arrays) ids.push_back(a.job_id);
  if (!s.aggregate_id.empty()) ids.push_back(s.aggregate_id);
  return ids;
}

std::string ParamsText(const nlohmann::json& params, const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) {
    if (!params.contains(k)) continue;
    s += (s.empty() ? "" : " ") + (k.rfind("params.", 0) == 0 ? k.substr(7) : k) + "=" +
         params.at(k).get<std::string>();
  }
  return s;
}

}  // namespace

int RunSlurmTask(const std::string& manifest_path, long index) {
  const SlurmManifest m = ReadManifest(manifest_path);
  if (index < 0 || static_cast<size_t>(index) >= m.tasks.size())
    throw Error(StrCat(manifest_path, ": --index ", index, " out of range (the manifest has ",
                       m.tasks.size(), " tasks)"));
  const SlurmTask& task = m.tasks[static_cast<size_t>(index)];
  const Plan plan = LoadManifestPlan(m);
  const Job& job = plan.jobs.at(task.job_index);
  if (ParamsJson(job.params) != task.params)
    throw Error(StrCat(manifest_path, ": tasks[", index, "]: field 'params' differs from job ",
                       task.job_index, " rebuilt from ", m.resolved_config));
  const std::string log = JobLogPath(m.run_dir, job.hash);
  std::printf("hribench job: task %ld (%s) of %s\nexperiment=%s\njob=%s\nseed=%llu\n", index,
              SlurmTaskKindName(task.kind), manifest_path.c_str(), m.experiment.c_str(),
              job.hash.c_str(), static_cast<unsigned long long>(job.seed));
  for (const auto& [k, v] : job.params) std::printf("%s=%s\n", k.c_str(), v.ToString().c_str());
  std::fflush(stdout);
  JobRunInfo info;
  try {
    info = ExecuteJob(*plan.experiment, job, m.cache, log, m.run_dir, m.threads, false);
  } catch (const std::exception& e) {
    info.ok = false;
    info.error = e.what();
  }
  SyncFilesystem(m.cache);  // the result must be durable before Slurm considers the task over
  const bool done = JobDone(m.cache, m.experiment, job.hash);
  if (done) {
    std::printf("ok: %s in %.3f s (stages computed %d, reused %d); job log %s\n",
                info.reused ? "already in the cache" : "computed", info.seconds,
                info.stages_computed, info.stages_reused, log.c_str());
  } else {
    std::printf("FAILED: %s; job log %s\n",
                info.error.empty() ? "no valid result record" : info.error.c_str(), log.c_str());
  }
  return done ? 0 : 1;
}

int RunSlurmAggregate(const std::string& manifest_path) {
  const SlurmManifest m = ReadManifest(manifest_path);
  const Plan plan = LoadManifestPlan(m);
  const std::string slurm_dir = SlurmDir(m.run_dir);
  Submission sub;
  const std::string sub_path = slurm_dir + "/submitted.json";
  if (FileExists(sub_path)) sub = ReadSubmission(sub_path);
  // Failed = planned by this manifest and without a valid result; name the task's Slurm log.
  std::vector<std::string> failed;
  for (size_t i = 0; i < m.tasks.size(); ++i) {
    const SlurmTask& t = m.tasks[i];
    if (JobDone(m.cache, m.experiment, t.hash)) continue;
    std::string where = "not submitted";
    for (const auto& a : sub.arrays)
      if (i >= a.chunk.offset && i < a.chunk.offset + a.chunk.count)
        where = "slurm log " + ExpandLog(a.log, a.job_id, i - a.chunk.offset);
    failed.push_back(
        StrCat(Hex12(t.hash), " ", SweptText(plan.jobs[t.job_index].params, plan.sweep_keys),
               ": no valid result (", where, ", job log ", JobLogPath(m.run_dir, t.hash), ")"));
  }
  nlohmann::json prov = BaseProvenance();
  prov["backend"] = "slurm";
  prov["config"] = m.config;
  prov["overrides"] = m.overrides;
  prov["experiment"] = m.experiment;
  prov["threads"] = m.threads;
  prov["cache"] = m.cache;
  prov["end"] = IsoNow();
  if (FileExists(sub_path)) prov["slurm"] = SubmissionToJson(sub);
  nlohmann::json seeds = nlohmann::json::object();
  for (const Job& j : plan.jobs) seeds[j.hash] = j.seed;
  prov["seeds"] = seeds;
  // Failures first (printed and in failed.txt), whatever aggregation does after.
  if (!failed.empty()) {
    std::string text;
    for (const auto& f : failed) text += f + "\n";
    WriteFileAtomic(m.run_dir + "/failed.txt", text);
    std::printf("%zu of %zu jobs without a result:\n", failed.size(), plan.jobs.size());
    for (const auto& f : failed) std::printf("  failed: %s\n", f.c_str());
    std::fflush(stdout);
  }
  AggregateInfo agg;
  try {
    agg = AggregateRun(plan, m.cache, m.run_dir, prov, failed);
  } catch (const std::exception& e) {
    std::fprintf(
        stderr,
        "error: aggregation failed: %s (with %zu failed jobs, listed above and in %s/failed.txt)\n",
        e.what(), failed.size(), m.run_dir.c_str());
    return 1;
  }
  prov["jobs"] = {{"total", plan.jobs.size()},
                  {"with_result", plan.jobs.size() - agg.missing},
                  {"missing", agg.missing}};
  WriteFileAtomic(m.run_dir + "/provenance.json", prov.dump(2) + "\n");
  UpdateRunIndexFor(m.run_dir);  // results/index.html
  const char* id = std::getenv("SLURM_JOB_ID");
  const nlohmann::json done = {{"slurm_job_id", id ? id : "local"},
                               {"at", IsoNow()},
                               {"jobs", plan.jobs.size()},
                               {"missing", agg.missing},
                               {"failed", failed}};
  WriteFileAtomic(slurm_dir + "/aggregate.json", done.dump(2) + "\n");
  std::printf("aggregated %zu jobs into %s: %zu without a result\n", plan.jobs.size(),
              m.run_dir.c_str(), agg.missing);
  return agg.missing == 0 ? 0 : 1;
}

int SlurmStatus(const std::string& run_dir_arg, std::ostream& out) {
  const std::string run_dir = Absolute(run_dir_arg);
  const Submission sub = ReadSubmission(SlurmDir(run_dir) + "/submitted.json");
  const SlurmManifest m = ReadManifest(sub.manifest);
  const std::map<std::string, std::string> queue = QueryQueue(SubmittedIds(sub));
  auto queued = [&](const std::string& id) -> std::string {
    auto it = queue.find(id);
    return it == queue.end() ? "" : it->second;
  };
  std::vector<std::string> sweep_keys;  // keys that vary across the manifest's tasks
  if (!m.tasks.empty())
    for (const auto& [k, v] : m.tasks[0].params.items())
      for (const auto& t : m.tasks)
        if (t.params.value(k, std::string()) != v.get<std::string>()) {
          sweep_keys.push_back(k);
          break;
        }
  out << "run " << run_dir << ": experiment " << m.experiment << ", submitted " << sub.submitted_at
      << ", " << m.tasks.size() << " tasks\n";
  size_t active = 0, failed_total = 0;
  for (const auto& a : sub.arrays) {
    size_t done = 0, pending = 0, running = 0;
    std::vector<std::string> failed;
    for (size_t k = 0; k < a.chunk.count; ++k) {
      const SlurmTask& t = m.tasks.at(a.chunk.offset + k);
      if (JobDone(m.cache, m.experiment, t.hash)) {
        ++done;
        continue;
      }
      const std::string st = queued(StrCat(a.job_id, "_", k));
      if (st == "PENDING" || st == "REQUEUED" || st == "REQUEUE_HOLD") {
        ++pending;
      } else if (!st.empty()) {
        ++running;
      } else {
        const std::string log = ExpandLog(a.log, a.job_id, k);
        failed.push_back(StrCat("task ", a.chunk.offset + k, " (slurm ", a.job_id, "_", k, ") ",
                                ParamsText(t.params, sweep_keys), " job ", Hex12(t.hash), ": log ",
                                log, " job log ", JobLogPath(m.run_dir, t.hash),
                                FileExists(log) ? "" : " (no log: the task never started)"));
      }
    }
    active += pending + running;
    failed_total += failed.size();
    char head[160];
    std::snprintf(head, sizeof(head),
                  "%-5s array %d (slurm job %s, tasks %zu-%zu):", SlurmTaskKindName(a.chunk.kind),
                  a.chunk.chunk, a.job_id.c_str(), a.chunk.offset,
                  a.chunk.offset + a.chunk.count - 1);
    out << head << " done " << done << ", pending " << pending << ", running " << running
        << ", failed " << failed.size() << "\n";
    for (const auto& f : failed) out << "  failed " << f << "\n";
  }
  // The aggregation job.
  std::string agg_state;
  nlohmann::json agg;
  const std::string agg_path = SlurmDir(run_dir) + "/aggregate.json";
  if (FileExists(agg_path)) {
    try {
      agg = nlohmann::json::parse(ReadFile(agg_path));
    } catch (const nlohmann::json::exception&) {
      agg = nullptr;
    }
  }
  const std::string agg_id = sub.aggregate_id.empty() ? "local" : sub.aggregate_id;
  const bool agg_done = agg.is_object() && agg.value("slurm_job_id", std::string()) == agg_id;
  const std::string agg_q = sub.aggregate_id.empty() ? "" : queued(sub.aggregate_id);
  if (!agg_q.empty()) {
    agg_state = agg_q == "PENDING" ? "pending" : "running";
    ++active;
  } else if (agg_done) {
    agg_state = StrCat("done (", agg.value("missing", size_t{0}), " jobs without a result)");
  } else {
    agg_state = "failed: log " + ExpandLog(sub.aggregate_log, sub.aggregate_id, 0);
    ++failed_total;
  }
  out << "aggregate (slurm job " << agg_id << "): " << agg_state << "\n";
  size_t with_result = 0;
  for (const auto& h : m.all_jobs) with_result += JobDone(m.cache, m.experiment, h);
  out << "jobs with a valid result: " << with_result << "/" << m.all_jobs.size()
      << (active ? StrCat("; ", active, " tasks still queued") : std::string()) << "\n";
  if (active) return 3;
  return failed_total == 0 && with_result == m.all_jobs.size() ? 0 : 1;
}

int RunSlurm(const RunOptions& run, const SlurmOptions& slurm) {
  Plan plan;
  try {
    CheckSlurmOptions(slurm);
    plan = MakePlan(run.config_path, run.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (run.force)
    throw Error(
        "--force is not supported with --backend slurm: remove the cache entries (or use "
        "a fresh --cache) to recompute");
  const std::string name = plan.experiment->name();
  const std::string cache = Absolute(ResolveCacheDir(run.cache_dir));
  MakeDirs(cache);
  std::vector<SlurmTask> tasks = PlanSlurmTasks(plan, cache);
  size_t n_stage = 0;
  for (const auto& t : tasks) n_stage += t.kind == SlurmTask::Kind::kStage;
  const size_t n_job = tasks.size() - n_stage;
  if (run.dry_run) {
    std::printf(
        "experiment %s: %zu jobs, %zu cached; would submit %zu stage tasks and %zu job "
        "tasks\n",
        name.c_str(), plan.jobs.size(), plan.jobs.size() - tasks.size(), n_stage, n_job);
    for (size_t i = 0; i < tasks.size(); ++i)
      std::printf("  task %4zu %-5s job %4zu %s %s\n", i, SlurmTaskKindName(tasks[i].kind),
                  tasks[i].job_index, Hex12(tasks[i].hash).c_str(),
                  SweptText(plan.jobs[tasks[i].job_index].params, plan.sweep_keys).c_str());
    return 0;
  }
  // Ask the cluster before writing anything: no half-made submission when Slurm is unreachable.
  const long max_array =
      tasks.empty() ? 0 : ParseMaxArraySize(SlurmCommand({"scontrol", "show", "config"}));
  const std::string run_dir =
      Absolute(MakeRunDir(plan.config_name, run.out_dir, plan.resolved_yaml));
  const std::string slurm_dir = SlurmDir(run_dir);
  const std::string sub_path = slurm_dir + "/submitted.json";
  if (FileExists(sub_path)) {  // resubmission into the same folder: the previous must be over
    const Submission prev = ReadSubmission(sub_path);
    const auto q = QueryQueue(SubmittedIds(prev));
    if (!q.empty())
      throw Error(StrCat(run_dir, ": the previous submission still has ", q.size(),
                         " queued tasks (slurm jobs ", Join(SubmittedIds(prev), ","),
                         "): wait for them (hribench status ", run_dir, ") or scancel them"));
  }
  MakeDirs(slurm_dir + "/logs");
  const std::string resolved = run_dir + "/config.resolved.yaml";
  WriteFileAtomic(resolved, plan.resolved_yaml);

  SlurmManifest m;
  m.path = slurm_dir + "/manifest.json";
  m.experiment = name;
  m.config = Absolute(run.config_path);
  m.config_name = plan.config_name;
  m.overrides = run.overrides;
  m.resolved_config = resolved;
  m.resolved_sha256 = Sha256File(resolved);
  m.cache = cache;
  m.run_dir = run_dir;
  m.hribench = fs::read_symlink("/proc/self/exe").string();
  m.workdir = fs::current_path().string();
  m.threads = run.jobs > 0 ? run.jobs : 1;
  for (const Job& j : plan.jobs) m.all_jobs.push_back(j.hash);
  m.tasks = std::move(tasks);
  WriteFileAtomic(m.path, ManifestToJson(m).dump(1) + "\n");
  // The tasks rebuild their jobs from the resolved config: make sure that gives the same jobs.
  (void)LoadManifestPlan(ReadManifest(m.path));

  Submission sub;
  sub.manifest = m.path;
  sub.submitted_at = IsoNow();
  std::remove((slurm_dir + "/aggregate.json").c_str());
  if (!run.quiet)
    std::fprintf(stderr,
                 "hribench run %s --backend slurm: experiment %s, %zu jobs (%zu cached); "
                 "%zu stage tasks, %zu job tasks\nrun folder: %s\ncache: %s\n",
                 run.config_path.c_str(), name.c_str(), plan.jobs.size(),
                 plan.jobs.size() - m.tasks.size(), n_stage, n_job, run_dir.c_str(), cache.c_str());
  if (m.tasks.empty()) {  // nothing pending: aggregate here, submit nothing
    WriteFileAtomic(sub_path, SubmissionToJson(sub).dump(2) + "\n");
    std::printf("submitted 0 tasks: every job has a result; aggregated without Slurm\n");
    return RunSlurmAggregate(m.path);
  }

  const std::string script = slurm_dir + "/task.sh";
  WriteFileAtomic(script,
                  StrCat("#!/bin/sh\n"
                         "# Written by `hribench run --backend slurm`. $1: offset of the array\n"
                         "# chunk in the manifest's task list, or 'aggregate'.\n"
                         "if [ \"$1\" = aggregate ]; then\n"
                         "  exec ",
                         ShellQuote(m.hribench), " job --manifest ", ShellQuote(m.path),
                         " --aggregate\nfi\n"
                         "exec ",
                         ShellQuote(m.hribench), " job --manifest ", ShellQuote(m.path),
                         " --index $(( $1 + SLURM_ARRAY_TASK_ID ))\n"));
  ::chmod(script.c_str(), 0755);
  std::vector<std::string> common = {"sbatch", "--parsable", "--export=ALL",
                                     "--job-name=hribench-" + plan.config_name,
                                     "--chdir=" + m.workdir};
  if (!slurm.partition.empty()) common.push_back("--partition=" + slurm.partition);
  if (!slurm.time.empty()) common.push_back("--time=" + slurm.time);
  if (!slurm.mem.empty()) common.push_back("--mem=" + slurm.mem);
  if (run.jobs > 0) common.push_back(StrCat("--cpus-per-task=", run.jobs));

  std::vector<std::string> stage_ids, all_ids;
  std::string prev_id;  // previous chunk: chained when --max-parallel caps the whole sweep
  auto submit = [&](std::vector<std::string> args) {
    std::string id;
    try {
      id = Trim(SlurmCommand(args));
    } catch (const Error&) {
      if (!all_ids.empty()) {
        (void)RunProcess([&] {
          std::vector<std::string> c = {"scancel"};
          c.insert(c.end(), all_ids.begin(), all_ids.end());
          return c;
        }());
        std::fprintf(stderr, "cancelled the jobs already submitted: %s\n",
                     Join(all_ids, " ").c_str());
      }
      throw;
    }
    id = id.substr(0, id.find(';'));  // --parsable: "id" or "id;cluster"
    if (id.empty() || !std::isdigit(static_cast<unsigned char>(id[0])))
      throw Error(StrCat("sbatch --parsable printed '", id, "', expected a job id"));
    all_ids.push_back(id);
    return id;
  };
  for (const ArrayChunk& c : ChunkTasks(n_stage, n_job, max_array)) {
    std::vector<std::string> args = common;
    const std::string kind = SlurmTaskKindName(c.kind);
    const std::string log = StrCat(slurm_dir, "/logs/", kind, "-", c.chunk, "-%A_%a.out");
    args.push_back("--array=" + ArraySpec(c.count, slurm.max_parallel));
    args.push_back("--output=" + log);
    std::vector<std::string> deps;
    if (c.kind == SlurmTask::Kind::kJob) deps = stage_ids;
    if (slurm.max_parallel > 0 && !prev_id.empty()) deps.push_back(prev_id);
    if (!deps.empty()) args.push_back("--dependency=afterany:" + Join(deps, ":"));
    args.push_back(script);
    args.push_back(std::to_string(c.offset));
    const std::string id = submit(args);
    if (c.kind == SlurmTask::Kind::kStage) stage_ids.push_back(id);
    prev_id = id;
    sub.arrays.push_back({c, id, log});
    WriteFileAtomic(sub_path, SubmissionToJson(sub).dump(2) + "\n");
  }
  {
    std::vector<std::string> args = common;
    sub.aggregate_log = slurm_dir + "/logs/aggregate-%j.out";
    args.push_back("--output=" + sub.aggregate_log);
    args.push_back("--dependency=afterany:" + Join(all_ids, ":"));
    args.push_back(script);
    args.push_back("aggregate");
    sub.aggregate_id = submit(args);
    WriteFileAtomic(sub_path, SubmissionToJson(sub).dump(2) + "\n");
  }
  std::printf(
      "submitted %zu tasks: %zu stage tasks, %zu job tasks in %zu arrays (MaxArraySize "
      "%ld), aggregation job %s\nstatus: hribench status %s\n",
      m.tasks.size(), n_stage, n_job, sub.arrays.size(), max_array, sub.aggregate_id.c_str(),
      run_dir.c_str());
  std::fflush(stdout);
  if (!slurm.wait) return 0;

  // Poll squeue until every submitted job has left it; then judge by the files, not by Slurm.
  const std::vector<std::string> ids = SubmittedIds(sub);
  size_t last_done = static_cast<size_t>(-1);
  int errors = 0;
  for (;;) {
    std::map<std::string, std::string> q;
    try {
      q = QueryQueue(ids);
      errors = 0;
    } catch (const Error& e) {
      if (++errors >= 20) throw;  // ~10 s of a controller that does not answer
      std::this_thread::sleep_for(std::chrono::duration<double>(slurm.poll_seconds));
      continue;
    }
    size_t done = 0;
    for (const auto& t : m.tasks) done += JobDone(cache, name, t.hash);
    if (!run.quiet && done != last_done) {
      std::fprintf(stderr, "[%zu/%zu] tasks with a result, %zu slurm jobs/tasks queued\n", done,
                   m.tasks.size(), q.size());
      last_done = done;
    }
    if (q.empty()) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(slurm.poll_seconds));
  }
  const int st = SlurmStatus(run_dir, std::cout);
  return st == 0 ? 0 : 1;
}

}  // namespace hribench::exp
