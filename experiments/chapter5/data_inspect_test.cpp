// `hribench data inspect` (issue 12): the data sanity check alone, on folders the test writes in
// the Stanford format and in hribench's layout. A deliberately wrong viewpoint and a wrong ground
// truth are flagged (exit 1); the correct data pass (exit 0).
#include <catch.hpp>
#include <filesystem>

#include "core/cloud/io.h"
#include "core/cloud/stanford_test_data.h"
#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
using Catch::Contains;
using hribench::testing::RunHribench;
using hribench::testing::TempDir;

namespace {
void WriteStanfordYaml(const std::string& path) {
  WriteFileAtomic(path,
                  "dataset:\n  layout:\n    mode: stanford\n    conf: test.conf\n"
                  "    resolution: mean_nn_distance\n");
}
}  // namespace

TEST_CASE("data inspect: Stanford scans pass; a wrong viewpoint is flagged") {
  TempDir d("inspect");
  cloud::testing::WriteStanfordTestData(d.path);
  WriteStanfordYaml(d.path + "/s.yaml");
  const auto ok = RunHribench("data inspect --config " + d.path + "/s.yaml " + d.path);
  INFO(ok.out);
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Contains("3 instances, 0 flagged"));
  CHECK_THAT(ok.out, Contains("stanford_scan/stanford_scan"));
  // Scan vs a reconstruction whose faces point out of the surface (+z), as a real full model's.
  Mesh recon;
  const int n = 70;
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double x = -0.05 + (c + 0.5) * 0.1 / n, y = -0.05 + (r + 0.5) * 0.1 / n;
      recon.vertices.emplace_back(x, y, cloud::testing::StanfordTestHeight(x, y));
    }
  for (int r = 0; r + 1 < n; ++r)
    for (int c = 0; c + 1 < n; ++c) {
      const int a = r * n + c;
      recon.faces.emplace_back(a, a + 1, a + n);  // counter-clockwise seen from +z
      recon.faces.emplace_back(a + 1, a + n + 1, a + n);
    }
  cloud::WritePly(d.path + "/recon.ply", recon);
  const std::string vs_model = "data inspect --config " + d.path + "/s.yaml " + d.path +
                               " dataset.layout.reconstruction=recon.ply";
  const auto good = RunHribench(vs_model);
  INFO(good.out);
  CHECK(good.code == 0);
  CHECK_THAT(good.out, Contains("3 instances, 0 flagged"));
  CHECK_THAT(good.out, Contains("stanford_scan/faces"));
  // The scanner put behind the surface: the scans' normals point into the object.
  const auto bad = RunHribench(vs_model + " 'dataset.layout.viewpoint=[0,0,-1000]'");
  INFO(bad.out);
  CHECK(bad.code == 1);
  CHECK_THAT(bad.out, Contains("3 instances, 3 flagged"));
  CHECK_THAT(bad.out, Contains("FLAGGED: normals agree at"));
  CHECK_THAT(bad.out, Contains("WARNING: 3 of 3 instances failed the data sanity check"));
  // Bad input: non-zero exit with the key.
  const auto wrong = RunHribench("data inspect --config " + d.path + "/s.yaml " + d.path +
                                 " dataset.layout.conf=nothere.conf");
  CHECK(wrong.code != 0);
  CHECK_THAT(wrong.out, Contains("dataset.layout.conf: '"));
}

TEST_CASE("data inspect: a wrong ground truth is flagged in hribench's layout") {
  TempDir d("inspect");
  cloud::testing::WriteStanfordTestData(d.path + "/raw");
  // Scene = scan 0, model = scan 1 (as a PCD model), ground truth T_0^-1 T_1.
  const Rigid3d T0 = cloud::StanfordPose(cloud::testing::StanfordTestPose(0));
  const Rigid3d T1 = cloud::StanfordPose(cloud::testing::StanfordTestPose(1));
  const cloud::CloudReadResult s = cloud::ReadCloud(d.path + "/raw/scan_0.ply");
  const cloud::CloudReadResult m = cloud::ReadCloud(d.path + "/raw/scan_12.ply");
  cloud::WritePcd(d.path + "/ds/scenes/s1.pcd", s.cloud);
  cloud::WritePcd(d.path + "/ds/models/m.pcd", m.cloud);
  Rigid3d T = T0.inverse() * T1;
  cloud::WriteXf(d.path + "/ds/gt/s1-m.xf", T);
  WriteFileAtomic(d.path + "/ds/configs/s1.txt",
                  "scene scenes/s1.pcd\nmodel m models/m.pcd gt/s1-m.xf\n");
  // Both PCDs carry no viewpoint: orient towards the scanner (+z) with the layout key.
  const std::string args = "data inspect " + d.path +
                           "/ds 'dataset.layout.viewpoint=[0,0,1000]' "
                           "dataset.layout.resolution=mean_nn_distance";
  const auto ok = RunHribench(args);
  INFO(ok.out);
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Contains("1 instances, 0 flagged"));
  CHECK_THAT(ok.out, Contains("layout_viewpoint/layout_viewpoint"));
  // The ground truth 3 mm off (about 2.5 mr): flagged by the median distance.
  T.translation() += Eigen::Vector3d(0.0, 0.0, 0.003);
  cloud::WriteXf(d.path + "/ds/gt/s1-m.xf", T);
  const auto bad = RunHribench(args);
  INFO(bad.out);
  CHECK(bad.code == 1);
  CHECK_THAT(bad.out, Contains("FLAGGED: median scene-to-model distance"));
}
