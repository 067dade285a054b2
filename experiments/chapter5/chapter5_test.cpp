// End-to-end test of the chapter5 experiment through the real `hribench` executable on a tiny
// generated Retrieval dataset: tables are produced, identical with --jobs 1 and --jobs 2, the
// numbers are those of a working pipeline (scenes are noisy copies of the models), and a sweep
// over selection rules reuses the cached U_T patterns.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
namespace fs = std::filesystem;

namespace {

using Result = testing::RunResult;
using testing::HribenchBin;
inline std::string Bin() { return HribenchBin(); }
inline Result Run(const std::string& args, const std::string& env = "") {
  return testing::RunHribench(args, env);
}

// Value of `column` in the first CSV row whose first cells match `prefix` ("Retrieval,0.1...").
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

TEST_CASE("chapter5 end to end on a tiny Retrieval dataset") {
  const std::string meshes = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes";
  if (!fs::exists(meshes + "/bunny00.off")) {
    WARN("data/meshes not installed (scripts/fetch-meshes.sh); skipping");
    return;
  }
  const std::string d =
      (fs::temp_directory_path() / ("hribench-chapter5-test-" + std::to_string(::getpid())))
          .string();
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string src = HRIBENCH_SOURCE_DIR;
  Result g = Run("data tombari --config " + src + "/configs/datasets/tombari-small.yaml --out " +
                 d + "/data meshes_dir=" + meshes +
                 " 'models=[bunny00,armadillo]' max_model_vertices=1500 'datasets=[retrieval]'"
                 " 'noise_levels_mr=[0.1,0.3]' previews=0");
  INFO(g.out);
  REQUIRE(g.code == 0);
  WriteFileAtomic(d + "/c5.yaml",
                  "experiment: chapter5\n"
                  "dataset:\n  root: " + d + "/data/retrieval\n  noise_mr: 0.1\n"
                  "params:\n  scale: 8\n  desc:\n    points: 200\n"
                  "  sbp:\n    rules: [F10, m26, N20, N30, M300]\n"
                  "sweep:\n  params.method: [det_sbp, det_iss, desc_sbp, desc_si]\n"
                  "outputs:\n  plots: false\n  report: false\n");
  Result a = Run("run " + d + "/c5.yaml --jobs 1 --quiet --cache " + d + "/c1 --out " + d + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  Result b = Run("run " + d + "/c5.yaml --jobs 2 --quiet --cache " + d + "/c2 --out " + d + "/r2");
  REQUIRE(b.code == 0);
  for (const char* t : {"table_5_repeatability", "table_5_1_best_selection",
                        "table_5_1_all_configurations", "table_5_2_descriptor_sizes",
                        "table_5_matching_auc"}) {
    const std::string f = std::string("/tables/") + t + ".csv";
    REQUIRE(fs::exists(d + "/r1" + f));
    CHECK(ReadFile(d + "/r1" + f) == ReadFile(d + "/r2" + f));
  }
  const std::string best = ReadFile(d + "/r1/tables/table_5_1_best_selection.csv");
  CHECK(best.rfind("dataset,best_configuration,rscore\nRetrieval,", 0) == 0);
  const std::string sizes = ReadFile(d + "/r1/tables/table_5_2_descriptor_sizes.csv");
  CHECK(sizes.find("SBP,binary,64,8\n") != std::string::npos);
  CHECK(sizes.find("SI,real,153,612\n") != std::string::npos);
  // Scenes are noisy rigid copies of the models: descriptors match far better than chance and
  // the detectors are repeatable.
  const std::string auc = ReadFile(d + "/r1/tables/table_5_matching_auc.csv");
  CHECK(std::stod(CsvCell(auc, "Retrieval,0.10,8.0,SBP", "auc")) > 0.3);
  CHECK(std::stod(CsvCell(auc, "Retrieval,0.10,8.0,SI", "auc")) > 0.3);
  const std::string rep = ReadFile(d + "/r1/tables/table_5_repeatability.csv");
  CHECK(std::stod(CsvCell(rep, "Retrieval,0.10,8.0,SBP", "rrel")) > 0.3);
  CHECK(std::stod(CsvCell(rep, "Retrieval,0.10,8.0,ISS", "rrel")) > 0.1);
  // Another comparison rule: U_T patterns come from the cache, nothing is recomputed.
  Result c = Run("run " + d + "/c5.yaml params.method=det_sbp params.sbp.rule=N20 --jobs 1 --cache " +
                 d + "/c1 --out " + d + "/r3");
  INFO(c.out);
  REQUIRE(c.code == 0);
  CHECK(c.out.find("stages: 0 computed") != std::string::npos);

  // Issue 12: on our generator's data, every claim measured on data says so in words, and the
  // report (claims first) shows it; the stored-size claim is about the code and says nothing.
  std::string with_report = ReadFile(d + "/c5.yaml");
  with_report.replace(with_report.find("report: false"), 13, "report: true");
  WriteFileAtomic(d + "/c5r.yaml", with_report);
  Result rr = Run("run " + d + "/c5r.yaml --jobs 1 --quiet --cache " + d + "/c1 --out " + d + "/r6");
  INFO(rr.out);
  REQUIRE(rr.code == 0);
  const auto claims = nlohmann::json::parse(ReadFile(d + "/r6/claims.json"))["claims"];
  REQUIRE(claims.size() >= 5);
  const std::string synthetic = "on SYNTHETIC data (generated by hribench data tombari: Retrieval";
  int measured = 0;
  for (const auto& cl : claims) {
    INFO(cl.dump());
    const std::string ours = cl["ours"], why = cl["why"], section = cl["section"];
    if (section.find("Table 5.2") != std::string::npos) {
      CHECK(ours.find("SYNTHETIC") == std::string::npos);
      continue;
    }
    if (ours.empty()) continue;  // not checked: the sweep lacks its jobs, no number shown
    CHECK(ours.rfind(synthetic, 0) == 0);
    CHECK(ours.find("not the thesis's datasets") != std::string::npos);
    CHECK(ours.find("real scans") == std::string::npos);
    if (cl["verdict"] == "not checked") continue;
    ++measured;
    CHECK(why.find("not about the thesis's datasets") != std::string::npos);
  }
  CHECK(measured >= 3);  // r_rel similar, detection time, SI best (this sweep)
  const std::string html = ReadFile(d + "/r6/report.html");
  CHECK(html.find(synthetic) != std::string::npos);
  // The generator's measured fidelity against real scans is a warning of every synthetic run.
  const bool warned =
      html.find("SYNTHETIC data: how hribench&#39;s generated Random Views compare") !=
          std::string::npos ||
      html.find("SYNTHETIC data: how hribench's generated Random Views compare") !=
          std::string::npos;
  CHECK(warned);

  // Swap two scene files in place (scene_000 at noise 0.1 and at 0.3: same pose, so the ground
  // truth still holds). The cache sees the data: the jobs that read the changed file are
  // recomputed, the stages of the scene whose cloud changed are computed, those of the other
  // scenes and the models are reused, and the tables are those of a fresh cache.
  const std::string lo = d + "/data/retrieval/scenes/0.1/scene_000.ply";
  const std::string hi = d + "/data/retrieval/scenes/0.3/scene_000.ply";
  const std::string s0 = ReadFile(lo), s1 = ReadFile(hi);
  REQUIRE(s0 != s1);
  WriteFileAtomic(lo, s1);
  WriteFileAtomic(hi, s0);
  Result sw = Run("run " + d + "/c5.yaml --jobs 2 --cache " + d + "/c1 --out " + d + "/r4");
  INFO(sw.out);
  REQUIRE(sw.code == 0);
  CHECK(sw.out.find("inputs: 1 changed since cached; 4 cached jobs invalidated") !=
        std::string::npos);
  CHECK(sw.out.find("changed: " + fs::canonical(lo).string()) != std::string::npos);
  CHECK(sw.out.find("4 computed, 0 reused") != std::string::npos);
  Result fresh = Run("run " + d + "/c5.yaml --jobs 2 --cache " + d + "/c3 --out " + d + "/r5");
  INFO(fresh.out);
  REQUIRE(fresh.code == 0);
  // stages: <computed> computed, <reused> reused
  auto computed = [](const std::string& out) {
    const size_t p = out.find("stages: ");
    return p == std::string::npos ? -1 : std::stoi(out.substr(p + 8));
  };
  CHECK(computed(sw.out) > 0);
  CHECK(computed(sw.out) < computed(fresh.out));
  for (const char* t : {"table_5_repeatability", "table_5_1_best_selection",
                        "table_5_1_all_configurations", "table_5_matching_auc"}) {
    const std::string f = std::string("/tables/") + t + ".csv";
    CHECK(ReadFile(d + "/r4" + f) == ReadFile(d + "/r5" + f));
    CHECK(ReadFile(d + "/r4" + f) != ReadFile(d + "/r1" + f));
  }
  // A second rerun reuses everything again.
  Result again = Run("run " + d + "/c5.yaml --jobs 2 --cache " + d + "/c1 --out " + d + "/r4");
  CHECK(again.out.find("4 jobs (4 cached, 0 to run)") != std::string::npos);
  fs::remove_all(d);
}
