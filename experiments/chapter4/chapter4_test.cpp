// End-to-end test of the chapter4 experiment through the real executable on a tiny profile (3
// frames of the tour at 320x240, oracle labeller, two segmenters): identical non-timing tables for
// --jobs 1 and 2, the sliding window's 7x7 windows, the memory argument measured, `hribench data
// home` byte-identical for the same seed, a config error naming the field.
#include <algorithm>
#include <catch.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;

namespace {
std::string CsvCell(const std::string& csv, const std::string& prefix, const std::string& column) {
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::stringstream ls(line);
    std::vector<std::string> cells;
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    for (size_t i = 0; i < cols.size() && i < cells.size(); ++i)
      if (cols[i] == column) return cells[i];
  }
  return "";
}
}  // namespace

TEST_CASE("chapter4 end to end on a tiny synthetic tour") {
  testing::TempDir tmp("hribench-chapter4-test");
  const std::string cfg = std::string(HRIBENCH_SOURCE_DIR) + "/configs/chapter4-small.yaml";
  const std::string common =
      " dataset.frame_step=177 segmenter=sliding_window,cpc labeller=oracle search.trials=6 "
      "lifelong.tau=200 lifelong.k=2";
  auto r = testing::RunHribench("run " + cfg + common + " --jobs 1 --quiet --cache " + tmp.path +
                                "/c1 --out " + tmp.path + "/run1");
  INFO(r.out);
  REQUIRE(r.code == 0);
  r = testing::RunHribench("run " + cfg + common + " --jobs 2 --quiet --cache " + tmp.path +
                           "/c2 --out " + tmp.path + "/run2");
  REQUIRE(r.code == 0);
  for (const char* t :
       {"table_4_2_subimages", "table_4_map_quality", "table_4_map_summary", "table_4_confusion",
        "table_4_localisation", "table_4_active_search", "table_4_memory"}) {
    INFO(t);
    CHECK(ReadFile(tmp.path + "/run1/tables/" + t + ".csv") ==
          ReadFile(tmp.path + "/run2/tables/" + t + ".csv"));
  }
  const std::string sub = ReadFile(tmp.path + "/run1/tables/table_4_2_subimages.csv");
  CHECK(CsvCell(sub, "sliding_window,oracle", "frames") == "3");
  const double spf = std::stod(CsvCell(sub, "sliding_window,oracle", "subimages_per_frame"));
  CHECK(spf <= 49.0);
  CHECK(spf >= 40.0);
  CHECK(std::stod(CsvCell(sub, "cpc,oracle", "subimages_per_frame")) > 1.0);
  const std::string mem = ReadFile(tmp.path + "/run1/tables/table_4_memory.csv");
  CHECK(std::stod(CsvCell(mem, "cpc,oracle", "map_bytes")) >
        1000 * std::stod(CsvCell(mem, "cpc,oracle", "lifelong_bytes")));
  // Every map row has the three update rules of the same observations.
  const std::string summary = ReadFile(tmp.path + "/run1/tables/table_4_map_summary.csv");
  CHECK(!CsvCell(summary, "cpc,oracle,log_odds,tour", "observed").empty());
  CHECK(CsvCell(summary, "cpc,oracle,thesis,tour", "observed") ==
        CsvCell(summary, "cpc,oracle,counting,tour", "observed"));
  // claims.json agrees with the tables it links: the sub-image counts and their 30% verdict, the
  // oracle-only run named as such, a claim whose jobs are missing not checked.
  const nlohmann::json claims = nlohmann::json::parse(ReadFile(tmp.path + "/run1/claims.json"));
  std::map<std::string, nlohmann::json> by_claim;
  for (const auto& c : claims.at("claims")) by_claim[c.at("claim").get<std::string>()] = c;
  REQUIRE(by_claim.count("# Subimages per frame"));
  const nlohmann::json& sc = by_claim["# Subimages per frame"];
  CHECK(sc.at("link") == "table_4_2_subimages");
  const std::string ours = sc.at("ours");
  CHECK(ours.find("sliding window " + CsvCell(sub, "sliding_window,oracle",
                                              "subimages_per_frame")) != std::string::npos);
  CHECK(ours.find("CPC " + CsvCell(sub, "cpc,oracle", "subimages_per_frame")) != std::string::npos);
  const bool all_within = CsvCell(sub, "sliding_window,oracle", "within_30") == "yes" &&
                          CsvCell(sub, "cpc,oracle", "within_30") == "yes";
  CHECK(sc.at("verdict") == (all_within ? "holds" : "does not hold"));
  REQUIRE(by_claim.count("3D methods are able to detect smaller objects (like coffee mugs)"));
  CHECK(by_claim["3D methods are able to detect smaller objects (like coffee mugs)"]
            .at("ours")
            .get<std::string>()
            .rfind("ORACLE labeller (UPPER BOUND) only", 0) == 0);
  REQUIRE(by_claim.count("YOLO produces fewer false positives than the other methods"));
  CHECK(by_claim["YOLO produces fewer false positives than the other methods"].at("verdict") ==
        "not checked");
  // `hribench data home`: same seed, same bytes; visit 2 lists its changes.
  for (const char* d : {"/home1", "/home2"}) {
    r = testing::RunHribench("data home frames=2 visits=2 image_scale=0.5 --out " + tmp.path + d);
    INFO(r.out);
    REQUIRE(r.code == 0);
  }
  CHECK(ReadFile(tmp.path + "/home1/visit_2/rgb/000001.png") ==
        ReadFile(tmp.path + "/home2/visit_2/rgb/000001.png"));
  CHECK(ReadFile(tmp.path + "/home1/visit_1/instance/000000.png") ==
        ReadFile(tmp.path + "/home2/visit_1/instance/000000.png"));
  const std::string poses = ReadFile(tmp.path + "/home1/visit_1/poses.csv");
  CHECK(std::count(poses.begin(), poses.end(), '\n') == 3);
  const std::string changes = ReadFile(tmp.path + "/home1/visit_2/changes.csv");
  CHECK(std::count(changes.begin(), changes.end(), '\n') >= 4);  // header + >= 3 changes
  r = testing::RunHribench("run " + cfg + " segmenter=yolo --dry-run --out " + tmp.path + "/bad");
  CHECK(r.code == 2);
  CHECK(r.out.find("params.segmenter") != std::string::npos);
}
