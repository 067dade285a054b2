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
#include "experiments/harness/index.h"
#include "experiments/harness/inputs.h"
#include "experiments/harness/outputs.h"
#include "experiments/harness/report.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTopLevelKeys = {"experiment", "description", "dataset",
                                                "params",     "sweep",       "outputs"};

std::vector<ParamSpec> OutputSpecs() {
  return {
      {"outputs.tables", ParamType::kBool, Value(true), {}, {}, {}, "write tables"},
      {"outputs.plots", ParamType::kBool, Value(true), {}, {}, {}, "draw plots with gnuplot"},
      {"outputs.report", ParamType::kBool, Value(true), {}, {}, {}, "write report.html/md"},
      {"outputs.title", ParamType::kString, Value(""), {}, {}, {}, "report title"},
  };
}

// "sbp.scale" -> "params.sbp.scale"; "dataset.root" stays.
std::string QualifyKey(const std::string& key) {
  if (key.rfind("dataset.", 0) == 0 || key.rfind("params.", 0) == 0) return key;
  return "params." + key;
}

const ParamSpec& FindSpec(const std::map<std::string, const ParamSpec*>& specs,
                          const std::vector<std::string>& keys, const std::string& key,
                          const Location& loc) {
  auto it = specs.find(key);
  if (it != specs.end()) return *it->second;
  const std::string near = NearestName(key, keys);
  throw ConfigError(loc.ToString() + ": unknown key '" + key + "'" +
                    (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

// Splits "3,5,[1,2],'a,b'" at top-level commas.
std::vector<std::string> SplitTopLevel(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : s) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      out.push_back(cur);
      cur.clear();
      continue;
    }
    cur.push_back(c);
  }
  out.push_back(cur);
  return out;
}

void EmitValue(YAML::Emitter& e, const Value& v) {
  if (v.is_list()) {
    e << YAML::Flow << YAML::BeginSeq;
    for (const auto& x : v.as_list()) EmitValue(e, x);
    e << YAML::EndSeq;
  } else if (v.is_string()) {
    e << YAML::DoubleQuoted << v.as_string();
  } else {
    e << v.Canonical();
  }
}

// Emits a flat dotted map as nested YAML mappings (keys sorted).
void EmitNested(YAML::Emitter& e, const ParamMap& m, const std::string& prefix) {
  e << YAML::BeginMap;
  std::set<std::string> done;
  for (const auto& [k, v] : m) {
    if (k.rfind(prefix, 0) != 0) continue;
    const std::string rest = k.substr(prefix.size());
    const size_t dot = rest.find('.');
    if (dot == std::string::npos) {
      e << YAML::Key << rest << YAML::Value;
      EmitValue(e, v);
    } else {
      const std::string head = rest.substr(0, dot);
      if (!done.insert(head).second) continue;
      e << YAML::Key << head << YAML::Value;
      EmitNested(e, m, prefix + head + ".");
    }
  }
  e << YAML::EndMap;
}

// A sweep that lists a value twice would silently run one job fewer than it says: an error.
// `seen` holds the canonical text of the values before the last one.
void RejectDuplicate(const Value::List& values, std::set<std::string>* seen,
                     const std::string& where) {
  if (!seen->insert(values.back().Canonical()).second)
    throw ConfigError(where + ": value " + values.back().ToString() +
                      " is listed twice; list each value once");
}

std::string Hex12(const std::string& h) { return h.substr(0, 12); }

std::string RunCommand(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out.append(buf, n);
  ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string IsoTime(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm;
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string FormatDuration(double s) {
  if (s < 0 || !std::isfinite(s)) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

std::string SweptText(const Job& job) {
  std::string s;
  for (const auto& k : job.swept_keys) {
    auto it = job.params.find(k);
    if (it == job.params.end()) continue;
    std::string short_key = k.rfind("params.", 0) == 0 ? k.substr(7) : k;
    s += (s.empty() ? "" : " ") + short_key + "=" + it->second.ToString();
  }
  return s;
}

// State shared by all jobs of one runner process.
struct StageState {
  bool force = false;
  std::mutex mu;
  std::set<std::string> forced;  // keys recomputed in this process under --force
  // "name key12" of stages recomputed because an input they read changed (for the run summary).
  std::set<std::string> invalidated;
};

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

  using JobContext::Stage;
  Artifact Stage(const StageSpec& spec, const std::function<StageOutput()>& compute) override {
    const std::string key = spec.Key();
    const std::string dir = StrCat(cache_, "/stages/", spec.name, "/", key.substr(0, 2));
    const std::string bin = dir + "/" + key + ".bin";
    const std::string meta = dir + "/" + key + ".json";
    bool must_compute = false;
    if (stages_->force) {
      std::lock_guard<std::mutex> lock(stages_->mu);
      must_compute = !stages_->forced.count(key);
    }
    Artifact art;
    bool rejected = false;  // present but invalid: recomputed, and warned about once
    if (!must_compute && TryRead(bin, meta, key, spec.name, &art, &rejected))
      return Reused(spec, art);
    FileLock lock(StrCat(cache_, "/locks/stage-", key, ".lock"));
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
};

nlohmann::json ParamsJson(const ParamMap& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : m) j[k] = v.Canonical();
  return j;
}

}  // namespace

Plan MakePlan(const std::string& config_path, const std::vector<std::string>& overrides) {
  Plan plan;
  plan.config_path = config_path;
  plan.config_name = fs::path(config_path).stem().string();
  ConfigNode root = LoadConfigFile(config_path);
  for (const auto& [k, v] : root.map) {
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), k) == kTopLevelKeys.end()) {
      const std::string near = NearestName(k, kTopLevelKeys);
      throw ConfigError(v.key_loc.ToString() + ": unknown top-level key '" + k + "'" +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                        "; expected: experiment, description, dataset, params, sweep, outputs");
    }
  }
  const ConfigNode* e = root.Find("experiment");
  if (!e || e->kind != ConfigNode::Kind::kScalar)
    throw ConfigError(root.loc.ToString() + ": missing 'experiment: NAME' (registered: " + [] {
      std::string s;
      for (const auto& n : ExperimentNames()) s += (s.empty() ? "" : ", ") + n;
      return s;
    }() + ")");
  plan.experiment = CreateExperiment(e->scalar);
  if (!plan.experiment) {
    const std::string near = NearestName(e->scalar, ExperimentNames());
    std::string names;
    for (const auto& n : ExperimentNames()) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError(e->loc.ToString() + ": unknown experiment '" + e->scalar + "'" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                      "; registered: " + names);
  }
  const std::vector<ParamSpec> specs = plan.experiment->params();
  std::map<std::string, const ParamSpec*> by_key;
  std::vector<std::string> keys;
  for (const auto& s : specs) {
    HRIBENCH_CHECK_MSG(s.key.rfind("dataset.", 0) == 0 || s.key.rfind("params.", 0) == 0,
                       "experiment ", e->scalar,
                       ": parameter key must start with dataset. or "
                       "params.: ",
                       s.key);
    by_key[s.key] = &s;
    keys.push_back(s.key);
  }
  // dataset + params sections.
  ConfigNode sections;
  sections.kind = ConfigNode::Kind::kMap;
  sections.loc = root.loc;
  for (const char* sec : {"dataset", "params"}) {
    if (const ConfigNode* n = root.Find(sec)) {
      if (n->kind != ConfigNode::Kind::kMap && n->kind != ConfigNode::Kind::kNull)
        throw ConfigError(n->loc.ToString() + ": '" + sec + "' must be a mapping");
      if (n->kind == ConfigNode::Kind::kMap) sections.map.emplace_back(sec, *n);
    }
  }
  std::vector<std::string> missing_required;  // may come from the sweep or the command line
  plan.base = ResolveFlatConfig(sections, specs, {}, &missing_required);
  // outputs section.
  ConfigNode outs;
  outs.kind = ConfigNode::Kind::kMap;
  if (const ConfigNode* o = root.Find("outputs")) outs.map.emplace_back("outputs", *o);
  const ParamMap out_params = ResolveFlatConfig(outs, OutputSpecs(), {});
  plan.outputs.tables = out_params.at("outputs.tables").as_bool();
  plan.outputs.plots = out_params.at("outputs.plots").as_bool();
  plan.outputs.report = out_params.at("outputs.report").as_bool();
  plan.outputs.title = out_params.at("outputs.title").as_string();

  // Sweep: config section, then command-line overrides (which replace config sweeps of a key).
  std::vector<std::pair<std::string, Value::List>> sweep;
  auto set_sweep = [&](const std::string& key, Value::List values) {
    for (auto& [k, v] : sweep)
      if (k == key) {
        v = std::move(values);
        return;
      }
    sweep.emplace_back(key, std::move(values));
  };
  if (const ConfigNode* s = root.Find("sweep")) {
    if (s->kind != ConfigNode::Kind::kMap && s->kind != ConfigNode::Kind::kNull)
      throw ConfigError(s->loc.ToString() + ": 'sweep' must map keys to lists of values");
    std::function<void(const ConfigNode&, const std::string&)> walk =
        [&](const ConfigNode& n, const std::string& prefix) {
          for (const auto& [k, v] : n.map) {
            const std::string raw = prefix.empty() ? k : prefix + "." + k;
            if (v.kind == ConfigNode::Kind::kMap) {
              walk(v, raw);
              continue;
            }
            const std::string key = QualifyKey(raw);
            const ParamSpec& spec = FindSpec(by_key, keys, key, v.key_loc);
            if (v.kind != ConfigNode::Kind::kList || v.list.empty())
              throw ConfigError(v.loc.ToString() + ": sweep '" + raw +
                                "': expected a non-empty list of values");
            Value::List values;
            std::set<std::string> seen;
            for (const auto& x : v.list) {
              values.push_back(ConvertValue(x, spec));
              RejectDuplicate(values, &seen, x.loc.ToString() + ": sweep '" + raw + "'");
            }
            set_sweep(key, std::move(values));
          }
        };
    if (s->kind == ConfigNode::Kind::kMap) walk(*s, "");
  }
  std::map<std::string, std::string> overridden;  // key -> the override that set it
  for (const auto& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("<command line>: override '" + o + "': expected key=value or key=a,b,c");
    const std::string key = QualifyKey(o.substr(0, eq));
    const ParamSpec& spec = FindSpec(by_key, keys, key, Location{});
    if (auto [it, fresh] = overridden.emplace(key, o); !fresh)
      throw ConfigError("<command line>: '" + key + "' is set twice ('" + it->second + "' and '" +
                        o + "'); give it once (key=a,b,c sweeps it)");
    const std::vector<std::string> parts = SplitTopLevel(o.substr(eq + 1));
    Value::List values;
    std::set<std::string> seen;
    for (const auto& p : parts) {
      ConfigNode n;
      if (spec.type == ParamType::kString || spec.type == ParamType::kEnum) {
        // A string is the text as written ('{dir}/{stem}{ext}' is not a YAML mapping); matching
        // quotes around it are removed.
        n.kind = ConfigNode::Kind::kScalar;
        n.scalar = p;
        if (p.size() >= 2 && (p.front() == '\'' || p.front() == '"') && p.back() == p.front())
          n.scalar = p.substr(1, p.size() - 2);
      } else {
        n = ParseConfigString(p, "<command line>");
      }
      if (n.kind == ConfigNode::Kind::kNull) n.kind = ConfigNode::Kind::kScalar;
      std::function<void(ConfigNode&)> clear = [&](ConfigNode& c) {
        c.loc = Location{"<command line: " + o + ">", 0, 0};
        for (auto& x : c.list) clear(x);
      };
      clear(n);
      values.push_back(ConvertValue(n, spec));
      RejectDuplicate(values, &seen, "<command line>: override '" + o + "'");
    }
    if (values.size() == 1) {
      plan.base[key] = values[0];
      sweep.erase(std::remove_if(sweep.begin(), sweep.end(),
                                 [&](const auto& kv) { return kv.first == key; }),
                  sweep.end());
    } else {
      set_sweep(key, std::move(values));
    }
  }
  for (const auto& [k, _] : sweep) plan.sweep_keys.push_back(k);
  for (const auto& key : missing_required) {
    if (plan.base.count(key) ||
        std::any_of(sweep.begin(), sweep.end(), [&](const auto& kv) { return kv.first == key; }))
      continue;
    const ParamSpec& spec = *by_key.at(key);
    throw ConfigError(root.loc.ToString() + ": required key '" + key + "' is missing (" + spec.doc +
                      "); set it in the config, its sweep section or on the command line (" +
                      key + "=...)");
  }

  // Grid expansion (last sweep key varies fastest), duplicates removed.
  std::set<std::string> seen;
  std::vector<size_t> idx(sweep.size(), 0);
  for (;;) {
    Job job;
    job.params = plan.base;
    for (size_t i = 0; i < sweep.size(); ++i) job.params[sweep[i].first] = sweep[i].second[idx[i]];
    ParamMap hashed = job.params;
    hashed["experiment"] = Value(plan.experiment->name());
    job.hash = HashParams(hashed);
    job.seed = HexPrefixToU64(Sha256Hex(job.hash + ":seed"));
    job.swept_keys = plan.sweep_keys;
    if (seen.insert(job.hash).second) {
      job.index = plan.jobs.size();
      plan.jobs.push_back(std::move(job));
    }
    size_t d = sweep.size();
    while (d > 0) {
      --d;
      if (++idx[d] < sweep[d].second.size()) break;
      idx[d] = 0;
      if (d == 0) {
        d = sweep.size() + 1;
        break;
      }
    }
    if (sweep.empty() || d == sweep.size() + 1) break;
  }

  // Resolved config (what the run folder records and what a rerun needs).
  YAML::Emitter em;
  em << YAML::BeginMap;
  em << YAML::Key << "experiment" << YAML::Value << plan.experiment->name();
  em << YAML::Key << "dataset" << YAML::Value;
  EmitNested(em, plan.base, "dataset.");
  em << YAML::Key << "params" << YAML::Value;
  EmitNested(em, plan.base, "params.");
  em << YAML::Key << "sweep" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : sweep) {
    em << YAML::Key << k << YAML::Value;
    EmitValue(em, Value(v));
  }
  em << YAML::EndMap;
  em << YAML::Key << "outputs" << YAML::Value << YAML::BeginMap;
  em << YAML::Key << "tables" << YAML::Value << plan.outputs.tables;
  em << YAML::Key << "plots" << YAML::Value << plan.outputs.plots;
  em << YAML::Key << "report" << YAML::Value << plan.outputs.report;
  em << YAML::Key << "title" << YAML::Value << plan.outputs.title;
  em << YAML::EndMap;
  em << YAML::EndMap;
  plan.resolved_yaml = std::string(em.c_str()) + "\n";
  return plan;
}

std::string ResolveCacheDir(const std::string& flag) {
  if (!flag.empty()) return flag;
  if (const char* env = std::getenv("HRIBENCH_CACHE"); env && *env) return env;
  return std::string(HRIBENCH_SOURCE_DIR) + "/results/cache";
}

std::string JobResultPath(const std::string& cache_dir, const std::string& experiment,
                          const std::string& hash) {
  return StrCat(cache_dir, "/jobs/", experiment, "/", hash.substr(0, 2), "/", hash, ".json");
}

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

// One hash cache and validation memo per cache folder for the whole process.
InputHashes& ProcessInputHashes(const std::string& cache_dir) {
  static std::map<std::string, std::unique_ptr<InputHashes>> by_cache;
  std::string key = fs::absolute(cache_dir).lexically_normal().string();
  while (key.size() > 1 && key.back() == '/') key.pop_back();
  std::lock_guard<std::mutex> lock(hashes_mu);
  auto& h = by_cache[key];
  if (!h) h = std::make_unique<InputHashes>(cache_dir);
  return *h;
}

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

static StageState& ProcessStageState() {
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
  FileLock lock(StrCat(cache_dir, "/locks/job-", job.hash, ".lock"));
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
      throw Error(StrCat("job ", Hex12(job.hash), " (", SweptText(job), "): result field '", field,
                         "' is ", bad, ", not a finite number; the result is not cached"));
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

nlohmann::json BaseProvenance() {
  nlohmann::json p;
  const std::string src = HRIBENCH_SOURCE_DIR;
  std::string commit = RunCommand("git -C '" + src + "' rev-parse HEAD 2>/dev/null");
  if (commit.empty()) commit = HRIBENCH_GIT_COMMIT;
  p["git_commit"] = commit;
  p["git_dirty"] =
      !RunCommand("git -C '" + src + "' status --porcelain --untracked-files=no 2>/dev/null")
           .empty();
  p["hribench_version"] = HRIBENCH_VERSION;
#if defined(__clang__)
  p["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  p["compiler"] = std::string("gcc ") + __VERSION__;
#endif
  struct utsname u;
  if (uname(&u) == 0) {
    p["machine"] = {
        {"system", u.sysname}, {"release", u.release}, {"arch", u.machine}, {"host", u.nodename}};
  }
  p["cores"] = HardwareThreads();
  nlohmann::json libs = nlohmann::json::object();
  const std::string out = RunCommand(
      "dpkg-query -W -f='${Package} ${Version}\\n' libpcl-dev libopencv-dev libeigen3-dev "
      "libsvm-dev libceres-dev libyaml-cpp-dev libvlfeat-dev libembree-dev gnuplot-nox "
      "2>/dev/null");
  size_t pos = 0;
  while (pos < out.size()) {
    size_t nl = out.find('\n', pos);
    if (nl == std::string::npos) nl = out.size();
    const std::string line = out.substr(pos, nl - pos);
    const size_t sp = line.find(' ');
    if (sp != std::string::npos) libs[line.substr(0, sp)] = line.substr(sp + 1);
    pos = nl + 1;
  }
  p["libraries"] = libs;
  return p;
}

std::string MakeRunDir(const std::string& config_name, const std::string& out_dir,
                       const std::string& resolved_yaml) {
  if (!out_dir.empty()) {
    std::error_code ec;
    if (fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
      // Rerunning the same config into its folder is a resume; anything else would mix runs.
      const std::string prev = out_dir + "/config.resolved.yaml";
      if (!FileExists(prev))
        throw ConfigError(StrCat("--out ", out_dir,
                                 ": folder is not empty and is not a hribench run folder (no "
                                 "config.resolved.yaml); give an empty or new folder"));
      if (ReadFile(prev) != resolved_yaml)
        throw ConfigError(StrCat("--out ", out_dir, ": folder holds a run of another config (",
                                 prev,
                                 " differs from this run's); give an empty or new folder, "
                                 "or remove it"));
    }
    MakeDirs(out_dir);
    return out_dir;
  }
  const std::string base = std::string(HRIBENCH_SOURCE_DIR) + "/results/runs/" + config_name;
  const auto now = std::chrono::system_clock::now();
  const std::time_t tt = std::chrono::system_clock::to_time_t(now);
  std::tm tm;
  localtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d-%H%M%S", &tm);
  std::string dir = base + "/" + buf;
  for (int i = 1; fs::exists(dir); ++i) dir = StrCat(base, "/", buf, "-", i);
  MakeDirs(dir);
  const std::string link = base + "/latest";
  std::error_code ec;
  fs::remove(link, ec);
  fs::create_directory_symlink(fs::path(dir).filename(), link, ec);
  return dir;
}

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
    in.reference_dir = std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis";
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
    const std::string line =
        StrCat("[", done_, "/", total_, "] running ", Hex12(job.hash), " ", SweptText(job),
               " elapsed ", FormatDuration(el), " eta ", FormatDuration(eta));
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
               SweptText(job), " (", FormatDuration(info.seconds), ") elapsed ", FormatDuration(el),
               " eta ", FormatDuration(eta), failed_ ? StrCat(" failed ", failed_) : "");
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
      std::printf("  %4zu %s %s\n", j.index, Hex12(j.hash).c_str(), SweptText(j).c_str());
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
      if (!why.empty()) invalidated.push_back(StrCat(Hex12(j.hash), " ", SweptText(j), ": ", why));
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
        const std::string log = StrCat(run_dir, "/logs/", Hex12(j->hash), ".log");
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
      failed.push_back(StrCat(Hex12(j->hash), " ", SweptText(*j), ": ", i.error, " (log ", run_dir,
                              "/logs/", Hex12(j->hash), ".log)"));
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
      const std::string log0 = StrCat(run_dir, "/logs/", Hex12(j0.hash), ".log");
      if (jobs.size() == 1) {
        std::fprintf(stderr, "  failed: %s %s: %s (log %s)\n", Hex12(j0.hash).c_str(),
                     SweptText(j0).c_str(), error.c_str(), log0.c_str());
      } else {
        std::fprintf(stderr, "  failed: %zu jobs: %s (logs %s/logs/, e.g. %s)\n", jobs.size(),
                     error.c_str(), run_dir.c_str(), log0.c_str());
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
