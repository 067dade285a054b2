#include "experiments/chapter5/dataset_layout.h"

#include <variant>

#include "core/util/error.h"

namespace hribench::exp {

namespace {
const std::string kPrefix = "dataset.layout.";
}  // namespace

std::vector<ParamSpec> BenchmarkLayoutParams() {
  using K = cloud::BenchmarkLayoutField::Kind;
  std::vector<ParamSpec> out;
  for (const cloud::BenchmarkLayoutField& f : cloud::BenchmarkLayoutFields()) {
    ParamSpec p;
    p.key = kPrefix + f.name;
    p.doc = f.doc;
    p.choices = f.choices;
    if (f.kind == K::kTextList) {
      p.type = ParamType::kStringList;
      p.default_value = Value(Value::List{});
    } else if (f.kind == K::kReal) {
      p.type = ParamType::kReal;
      p.default_value = Value(f.default_real);
      p.min = f.min;
      p.max = f.max;
    } else if (f.kind == K::kRealList) {
      p.type = ParamType::kRealList;
      p.default_value = Value(Value::List{});
      p.min = f.min;
      p.max = f.max;
    } else {
      p.type = f.choices.empty() ? ParamType::kString : ParamType::kEnum;
      p.default_value = Value(f.default_text);
    }
    out.push_back(std::move(p));
  }
  return out;
}

void BindBenchmarkLayoutParams(ParamBinder& b, ParamMap* values) {
  for (ParamSpec& p : BenchmarkLayoutParams()) {
    const std::string key = p.key;
    b.Custom(std::move(p), [values, key](const Value& v) { (*values)[key] = v; });
  }
}

void ApplyBenchmarkLayoutParams(const ParamMap& params, cloud::BenchmarkLayout* layout) {
  using K = cloud::BenchmarkLayoutField::Kind;
  for (const cloud::BenchmarkLayoutField& f : cloud::BenchmarkLayoutFields()) {
    const std::string key = kPrefix + f.name;
    auto it = params.find(key);
    if (it == params.end() || it->second.is_null())
      throw Error(StrCat(key, ": missing (is BenchmarkLayoutParams() in the schema?)"));
    cloud::BenchmarkLayoutValue v;
    try {
      if (f.kind == K::kTextList) {
        for (const Value& e : it->second.as_list()) v.list.push_back(e.as_string());
      } else if (f.kind == K::kReal) {
        v.real = it->second.as_real();
      } else if (f.kind == K::kRealList) {
        for (const Value& e : it->second.as_list()) v.reals.push_back(e.as_real());
      } else {
        v.text = it->second.as_string();
      }
    } catch (const std::bad_variant_access&) {
      throw Error(StrCat(key, ": value of the wrong type"));
    }
    try {
      cloud::SetBenchmarkLayoutField(f.name, v, layout);
    } catch (const Error& e) {
      throw Error(StrCat(kPrefix, e.what()));
    }
  }
  layout->patterns.field_prefix = kPrefix;
}

}  // namespace hribench::exp
