#include "experiments/harness/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"

namespace hribench::exp {

namespace fs = std::filesystem;

std::string Location::ToString() const {
  if (file.empty()) return "<command line>";
  if (line <= 0) return file;
  return StrCat(file, ":", line, ":", col);
}

const ConfigNode* ConfigNode::Find(const std::string& key) const {
  for (const auto& [k, v] : map)
    if (k == key) return &v;
  return nullptr;
}
ConfigNode* ConfigNode::Find(const std::string& key) {
  for (auto& [k, v] : map)
    if (k == key) return &v;
  return nullptr;
}

namespace {

Location At(const std::string& file, const YAML::Mark& m) {
  return Location{file, m.line + 1, m.column + 1};
}

ConfigNode Convert(const YAML::Node& n, const std::string& file) {
  ConfigNode out;
  out.loc = At(file, n.Mark());
  switch (n.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      out.kind = ConfigNode::Kind::kNull;
      break;
    case YAML::NodeType::Scalar:
      out.kind = ConfigNode::Kind::kScalar;
      out.scalar = n.Scalar();
      out.quoted = n.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      out.kind = ConfigNode::Kind::kList;
      for (const auto& e : n) out.list.push_back(Convert(e, file));
      break;
    case YAML::NodeType::Map: {
      out.kind = ConfigNode::Kind::kMap;
      std::set<std::string> seen;
      for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        if (!seen.insert(key).second)
          throw ConfigError(
              StrCat(At(file, kv.first.Mark()).ToString(), ": duplicate key '", key, "'"));
        ConfigNode child = Convert(kv.second, file);
        child.key_loc = At(file, kv.first.Mark());
        if (child.kind == ConfigNode::Kind::kNull) child.loc = child.key_loc;
        out.map.emplace_back(key, std::move(child));
      }
      break;
    }
  }
  return out;
}

// Deep merge: maps merge key by key, anything else in `top` replaces `base`.
void Merge(ConfigNode& base, const ConfigNode& top) {
  if (base.kind != ConfigNode::Kind::kMap || top.kind != ConfigNode::Kind::kMap) {
    base = top;
    return;
  }
  for (const auto& [k, v] : top.map) {
    ConfigNode* b = base.Find(k);
    if (b) {
      Merge(*b, v);
    } else {
      base.map.emplace_back(k, v);
    }
  }
}

ConfigNode LoadWithIncludes(const std::string& path, std::vector<std::string>& stack) {
  const std::string canon = fs::weakly_canonical(path).string();
  const auto again = std::find(stack.begin(), stack.end(), canon);
  if (again != stack.end()) {
    if (again + 1 == stack.end())
      throw ConfigError(path + ": include cycle (" + canon + " includes itself)");
    std::string chain;
    for (auto it = again; it != stack.end(); ++it) chain += *it + " -> ";
    throw ConfigError(path + ": include cycle: " + chain + canon);
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw ConfigError(path + ": is a directory; expected a YAML config file (e.g. " +
                      (fs::path(path) / "NAME.yaml").string() + ")");
  if (!FileExists(path)) throw ConfigError(path + ": config file not found");
  stack.push_back(canon);
  ConfigNode root = ParseConfigString(ReadFile(path), path);
  if (root.kind == ConfigNode::Kind::kNull) root.kind = ConfigNode::Kind::kMap;
  if (root.kind != ConfigNode::Kind::kMap)
    throw ConfigError(root.loc.ToString() + ": expected a mapping at the top of the config");
  ConfigNode merged;
  merged.kind = ConfigNode::Kind::kMap;
  merged.loc = root.loc;
  auto it = std::find_if(root.map.begin(), root.map.end(),
                         [](const auto& kv) { return kv.first == "defaults"; });
  if (it != root.map.end()) {
    const ConfigNode& d = it->second;
    std::vector<const ConfigNode*> items;
    if (d.kind == ConfigNode::Kind::kScalar) {
      items.push_back(&d);
    } else if (d.kind == ConfigNode::Kind::kList) {
      for (const auto& e : d.list) items.push_back(&e);
    } else {
      throw ConfigError(d.loc.ToString() + ": 'defaults' must be a file path or a list of paths");
    }
    for (const ConfigNode* e : items) {
      if (e->kind != ConfigNode::Kind::kScalar)
        throw ConfigError(e->loc.ToString() + ": 'defaults' entries must be file paths");
      fs::path inc = fs::path(path).parent_path() / e->scalar;
      if (!FileExists(inc.string()) && inc.extension() != ".yaml") inc += ".yaml";
      if (!FileExists(inc.string()))
        throw ConfigError(e->loc.ToString() + ": included file '" + e->scalar + "' not found (" +
                          inc.string() + ")");
      Merge(merged, LoadWithIncludes(inc.string(), stack));
    }
    root.map.erase(it);
  }
  Merge(merged, root);
  stack.pop_back();
  return merged;
}

bool ParseInt(const std::string& s, int64_t* out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size()) return false;
  *out = v;
  return true;
}

bool ParseReal(const std::string& s, double* out) {
  if (s.empty()) return false;
  std::string t = s;
  if (t == ".nan" || t == ".NaN") t = "nan";
  if (t == ".inf" || t == ".Inf") t = "inf";
  if (t == "-.inf" || t == "-.Inf") t = "-inf";
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (errno == ERANGE || end != t.c_str() + t.size()) return false;
  *out = v;
  return true;
}

std::string Describe(const ConfigNode& n) {
  switch (n.kind) {
    case ConfigNode::Kind::kNull:
      return "nothing";
    case ConfigNode::Kind::kScalar:
      return "'" + n.scalar + "'";
    case ConfigNode::Kind::kList:
      return "a list";
    case ConfigNode::Kind::kMap:
      return "a mapping";
  }
  return "?";
}

std::string RangeText(const ParamSpec& s) {
  if (s.min && s.max) return StrCat(" in [", *s.min, ", ", *s.max, "]");
  if (s.min) return StrCat(" >= ", *s.min);
  if (s.max) return StrCat(" <= ", *s.max);
  return "";
}

std::string JoinNames(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

// "an integer", "a number", "a list of strings": the type name with its article.
std::string WithArticle(ParamType t) {
  return std::string(t == ParamType::kInt ? "an " : "a ") + ParamTypeName(t);
}

Value ConvertScalar(const ConfigNode& n, ParamType t, const ParamSpec& spec) {
  const std::string where = n.loc.ToString() + ": '" + spec.key + "': ";
  if (n.kind != ConfigNode::Kind::kScalar)
    throw ConfigError(where + "expected " + WithArticle(t) + ", got " + Describe(n));
  auto check_range = [&](double v) {
    if (!std::isfinite(v))
      throw ConfigError(StrCat(where, "value ", n.scalar, ": expected a finite number",
                               RangeText(spec), " (inf and nan are not accepted)"));
    if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max))
      throw ConfigError(StrCat(where, "value ", n.scalar, " out of range: expected ",
                               WithArticle(t), RangeText(spec)));
  };
  switch (t) {
    case ParamType::kInt: {
      int64_t v;
      if (n.quoted || !ParseInt(n.scalar, &v))
        throw ConfigError(where + "expected an integer, got " + Describe(n));
      check_range(static_cast<double>(v));
      return Value(v);
    }
    case ParamType::kReal: {
      double v;
      if (n.quoted || !ParseReal(n.scalar, &v))
        throw ConfigError(where + "expected a number, got " + Describe(n));
      check_range(v);
      return Value(v);
    }
    case ParamType::kBool: {
      const std::string& s = n.scalar;
      if (!n.quoted && (s == "true" || s == "True" || s == "TRUE" || s == "yes"))
        return Value(true);
      if (!n.quoted && (s == "false" || s == "False" || s == "FALSE" || s == "no"))
        return Value(false);
      throw ConfigError(where + "expected true or false, got " + Describe(n));
    }
    case ParamType::kString:
      return Value(n.scalar);
    case ParamType::kEnum: {
      if (std::find(spec.choices.begin(), spec.choices.end(), n.scalar) == spec.choices.end()) {
        const std::string near = NearestName(n.scalar, spec.choices);
        throw ConfigError(where + "unknown value '" + n.scalar + "'" +
                          (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                          "; expected one of: " + JoinNames(spec.choices));
      }
      return Value(n.scalar);
    }
    default:
      break;
  }
  HRIBENCH_CHECK_MSG(false, "ConvertScalar on a list type");
  return {};
}

}  // namespace

ConfigNode ParseConfigString(const std::string& text, const std::string& file_label) {
  YAML::Node n;
  try {
    n = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(StrCat(At(file_label, e.mark).ToString(), ": YAML syntax error: ", e.msg));
  }
  return Convert(n, file_label);
}

ConfigNode LoadConfigFile(const std::string& path) {
  std::vector<std::string> stack;
  return LoadWithIncludes(path, stack);
}

Value ConvertValue(const ConfigNode& node, const ParamSpec& spec) {
  ParamType elem;
  switch (spec.type) {
    case ParamType::kIntList:
      elem = ParamType::kInt;
      break;
    case ParamType::kRealList:
      elem = ParamType::kReal;
      break;
    case ParamType::kStringList:
      elem = spec.choices.empty() ? ParamType::kString : ParamType::kEnum;
      break;
    default:
      return ConvertScalar(node, spec.type, spec);
  }
  if (node.kind != ConfigNode::Kind::kList)
    throw ConfigError(node.loc.ToString() + ": '" + spec.key + "': expected " +
                      ParamTypeName(spec.type) + " like [1, 2], got " + Describe(node));
  Value::List out;
  for (const auto& e : node.list) out.push_back(ConvertScalar(e, elem, spec));
  return Value(std::move(out));
}

std::string NearestName(const std::string& name, const std::vector<std::string>& candidates) {
  auto dist = [](const std::string& a, const std::string& b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    // Compare the last component too, so "params.sbp.scal" finds "params.sbp.scale".
    const size_t d = dist(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  const size_t limit = std::max<size_t>(2, name.size() / 3);
  return best_d <= limit ? best : "";
}

namespace {

void Flatten(const ConfigNode& n, const std::string& prefix,
             const std::map<std::string, const ParamSpec*>& specs,
             const std::vector<std::string>& all_keys, ParamMap* out) {
  for (const auto& [k, child] : n.map) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    auto it = specs.find(key);
    if (it != specs.end()) {
      (*out)[key] = ConvertValue(child, *it->second);
      continue;
    }
    const bool is_prefix = std::any_of(all_keys.begin(), all_keys.end(), [&](const auto& s) {
      return s.size() > key.size() && s.compare(0, key.size() + 1, key + ".") == 0;
    });
    if (is_prefix && child.kind == ConfigNode::Kind::kMap) {
      Flatten(child, key, specs, all_keys, out);
      continue;
    }
    if (is_prefix)
      throw ConfigError(child.loc.ToString() + ": '" + key + "': expected a mapping, got " +
                        Describe(child));
    const std::string near = NearestName(key, all_keys);
    throw ConfigError(child.key_loc.ToString() + ": unknown key '" + key + "'" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
}

}  // namespace

ParamMap ResolveFlatConfig(const ConfigNode& node, const std::vector<ParamSpec>& specs,
                           const std::vector<std::string>& overrides,
                           std::vector<std::string>* missing_required) {
  std::map<std::string, const ParamSpec*> by_key;
  std::vector<std::string> keys;
  for (const auto& s : specs) {
    by_key[s.key] = &s;
    keys.push_back(s.key);
  }
  ParamMap out;
  if (node.kind == ConfigNode::Kind::kMap) {
    Flatten(node, "", by_key, keys, &out);
  } else if (node.kind != ConfigNode::Kind::kNull) {
    throw ConfigError(node.loc.ToString() + ": expected a mapping");
  }
  for (const auto& o : overrides) {
    const size_t eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("<command line>: override '" + o + "': expected key=value");
    const std::string key = o.substr(0, eq);
    auto it = by_key.find(key);
    if (it == by_key.end()) {
      const std::string near = NearestName(key, keys);
      throw ConfigError("<command line>: unknown key '" + key + "'" +
                        (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    ConfigNode v = ParseConfigString(o.substr(eq + 1), "<command line>");
    v.loc = Location{};
    out[key] = ConvertValue(v, *it->second);
  }
  for (const auto& s : specs) {
    if (out.count(s.key)) continue;
    if (s.default_value.is_null()) {
      if (missing_required) {
        missing_required->push_back(s.key);
        continue;
      }
      throw ConfigError(node.loc.ToString() + ": required key '" + s.key + "' is missing (" +
                        s.doc + ")");
    }
    out[s.key] = s.default_value;
  }
  return out;
}

}  // namespace hribench::exp
