// End-to-end test of the chapter6 experiment through the real `hribench` executable on the
// vendored HuRIC corpus (two corpora, whole): the tables exist, are identical with
// --jobs 1 and --jobs 2 and across a rerun from the cache, the parser beats the floor, and bad
// configs are rejected naming the field.
#include <catch.hpp>
#include <sstream>

#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;

namespace {
std::vector<std::string> CsvRow(const std::string& csv, const std::string& prefix) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    return cells;
  }
  return {};
}
}  // namespace

TEST_CASE("chapter6 end to end on gold transcriptions") {
  testing::TempDir d("hribench-chapter6-test");
  const std::string src = HRIBENCH_SOURCE_DIR;
  WriteFileAtomic(d.path + "/c6.yaml",
                  "experiment: chapter6\n"
                  "dataset:\n  root: " +
                      src +
                      "/third_party/huric/en\n"
                      "params:\n  timing_repeats: 1\n"
                      "sweep:\n  dataset.corpus: [RC, S4R]\n  params.nlu: [ursus, floor]\n"
                      "outputs:\n  plots: false\n  report: false\n");
  auto a = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 1 --quiet --cache " + d.path +
                                "/c1 --out " + d.path + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  auto b = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 2 --quiet --cache " + d.path +
                                "/c2 --out " + d.path + "/r2");
  REQUIRE(b.code == 0);
  for (const char* t :
       {"table_6_1_huric_statistics", "table_6_3_nlu_acc_agc", "table_6_3_nlu_details"}) {
    const std::string f = std::string("/tables/") + t + ".csv";
    CHECK(ReadFile(d.path + "/r1" + f) == ReadFile(d.path + "/r2" + f));
  }
  const std::string t61 = ReadFile(d.path + "/r1/tables/table_6_1_huric_statistics.csv");
  CHECK(t61.find("commands (.hrc files),167,,87\n") != std::string::npos);
  CHECK(t61.find("commands used (an FBM3 frame),107,,75\n") != std::string::npos);
  const std::string t63 = ReadFile(d.path + "/r1/tables/table_6_3_nlu_acc_agc.csv");
  const auto ursus = CsvRow(t63, "Gold,URSUS");
  const auto floor = CsvRow(t63, "Gold,verb-lexicon");
  REQUIRE(ursus.size() == 8);
  REQUIRE(floor.size() == 8);
  CHECK(std::stod(ursus[2]) > std::stod(floor[2]));  // RC AcC
  CHECK(std::stod(ursus[3]) > 50.0);                 // RC AgC
  CHECK(std::stod(floor[3]) == 0.0);                 // the floor outputs no arguments
  CHECK(std::stod(ursus[6]) > std::stod(floor[6]));  // S4R AcC
  // Per-utterance listing beside the tables.
  CHECK(ReadFile(d.path + "/r1/cfr-RC-gold-ursus.tsv").rfind("id\tsentence\tgold\tsystem\n", 0) ==
        0);
  // Rerun: everything from the cache, same tables.
  auto c = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 1 --quiet --cache " + d.path +
                                "/c1 --out " + d.path + "/r3");
  REQUIRE(c.code == 0);
  CHECK(ReadFile(d.path + "/r3/tables/table_6_3_nlu_acc_agc.csv") == t63);
  // Bad values are config errors naming the key.
  auto e = testing::RunHribench("run " + d.path + "/c6.yaml dataset.corpus=XX --dry-run");
  CHECK(e.code == 2);
  CHECK(e.out.find("dataset.corpus") != std::string::npos);
  auto f = testing::RunHribench("run " + d.path + "/c6.yaml dataset.root=/nonexistent --out " +
                                d.path + "/r4 --cache " + d.path + "/c4");
  CHECK(f.code == 1);
  CHECK(f.out.find("dataset.root: '/nonexistent' is not a folder") != std::string::npos);
}
