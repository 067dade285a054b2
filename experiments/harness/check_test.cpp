#include <unistd.h>

#include <catch.hpp>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/check.h"
#include "experiments/harness/outputs.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  std::string root, run, golden;
  Fixture() {
    root = (fs::temp_directory_path() / ("hribench_check_test_" + std::to_string(::getpid()))).string();
    fs::remove_all(root);
    run = root + "/run";
    golden = root + "/golden";
    WriteTable(Accuracy(), run + "/tables");
    WriteTable(Sizes(), run + "/tables");
    WriteGolden(run, golden);
  }
  ~Fixture() { fs::remove_all(root); }

  static Table Accuracy(double first_acc = 51.84, double first_std = 7.59) {
    Table t;
    t.name = "table_acc";
    t.columns = {{"division", "", 0, ""}, {"level", "", 0, ""}, {"accuracy", "", 2, "%"},
                 {"std", "", 2, ""}};
    t.AddRow({"X", 1, first_acc, first_std});
    t.AddRow({"Y", 2, 64.36, 6.88});
    t.AddRow({"Z", 3, 69.53, 5.52});
    return t;
  }
  static Table Sizes() {
    Table t;
    t.name = "table_sizes";
    t.columns = {{"descriptor", "", 0, ""}, {"bytes", "", 0, ""}};
    t.AddRow({"SBP", 8});
    t.AddRow({"FPFH", 132});
    return t;
  }
  CheckReport Check() const { return CheckAgainstGolden({run, golden}); }
  void Tolerances(const std::string& yaml) const { WriteFileAtomic(golden + "/tolerances.yaml", yaml); }
};

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

}  // namespace

TEST_CASE("WriteGolden copies tables and writes a default tolerances.yaml") {
  Fixture f;
  CHECK(ReadFile(f.golden + "/table_acc.csv") == ReadFile(f.run + "/tables/table_acc.csv"));
  CHECK(FileExists(f.golden + "/table_sizes.csv"));
  CHECK(ReadFile(f.golden + "/tolerances.yaml").find("default: {abs: 0, rel: 0}") !=
        std::string::npos);
  // An existing tolerances.yaml is kept; stale golden tables are removed.
  f.Tolerances("default: {abs: 1}\n");
  WriteFileAtomic(f.golden + "/table_stale.csv", "a\n1\n");
  WriteGolden(f.run, f.golden);
  CHECK(ReadFile(f.golden + "/tolerances.yaml") == "default: {abs: 1}\n");
  CHECK(!FileExists(f.golden + "/table_stale.csv"));
  CHECK_THROWS_AS(WriteGolden(f.root + "/nothing", f.golden), Error);
  // A timing table (Table::timing) is measured, not reproduced: it is never blessed.
  Table t = Fixture::Sizes();
  t.name = "table_times";
  t.timing = true;
  WriteTable(t, f.run + "/tables");
  WriteGolden(f.run, f.golden);
  CHECK(FileExists(f.run + "/tables/table_times.csv"));
  CHECK(!FileExists(f.golden + "/table_times.csv"));
  CHECK(FileExists(f.golden + "/table_sizes.csv"));
  CHECK(f.Check().ok());
}

TEST_CASE("Identical tables pass") {
  Fixture f;
  const CheckReport r = f.Check();
  INFO(Join(r.errors) << Join(r.differences));
  CHECK(r.ok());
  CHECK(r.tables_compared == 2);
  CHECK(r.cells_compared == 3 * 4 + 2 * 2);
}

TEST_CASE("Numeric differences within tolerance pass, beyond fail with a precise message") {
  Fixture f;
  WriteTable(Fixture::Accuracy(52.10, 7.59), f.run + "/tables");
  {
    const CheckReport r = f.Check();  // exact tolerance: 0.26 off
    REQUIRE(r.differences.size() == 1);
    CHECK(r.errors.empty());
    CHECK(r.differences[0] ==
          "table_acc row 1 (key=X) column accuracy: golden 51.84, run 52.10, |diff| 0.26 > tol 0");
  }
  f.Tolerances("default: {abs: 0, rel: 0}\ntables:\n  table_acc:\n    accuracy: {abs: 0.5}\n");
  CHECK(f.Check().ok());
  f.Tolerances("tables:\n  table_acc:\n    accuracy: {rel: 0.01}\n");  // 1% of 51.84 = 0.5184
  CHECK(f.Check().ok());
  f.Tolerances("tables:\n  table_acc:\n    accuracy: {abs: 0.1, rel: 0.001}\n");
  {
    const CheckReport r = f.Check();
    REQUIRE(r.differences.size() == 1);
    CHECK(r.differences[0].find("> tol 0.1") != std::string::npos);
  }
  // The tolerance is per column: std is still exact.
  WriteTable(Fixture::Accuracy(51.84, 8.0), f.run + "/tables");
  f.Tolerances("tables:\n  table_acc:\n    accuracy: {abs: 0.5}\n");
  {
    const CheckReport r = f.Check();
    REQUIRE(r.differences.size() == 1);
    CHECK(r.differences[0].find("column std: golden 7.59, run 8.00") != std::string::npos);
  }
  // A table-level default applies to all its columns.
  f.Tolerances("tables:\n  table_acc:\n    default: {abs: 0.5}\n");
  CHECK(f.Check().ok());
}

TEST_CASE("Text cells must match exactly") {
  Fixture f;
  Table t = Fixture::Sizes();
  t.rows[1][0] = Cell("FPFH-33");
  WriteTable(t, f.run + "/tables");
  f.Tolerances("default: {abs: 1000}\n");
  const CheckReport r = f.Check();
  REQUIRE(r.differences.size() == 1);
  CHECK(r.differences[0] ==
        "table_sizes row 2 (key=FPFH) column descriptor: golden FPFH, run FPFH-33, text differs");
}

TEST_CASE("Structural problems are errors") {
  SECTION("golden table missing from the run") {
    Fixture f;
    fs::remove(f.run + "/tables/table_sizes.csv");
    const CheckReport r = f.Check();
    CHECK(!r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].find("table_sizes: golden table missing from the run") != std::string::npos);
  }
  SECTION("run table missing from the golden folder (timing tables excepted)") {
    Fixture f;
    Table extra = Fixture::Sizes();
    extra.name = "table_new";
    WriteTable(extra, f.run + "/tables");
    Table timing = Fixture::Sizes();
    timing.name = "table_timing";
    timing.timing = true;
    WriteTable(timing, f.run + "/tables");
    const CheckReport r = f.Check();
    CHECK(!r.ok());
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].find("table_new: run table missing from the golden folder (" + f.golden +
                           "/table_new.csv)") != std::string::npos);
  }
  SECTION("missing and extra columns") {
    Fixture f;
    Table t = Fixture::Sizes();
    t.columns[1].name = "length";
    WriteTable(t, f.run + "/tables");
    const CheckReport r = f.Check();
    const std::string all = Join(r.errors);
    CHECK(all.find("column 'bytes' of the golden table is missing") != std::string::npos);
    CHECK(all.find("extra column 'length'") != std::string::npos);
  }
  SECTION("row count mismatch") {
    Fixture f;
    Table t = Fixture::Sizes();
    t.AddRow({"SHOT", 1408});
    WriteTable(t, f.run + "/tables");
    const CheckReport r = f.Check();
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0] == "table_sizes: golden has 2 rows, run has 3");
  }
  SECTION("malformed run CSV") {
    Fixture f;
    WriteFileAtomic(f.run + "/tables/table_sizes.csv", "descriptor,bytes\nSBP,8,9\n");
    const CheckReport r = f.Check();
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].find("table_sizes.csv:2") != std::string::npos);
  }
}

TEST_CASE("Bad tolerances.yaml keys are errors naming file:line") {
  Fixture f;
  f.Tolerances("default: {abs: 0}\ntables:\n  table_acc:\n    accuracy: {abs: 0.5, absolute: 1}\n");
  CheckReport r = f.Check();
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].find("tolerances.yaml:4") != std::string::npos);
  CHECK(r.errors[0].find("unknown key 'absolute'") != std::string::npos);

  f.Tolerances("default: {abs: 0}\ntolerance: 3\n");
  r = f.Check();
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].find("tolerances.yaml:2: unknown key 'tolerance'") != std::string::npos);

  f.Tolerances("tables:\n  table_acc:\n    acuracy: {abs: 0.5}\n  table_nope:\n    x: {abs: 1}\n");
  r = f.Check();
  const std::string all = Join(r.errors);
  CHECK(all.find("tolerances.yaml:3: tables.table_acc: unknown column 'acuracy'") != std::string::npos);
  CHECK(all.find("tolerances.yaml:4: tables: unknown table 'table_nope'") != std::string::npos);

  f.Tolerances("default: {abs: -1}\n");
  r = f.Check();
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].find("tolerances.yaml:1") != std::string::npos);
  CHECK(r.errors[0].find("non-negative") != std::string::npos);

  f.Tolerances("default: {abs: [1\n");
  r = f.Check();
  REQUIRE(r.errors.size() == 1);
  CHECK(r.errors[0].find("invalid YAML") != std::string::npos);
}
