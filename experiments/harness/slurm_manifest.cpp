// The Slurm manifest (format hribench-slurm-manifest/1) and the planning that fills it: options
// checks, manifest JSON both ways, array chunking, and the parsers of Slurm's own outputs
// (slurm.h). Submission, tasks and status are in slurm.cpp.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <regex>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/cache.h"
#include "experiments/harness/json_fields.h"
#include "experiments/harness/slurm.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

namespace {
constexpr const char* kManifestFormat = "hribench-slurm-manifest/1";
}  // namespace

void CheckSlurmOptions(const SlurmOptions& o) {
  // sbatch --time: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S; "UNLIMITED"/"INFINITE" too.
  static const std::regex time_re(R"((\d+-)?\d+(:\d+){0,2}|UNLIMITED|INFINITE|unlimited|infinite)");
  if (!o.time.empty() &&
      (!std::regex_match(o.time, time_re) || (o.time.find('-') == std::string::npos &&
                                              std::count(o.time.begin(), o.time.end(), ':') > 2)))
    throw ConfigError(StrCat("<command line>: --time '", o.time,
                             "': expected minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or D-HH:MM:SS"));
  static const std::regex mem_re(R"(\d+[KMGTkmgt]?)");
  if (!o.mem.empty() && !std::regex_match(o.mem, mem_re))
    throw ConfigError(StrCat("<command line>: --mem '", o.mem,
                             "': expected a size in megabytes or with a K, M, G or T suffix (4G)"));
  if (o.partition.find_first_of(" \t\n") != std::string::npos)
    throw ConfigError(StrCat("<command line>: --partition '", o.partition,
                             "': expected a partition name (no spaces; several: a,b)"));
}

const char* SlurmTaskKindName(SlurmTask::Kind kind) {
  return kind == SlurmTask::Kind::kStage ? "stage" : "job";
}

nlohmann::json ManifestToJson(const SlurmManifest& m) {
  nlohmann::json tasks = nlohmann::json::array();
  for (const auto& t : m.tasks)
    tasks.push_back({{"kind", SlurmTaskKindName(t.kind)},
                     {"job_index", t.job_index},
                     {"hash", t.hash},
                     {"params", t.params},
                     {"stages", t.stages}});
  return {{"format", kManifestFormat},
          {"experiment", m.experiment},
          {"config", m.config},
          {"config_name", m.config_name},
          {"overrides", m.overrides},
          {"resolved_config", m.resolved_config},
          {"resolved_sha256", m.resolved_sha256},
          {"cache", m.cache},
          {"run_dir", m.run_dir},
          {"hribench", m.hribench},
          {"workdir", m.workdir},
          {"threads", m.threads},
          {"all_jobs", m.all_jobs},
          {"tasks", tasks}};
}

SlurmManifest ManifestFromJson(const nlohmann::json& j, const std::string& path) {
  SlurmManifest m;
  m.path = path;
  const std::string format = StrField(j, "format", path);
  if (format != kManifestFormat)
    throw Error(
        StrCat(path, ": field 'format': expected '", kManifestFormat, "', got '", format, "'"));
  m.experiment = StrField(j, "experiment", path);
  m.config = StrField(j, "config", path);
  m.config_name = StrField(j, "config_name", path);
  m.overrides = StrListField(j, "overrides", path);
  m.resolved_config = StrField(j, "resolved_config", path);
  m.resolved_sha256 = StrField(j, "resolved_sha256", path);
  m.cache = StrField(j, "cache", path);
  m.run_dir = StrField(j, "run_dir", path);
  m.hribench = StrField(j, "hribench", path);
  m.workdir = StrField(j, "workdir", path);
  for (const char* key : {"resolved_config", "cache", "run_dir", "hribench", "workdir"}) {
    const std::string v = j.at(key).get<std::string>();
    if (v.empty() || v[0] != '/')
      throw Error(StrCat(path, ": field '", key, "': expected an absolute path, got '", v, "'"));
  }
  const uint64_t threads = UIntField(j, "threads", path);
  if (threads < 1 || threads > 4096)
    throw Error(StrCat(path, ": field 'threads': expected 1..4096, got ", threads));
  m.threads = static_cast<int>(threads);
  m.all_jobs = StrListField(j, "all_jobs", path);
  const auto& tasks = Field(j, "tasks", path);
  if (!tasks.is_array()) throw Error(StrCat(path, ": field 'tasks': expected a list"));
  bool seen_job = false;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const std::string where = StrCat(path, ": tasks[", i, "]");
    SlurmTask t;
    const std::string kind = StrField(tasks[i], "kind", where);
    if (kind == "stage") {
      t.kind = SlurmTask::Kind::kStage;
      if (seen_job) throw Error(StrCat(where, ": stage task after a job task (stages come first)"));
    } else if (kind == "job") {
      t.kind = SlurmTask::Kind::kJob;
      seen_job = true;
    } else {
      throw Error(StrCat(where, ": field 'kind': expected stage or job, got '", kind, "'"));
    }
    t.job_index = UIntField(tasks[i], "job_index", where);
    t.hash = StrField(tasks[i], "hash", where);
    if (t.job_index >= m.all_jobs.size() || m.all_jobs[t.job_index] != t.hash)
      throw Error(StrCat(where, ": field 'hash' ", t.hash, " is not job ", t.job_index,
                         " of 'all_jobs' (", m.all_jobs.size(), " jobs)"));
    t.params = Field(tasks[i], "params", where);
    if (!t.params.is_object()) throw Error(StrCat(where, ": field 'params': expected an object"));
    for (const auto& [k, v] : t.params.items())
      if (!v.is_string())
        throw Error(StrCat(where, ": field 'params." + k + "': expected a canonical string"));
    t.stages = StrListField(tasks[i], "stages", where);
    m.tasks.push_back(std::move(t));
  }
  return m;
}

SlurmManifest ReadManifest(const std::string& path) {
  if (!FileExists(path)) throw Error(StrCat(path, ": manifest not found"));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(StrCat(path, ": manifest is not valid JSON: ", e.what()));
  }
  return ManifestFromJson(j, path);
}

std::vector<ArrayChunk> ChunkTasks(size_t n_stage, size_t n_job, long max_array_size) {
  HRIBENCH_CHECK_MSG(max_array_size >= 1, "MaxArraySize must be positive: ", max_array_size);
  const size_t size = static_cast<size_t>(max_array_size);
  std::vector<ArrayChunk> chunks;
  auto add = [&](SlurmTask::Kind kind, size_t begin, size_t n) {
    int c = 0;
    for (size_t off = 0; off < n; off += size)
      chunks.push_back({kind, begin + off, std::min(size, n - off), c++});
  };
  add(SlurmTask::Kind::kStage, 0, n_stage);
  add(SlurmTask::Kind::kJob, n_stage, n_job);
  return chunks;
}

std::string ArraySpec(size_t count, int max_parallel) {
  HRIBENCH_CHECK(count >= 1);
  std::string s = StrCat("0-", count - 1);
  if (max_parallel > 0) s += StrCat("%", max_parallel);
  return s;
}

long ParseMaxArraySize(const std::string& text) {
  size_t pos = 0;
  while (pos < text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    const size_t eq = line.find('=');
    if (eq == std::string::npos || Trim(line.substr(0, eq)) != "MaxArraySize") continue;
    const std::string v = Trim(line.substr(eq + 1));
    char* end = nullptr;
    const long n = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || n < 1)
      throw Error(
          StrCat("scontrol show config: MaxArraySize: expected a positive integer, got '", v, "'"));
    return n;
  }
  throw Error("scontrol show config: no MaxArraySize line (is slurmctld reachable?)");
}

std::map<std::string, std::string> ParseSqueue(const std::string& out) {
  std::map<std::string, std::string> states;
  size_t pos = 0;
  while (pos < out.size()) {
    size_t nl = out.find('\n', pos);
    if (nl == std::string::npos) nl = out.size();
    const std::string line = Trim(out.substr(pos, nl - pos));
    pos = nl + 1;
    const size_t sp = line.find(' ');
    if (sp == std::string::npos || sp == 0) continue;
    const std::string id = line.substr(0, sp), state = Trim(line.substr(sp + 1));
    if (state.empty() || !std::isdigit(static_cast<unsigned char>(id[0]))) continue;
    if (state.find(' ') != std::string::npos) continue;
    states[id] = state;
  }
  return states;
}

std::vector<SlurmTask> PlanSlurmTasks(const Plan& plan, const std::string& cache_dir) {
  const std::string name = plan.experiment->name();
  std::vector<SlurmTask> stage_tasks, job_tasks;
  std::set<std::string> covered;
  for (const Job& job : plan.jobs) {
    if (JobDone(cache_dir, name, job.hash)) continue;
    SlurmTask t;
    t.job_index = job.index;
    t.hash = job.hash;
    t.params = ParamsJson(job.params);
    bool computes_stage = false;
    for (const StageSpec& s : plan.experiment->PlannedStages(job.params)) {
      const std::string id = s.name + ":" + s.Key();
      t.stages.push_back(id);
      if (!covered.count(id) && !StageCached(cache_dir, s)) {
        covered.insert(id);
        computes_stage = true;
      }
    }
    t.kind = computes_stage ? SlurmTask::Kind::kStage : SlurmTask::Kind::kJob;
    (computes_stage ? stage_tasks : job_tasks).push_back(std::move(t));
  }
  stage_tasks.insert(stage_tasks.end(), std::make_move_iterator(job_tasks.begin()),
                     std::make_move_iterator(job_tasks.end()));
  return stage_tasks;
}

}  // namespace hribench::exp
