// One job in this process: the job context that serves cached stages (verified reads, locks,
// recorded inputs), result records with checksums and input fingerprints, and ExecuteJob
// (runner.h). Paths come from cache.h.
#include "experiments/harness/execute.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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
#include "experiments/harness/inputs.h"
#include "experiments/harness/runner.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

class LocalJobContext : public JobContext {
 public:
  LocalJobContext(const Job& job, const std::string& cache, std::ofstream* log,
                  const std::string& run_dir, int threads, StageState* stages, JobRunInfo* info,
                  InputRecorder* inputs)
      : job_(job),
        cache_(cache),
        log_(log),
        run_dir_(run_dir),
        threads_(threads),
        stages_(stages),
        info_(info),
        inputs_(inputs) {}

  std::string InputHash(const std::string& path) override {
    const InputRecord r = inputs_->hashes()->Fingerprint(path);
    inputs_->Add(r);
    return r.sha256;
  }

  const ParamMap& params() const override { return job_.params; }
  const std::string& job_hash() const override { return job_.hash; }
  uint64_t seed() const override { return job_.seed; }
  int threads() const override { return threads_; }
  std::string run_dir() const override { return run_dir_; }
  // Each line carries the seconds since the job started and is flushed at once, so a long job's
  // progress can be followed in its log (tail -f) and survives a kill.
  void Log(const std::string& line) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (!log_) return;
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "[%8.1f s] ", since_start_.Seconds());
    *log_ << stamp << line << "\n" << std::flush;
  }

  bool Cached(const StageSpec& spec) override {
    const std::string key = spec.Key();
    if (stages_->force) {
      std::lock_guard<std::mutex> lock(stages_->mu);
      if (!stages_->forced.count(key)) return false;
    }
    return StageCached(cache_, spec);
  }

  using JobContext::Stage;
  Artifact Stage(const StageSpec& spec, const std::function<StageOutput()>& compute) override {
    if (const std::string* declared = DeclaredStageVersion(spec.name);
        declared && *declared != spec.code_version)
      throw Error(StrCat("stage ", spec.name, " requested at code version '", spec.code_version,
                         "', but its StageVersion declares '", *declared, "'"));
    {
      std::lock_guard<std::mutex> lock(mu_);
      versions_[spec.name] = spec.code_version;
    }
    const std::string key = spec.Key();
    const std::string base = StageBase(cache_, spec.name, key);
    const std::string bin = base + ".bin";
    const std::string meta = base + ".json";
    bool must_compute = false;
    if (stages_->force) {
      std::lock_guard<std::mutex> lock(stages_->mu);
      must_compute = !stages_->forced.count(key);
    }
    Artifact art;
    bool rejected = false;  // present but invalid: recomputed, and warned about once
    if (!must_compute && TryRead(bin, meta, key, spec.name, &art, &rejected))
      return Reused(spec, art);
    FileLock lock(StageLockPath(cache_, key));
    if (stages_->force) {
      std::lock_guard<std::mutex> l(stages_->mu);
      must_compute = !stages_->forced.count(key);
    }
    if (!must_compute && !rejected && TryRead(bin, meta, key, spec.name, &art, &rejected))
      return Reused(spec, art);
    Timer t;
    art.key = key;
    // What the compute reads (on this thread and in its ParallelFors) is this stage's input list,
    // and the job's.
    InputRecorder stage_inputs(inputs_->hashes(), inputs_);
    StageOutput out;
    {
      ScopedReadObserver observe(&stage_inputs);
      out = compute();
    }
    art.data = std::move(out.data);
    art.timings = std::move(out.timings);
    art.content_hash = Sha256Hex(art.data);
    art.reused = false;
    const double secs = t.Seconds();
    WriteFileAtomic(bin, art.data);
    nlohmann::json m = {{"name", spec.name},
                        {"key", key},
                        {"content_hash", art.content_hash},
                        {"size", art.data.size()},
                        {"params", CanonicalSerialise(spec.params)},
                        {"inputs", spec.input_hashes},
                        {"code_version", spec.code_version},
                        {"seconds", secs},
                        {"timings", art.timings},
                        {"files", InputsToJson(stage_inputs.Sorted())}};
    WriteFileAtomic(meta, m.dump(1) + "\n");
    if (stages_->force) {
      std::lock_guard<std::mutex> l(stages_->mu);
      stages_->forced.insert(key);
    }
    Record(spec, key, secs, false);
    Log(StrCat("stage ", spec.name, " ", Hex12(key), " computed in ", secs, " s"));
    return art;
  }

 private:
  // Every read is verified: the sidecar's key, the bytes' size and SHA-256 against the sidecar,
  // and the files the stage read when it was computed against the disk. A mismatch is a warning
  // naming the file, and the stage is recomputed.
  bool TryRead(const std::string& bin, const std::string& meta, const std::string& key,
               const std::string& name, Artifact* art, bool* rejected) {
    if (!FileExists(meta) || !FileExists(bin)) return false;
    *rejected = true;
    ScopedReadObserver unobserved(nullptr);  // the cache is not an input of the job
    std::string why;
    try {
      const nlohmann::json m = nlohmann::json::parse(ReadFile(meta));
      std::string data = ReadFile(bin);
      if (m.at("key").get<std::string>() != key) {
        why = meta + ": sidecar names another key";
      } else if (m.at("size").get<size_t>() != data.size()) {
        why =
            StrCat(bin, ": ", data.size(), " bytes, its sidecar says ", m.at("size").get<size_t>());
      } else if (Sha256Hex(data) != m.at("content_hash").get<std::string>()) {
        why = bin + ": content does not match the sidecar's content_hash (damaged or edited)";
      } else {
        std::vector<InputRecord> files;
        if (m.contains("files")) files = InputsFromJson(m.at("files"));
        const std::vector<std::string> changed = inputs_->hashes()->Changed(files);
        if (!changed.empty()) {
          Log(StrCat("stage ", name, " ", Hex12(key), ": ", changed.size(), " input(s) changed (",
                     changed[0], "); recomputing"));
          std::lock_guard<std::mutex> lock(stages_->mu);
          stages_->invalidated.insert(StrCat(name, " ", Hex12(key)));
          return false;
        }
        for (const auto& f : files) inputs_->Add(f);
        *rejected = false;
        art->key = key;
        art->content_hash = m.at("content_hash").get<std::string>();
        art->data = std::move(data);
        art->timings = m.value("timings", std::vector<double>{});
        art->reused = true;
        return true;
      }
    } catch (const std::exception& e) {
      why = StrCat(meta, ": unreadable sidecar (", e.what(), ")");
    }
    LOG_WARN("cache: ", why, "; recomputing stage ", name);
    Log("cache: " + why + "; recomputing");
    return false;
  }
  Artifact Reused(const StageSpec& spec, Artifact& art) {
    Record(spec, art.key, 0.0, true);
    return std::move(art);
  }
  void Record(const StageSpec& spec, const std::string& key, double secs, bool reused) {
    std::lock_guard<std::mutex> lock(mu_);
    (reused ? info_->stages_reused : info_->stages_computed)++;
    info_->stage_times.push_back(
        {{"name", spec.name}, {"key", Hex12(key)}, {"seconds", secs}, {"reused", reused}});
  }

 public:
  // (name, code version) of every stage this job used, for its record (StageVersion).
  std::map<std::string, std::string> StageVersionsUsed() {
    std::lock_guard<std::mutex> lock(mu_);
    return versions_;
  }

 private:
  const Job& job_;
  std::string cache_;
  std::ofstream* log_;
  Timer since_start_;
  std::string run_dir_;
  int threads_;
  StageState* stages_;
  JobRunInfo* info_;
  InputRecorder* inputs_;
  std::mutex mu_;
  std::map<std::string, std::string> versions_;
};

}  // namespace

namespace {

// SHA-256 of a job record without its "checksum" member: a hand-edited record fails it.
std::string RecordChecksum(nlohmann::json rec) {
  rec.erase("checksum");
  return Sha256Hex(rec.dump());
}

// The path of the first non-finite number in `j` ("value", "per_scene[3].auc") and its text
// (inf, -inf, nan) in *text; "" if every number is finite.
std::string NonFiniteField(const nlohmann::json& j, const std::string& at, std::string* text) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isfinite(v)) return "";
    *text = std::isnan(v) ? "nan" : v > 0 ? "inf" : "-inf";
    return at.empty() ? "(the result)" : at;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string f =
          NonFiniteField(it.value(), at.empty() ? it.key() : at + "." + it.key(), text);
      if (!f.empty()) return f;
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string f = NonFiniteField(j[i], StrCat(at, "[", i, "]"), text);
      if (!f.empty()) return f;
    }
  }
  return "";
}

std::mutex hashes_mu;

}  // namespace

namespace {
// Records verified in this process, by path, with the identity they were read with: the runner
// reads every record twice (planning, aggregation); the second read of an unchanged file is a
// stat, not a parse and a checksum.
struct VerifiedRecord {
  FileStat stat;
  nlohmann::json record;
};
std::mutex verified_mu;
std::unordered_map<std::string, VerifiedRecord> verified;
}  // namespace

bool ReadJobResult(const std::string& path, const std::string& hash, nlohmann::json* record,
                   std::string* why) {
  FileStat id;
  if (!StatFile(path, &id)) return false;
  {
    std::lock_guard<std::mutex> lock(verified_mu);
    auto it = verified.find(path);
    if (it != verified.end() && it->second.stat == id && it->second.record.at("hash") == hash) {
      *record = it->second.record;
      return true;
    }
  }
  std::string reason;
  try {
    ScopedReadObserver unobserved(nullptr);
    nlohmann::json r = nlohmann::json::parse(ReadFile(path));
    if (r.at("hash").get<std::string>() != hash || !r.contains("result")) {
      reason = path + ": job record of another job";
    } else if (!r.contains("checksum")) {
      reason = path + ": job record without a checksum (written by an older hribench)";
    } else if (r.at("checksum").get<std::string>() != RecordChecksum(r)) {
      reason = path + ": job record fails its checksum (edited or damaged)";
      LOG_WARN("cache: ", reason, "; the job is recomputed");
    } else {
      // A relative dataset.root run from another working directory names other files.
      if (r.contains("paths"))
        for (const auto& [key, v] : r.at("paths").items()) {
          const std::string now = InputHashes::Canonical(v.at(0).get<std::string>());
          if (now != v.at(1).get<std::string>()) {
            if (why)
              *why = StrCat(key, " '", v.at(0).get<std::string>(), "' now resolves to ", now,
                            ", cached for ", v.at(1).get<std::string>());
            return false;
          }
        }
      // The experiment's job code moved on since the record was computed (JobVersion).
      const std::string used = r.value("job_version", std::string("1"));
      const std::string& now = DeclaredJobVersion(r.value("experiment", std::string()));
      if (used != now) {
        if (why)
          *why = StrCat("the ", r.value("experiment", std::string()),
                        " experiment's job code is at version ", now,
                        ", the record was computed by version ", used);
        return false;
      }
      // A stage whose declared code version moved on since the job used it (StageVersion).
      if (r.contains("stages"))
        for (const auto& [name, v] : r.at("stages").items()) {
          const std::string* now = DeclaredStageVersion(name);
          if (now && *now != v.get<std::string>()) {
            if (why)
              *why = StrCat("stage ", name, " is at code version ", *now, ", the job used version ",
                            v.get<std::string>());
            return false;
          }
        }
      if (r.contains("inputs")) {
        // JobResultPath: <cache>/jobs/<experiment>/<hh>/<hash>.json
        const std::string cache_dir =
            fs::path(path).parent_path().parent_path().parent_path().parent_path().string();
        const auto changed = ProcessInputHashes(cache_dir).ManifestChanged(
            r.at("inputs").at("sha256").get<std::string>());
        if (!changed.empty()) {
          if (why)
            *why = StrCat(changed.size(), " of its ", r.at("inputs").at("count").get<size_t>(),
                          " input files changed (", changed[0], ")");
          return false;
        }
      }
      {
        std::lock_guard<std::mutex> lock(verified_mu);
        verified[path] = {id, r};
      }
      *record = std::move(r);
      return true;
    }
  } catch (const std::exception& e) {
    reason = StrCat(path, ": unreadable job record (", e.what(), ")");
    LOG_WARN("cache: ", reason, "; the job is recomputed");
  }
  if (why) *why = reason;
  return false;
}

InputHashes& ProcessInputHashes(const std::string& cache_dir) {
  static std::map<std::string, std::unique_ptr<InputHashes>> by_cache;
  std::string key = fs::absolute(cache_dir).lexically_normal().string();
  while (key.size() > 1 && key.back() == '/') key.pop_back();
  std::lock_guard<std::mutex> lock(hashes_mu);
  auto& h = by_cache[key];
  if (!h) h = std::make_unique<InputHashes>(cache_dir);
  return *h;
}

bool JobDone(const std::string& cache_dir, const std::string& experiment, const std::string& hash) {
  nlohmann::json rec;
  return ReadJobResult(JobResultPath(cache_dir, experiment, hash), hash, &rec);
}

StageState& ProcessStageState() {
  static StageState s;
  return s;
}

JobRunInfo ExecuteJob(const Experiment& experiment, const Job& job, const std::string& cache_dir,
                      const std::string& log_path, const std::string& run_dir, int threads,
                      bool force) {
  JobRunInfo info;
  info.stage_times = nlohmann::json::array();
  const std::string result_path = JobResultPath(cache_dir, experiment.name(), job.hash);
  nlohmann::json record;
  if (!force && ReadJobResult(result_path, job.hash, &record)) {
    info.ok = info.reused = true;
    return info;
  }
  FileLock lock(JobLockPath(cache_dir, job.hash));
  if (!force && ReadJobResult(result_path, job.hash, &record)) {  // another runner finished it
    info.ok = info.reused = true;
    return info;
  }
  MakeDirs(fs::path(log_path).parent_path().string());
  // Appended, not truncated: a job resumed after a kill keeps the log of its earlier attempts.
  const bool earlier = FileExists(log_path) && fs::file_size(log_path) > 0;
  std::ofstream log(log_path, std::ios::app);
  if (earlier) {
    const std::time_t now = std::time(nullptr);
    char when[32];
    std::strftime(when, sizeof(when), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    log << "\n=== run again at " << when << " (the lines above are an earlier attempt) ===\n";
  }
  log << "experiment=" << experiment.name() << "\njob=" << job.hash << "\nseed=" << job.seed
      << "\n";
  for (const auto& [k, v] : job.params) log << k << "=" << v.ToString() << "\n";
  log << "---\n";
  log.flush();
  StageState& stages = ProcessStageState();
  if (force) stages.force = true;
  InputHashes& hashes = ProcessInputHashes(cache_dir);
  InputRecorder inputs(&hashes, nullptr);
  LocalJobContext ctx(job, cache_dir, &log, run_dir, threads, &stages, &info, &inputs);
  Timer t;
  try {
    nlohmann::json result;
    {
      ScopedReadObserver observe(&inputs);  // every file the job reads is one of its inputs
      result = experiment.RunJob(ctx);
    }
    info.seconds = t.Seconds();
    // nlohmann writes inf and nan as null: such a result would break aggregation on every rerun.
    std::string bad;
    if (const std::string field = NonFiniteField(result, "", &bad); !field.empty())
      throw Error(StrCat("job ", Hex12(job.hash), " (", SweptText(job.params, job.swept_keys),
                         "): result field '", field, "' is ", bad,
                         ", not a finite number; the result is not cached"));
    nlohmann::json rec = {
        {"hash", job.hash}, {"experiment", experiment.name()}, {"params", ParamsJson(job.params)},
        {"seed", job.seed}, {"seconds", info.seconds},         {"result", std::move(result)}};
    nlohmann::json paths = nlohmann::json::object();  // path parameters, resolved
    for (const ParamSpec& spec : experiment.params()) {
      auto it = job.params.find(spec.key);
      if (!spec.is_path || it == job.params.end() || !it->second.is_string() ||
          it->second.as_string().empty())
        continue;
      paths[spec.key] = {it->second.as_string(), InputHashes::Canonical(it->second.as_string())};
    }
    if (!paths.empty()) rec["paths"] = paths;
    const std::vector<InputRecord> files = inputs.Sorted();
    if (!files.empty())
      rec["inputs"] = {{"sha256", hashes.SaveManifest(files)}, {"count", files.size()}};
    if (const auto used = ctx.StageVersionsUsed(); !used.empty()) rec["stages"] = used;
    rec["job_version"] = DeclaredJobVersion(experiment.name());
    rec["checksum"] = RecordChecksum(rec);
    WriteFileAtomic(result_path, rec.dump() + "\n", Durability::kDeferred);
    info.inputs = files.size();
    info.ok = true;
    log << "--- ok in " << info.seconds << " s\n";
  } catch (const std::exception& ex) {
    info.seconds = t.Seconds();
    info.error = ex.what();
    log << "--- FAILED after " << info.seconds << " s: " << info.error << "\n";
  }
  return info;
}

}  // namespace hribench::exp
