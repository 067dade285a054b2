// End-to-end run of the chapter3 experiment on a tiny sequence set written in the ImageCLEF 2012
// layout (procedural 160x120 images of 3 categories), through the runner.
#include <unistd.h>

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/image/imageclef.h"
#include "core/util/fs.h"
#include "core/util/rng.h"
#include "experiments/harness/outputs.h"
#include "experiments/harness/runner.h"

using namespace hribench;
using namespace hribench::exp;

namespace {
// Category c: stripes of period 6 + 4c along x (visual) and a depth ramp of slope c (depth).
void WriteSequence(const std::string& root, const std::string& seq, int frames, uint64_t seed) {
  Rng rng(seed);
  const auto& cats = imageclef::Categories(imageclef::Edition::k2012);
  std::vector<std::pair<std::string, std::string>> gt;
  for (int n = 1; n <= frames; ++n) {
    const int c = ((n - 1) / 4) % 3;  // runs of 4 consecutive frames per category
    ImageU8 rgb(160, 120, 3), depth(160, 120, 3);
    const double period = 6 + 4 * c, phase = rng.Uniform(0, 6.28);
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        const double v = 0.5 + 0.4 * std::sin(2 * M_PI * x / period + phase) + rng.Normal(0, 0.05);
        for (int k = 0; k < 3; ++k)
          rgb.at(x, y, k) = static_cast<uint8_t>(std::clamp(v, 0.0, 1.0) * 255);
        const double d = std::fmod(0.2 + 0.01 * (c + 1) * y + 0.02 * x * (c == 2), 1.0);
        for (int k = 0; k < 3; ++k) depth.at(x, y, k) = static_cast<uint8_t>(d * 255);
      }
    const std::string num = imageclef::ExpandPattern("{n}", seq, n, 5);
    imageclef::WriteJpeg(root + "/" + seq + "/visual/rgb_" + num + ".jpg", rgb, 95);
    imageclef::WritePng(root + "/" + seq + "/depth/depth_" + num + ".png", depth);
    gt.push_back({"rgb_" + num + ".jpg", cats[c]});
  }
  WriteFileAtomic(root + "/" + seq + "/" + seq + ".txt", imageclef::FormatGroundTruth(gt));
}
}  // namespace

TEST_CASE("chapter3 end to end on a tiny generated sequence set") {
  const std::string tmp =
      (std::filesystem::temp_directory_path() / ("hribench-ch3-test-" + std::to_string(getpid())))
          .string();
  std::filesystem::remove_all(tmp);
  const std::string data = tmp + "/data";
  WriteSequence(data, "training1", 24, 1);
  WriteSequence(data, "training2", 24, 2);
  WriteSequence(data, "test1", 12, 3);
  WriteSequence(data, "test2", 8, 4);  // sizes differ from test1 on purpose
  WriteFileAtomic(
      tmp + "/c.yaml",
      "experiment: chapter3\n"
      "dataset: {root: " +
          data +
          ", training: [training1, training2], tests: [test1, test2]}\n"
          "params:\n"
          "  depth_source: raw\n"  // the override below selects the coded PNGs written here
          "  dsift: {step: 8, bin_size: 4}\n"
          "  dictionary: {sizes: [4, 8], samples: 2000}\n"
          "  folds: {block_size: 4, num_folds: 4}\n"
          "  pca: {dims: [5, 10]}\n"
          "outputs: {plots: false, report: false}\n");
  RunOptions o;
  o.config_path = tmp + "/c.yaml";
  o.overrides = {"params.depth_source=coded"};
  o.cache_dir = tmp + "/cache";
  o.out_dir = tmp + "/run1";
  o.quiet = true;
  o.jobs = 2;
  REQUIRE(RunLocal(o) == 0);
  const Table t33 = ReadCsvTable(tmp + "/run1/tables/table_3_3_descriptor_cv_accuracy.csv");
  CHECK(t33.rows.size() == 2 * 7);  // 2 dictionaries x (1 + 3 + 3) pyramids
  // Visual stripes tell the categories apart: the best visual CV accuracy is far above chance.
  double best = 0;
  for (size_t r = 0; r < t33.rows.size(); ++r) best = std::max(best, t33.rows[r][4].real);
  CHECK(best > 70.0);
  const Table t34 = ReadCsvTable(tmp + "/run1/tables/table_3_4_selected_descriptors.csv");
  REQUIRE(t34.rows.size() >= 2);
  int nv = 0, nd = 0;
  for (size_t r = 0; r < t34.rows.size(); ++r) (t34.Format(r, 1) == "visual" ? nv : nd)++;
  const Table t35 = ReadCsvTable(tmp + "/run1/tables/table_3_5_same_source_combinations.csv");
  const Table t36 = ReadCsvTable(tmp + "/run1/tables/table_3_6_different_source_combinations.csv");
  CHECK(t35.rows.size() == static_cast<size_t>(nv * (nv - 1) / 2 + nd * (nd - 1) / 2));
  CHECK(t36.rows.size() == static_cast<size_t>(nv * nd));
  const Table tp = ReadCsvTable(tmp + "/run1/tables/figure_3_5_pca_accuracy.csv");
  CHECK(tp.rows.size() == 2);
  // Timing tables (Tables 3.1, 3.2): measured phases of this run beside the thesis's.
  const Table t31 = ReadCsvTable(tmp + "/run1/tables/table_3_1_phase_times.csv");
  REQUIRE(t31.rows.size() >= 7);  // SIFT, 2 word maps, 4 histogram sizes (+ PCA)
  CHECK(t31.Format(0, 0) == "compute_local_features");
  CHECK(t31.Format(0, 1) == "image_160x120");
  CHECK(t31.rows[0][t31.ColumnIndex("ours_cpu_ms")].real > 0);
  const Table t32 = ReadCsvTable(tmp + "/run1/tables/table_3_2_frame_times.csv");
  CHECK(t32.rows.size() == 3);  // 1, 2, 4 processors
  CHECK(t32.rows[0][t32.ColumnIndex("thesis_ms")].real == Approx(475.2));
  // Every accuracy table of run1 and of another run are byte-identical (timing tables excepted).
  const auto same_tables = [&](const std::string& other) {
    for (const char* t :
         {"table_3_3_descriptor_cv_accuracy", "table_3_4_selected_descriptors",
          "table_3_5_same_source_combinations", "table_3_6_different_source_combinations",
          "table_3_7_3_8_best_results", "figure_3_5_pca_accuracy"}) {
      INFO(other << ": " << t);
      CHECK(ReadFile(tmp + "/run1/tables/" + t + ".csv") ==
            ReadFile(tmp + "/" + other + "/tables/" + t + ".csv"));
    }
  };
  // Resume: with the job result gone (a run killed after its last stage), a rerun on the same
  // cache computes no stage (every descriptor, pair and PCA fold evaluation is cached) and gives
  // byte-identical tables.
  std::filesystem::remove_all(tmp + "/cache/jobs");
  o.out_dir = tmp + "/run1b";
  REQUIRE(RunLocal(o) == 0);
  const auto prov = nlohmann::json::parse(ReadFile(tmp + "/run1b/provenance.json"));
  CHECK(prov["stages"]["computed"] == 0);
  std::map<std::string, int> reused;
  for (const auto& st : prov["job_times"][0]["stages"])
    if (st["reused"].get<bool>()) ++reused[st["name"].get<std::string>()];
  CHECK(reused["ch3_single"] == 28);  // 2 image types x 2 dictionaries x 7 pyramids
  // The histograms come from their own stages: no word stage is read on resume.
  CHECK(reused["ch3_hist"] == 28);
  CHECK(reused["ch3_words"] == 0);
  CHECK(reused["ch3_dlc"] >= 1);
  CHECK(reused["ch3_pca_fold"] == 4);
  CHECK(reused["ch3_pca_test"] == 1);
  same_tables("run1b");
  // A fresh computation with one thread gives byte-identical tables.
  o.out_dir = tmp + "/run2";
  o.cache_dir = tmp + "/cache2";
  o.jobs = 1;
  REQUIRE(RunLocal(o) == 0);
  same_tables("run2");
  // The OISVM as classifier runs the same pipeline (fewer stored vectors, similar accuracy).
  o.overrides = {"params.depth_source=coded", "params.classifier=oisvm"};
  o.out_dir = tmp + "/run3";
  REQUIRE(RunLocal(o) == 0);
  const Table o33 = ReadCsvTable(tmp + "/run3/tables/table_3_3_descriptor_cv_accuracy.csv");
  REQUIRE(o33.rows.size() == t33.rows.size());
  double best_o = 0;
  for (size_t r = 0; r < o33.rows.size(); ++r) best_o = std::max(best_o, o33.rows[r][4].real);
  CHECK(best_o > 70.0);
  // The incremental OISVM (issue 19), refitted, has the batch form's basis and margins up to
  // rounding: the same accuracy tables, under its own stage keys (every evaluation stage is
  // computed again; none of the batch OISVM's is reused).
  o.overrides = {"params.depth_source=coded", "params.classifier=oisvm_online"};
  o.out_dir = tmp + "/run4";
  REQUIRE(RunLocal(o) == 0);
  const auto prov4 = nlohmann::json::parse(ReadFile(tmp + "/run4/provenance.json"));
  int computed_single = 0, continual = 0;
  for (const auto& st : prov4["job_times"][0]["stages"]) {
    computed_single += st["name"] == "ch3_single" && !st["reused"].get<bool>();
    continual += st["name"] == "ch3_continual";
  }
  CHECK(computed_single == 28);
  CHECK(continual == 1);
  for (const char* t :
       {"table_3_3_descriptor_cv_accuracy", "table_3_4_selected_descriptors",
        "table_3_5_same_source_combinations", "table_3_6_different_source_combinations",
        "table_3_7_3_8_best_results", "figure_3_5_pca_accuracy"}) {
    INFO(t);
    CHECK(ReadFile(tmp + "/run3/tables/" + t + ".csv") ==
          ReadFile(tmp + "/run4/tables/" + t + ".csv"));
  }
  // Continual learning: one row per training sequence in dataset.training order, frames growing,
  // the basis never larger than the frames and equal to that of the batch OISVM retrained on the
  // same frames; after each sequence the refitted online model scores what that batch OISVM
  // scores.
  const Table cl = ReadCsvTable(tmp + "/run4/tables/table_continuous_learning.csv");
  REQUIRE(cl.rows.size() == 2);
  const char* after[2] = {"training1", "training2"};
  for (size_t r = 0; r < cl.rows.size(); ++r) {
    INFO("row " << r);
    CHECK(cl.Format(r, cl.ColumnIndex("after")) == after[r]);
    const int frames = std::stoi(cl.Format(r, cl.ColumnIndex("frames")));
    if (r > 0) CHECK(frames > std::stoi(cl.Format(r - 1, cl.ColumnIndex("frames"))));
    const int basis = std::stoi(cl.Format(r, cl.ColumnIndex("basis")));
    CHECK(basis >= 1);
    CHECK(basis <= frames);
    CHECK(basis == std::stoi(cl.Format(r, cl.ColumnIndex("batch_basis"))));
    for (const char* t : {"test1", "test2"}) {
      INFO(t);
      CHECK(cl.Format(r, cl.ColumnIndex(StrCat(t, "_refit"))) ==
            cl.Format(r, cl.ColumnIndex(StrCat(t, "_batch"))));
      const double online = cl.rows[r][cl.ColumnIndex(StrCat(t, "_online"))].real;
      CHECK(online >= 0.0);
      CHECK(online <= 100.0);
    }
  }
  CHECK(std::stoi(cl.Format(cl.rows.size() - 1, cl.ColumnIndex("frames"))) == 48);  // 24 + 24
  CHECK(std::filesystem::exists(tmp + "/run4/tables/table_continuous_learning_times.csv"));
  CHECK(!std::filesystem::exists(tmp + "/run3/tables/table_continuous_learning.csv"));
  CHECK(!std::filesystem::exists(tmp + "/run1/tables/table_continuous_learning.csv"));
  std::filesystem::remove_all(tmp);
}
