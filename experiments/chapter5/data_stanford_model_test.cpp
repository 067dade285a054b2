// `hribench data stanford-model` (issue 12): scan-vs-model folders from Stanford range scans. On
// the tests' own scans (core/cloud/stanford_test_data.h): the held-out scan's points are not in
// its model, the model's normals point out of the surface (towards the scanners), the folder
// loads as a scan-vs-model dataset that passes the data sanity check, and bad arguments are
// named.
#include <catch.hpp>
#include <cmath>
#include <filesystem>

#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/cloud/stanford_test_data.h"
#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
using Catch::Contains;
using hribench::testing::RunHribench;
using hribench::testing::TempDir;

TEST_CASE("data stanford-model: the held-out scan against a model of the others") {
  TempDir d("stanford-model");
  cloud::testing::WriteStanfordTestData(d.path);
  const std::string conf = d.path + "/test.conf";
  const auto raw = RunHribench("data stanford-model " + conf + " " + d.path +
                               "/raw holdout=scan_0.ply mls_radius_mr=0");
  INFO(raw.out);
  REQUIRE(raw.code == 0);
  CHECK_THAT(raw.out, Contains("model of 2 other scans"));
  CHECK_THAT(raw.out, Contains("not smoothed"));
  const std::string text = ReadFile(d.path + "/raw/scan_0/scan.conf");
  CHECK_THAT(
      text,
      Contains("bmesh " +
               std::filesystem::absolute(d.path + "/scan_0.ply").lexically_normal().string()));
  const cloud::CloudReadResult model = cloud::ReadPcd(d.path + "/raw/scan_0/model.pcd");
  REQUIRE(model.cloud.has_normals());
  REQUIRE(model.cloud.size() > 1000);
  // No point of the held-out scan (in the common frame) is in its model.
  const cloud::MeshReadResult held = cloud::ReadMesh(d.path + "/scan_0.ply");
  const Rigid3d T = cloud::StanfordPose(cloud::testing::StanfordTestPose(0));
  const cloud::KdTree tree(model.cloud.points);
  size_t shared = 0;
  for (const auto& p : held.mesh.vertices) {
    float d2 = 0;
    tree.Nearest((T * p.cast<double>()).cast<float>(), &d2);
    shared += d2 < 1e-12f ? 1 : 0;
  }
  CHECK(shared == 0);
  // The surface is z = h(x, y) with every scanner above it: normals point up.
  size_t up = 0;
  for (const auto& n : model.cloud.normals) up += n.z() > 0.5f ? 1 : 0;
  CHECK(up > model.cloud.size() * 95 / 100);

  // Smoothed (the default): the points stay on the surface, and the folder is a scan-vs-model
  // dataset that passes the data sanity check.
  const auto mls =
      RunHribench("data stanford-model " + conf + " " + d.path + "/mls holdout=scan_12.ply");
  INFO(mls.out);
  REQUIRE(mls.code == 0);
  CHECK_THAT(mls.out, Contains("MLS-smoothed at 3 mr"));
  const cloud::CloudReadResult smooth = cloud::ReadPcd(d.path + "/mls/scan_12/model.pcd");
  double err = 0;
  for (const auto& p : smooth.cloud.points)
    err += std::abs(p.z() - cloud::testing::StanfordTestHeight(p.x(), p.y()));
  CHECK(err / smooth.cloud.size() < 1e-4);  // 0.1 mm on a 6 mm bump field
  WriteFileAtomic(d.path + "/s.yaml",
                  "dataset:\n  layout:\n    mode: stanford\n    conf: scan.conf\n"
                  "    reconstruction: model.pcd\n    resolution: mean_nn_distance\n");
  const auto ok =
      RunHribench("data inspect --config " + d.path + "/s.yaml " + d.path + "/mls/scan_12");
  INFO(ok.out);
  CHECK(ok.code == 0);
  CHECK_THAT(ok.out, Contains("1 instances, 0 flagged"));
  CHECK_THAT(ok.out, Contains("stanford_scan/file_normals"));
}

TEST_CASE("data stanford-model: bad arguments are named") {
  TempDir d("stanford-model-bad");
  cloud::testing::WriteStanfordTestData(d.path);
  const std::string conf = d.path + "/test.conf";
  const auto unknown =
      RunHribench("data stanford-model " + conf + " " + d.path + "/o holdout=nope.ply");
  CHECK(unknown.code == 2);
  CHECK_THAT(unknown.out, Contains("holdout 'nope.ply' is not a bmesh file of"));
  const auto one = RunHribench("data stanford-model " + conf);
  CHECK(one.code == 2);
  CHECK_THAT(one.out, Contains("expected CONF (a Stanford .conf) and OUT (a folder)"));
  const auto spacing =
      RunHribench("data stanford-model " + conf + " " + d.path + "/o spacing_mr=-1");
  CHECK(spacing.code == 2);
  CHECK_THAT(spacing.out, Contains("spacing_mr='-1': expected a positive number"));
  const auto missing = RunHribench("data stanford-model " + d.path + "/none.conf " + d.path + "/o");
  CHECK(missing.code != 0);
  CHECK_THAT(missing.out, Contains("none.conf"));
}
