#include "experiments/harness/params.h"

#include <algorithm>
#include <cmath>

namespace hribench::exp {
namespace {

// Whether `v` has the shape of `t` (reals accept integers, as Value::as_real does).
bool ScalarFits(const Value& v, ParamType t) {
  switch (t) {
    case ParamType::kInt:
      return v.is_int();
    case ParamType::kReal:
      return v.is_real() || v.is_int();
    case ParamType::kBool:
      return v.is_bool();
    case ParamType::kString:
    case ParamType::kEnum:
      return v.is_string();
    default:
      return false;
  }
}

ParamType ElementType(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::kIntList:
      return ParamType::kInt;
    case ParamType::kRealList:
      return ParamType::kReal;
    case ParamType::kStringList:
      return s.choices.empty() ? ParamType::kString : ParamType::kEnum;
    default:
      return s.type;
  }
}

bool IsList(ParamType t) {
  return t == ParamType::kIntList || t == ParamType::kRealList || t == ParamType::kStringList;
}

std::string FormatBound(double x) { return Value(x).ToString(); }

// Throws unless the scalar `v` (already of the right type) is within the spec's range/choices.
void CheckScalar(const ParamSpec& s, ParamType t, const Value& v) {
  if (t == ParamType::kInt || t == ParamType::kReal) {
    const double x = v.as_real();
    if (!std::isfinite(x) || (s.min && x < *s.min) || (s.max && x > *s.max))
      throw Error(StrCat(s.key, ": value ", v.ToString(), " out of range [",
                         s.min ? FormatBound(*s.min) : "", "..", s.max ? FormatBound(*s.max) : "",
                         "]"));
  } else if (t == ParamType::kEnum) {
    if (std::find(s.choices.begin(), s.choices.end(), v.as_string()) == s.choices.end()) {
      std::string valid;
      for (const auto& c : s.choices) valid += (valid.empty() ? "" : ", ") + c;
      throw Error(StrCat(s.key, ": expected one of ", valid, "; got '", v.as_string(), "'"));
    }
  }
}

// Throws hribench::Error naming the key unless `v` has the spec's type and is within its range /
// choices (each element of a list).
void CheckFits(const ParamSpec& s, const Value& v) {
  const ParamType t = ElementType(s);
  const std::string want =
      std::string(s.type == ParamType::kInt ? "an " : "a ") + ParamTypeName(s.type);
  if (IsList(s.type)) {
    if (!v.is_list()) throw Error(StrCat(s.key, ": expected ", want, ", got ", v.ToString()));
    for (const Value& x : v.as_list()) {
      if (!ScalarFits(x, t))
        throw Error(StrCat(s.key, ": expected ", want, ", got element ", x.ToString()));
      CheckScalar(s, t, x);
    }
  } else {
    if (!ScalarFits(v, t)) throw Error(StrCat(s.key, ": expected ", want, ", got ", v.ToString()));
    CheckScalar(s, t, v);
  }
}

}  // namespace

ParamSpec ParamBinder::Spec(const std::string& key, ParamType type, Value def,
                            const std::string& doc) {
  ParamSpec s;
  s.key = key;
  s.type = type;
  s.default_value = std::move(def);
  s.doc = doc;
  return s;
}

void ParamBinder::HashOnlyWhenSet(const std::string& key) {
  for (auto& e : entries_)
    if (e.spec.key == key) {
      e.spec.hash_only_when_set = true;
      return;
    }
  HRIBENCH_CHECK_MSG(false, "HashOnlyWhenSet: parameter not bound: " + key);
}

void ParamBinder::Add(ParamSpec spec, std::function<void(const Value&)> set) {
  for (const auto& e : entries_)
    HRIBENCH_CHECK_MSG(e.spec.key != spec.key, "parameter bound twice: " + spec.key);
  entries_.push_back({std::move(spec), std::move(set)});
}

void ParamBinder::Real(const std::string& key, double* field, Bound min, Bound max,
                       const std::string& doc) {
  ParamSpec s = Spec(key, ParamType::kReal, Value(*field), doc);
  s.min = min, s.max = max;
  Add(std::move(s), [field](const Value& v) { *field = v.as_real(); });
}

void ParamBinder::Bool(const std::string& key, bool* field, const std::string& doc) {
  Add(Spec(key, ParamType::kBool, Value(*field), doc),
      [field](const Value& v) { *field = v.as_bool(); });
}

void ParamBinder::Str(const std::string& key, std::string* field, const std::string& doc) {
  Add(Spec(key, ParamType::kString, Value(*field), doc),
      [field](const Value& v) { *field = v.as_string(); });
}

void ParamBinder::Path(const std::string& key, std::string* field, const std::string& doc) {
  ParamSpec s = Spec(key, ParamType::kString, Value(*field), doc);
  s.is_path = true;
  Add(std::move(s), [field](const Value& v) { *field = v.as_string(); });
}

void ParamBinder::RequiredStr(const std::string& key, std::string* field, const std::string& doc) {
  Add(Spec(key, ParamType::kString, Value(), doc),
      [field](const Value& v) { *field = v.as_string(); });
}

void ParamBinder::RequiredPath(const std::string& key, std::string* field, const std::string& doc) {
  ParamSpec s = Spec(key, ParamType::kString, Value(), doc);
  s.is_path = true;
  Add(std::move(s), [field](const Value& v) { *field = v.as_string(); });
}

void ParamBinder::Custom(ParamSpec spec, std::function<void(const Value&)> set) {
  // A default the spec itself would reject is a programming error of the table it came from.
  if (!spec.default_value.is_null()) CheckFits(spec, spec.default_value);
  Add(std::move(spec), std::move(set));
}

void ParamBinder::Choice(const std::string& key, std::string* field,
                         std::vector<std::string> choices, const std::string& doc) {
  HRIBENCH_CHECK_MSG(std::find(choices.begin(), choices.end(), *field) != choices.end(),
                     key + ": the default is not one of the choices");
  ParamSpec s = Spec(key, ParamType::kEnum, Value(*field), doc);
  s.choices = std::move(choices);
  Add(std::move(s), [field](const Value& v) { *field = v.as_string(); });
}

void ParamBinder::RealList(const std::string& key, std::vector<double>* field, Bound min, Bound max,
                           const std::string& doc) {
  Value::List def(field->begin(), field->end());
  ParamSpec s = Spec(key, ParamType::kRealList, Value(std::move(def)), doc);
  s.min = min, s.max = max;
  Add(std::move(s), [field](const Value& v) {
    field->clear();
    for (const Value& e : v.as_list()) field->push_back(e.as_real());
  });
}

void ParamBinder::StrList(const std::string& key, std::vector<std::string>* field,
                          std::vector<std::string> choices, const std::string& doc) {
  Value::List def(field->begin(), field->end());
  ParamSpec s = Spec(key, ParamType::kStringList, Value(std::move(def)), doc);
  s.choices = std::move(choices);
  Add(std::move(s), [field](const Value& v) {
    field->clear();
    for (const Value& e : v.as_list()) field->push_back(e.as_string());
  });
}

std::vector<ParamSpec> ParamBinder::Specs() const {
  std::vector<ParamSpec> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.spec);
  return out;
}

void ParamBinder::Apply(const ParamMap& params) const {
  for (const auto& e : entries_) {
    const ParamSpec& s = e.spec;
    const auto it = params.find(s.key);
    if (it == params.end()) throw Error(s.key + ": missing from the job's parameters");
    CheckFits(s, it->second);
    e.set(it->second);
  }
}

}  // namespace hribench::exp
