// End to end: chapter8 on a tiny generated Retrieval dataset (scenes are noisy rigid copies of
// the models, so registration must succeed), same tables for --jobs 1 and 2, and a missing
// dataset reported with its path.
#include <unistd.h>

#include <catch.hpp>
#include <filesystem>
#include <string>

#include "core/util/fs.h"
#include "tests/test_util.h"

namespace fs = std::filesystem;
using hribench::ReadFile;
using hribench::WriteFileAtomic;

namespace {
// Value of `column` in the CSV row starting with `prefix`.
std::string Cell(const std::string& csv, const std::string& prefix, const std::string& column) {
  const std::string header = csv.substr(0, csv.find('\n'));
  int col = 0;
  size_t pos = 0;
  for (;;) {
    const size_t e = header.find(',', pos);
    if (header.substr(pos, e - pos) == column) break;
    if (e == std::string::npos) return "";
    pos = e + 1;
    ++col;
  }
  const size_t r = csv.find("\n" + prefix);
  if (r == std::string::npos) return "";
  std::string line = csv.substr(r + 1, csv.find('\n', r + 1) - r - 1);
  for (int k = 0; k < col; ++k) line = line.substr(line.find(',') + 1);
  return line.substr(0, line.find(','));
}
}  // namespace

TEST_CASE("chapter8 end to end on a tiny Retrieval dataset") {
  const std::string meshes = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes";
  if (!fs::exists(meshes + "/bunny00.off")) {
    WARN("data/meshes not installed (scripts/fetch-meshes.sh); skipping");
    return;
  }
  const hribench::testing::TempDir tmp("hribench-chapter8-test");  // removed on every exit
  const std::string& d = tmp.path;
  const std::string src = HRIBENCH_SOURCE_DIR;
  auto g = hribench::testing::RunHribench(
      "data tombari --config " + src + "/configs/datasets/tombari-small.yaml --out " + d +
      "/data meshes_dir=" + meshes +
      " 'models=[bunny00,armadillo]' max_model_vertices=1500 'datasets=[retrieval]'"
      " 'noise_levels_mr=[0.1]' previews=0");
  INFO(g.out);
  REQUIRE(g.code == 0);
  WriteFileAtomic(d + "/c8.yaml",
                  "experiment: chapter8\n"
                  "dataset:\n  root: " +
                      d +
                      "/data/retrieval\n  noise_mr: 0.1\n"
                      "params:\n  scale: 10\n  keypoints:\n    max: 300\n"
                      "sweep:\n  params.method: [sbp_ransac, fpfh_ransac]\n"
                      "  params.refine: [none, ceres]\n"
                      "outputs:\n  plots: false\n  report: false\n");
  auto a = hribench::testing::RunHribench("run " + d + "/c8.yaml --jobs 1 --quiet --cache " + d +
                                          "/c1 --out " + d + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  auto b = hribench::testing::RunHribench("run " + d + "/c8.yaml --jobs 2 --quiet --cache " + d +
                                          "/c2 --out " + d + "/r2");
  REQUIRE(b.code == 0);
  for (const char* t : {"table_8_registration", "table_8_failures"}) {
    const std::string f = std::string("/tables/") + t + ".csv";
    REQUIRE(fs::exists(d + "/r1" + f));
    CHECK(ReadFile(d + "/r1" + f) == ReadFile(d + "/r2" + f));
  }
  const std::string reg = ReadFile(d + "/r1/tables/table_8_registration.csv");
  INFO(reg);
  // Full-model scenes: SBP + RANSAC + Ceres registers most instances, within a degree.
  CHECK(std::stod(Cell(reg, "retrieval,0.10,sbp_ransac,ceres", "success_rate")) >= 50.0);
  CHECK(std::stod(Cell(reg, "retrieval,0.10,sbp_ransac,ceres", "median_rot_deg")) < 1.0);
  // Ceres refinement does not worsen the median rotation error of the coarse poses.
  CHECK(std::stod(Cell(reg, "retrieval,0.10,sbp_ransac,ceres", "median_rot_deg")) <=
        std::stod(Cell(reg, "retrieval,0.10,sbp_ransac,none", "median_rot_deg")));
  // The Ceres summary is in the job logs.
  bool brief = false;
  for (const auto& e : fs::directory_iterator(d + "/r1/logs"))
    brief = brief || ReadFile(e.path().string()).find("Ceres Solver Report") != std::string::npos;
  CHECK(brief);
  // A missing dataset: the job fails with the path in its message, not a crash.
  auto c = hribench::testing::RunHribench("run " + d + "/c8.yaml dataset.root=" + d +
                                          "/nowhere params.method=sbp_ransac params.refine=none "
                                          "--jobs 1 --cache " +
                                          d + "/c3 --out " + d + "/r3");
  CHECK(c.code == 1);
  CHECK(c.out.find(d + "/nowhere") != std::string::npos);
}

TEST_CASE("chapter8 segmented view on tabletop scenes: a good prior segments, a bad one fails") {
  const std::string meshes = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes";
  if (!fs::exists(meshes + "/bunny00.off")) {
    WARN("data/meshes not installed (scripts/fetch-meshes.sh); skipping");
    return;
  }
  const hribench::testing::TempDir tmp("hribench-chapter8-seg-test");  // removed on every exit
  const std::string& d = tmp.path;
  const std::string src = HRIBENCH_SOURCE_DIR;
  auto g = hribench::testing::RunHribench(
      "data tabletop --config " + src + "/configs/datasets/tabletop-small.yaml --out " + d +
      "/data meshes_dir=" + meshes +
      " 'models=[bunny00,armadillo]' max_model_vertices=1500 scenes=2 camera.width=320"
      " camera.height=240 camera.fx=262.5 camera.fy=262.5 camera.cx=159.5 camera.cy=119.5"
      " min_visible_pixels=40");
  INFO(g.out);
  REQUIRE(g.code == 0);
  WriteFileAtomic(d + "/c8.yaml",
                  "experiment: chapter8\n"
                  "dataset:\n  root: " +
                      d +
                      "/data\n  name: tt\n  noise_mr: 0\n"
                      "params:\n  view: segmented\n  method: sbp_ransac\n"
                      "  refine: none\n  keypoints:\n    max: 300\n"
                      "outputs:\n  plots: false\n  report: false\n");
  auto a = hribench::testing::RunHribench("run " + d + "/c8.yaml --jobs 1 --quiet --cache " + d +
                                          "/c --out " + d + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  const std::string reg = ReadFile(d + "/r1/tables/table_8_registration.csv");
  const std::string fails = ReadFile(d + "/r1/tables/table_8_failures.csv");
  INFO(reg + fails);
  const int n = std::stoi(Cell(reg, "tt [segmented view]", "instances"));
  REQUIRE(n >= 2);
  // Every instance's cluster is its object's (registration itself may still fail).
  CHECK(fails.find("segmentation ") == std::string::npos);
  CHECK(fails.find("wrong cluster") == std::string::npos);
  CHECK(fs::exists(d + "/r1/tables/table_8_3_segmented_timings.csv"));
  // A prediction 5 m off: every instance is a failure row naming why, and the run succeeds.
  auto b = hribench::testing::RunHribench("run " + d +
                                          "/c8.yaml params.prior_offset_m=5 --jobs 1 --quiet "
                                          "--cache " +
                                          d + "/c --out " + d + "/r2");
  REQUIRE(b.code == 0);
  const std::string bad = ReadFile(d + "/r2/tables/table_8_failures.csv");
  INFO(bad);
  size_t rows = 0;
  for (size_t p = bad.find('\n'); p != std::string::npos && p + 1 < bad.size();
       p = bad.find('\n', p + 1)) {
    const std::string line = bad.substr(p + 1, bad.find('\n', p + 1) - p - 1);
    CHECK((line.find("segmentation nothing_above") != std::string::npos ||
           line.find("segmentation no_cluster") != std::string::npos ||
           line.find("wrong cluster") != std::string::npos));
    ++rows;
  }
  CHECK(static_cast<int>(rows) == n);
}
