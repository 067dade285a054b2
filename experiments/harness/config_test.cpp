// Config loading, validation messages (FILE:LINE:COL), includes, overrides, grid and hashing.
#include "experiments/harness/config.h"

#include <unistd.h>

#include <catch.hpp>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/runner.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

struct ConfigDir : testing::TempDir {
  ConfigDir() : testing::TempDir("hribench-config-test") {}
  std::string Write(const std::string& name, const std::string& text) const {
    const std::string p = path + "/" + name;
    WriteFileAtomic(p, text);
    return p;
  }
};

std::string PlanError(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    MakePlan(path, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("A valid toy config expands the sweep into jobs in grid order") {
  ConfigDir d;
  const auto p = d.Write("a.yaml", "experiment: toy\nparams:\n  y: 2.5\nsweep:\n  x: [1, 2, 3]\n");
  Plan plan = MakePlan(p, {"params.work_ms=0"});
  REQUIRE(plan.jobs.size() == 3);
  CHECK(plan.jobs[0].params.at("params.x").as_int() == 1);
  CHECK(plan.jobs[2].params.at("params.x").as_int() == 3);
  CHECK(plan.jobs[1].params.at("params.y").as_real() == 2.5);
  CHECK(plan.jobs[0].hash != plan.jobs[1].hash);
  CHECK(plan.jobs[0].seed != plan.jobs[1].seed);
  CHECK(plan.config_name == "a");
}

TEST_CASE("Job hashes do not depend on key order in the YAML") {
  ConfigDir d;
  const auto a = d.Write("a.yaml", "experiment: toy\nparams:\n  x: 4\n  y: 0.5\n  work_ms: 0\n");
  const auto b = d.Write("b.yaml", "params:\n  work_ms: 0\n  y: 0.5\n  x: 4\nexperiment: toy\n");
  CHECK(MakePlan(a, {}).jobs.at(0).hash == MakePlan(b, {}).jobs.at(0).hash);
  // ... but they do depend on values; 0.5 written as 5e-1 is the same value.
  const auto c = d.Write("c.yaml", "experiment: toy\nparams:\n  x: 4\n  y: 5e-1\n");
  CHECK(MakePlan(a, {}).jobs.at(0).hash == MakePlan(c, {}).jobs.at(0).hash);
  CHECK(MakePlan(a, {}).jobs.at(0).hash != MakePlan(a, {"y=0.25"}).jobs.at(0).hash);
}

TEST_CASE("Command-line overrides set and sweep, cartesian with the config's sweep") {
  ConfigDir d;
  const auto p = d.Write("a.yaml", "experiment: toy\nsweep:\n  x: [1, 2]\n");
  Plan plan = MakePlan(p, {"y=1,2,3"});
  CHECK(plan.jobs.size() == 6);
  CHECK(plan.jobs[1].params.at("params.y").as_real() == 2.0);  // last key varies fastest
  Plan set = MakePlan(p, {"x=7"});                             // a set replaces the sweep
  REQUIRE(set.jobs.size() == 1);
  CHECK(set.jobs[0].params.at("params.x").as_int() == 7);
  // A value listed twice, or a key set twice, is an error (it would run fewer jobs than listed,
  // or silently drop one of the settings).
  CHECK_THAT(PlanError(p, {"x=5,5"}), Catch::Contains("override 'x=5,5': value 5 is listed twice"));
  CHECK_THAT(PlanError(p, {"y=1,1.0"}), Catch::Contains("is listed twice"));
  CHECK_THAT(PlanError(p, {"x=3", "x=4"}),
             Catch::Contains("'params.x' is set twice ('x=3' and 'x=4')"));
  const auto sw = d.Write("sw.yaml", "experiment: toy\nsweep:\n  x: [1, 2, 1]\n");
  CHECK_THAT(PlanError(sw), Catch::Contains("sw.yaml:3:13: sweep 'x': value 1 is listed twice"));
}

TEST_CASE("An override whose value starts with '{' is a string, not a YAML mapping") {
  ConfigDir d;
  const auto p = d.Write("c5.yaml", "experiment: chapter5\ndataset:\n  root: data/x\n");
  Plan plan = MakePlan(p, {"dataset.layout.config_scene_file={dir}/{stem}{ext}"});
  CHECK(plan.base.at("dataset.layout.config_scene_file").as_string() == "{dir}/{stem}{ext}");
  Plan quoted = MakePlan(p, {"dataset.layout.config_scene_file='{stem}.ini'"});
  CHECK(quoted.base.at("dataset.layout.config_scene_file").as_string() == "{stem}.ini");
}

TEST_CASE("Config messages: include chains, directories, articles, non-finite numbers") {
  ConfigDir d;
  d.Write("a.yaml", "defaults: [b]\nexperiment: toy\n");
  d.Write("b.yaml", "defaults: [a]\n");
  const std::string cyc = PlanError(d.path + "/a.yaml");
  CHECK_THAT(cyc, Catch::Contains("include cycle: " + fs::canonical(d.path + "/a.yaml").string() +
                                  " -> " + fs::canonical(d.path + "/b.yaml").string() + " -> " +
                                  fs::canonical(d.path + "/a.yaml").string()));
  CHECK_THAT(cyc, !Catch::Contains("includes itself"));
  CHECK_THAT(PlanError(d.path),
             Catch::Contains(d.path + ": is a directory; expected a YAML config"));
  const auto r = d.Write("r.yaml", "experiment: toy\nparams:\n  x: 2000000\n");
  CHECK_THAT(PlanError(r), Catch::Contains("value 2000000 out of range: expected an integer in ["));
  const auto m = d.Write("m.yaml", "experiment: toy\nparams:\n  x: {a: 1}\n");
  CHECK_THAT(PlanError(m), Catch::Contains("expected an integer, got a mapping"));
  for (const char* v : {".inf", "-.inf", ".nan", "inf", "nan"}) {
    const auto f = d.Write("f.yaml", std::string("experiment: toy\nparams:\n  y: ") + v + "\n");
    CHECK_THAT(PlanError(f), Catch::Contains("'params.y': value " + std::string(v) +
                                             ": expected a finite number"));
  }
}

TEST_CASE("defaults: includes are merged below the including file") {
  ConfigDir d;
  fs::create_directories(d.path + "/datasets");
  d.Write("datasets/base.yaml", "dataset:\n  name: shared\nparams:\n  y: 3.0\n  x: 9\n");
  const auto p =
      d.Write("main.yaml", "defaults: [datasets/base]\nexperiment: toy\nparams:\n  x: 2\n");
  Plan plan = MakePlan(p, {});
  CHECK(plan.base.at("dataset.name").as_string() == "shared");
  CHECK(plan.base.at("params.y").as_real() == 3.0);
  CHECK(plan.base.at("params.x").as_int() == 2);
  const auto missing = d.Write("m.yaml", "defaults: [nothere]\nexperiment: toy\n");
  CHECK_THAT(PlanError(missing), Catch::Contains("m.yaml:1:12: included file 'nothere' not found"));
  const auto cyc = d.Write("cyc.yaml", "defaults: [cyc]\nexperiment: toy\n");
  CHECK_THAT(PlanError(cyc), Catch::Contains("include cycle"));
}

TEST_CASE("Bad configs are reported as FILE:LINE:COL with a useful message") {
  ConfigDir d;
  SECTION("YAML syntax error") {
    const auto p = d.Write("s.yaml", "experiment: toy\nparams:\n  x: [1, 2\n");
    CHECK_THAT(PlanError(p), Catch::Contains("s.yaml:") && Catch::Contains("YAML syntax error"));
  }
  SECTION("unknown key with the nearest valid name") {
    const auto p = d.Write("u.yaml", "experiment: toy\nparams:\n  wrok_ms: 3\n");
    CHECK(PlanError(p) ==
          d.path + "/u.yaml:3:3: unknown key 'params.wrok_ms' (did you mean 'params.work_ms'?)");
  }
  SECTION("unknown top-level section") {
    const auto p = d.Write("t.yaml", "experiment: toy\nparam:\n  x: 3\n");
    CHECK_THAT(PlanError(p), Catch::StartsWith(d.path + "/t.yaml:2:1: unknown top-level key "
                                                        "'param' (did you mean 'params'?)"));
  }
  SECTION("wrong type") {
    const auto p = d.Write("w.yaml", "experiment: toy\nparams:\n  x: three\n");
    CHECK(PlanError(p) == d.path + "/w.yaml:3:6: 'params.x': expected an integer, got 'three'");
    const auto q = d.Write("q.yaml", "experiment: toy\nparams:\n  x: \"3\"\n");
    CHECK_THAT(PlanError(q), Catch::Contains("q.yaml:3:6: 'params.x': expected an integer"));
  }
  SECTION("out of range") {
    const auto p = d.Write("r.yaml", "experiment: toy\nparams:\n  work_ms: -5\n");
    CHECK_THAT(PlanError(p), Catch::StartsWith(d.path + "/r.yaml:3:12: 'params.work_ms': value "
                                                        "-5 out of range"));
  }
  SECTION("enum with nearest choice") {
    const auto p = d.Write("e.yaml", "experiment: toy\nparams:\n  mode: stag\n");
    CHECK_THAT(PlanError(p), Catch::Contains("e.yaml:3:9: 'params.mode': unknown value 'stag' "
                                             "(did you mean 'stage'?); expected one of: stage, "
                                             "direct"));
  }
  SECTION("unknown experiment") {
    const auto p = d.Write("x.yaml", "experiment: tyo\n");
    CHECK_THAT(PlanError(p), Catch::StartsWith(d.path + "/x.yaml:1:13: unknown experiment 'tyo' "
                                                        "(did you mean 'toy'?)"));
  }
  SECTION("sweep value that is not a list, or of the wrong type") {
    const auto p = d.Write("sw.yaml", "experiment: toy\nsweep:\n  x: 3\n");
    CHECK_THAT(PlanError(p), Catch::Contains("sw.yaml:3:6: sweep 'x': expected a non-empty list"));
    const auto q = d.Write("sw2.yaml", "experiment: toy\nsweep:\n  x: [1, b]\n");
    CHECK_THAT(PlanError(q), Catch::Contains("sw2.yaml:3:10: 'params.x': expected an integer"));
  }
  SECTION("bad override") {
    const auto p = d.Write("o.yaml", "experiment: toy\n");
    CHECK_THAT(PlanError(p, {"xx=3"}), Catch::Contains("unknown key 'params.xx'"));
    CHECK_THAT(PlanError(p, {"x=1,a"}), Catch::Contains("expected an integer, got 'a'"));
    CHECK_THAT(PlanError(p, {"x"}), Catch::Contains("expected key=value"));
  }
  SECTION("duplicate key") {
    const auto p = d.Write("dup.yaml", "experiment: toy\nparams:\n  x: 1\n  x: 2\n");
    CHECK_THAT(PlanError(p), Catch::Contains("dup.yaml:4:3: duplicate key 'x'"));
  }
  SECTION("missing file") {
    CHECK_THAT(PlanError(d.path + "/none.yaml"), Catch::Contains("config file not found"));
  }
}

TEST_CASE("ResolveFlatConfig validates generator configs the same way") {
  std::vector<ParamSpec> specs = {
      {"models", ParamType::kStringList, Value(Value::List{Value("bunny")}), {}, {}, {}, ""},
      {"noise.levels", ParamType::kRealList, Value(Value::List{}), 0.0, 1.0, {}, ""},
      {"seed", ParamType::kInt, Value(1), 0, {}, {}, ""},
  };
  ConfigNode n = ParseConfigString("models: [a, b]\nnoise:\n  levels: [0.1, 0.3]\n", "g.yaml");
  ParamMap m = ResolveFlatConfig(n, specs, {"seed=5"});
  CHECK(m.at("models").as_list().size() == 2);
  CHECK(m.at("noise.levels").as_list()[1].as_real() == 0.3);
  CHECK(m.at("seed").as_int() == 5);
  ConfigNode bad = ParseConfigString("noise:\n  levels: [0.1, 3]\n", "g.yaml");
  CHECK_THROWS_WITH(ResolveFlatConfig(bad, specs, {}),
                    Catch::Contains("g.yaml:2:17: 'noise.levels': value 3 out of range"));
  ConfigNode unk = ParseConfigString("noise:\n  level: [0.1]\n", "g.yaml");
  CHECK_THROWS_WITH(ResolveFlatConfig(unk, specs, {}),
                    Catch::Contains("g.yaml:2:3: unknown key 'noise.level' (did you mean "
                                    "'noise.levels'?)"));
}

TEST_CASE("Canonical values round-trip and distinguish types") {
  CHECK(Value(3).Canonical() == "3");
  CHECK(Value(3.0).Canonical() == "3.0");
  CHECK(Value(0.1).Canonical() == "0.1");
  CHECK(Value("3").Canonical() == "\"3\"");
  CHECK(Value(Value::List{Value(1), Value(2.5)}).Canonical() == "[1,2.5]");
  CHECK(HashParams({{"a", Value(1)}, {"b", Value(2)}}) !=
        HashParams({{"a", Value(2)}, {"b", Value(1)}}));
}
