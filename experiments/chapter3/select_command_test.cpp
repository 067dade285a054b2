#include <catch.hpp>
#include <sstream>

#include "core/util/fs.h"
#include "experiments/harness/outputs.h"
#include "experiments/chapter3/select_command.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;

namespace {
// Scratch files live in a temporary folder, never in the working directory.
std::string Tmp(const std::string& name) {
  static const testing::TempDir dir("hribench-select-test");
  return dir.path + "/" + name;
}
std::vector<std::string> ColumnText(const Table& t, const std::string& col) {
  std::vector<std::string> v;
  for (size_t r = 0; r < t.rows.size(); ++r) v.push_back(t.Format(r, t.ColumnIndex(col)));
  return v;
}
}  // namespace

TEST_CASE("select on a long-form table writes the selected rows") {
  WriteFileAtomic(Tmp("in.csv"),
                  "descriptor,size,accuracy,extra\n"
                  "a,20,60,x\nd,100,80,x\nb,50,76,x\nc,40,70,x\ne,200,50,x\n");
  std::ostringstream out, err;
  REQUIRE(RunSelectCommand(Tmp("in.csv"), Tmp("out.csv"), out, err) == 0);
  const Table t = ReadCsvTable(Tmp("out.csv"));
  CHECK(ColumnText(t, "descriptor") == std::vector<std::string>{"a", "b", "c", "e"});
  CHECK(ColumnText(t, "interval") == std::vector<std::string>{"1", "1", "1", "2"});
  CHECK(out.str().find("4 of 5 descriptors kept") != std::string::npos);
}

TEST_CASE("select reports a table without the needed columns") {
  WriteFileAtomic(Tmp("bad.csv"), "name,acc\na,1\n");
  std::ostringstream out, err;
  CHECK(RunSelectCommand(Tmp("bad.csv"), "", out, err) == 1);
  CHECK(err.str().find("bad.csv") != std::string::npos);
  CHECK(err.str().find("descriptor,size,accuracy") != std::string::npos);
  CHECK(RunSelectCommand(Tmp("missing.csv"), "", out, err) == 1);
}

// The rule applied to the thesis's own Table 3.3. Table 3.4 lists V1-V4 (visual) and D1-D7 (depth).
// What the prose's rule gives on the printed numbers is checked here, including where it differs
// from Table 3.4 (the rule is not bent to match; see the chapter-3 report notes).
TEST_CASE("select on the thesis Table 3.3 versus Table 3.4") {
  const std::string t33 =
      std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis/table_3_3_descriptor_cv_accuracy.csv";
  std::ostringstream out, err;
  REQUIRE(RunSelectCommand(t33, Tmp("t34.csv"), out, err) == 0);
  INFO(out.str());
  const Table t = ReadCsvTable(Tmp("t34.csv"));
  std::vector<std::string> visual, depth;
  for (size_t r = 0; r < t.rows.size(); ++r)
    (t.Format(r, 0) == "visual" ? visual : depth).push_back(t.Format(r, 1) + " (" + t.Format(r, 4) + ")");
  // Visual. Interval 1: |D|=20 L=0 (weight 16.07) is followed by |D|=50 L=0 at 15.02 < 0.95 x
  // 16.07: only V1, as in the thesis. Interval 2 (weights 13.66, 13.59, 13.12, 13.03, 12.43, then
  // 11.71): each is > 0.95 x the previous until 11.71, so five are kept where Table 3.4 keeps two
  // (V2, V3). Interval 3 (12.99, 12.41, 12.03, then 11.26): three where Table 3.4 keeps V4.
  CHECK(visual == std::vector<std::string>{
                      "visual |D|=20 L=0 S=none (1)",  // V1
                      "visual |D|=50 L=2 S=Y (2)",     // V2
                      "visual |D|=100 L=1 S=Y (2)",    // V3
                      "visual |D|=100 L=1 S=X (2)",   "visual |D|=50 L=1 S=XY (2)",
                      "visual |D|=50 L=2 S=X (2)",
                      "visual |D|=100 L=2 S=Y (3)",    // V4
                      "visual |D|=100 L=1 S=XY (3)",  "visual |D|=100 L=2 S=X (3)"});
  // Depth. Interval 2 gives D2..D6 in Table 3.4's order, then |D|=20 L=2 XY (9.15 > 0.95 x 9.53)
  // which the thesis does not list; interval 3 adds two after D7.
  CHECK(depth == std::vector<std::string>{
                     "depth |D|=20 L=0 S=none (1)",                             // D1
                     "depth |D|=50 L=2 S=Y (2)",   "depth |D|=50 L=1 S=XY (2)",  // D2, D3
                     "depth |D|=100 L=1 S=X (2)",  "depth |D|=100 L=1 S=Y (2)",  // D4, D5
                     "depth |D|=50 L=2 S=X (2)",                                 // D6
                     "depth |D|=20 L=2 S=XY (2)",
                     "depth |D|=100 L=2 S=Y (3)",                                // D7
                     "depth |D|=100 L=1 S=XY (3)", "depth |D|=100 L=2 S=X (3)"});
  // Finding: the rule keeps 19 of 42; the thesis's 11 (Table 3.4) are all among them.
  CHECK(t.rows.size() == 19);
}
