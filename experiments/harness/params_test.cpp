// The parameter binder: the schema read off the bindings (defaults from the struct), Apply()
// filling nested fields, and the errors Apply() raises for parameters that do not fit.
#include "experiments/harness/params.h"

#include <catch.hpp>

#include "core/util/error.h"
#include "experiments/harness/text.h"

using namespace hribench;
using namespace hribench::exp;

namespace {

enum class Kernel { kChi2, kGauss };
const EnumNames<Kernel> kKernels = {{"chi2", Kernel::kChi2}, {"gauss", Kernel::kGauss}};

struct SvmPart {
  double c = 10.0;
  bool shrinking = true;
};
struct Options {
  std::string root = "data/x";
  std::string mode = "fast";
  int steps = 8;
  uint64_t seed = 7;
  SvmPart svm;
  Kernel kernel = Kernel::kGauss;
  std::vector<int> sizes = {20, 50};
  std::vector<double> bounds = {150.0, 350.5};
  std::vector<std::string> names = {"a", "b"};
  std::vector<Kernel> kernels = {Kernel::kChi2};
};

void Bind(ParamBinder& b, Options* o) {
  b.Path("dataset.root", &o->root, "data root");
  b.Choice("params.mode", &o->mode, {"fast", "slow"}, "speed");
  b.Int("params.steps", &o->steps, 1, 64, "steps");
  b.Int("params.seed", &o->seed, 0, {}, "seed");
  b.Real("params.svm.c", &o->svm.c, 1e-6, 1e9, "cost");
  b.Bool("params.svm.shrinking", &o->svm.shrinking, "shrinking");
  b.Enum("params.kernel", &o->kernel, kKernels, "kernel");
  b.IntList("params.sizes", &o->sizes, 2, 1000, "sizes");
  b.RealList("params.bounds", &o->bounds, 1, {}, "bounds");
  b.StrList("dataset.names", &o->names, {}, "names");
  b.EnumList("params.kernels", &o->kernels, kKernels, "kernels");
}

std::vector<ParamSpec> Schema() {
  Options o;
  ParamBinder b;
  Bind(b, &o);
  return b.Specs();
}

// A job's resolved parameters: every key at its default.
ParamMap Defaults() {
  ParamMap p;
  for (const auto& s : Schema()) p[s.key] = s.default_value;
  return p;
}

Options Applied(const ParamMap& p) {
  Options o;
  ParamBinder b;
  Bind(b, &o);
  b.Apply(p);
  return o;
}

std::string ApplyError(const std::string& key, const Value& v) {
  ParamMap p = Defaults();
  if (v.is_null())
    p.erase(key);
  else
    p[key] = v;
  try {
    Applied(p);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("The schema comes from the bindings, in binding order, defaults from the struct") {
  const auto s = Schema();
  REQUIRE(s.size() == 11);
  CHECK(s[0].key == "dataset.root");
  CHECK(s[0].type == ParamType::kString);
  CHECK(s[0].is_path);
  CHECK(s[0].default_value.Canonical() == "\"data/x\"");
  CHECK(s[1].type == ParamType::kEnum);
  CHECK(s[1].choices == std::vector<std::string>{"fast", "slow"});
  CHECK_FALSE(s[1].is_path);
  CHECK(s[2].type == ParamType::kInt);
  CHECK(s[2].default_value.is_int());
  CHECK(s[2].default_value.as_int() == 8);
  CHECK(*s[2].min == 1);
  CHECK(*s[2].max == 64);
  CHECK(s[2].doc == "steps");
  CHECK(s[3].default_value.as_int() == 7);
  CHECK_FALSE(s[3].max.has_value());
  // A real default stays a real (its canonical text, and so job hashes, depend on it).
  CHECK(s[4].type == ParamType::kReal);
  CHECK(s[4].default_value.is_real());
  CHECK(s[4].default_value.Canonical() == "10.0");
  CHECK(s[5].type == ParamType::kBool);
  CHECK(s[5].default_value.as_bool());
  CHECK(s[6].type == ParamType::kEnum);
  CHECK(s[6].default_value.as_string() == "gauss");
  CHECK(s[6].choices == std::vector<std::string>{"chi2", "gauss"});
  CHECK(s[7].type == ParamType::kIntList);
  CHECK(s[7].default_value.Canonical() == "[20,50]");
  CHECK(s[8].type == ParamType::kRealList);
  CHECK(s[8].default_value.Canonical() == "[150.0,350.5]");
  CHECK(s[9].type == ParamType::kStringList);
  CHECK(s[9].choices.empty());
  CHECK(s[10].type == ParamType::kStringList);
  CHECK(s[10].default_value.Canonical() == "[\"chi2\"]");
  CHECK(s[10].choices == std::vector<std::string>{"chi2", "gauss"});
}

TEST_CASE("A changed struct initialiser changes the schema's default") {
  Options o;
  o.svm.c = 2.5;
  o.kernel = Kernel::kChi2;
  ParamBinder b;
  Bind(b, &o);
  const auto s = b.Specs();
  CHECK(s[4].default_value.as_real() == 2.5);
  CHECK(s[6].default_value.as_string() == "chi2");
}

TEST_CASE("Apply fills every bound field, nested ones and enums included") {
  ParamMap p = Defaults();
  p["dataset.root"] = Value("/data/real");
  p["params.mode"] = Value("slow");
  p["params.steps"] = Value(3);
  p["params.seed"] = Value(int64_t{12345678901});
  p["params.svm.c"] = Value(0.5);
  p["params.svm.shrinking"] = Value(false);
  p["params.kernel"] = Value("chi2");
  p["params.sizes"] = Value(Value::List{100, 200, 400});
  p["params.bounds"] = Value(Value::List{2.0});
  p["dataset.names"] = Value(Value::List{});
  p["params.kernels"] = Value(Value::List{"gauss", "chi2"});
  p["params.unbound"] = Value(1);  // keys nobody bound are ignored
  const Options o = Applied(p);
  CHECK(o.root == "/data/real");
  CHECK(o.mode == "slow");
  CHECK(o.steps == 3);
  CHECK(o.seed == 12345678901u);
  CHECK(o.svm.c == 0.5);
  CHECK_FALSE(o.svm.shrinking);
  CHECK(o.kernel == Kernel::kChi2);
  CHECK(o.sizes == std::vector<int>{100, 200, 400});
  CHECK(o.bounds == std::vector<double>{2.0});
  CHECK(o.names.empty());
  CHECK(o.kernels == std::vector<Kernel>{Kernel::kGauss, Kernel::kChi2});
}

TEST_CASE("Apply of the schema's defaults gives the default struct") {
  const Options o = Applied(Defaults());
  const Options d;
  CHECK(o.root == d.root);
  CHECK(o.steps == d.steps);
  CHECK(o.svm.c == d.svm.c);
  CHECK(o.kernel == d.kernel);
  CHECK(o.sizes == d.sizes);
  CHECK(o.bounds == d.bounds);
  CHECK(o.kernels == d.kernels);
}

TEST_CASE("A real parameter accepts an integer value") {
  ParamMap p = Defaults();
  p["params.svm.c"] = Value(3);
  CHECK(Applied(p).svm.c == 3.0);
}

TEST_CASE("Apply names the key and what was expected when a parameter does not fit") {
  CHECK(ApplyError("params.steps", Value()) == "params.steps: missing from the job's parameters");
  CHECK(ApplyError("params.steps", Value(2.5)).find("params.steps: expected an integer") == 0);
  CHECK(ApplyError("params.steps", Value(65)).find("params.steps: value 65 out of range") == 0);
  CHECK(ApplyError("params.steps", Value(0)).find("out of range [1..64]") != std::string::npos);
  CHECK(ApplyError("params.svm.c", Value("x")).find("params.svm.c: expected a number") == 0);
  CHECK(ApplyError("params.svm.shrinking", Value(1)).find("expected a boolean") !=
        std::string::npos);
  CHECK(ApplyError("params.kernel", Value("rbf")) ==
        "params.kernel: expected one of chi2, gauss; got 'rbf'");
  CHECK(ApplyError("params.mode", Value("medium")) ==
        "params.mode: expected one of fast, slow; got 'medium'");
  CHECK(ApplyError("params.sizes", Value(20)).find("params.sizes: expected a list") == 0);
  CHECK(ApplyError("params.sizes", Value(Value::List{20, 1})).find("value 1 out of range") !=
        std::string::npos);
  CHECK(ApplyError("params.kernels", Value(Value::List{"chi2", "rbf"})) ==
        "params.kernels: expected one of chi2, gauss; got 'rbf'");
  CHECK(ApplyError("dataset.names", Value(Value::List{1})).find("got element 1") !=
        std::string::npos);
}

TEST_CASE("A failed Apply names the first bad key in binding order") {
  ParamMap p = Defaults();
  p["params.steps"] = Value(100);
  p["params.svm.c"] = Value(-1.0);
  try {
    Applied(p);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("params.steps") == 0);
  }
}

TEST_CASE("RequiredPath has no default, is a path, and Apply sets it") {
  std::string root = "ignored";
  ParamBinder b;
  b.RequiredPath("dataset.root", &root, "root");
  const auto s = b.Specs();
  REQUIRE(s.size() == 1);
  CHECK(s[0].default_value.is_null());
  CHECK(s[0].is_path);
  CHECK(s[0].type == ParamType::kString);
  b.Apply({{"dataset.root", Value("data/a")}});
  CHECK(root == "data/a");
  CHECK_THROWS_WITH(b.Apply({}), "dataset.root: missing from the job's parameters");
  CHECK_THROWS_WITH(b.Apply({{"dataset.root", Value(3)}}),
                    "dataset.root: expected a string, got 3");
}

TEST_CASE("RequiredStr has no default and is not a path") {
  std::string name;
  ParamBinder b;
  b.RequiredStr("dataset.name", &name, "name");
  const auto s = b.Specs();
  REQUIRE(s.size() == 1);
  CHECK(s[0].default_value.is_null());
  CHECK(!s[0].is_path);
  b.Apply({{"dataset.name", Value("x")}});
  CHECK(name == "x");
  CHECK_THROWS_WITH(b.Apply({}), "dataset.name: missing from the job's parameters");
}

TEST_CASE("Custom binds a spec as given and checks values and its default against it") {
  ParamSpec p;
  p.key = "dataset.layout.min_overlap";
  p.type = ParamType::kReal;
  p.default_value = Value(0.02);
  p.min = 0.0;
  p.max = 1.0;
  p.doc = "overlap";
  Value got;
  ParamBinder b;
  b.Custom(p, [&](const Value& v) { got = v; });
  const auto s = b.Specs();
  REQUIRE(s.size() == 1);
  CHECK(s[0].key == p.key);
  CHECK(s[0].default_value == Value(0.02));
  CHECK(*s[0].max == 1.0);
  CHECK(s[0].doc == "overlap");
  b.Apply({{p.key, Value(0.5)}});
  CHECK(got == Value(0.5));
  CHECK_THROWS_WITH(b.Apply({{p.key, Value(2.0)}}),
                    "dataset.layout.min_overlap: value 2 out of range [0..1]");
  // A default outside the spec's own range is refused when bound.
  p.default_value = Value(5.0);
  ParamBinder bad;
  CHECK_THROWS_WITH(bad.Custom(p, [](const Value&) {}),
                    "dataset.layout.min_overlap: value 5 out of range [0..1]");
  // Enum choices are checked like Choice()'s.
  ParamSpec e;
  e.key = "dataset.layout.mode";
  e.type = ParamType::kEnum;
  e.default_value = Value("hribench");
  e.choices = {"hribench", "patterns"};
  ParamBinder be;
  be.Custom(e, [](const Value&) {});
  CHECK_THROWS_WITH(be.Apply({{e.key, Value("x")}}),
                    "dataset.layout.mode: expected one of hribench, patterns; got 'x'");
}

TEST_CASE("Data-command arguments: comma lists and numbers, errors naming command and key") {
  CHECK(SplitNonEmpty("a,,b,", ',') == std::vector<std::string>{"a", "b"});
  CHECK(SplitNonEmpty("", ',').empty());
  CHECK(SplitNonEmpty("one", ',') == std::vector<std::string>{"one"});
  CHECK(NumberArg("data x", "k", "-2.5") == -2.5);
  CHECK(NumberArg("data x", "k", "3", true) == 3.0);
  auto message = [](const std::string& text, bool positive) {
    try {
      NumberArg("data stanford-model", "spacing_mr", text, positive);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(message("1x", false) == "data stanford-model: spacing_mr='1x': expected a number");
  CHECK(message("", false) == "data stanford-model: spacing_mr='': expected a number");
  CHECK(message("inf", false) == "data stanford-model: spacing_mr='inf': expected a number");
  CHECK(message("0", true) == "data stanford-model: spacing_mr='0': expected a positive number");
  CHECK(message("-1", true) == "data stanford-model: spacing_mr='-1': expected a positive number");
}
