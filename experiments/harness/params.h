// Parameters bound once (STYLE 3, 5): a key of the config is bound to one field of an options
// struct, with its range and doc. The default is whatever the struct's initialiser gives the field,
// so it is stated once; the schema an experiment reports (Experiment::params(), what `hribench
// list` prints and what the config is checked against) is read off the bindings; Apply() fills the
// struct from a job's resolved parameters, so algorithm code reads `o.svm.c`, not
// `ctx.Real("params.svm.c")`.
//
// Usage (one function names every key, used for both directions):
//
//   void Bind(ParamBinder& b, MyOptions* o) {
//     b.Int("params.folds.num_folds", &o->folds.num_folds, 2, 100, "cross-validation folds");
//     b.Enum("params.classifier", &o->classifier, {{"libsvm", Kind::kSvm}, {"oisvm", ...}}, "..");
//   }
//   std::vector<ParamSpec> params() const { MyOptions o; ParamBinder b; Bind(b, &o); return
//   b.Specs(); } MyOptions FromParams(const ParamMap& p) { MyOptions o; ParamBinder b; Bind(b, &o);
//   b.Apply(p);
//                                             return o; }
//
// The binder holds pointers into the struct it was bound to: bind, then call Specs() or Apply()
// while that struct is alive.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/util/error.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/value.h"

namespace hribench::exp {

// Names of an enum's values as YAML spells them, in the order `hribench list` shows them.
template <typename E>
using EnumNames = std::vector<std::pair<std::string, E>>;

class ParamBinder {
 public:
  using Bound = std::optional<double>;  // an inclusive bound; {} = none

  // Integer field (int, int64_t, uint64_t, ...) as ParamType::kInt.
  template <typename I>
  void Int(const std::string& key, I* field, Bound min, Bound max, const std::string& doc) {
    static_assert(std::is_integral_v<I> && !std::is_same_v<I, bool>, "Int() binds integers");
    ParamSpec s = Spec(key, ParamType::kInt, Value(static_cast<int64_t>(*field)), doc);
    s.min = min, s.max = max;
    Add(std::move(s), [field](const Value& v) { *field = static_cast<I>(v.as_int()); });
  }
  void Real(const std::string& key, double* field, Bound min, Bound max, const std::string& doc);
  void Bool(const std::string& key, bool* field, const std::string& doc);
  void Str(const std::string& key, std::string* field, const std::string& doc);
  // A file or folder (ParamSpec::is_path): cached jobs are reused only while it resolves to the
  // same canonical path.
  void Path(const std::string& key, std::string* field, const std::string& doc);
  // A required string: no default (null in the schema; the config must set it).
  void RequiredStr(const std::string& key, std::string* field, const std::string& doc);
  // A required file or folder: no default (null in the schema; the config must set it).
  void RequiredPath(const std::string& key, std::string* field, const std::string& doc);
  // A string limited to `choices` (ParamType::kEnum), for fields that stay strings.
  void Choice(const std::string& key, std::string* field, std::vector<std::string> choices,
              const std::string& doc);
  // Enum field (ParamType::kEnum): its default is the name of the field's initial value, which
  // must be one of `names`.
  template <typename E>
  void Enum(const std::string& key, E* field, const EnumNames<E>& names, const std::string& doc) {
    ParamSpec s = Spec(key, ParamType::kEnum, Value(NameOf(key, *field, names)), doc);
    for (const auto& n : names) s.choices.push_back(n.first);
    Add(std::move(s),
        [key, field, names](const Value& v) { *field = ValueOf(key, v.as_string(), names); });
  }

  // Lists: each element is checked against the bounds (numbers) or the choices (strings).
  template <typename I>
  void IntList(const std::string& key, std::vector<I>* field, Bound min, Bound max,
               const std::string& doc) {
    static_assert(std::is_integral_v<I> && !std::is_same_v<I, bool>, "IntList() binds integers");
    Value::List def;
    for (I x : *field) def.emplace_back(static_cast<int64_t>(x));
    ParamSpec s = Spec(key, ParamType::kIntList, Value(std::move(def)), doc);
    s.min = min, s.max = max;
    Add(std::move(s), [field](const Value& v) {
      field->clear();
      for (const Value& e : v.as_list()) field->push_back(static_cast<I>(e.as_int()));
    });
  }
  void RealList(const std::string& key, std::vector<double>* field, Bound min, Bound max,
                const std::string& doc);
  // `choices` empty = any strings.
  void StrList(const std::string& key, std::vector<std::string>* field,
               std::vector<std::string> choices, const std::string& doc);
  template <typename E>
  void EnumList(const std::string& key, std::vector<E>* field, const EnumNames<E>& names,
                const std::string& doc) {
    Value::List def;
    for (E x : *field) def.emplace_back(NameOf(key, x, names));
    ParamSpec s = Spec(key, ParamType::kStringList, Value(std::move(def)), doc);
    for (const auto& n : names) s.choices.push_back(n.first);
    Add(std::move(s), [key, field, names](const Value& v) {
      field->clear();
      for (const Value& e : v.as_list()) field->push_back(ValueOf(key, e.as_string(), names));
    });
  }

  // Marks the bound `key` ParamSpec::hash_only_when_set (a key added after jobs were cached).
  void HashOnlyWhenSet(const std::string& key);

  // A spec made elsewhere (from a table of fields in core/, such as cloud::BenchmarkLayoutFields,
  // which states its defaults itself): bound as given, checked by Apply() like the others; `set`
  // receives the checked value. Prefer the typed binders above; this is for specs that a shared
  // table already defines, so their defaults are not stated twice.
  void Custom(ParamSpec spec, std::function<void(const Value&)> set);

  // The schema, in binding order.
  std::vector<ParamSpec> Specs() const;
  // Fills every bound field from `params` (a job's resolved parameters: every bound key present;
  // keys not bound here are ignored). Throws hribench::Error naming the key when a bound key is
  // missing, has the wrong type, is out of range or names no choice.
  void Apply(const ParamMap& params) const;

 private:
  struct Entry {
    ParamSpec spec;
    std::function<void(const Value&)> set;
  };
  static ParamSpec Spec(const std::string& key, ParamType type, Value def, const std::string& doc);
  void Add(ParamSpec spec, std::function<void(const Value&)> set);

  template <typename E>
  static std::string NameOf(const std::string& key, E x, const EnumNames<E>& names) {
    for (const auto& n : names)
      if (n.second == x) return n.first;
    throw Error(key + ": the options struct's value has no name in the binding");
  }
  template <typename E>
  static E ValueOf(const std::string& key, const std::string& s, const EnumNames<E>& names) {
    std::string valid;
    for (const auto& n : names) {
      if (n.first == s) return n.second;
      valid += (valid.empty() ? "" : ", ") + n.first;
    }
    throw Error(key + ": expected one of " + valid + "; got '" + s + "'");
  }

  std::vector<Entry> entries_;
};

}  // namespace hribench::exp
