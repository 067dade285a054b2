// End-to-end test of `hribench data inlida` and the chapter7 experiment through the real
// executable on two tiny simulated sequences: Table 7.1's counts and people per frame, byte-
// identical data for the same seed, identical tables for --jobs 1 and 2, a working pipeline (the
// simple-path sequence is tracked well), a truncated frame reported by name with the other frames
// kept, and a config error naming the field.
#include <catch.hpp>
#include <filesystem>
#include <sstream>

#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
namespace fs = std::filesystem;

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

TEST_CASE("chapter7 end to end on simulated InLiDa-like sequences") {
  const std::string meshes = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes";
  if (!fs::exists(meshes + "/man.off")) {
    FAIL("data/meshes/man.off missing: run scripts/fetch-meshes.sh");
  }
  testing::TempDir tmp("hribench-chapter7-test");
  const std::string data = tmp.path + "/inlida", data2 = tmp.path + "/inlida2";
  const std::string gen = "data inlida meshes_dir=" + meshes +
                          " sequences=[1,4] max_frames=30 background_seconds=0.5 seed=3 --out ";
  auto r = testing::RunHribench(gen + data);
  INFO(r.out);
  REQUIRE(r.code == 0);
  r = testing::RunHribench(gen + data2);
  REQUIRE(r.code == 0);
  // Same seed: byte-identical ground truth and frames.
  CHECK(ReadFile(data + "/sequence_4/groundtruth.csv") ==
        ReadFile(data2 + "/sequence_4/groundtruth.csv"));
  CHECK(ReadFile(data + "/sequence_4/frames/000017.pcd") ==
        ReadFile(data2 + "/sequence_4/frames/000017.pcd"));
  const std::string stats = ReadFile(data + "/statistics.csv");
  CHECK(CsvCell(stats, "1,", "images") == "30");
  CHECK(CsvCell(stats, "1,", "people") == "5");
  CHECK(CsvCell(stats, "4,", "robot") == "yes");
  // round(3.73 * 30) = 112 person-frames.
  CHECK(std::stod(CsvCell(stats, "4,", "avg_people_per_frame")) == Approx(112.0 / 30));
  CHECK(std::stod(CsvCell(stats, "1,", "avg_people_per_frame")) == Approx(36.0 / 30));
  // Rate of Table 7.1 (787 frames in 82.41 s): elapsed scales with the frames.
  CHECK(std::stod(CsvCell(stats, "1,", "elapsed_s")) == Approx(82.41 * 30 / 787).margin(0.006));

  const std::string cfg = std::string(HRIBENCH_SOURCE_DIR) + "/configs/chapter7-small.yaml";
  const std::string common = " dataset.root=" + data + " dataset.sequence=1,4 background_frames=4";
  r = testing::RunHribench("run " + cfg + common + " --jobs 1 --quiet --cache " + tmp.path +
                           "/c1 --out " + tmp.path + "/run1");
  INFO(r.out);
  REQUIRE(r.code == 0);
  r = testing::RunHribench("run " + cfg + common + " --jobs 2 --quiet --cache " + tmp.path +
                           "/c2 --out " + tmp.path + "/run2");
  REQUIRE(r.code == 0);
  const std::string acc1 = ReadFile(tmp.path + "/run1/tables/table_7_tracking_accuracy.csv");
  CHECK(acc1 == ReadFile(tmp.path + "/run2/tables/table_7_tracking_accuracy.csv"));
  CHECK(ReadFile(tmp.path + "/run1/tables/table_7_1_inlida_statistics.csv") ==
        ReadFile(tmp.path + "/run2/tables/table_7_1_inlida_statistics.csv"));
  // A working pipeline: one person at a time on simple paths is tracked well.
  const double mota = std::stod(CsvCell(acc1, "1,simple,nn,ground2d", "mota"));
  CHECK(mota > 0.6);
  CHECK(std::stod(CsvCell(acc1, "1,simple,nn,ground2d", "det_recall")) > 0.8);
  CHECK(ReadFile(tmp.path + "/run1/report.md").find("SIMULATED") != std::string::npos);
  // The IDF1 comparison: sequence 4 (3.73 people per frame) is a group sequence, 1 (1.2) is not;
  // its values are the accuracy table's.
  const std::string groups = ReadFile(tmp.path + "/run1/tables/table_7_idf1_group_sequences.csv");
  CHECK(groups == ReadFile(tmp.path + "/run2/tables/table_7_idf1_group_sequences.csv"));
  CHECK(CsvCell(groups, "4,groups,ground2d", "idf1_nn") ==
        CsvCell(acc1, "4,groups,nn,ground2d", "idf1"));
  CHECK(CsvCell(groups, "4,groups,ground2d", "idf1_kalman") ==
        CsvCell(acc1, "4,groups,kalman,ground2d", "idf1"));
  CHECK(CsvCell(groups, "1,", "idf1_nn").empty());
  CHECK(ReadFile(tmp.path + "/run1/report.md").find("table_7_idf1_group_sequences") !=
        std::string::npos);
  // Timing: the Kalman rows carry their tracking time over the nearest-neighbour tracker's.
  const std::string timing = ReadFile(tmp.path + "/run1/tables/table_7_timing.csv");
  CHECK(!CsvCell(timing, "4,kalman,ground2d", "tracking_vs_nn").empty());
  CHECK(CsvCell(timing, "4,nn,ground2d", "tracking_vs_nn").empty());
  CHECK(!CsvCell(timing, "mean,kalman,3d", "period_share").empty());
  // The Fig. 7.2-like figure of the group sequence, through the harness's plotting.
  for (const char* ext : {".png", ".svg", ".gp", ".dat"})
    CHECK(fs::exists(tmp.path + "/run1/plots/figure_7_2_pipeline_sequence_4" + ext));
  const std::string dat = ReadFile(tmp.path + "/run1/plots/figure_7_2_pipeline_sequence_4.dat");
  CHECK(dat.find("ground-truth person") != std::string::npos);
  CHECK(dat.find("detection (cluster centroid)") != std::string::npos);

  // A truncated frame: named in the log, counted, the other frames evaluated.
  const std::string bad = data + "/sequence_1/frames/000010.pcd";
  const std::string bytes = ReadFile(bad);
  WriteFileAtomic(bad, bytes.substr(0, bytes.size() / 3));
  r = testing::RunHribench("run " + cfg + common +
                           " tracker=nn clustering=ground2d --quiet --cache " + tmp.path +
                           "/c3 --out " + tmp.path + "/run3");
  REQUIRE(r.code == 0);
  const std::string acc3 = ReadFile(tmp.path + "/run3/tables/table_7_tracking_accuracy.csv");
  CHECK(CsvCell(acc3, "1,simple,nn,ground2d", "corrupt_frames") == "1");
  CHECK(CsvCell(acc3, "1,simple,nn,ground2d", "status") == "ok");
  bool named = false;
  for (const auto& e : fs::directory_iterator(tmp.path + "/run3/logs"))
    named = named || ReadFile(e.path().string()).find("000010.pcd") != std::string::npos;
  CHECK(named);

  // Bad input: the field and the expected range.
  r = testing::RunHribench("run " + cfg + common + " dataset.sequence=9 --quiet --out " + tmp.path +
                           "/run4");
  CHECK(r.code == 2);
  CHECK(r.out.find("dataset.sequence") != std::string::npos);
}
