// MakePlan: a config file and command-line overrides -> a validated grid of jobs and the
// resolved configuration (runner.h).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "experiments/harness/runner.h"
#include "experiments/harness/text.h"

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
                      "); set it in the config, its sweep section or on the command line (" + key +
                      "=...)");
  }

  // Grid expansion (last sweep key varies fastest), duplicates removed.
  std::set<std::string> seen;
  std::vector<size_t> idx(sweep.size(), 0);
  for (;;) {
    Job job;
    job.params = plan.base;
    for (size_t i = 0; i < sweep.size(); ++i) job.params[sweep[i].first] = sweep[i].second[idx[i]];
    ParamMap hashed = job.params;
    for (const ParamSpec& spec : specs) {
      auto it = hashed.find(spec.key);
      if (spec.hash_only_when_set && it != hashed.end() && it->second == spec.default_value)
        hashed.erase(it);
    }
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

}  // namespace hribench::exp
