// End-to-end test of the "chapter3_3dsp" experiment through the hribench executable on a tiny
// ImageCLEF-2013-layout dataset written here (analytic room-corner clouds, three classes): tables
// exist with the thesis reference, 3DSP sizes follow Eq. 3.7 as read, and the tables are identical
// with --jobs 1 and --jobs 2.
#include <unistd.h>

#include <catch.hpp>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "core/features3d/sp3d_test_scene.h"
#include "core/image/imageclef.h"
#include "core/util/fs.h"

using namespace hribench;
namespace fs = std::filesystem;

namespace {

std::string Bin() {
  const char* b = std::getenv("HRIBENCH_BIN");
  return b ? b : "./hribench";
}

int Run(const std::string& args, std::string* out) {
  FILE* p = ::popen(("'" + Bin() + "' " + args + " 2>&1").c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) out->append(buf, n);
  const int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Sequences "training1" (2 frames per class) and "test" (1 per class plus one frame without any
// valid depth); class c has its box at x = -0.8 + 0.8 c and a per-class noise seed.
void WriteDataset(const std::string& root) {
  const char* labels[3] = {"Corridor", "Hall", "TechnicalRoom"};
  for (const char* seq : {"training1", "test"}) {
    const int per_class = std::string(seq) == "test" ? 1 : 2;
    std::vector<std::pair<std::string, std::string>> gt;
    int n = 0;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < per_class; ++k) {
        ++n;
        char num[16];
        std::snprintf(num, sizeof(num), "%05d", n);
        const PointCloud cloud = testing::CornerScene(640, 480, -0.8 + 0.8 * c + 0.05 * k,
                                                      static_cast<uint64_t>(n), 0.002);
        fs::create_directories(root + "/" + seq + "/pcd");
        fs::create_directories(root + "/" + seq + "/rgb");
        imageclef::WriteCloud2013(root + "/" + seq + "/pcd/cloud_" + num + ".pcd", cloud, true);
        ImageU8 rgb(640, 480, 3);
        for (size_t i = 0; i < cloud.colors.size(); ++i)
          for (int ch = 0; ch < 3; ++ch) rgb.data[i * 3 + ch] = cloud.colors[i][ch];
        imageclef::WriteJpeg(root + "/" + seq + "/rgb/rgb_" + num + ".jpg", rgb, 90);
        gt.emplace_back(std::string("rgb_") + num + ".jpg", labels[c]);
      }
    if (std::string(seq) == "test") {  // a frame without any depth: must not fail the jobs
      ++n;
      char num[16];
      std::snprintf(num, sizeof(num), "%05d", n);
      PointCloud blind = testing::CornerScene(640, 480);
      for (auto& q : blind.points) q.setConstant(std::numeric_limits<float>::quiet_NaN());
      imageclef::WriteCloud2013(root + "/" + seq + "/pcd/cloud_" + num + ".pcd", blind, true);
      imageclef::WriteJpeg(root + "/" + seq + "/rgb/rgb_" + num + ".jpg", ImageU8(640, 480, 3), 90);
      gt.emplace_back(std::string("rgb_") + num + ".jpg", labels[0]);
    }
    WriteFileAtomic(root + "/" + seq + "/" + seq + ".txt", imageclef::FormatGroundTruth(gt));
  }
}

}  // namespace

TEST_CASE("chapter3_3dsp end to end on a tiny dataset: tables, sizes, --jobs independence") {
  const std::string d =
      (fs::temp_directory_path() / ("hribench-3dsp-test-" + std::to_string(::getpid()))).string();
  fs::remove_all(d);
  WriteDataset(d + "/data");
  const std::string cfg = d + "/c.yaml";
  WriteFileAtomic(cfg, "experiment: chapter3_3dsp\ndataset:\n  root: " + d + "/data\n" +
                           "  training: [training1]\n  tests: [test]\n"
                           "params:\n  repetitions: 2\n  knn: {k: 3}\n"
                           "  dictionary: {sizes: [5], samples: 2000, iterations: 10}\n"
                           "  pyramid: {levels: [0, 1]}\n  figure: {dictionary_size: 5, levels: 1}\n"
                           "sweep:\n  method: [esf, vfh, 3dsp_dpfhrgb]\noutputs:\n  plots: false\n");
  std::string out1, out2;
  REQUIRE(Run("run " + cfg + " --jobs 1 --quiet --cache " + d + "/c1 --out " + d + "/r1", &out1) == 0);
  REQUIRE(Run("run " + cfg + " --jobs 2 --quiet --cache " + d + "/c2 --out " + d + "/r2", &out2) == 0);
  for (const char* t : {"table_3_10_global_features", "table_3_11_3dsp_best", "table_3dsp_settings"}) {
    INFO(t);
    const std::string a = ReadFile(d + "/r1/tables/" + t + ".csv");
    REQUIRE(!a.empty());
    CHECK(a == ReadFile(d + "/r2/tables/" + t + ".csv"));
  }
  const std::string settings = ReadFile(d + "/r1/tables/table_3dsp_settings.csv");
  // |D| = 5: L = 0 -> |x| = 5, L = 1 -> |x| = 45; two repetitions each.
  CHECK(settings.find("3DSP-DPFHRGB,5,0,5,") != std::string::npos);
  CHECK(settings.find("3DSP-DPFHRGB,5,1,45,") != std::string::npos);
  const std::string report = ReadFile(d + "/r1/report.md");
  CHECK(report.find("Thesis (reference): `table_3_11_3dsp_best`") != std::string::npos);
  CHECK(report.find("Descriptor computation per cloud") != std::string::npos);
  fs::remove_all(d);
}
