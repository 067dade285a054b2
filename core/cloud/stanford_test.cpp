// The Stanford range-scan format (issue 12): .conf parsing, the pose convention, and the dataset
// layout (scan pairs by measured overlap, scan-vs-model) on files the test writes itself.
#include "core/cloud/stanford.h"

#include <catch.hpp>
#include <filesystem>

#include "core/cloud/benchmark.h"
#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/cloud/stanford_test_data.h"
#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::cloud;
using Catch::Contains;

TEST_CASE("ParseStanfordConf reads camera, mesh and bmesh lines") {
  const StanfordConf c = ParseStanfordConf(
      "camera 0 -0.1 -0.7 0 1 0 0\r\n"
      "mesh dragon_cyb -0.01 0.1 -0.12 0.07 0.69 0.71 -0.015\n"
      "# a comment\n"
      "bmesh a.ply 1 2 3 0 0 0 1\n"
      "bmesh b.ply 0 0 0 0 0 0.7071068 0.7071068\n",
      "x.conf");
  REQUIRE(c.scans.size() == 2);
  REQUIRE(c.meshes.size() == 1);
  CHECK(c.scans[0].file == "a.ply");
  CHECK(c.scans[0].t == Eigen::Vector3d(1, 2, 3));
  CHECK(c.scans[1].line == 5);
  CHECK(std::abs(c.scans[1].q.norm() - 1.0) < 1e-12);
  // (qx qy qz qw) = 90 degrees about z; the common frame gets R^T p + t.
  const Rigid3d T = StanfordPose(c.scans[1]);
  const Eigen::Vector3d p = T * Eigen::Vector3d(1, 0, 0);
  CHECK((p - Eigen::Vector3d(0, -1, 0)).norm() < 1e-6);
  const Rigid3d T2 = StanfordPose(c.scans[1], StanfordPoseConvention::kRotationAsIs);
  CHECK(((T2 * Eigen::Vector3d(1, 0, 0)) - Eigen::Vector3d(0, 1, 0)).norm() < 1e-6);
}

TEST_CASE("ParseStanfordConf names the line and what was expected") {
  CHECK_THROWS_WITH(ParseStanfordConf("bmesh a.ply 1 2 3 0 0 0\n", "s.conf"),
                    Contains("s.conf:1: bmesh: expected FILE tx ty tz qx qy qz qw"));
  CHECK_THROWS_WITH(ParseStanfordConf("bmesh a.ply 1 2 x 0 0 0 1\n", "s.conf"),
                    Contains("s.conf:1: tz: expected a finite number, got 'x'"));
  CHECK_THROWS_WITH(ParseStanfordConf("bmesh a.ply 1 2 3 0 0 0 0\n", "s.conf"),
                    Contains("zero norm"));
  CHECK_THROWS_WITH(ParseStanfordConf("\nscan a.ply 1 2 3 0 0 0 1\n", "s.conf"),
                    Contains("s.conf:2: unknown keyword 'scan'"));
  CHECK_THROWS_WITH(ParseStanfordConf("camera 0 0 0 0 0 0 1\n", "s.conf"), Contains("no 'bmesh"));
}

namespace {
BenchmarkLayout StanfordLayoutFor(const std::string& root) {
  BenchmarkLayout L;
  L.name = "stanford-test";
  L.root = root;
  L.use_stanford = true;
  L.stanford.conf = "test.conf";
  L.resolution_method = MeshResolutionMethod::kMeanNearestNeighbour;
  return L;
}
}  // namespace

TEST_CASE("Stanford layout: scan pairs by overlap, poses T_scene_model = T_i^-1 T_j") {
  hribench::testing::TempDir d("stanford");
  cloud::testing::WriteStanfordTestData(d.path);
  BenchmarkLayout L = StanfordLayoutFor(d.path);
  const BenchmarkDataset ds = LoadBenchmark(L);
  // 3 scans, each the scene of its best-overlapping partner, no pair taken both ways round.
  REQUIRE(ds.scenes.size() == 3);
  CHECK(ds.scenes[0].name == "scan_0~scan_12");
  CHECK(ds.scenes[1].name == "scan_12~scan_24");
  CHECK(ds.scenes[2].name == "scan_24~scan_0");
  CHECK(ds.models.size() == 3);
  CHECK(ds.ResolutionUsed() == "mean_nn_distance");
  for (const auto& sc : ds.scenes) {
    CHECK(sc.normal_orientation == NormalOrientation::kStanfordScan);
    CHECK(sc.viewpoint == StanfordScanViewpoint());
    REQUIRE(sc.instances.size() == 1);
    CHECK(sc.instances[0].overlap > 0.9);
    // The model scan moved by the ground truth lies on the scene scan's surface.
    const auto& model = ds.models[sc.instances[0].model_index];
    const KdTree tree(sc.cloud.points);
    double sum = 0;
    for (const auto& v : model.mesh.vertices) {
      float d2 = 0;
      tree.Nearest((sc.instances[0].T_scene_model * v.cast<double>()).cast<float>(), &d2);
      sum += std::sqrt(d2);
    }
    CHECK(sum / model.mesh.vertices.size() < ds.mesh_resolution);
  }
  // The other pose convention puts them far apart: the overlap check fails every pair.
  L.stanford.pose = StanfordPoseConvention::kRotationAsIs;
  L.stanford.min_pair_overlap = 0.9;
  CHECK_THROWS_WITH(LoadBenchmark(L), Contains("no scan pair overlaps"));
  // Two partners per scan: every ordered pair whose reverse is not taken (still 3).
  L = StanfordLayoutFor(d.path);
  L.stanford.partners = 2;
  CHECK(LoadBenchmark(L).scenes.size() == 3);
  // max_scenes and a layout viewpoint.
  L = StanfordLayoutFor(d.path);
  L.max_scenes = 1;
  L.patterns.viewpoint = {0, 0, -5};
  const BenchmarkDataset one = LoadBenchmark(L);
  REQUIRE(one.scenes.size() == 1);
  CHECK(one.scenes[0].normal_orientation == NormalOrientation::kLayoutViewpoint);
  CHECK(one.scenes[0].viewpoint == Eigen::Vector3f(0, 0, -5));
}

TEST_CASE("Stanford layout: scan-vs-model with a reconstruction in the common frame") {
  hribench::testing::TempDir d("stanford");
  cloud::testing::WriteStanfordTestData(d.path);
  // The reconstruction: a PCD model (issue 12: PCD models load) sampled in the common frame.
  PointCloud recon;
  for (int r = 0; r < 80; ++r)
    for (int c = 0; c < 80; ++c) {
      const double x = -0.05 + (c + 0.5) * 0.00125, y = -0.05 + (r + 0.5) * 0.00125;
      recon.points.emplace_back(x, y, cloud::testing::StanfordTestHeight(x, y));
    }
  WritePcd(d.path + "/recon.pcd", recon);
  BenchmarkLayout L = StanfordLayoutFor(d.path);
  L.stanford.reconstruction = "recon.pcd";
  const BenchmarkDataset ds = LoadBenchmark(L);
  REQUIRE(ds.scenes.size() == 3);
  REQUIRE(ds.models.size() == 1);
  CHECK(ds.models[0].name == "recon");
  CHECK(ds.models[0].mesh.faces.empty());
  for (const auto& sc : ds.scenes) {
    REQUIRE(sc.instances.size() == 1);
    const Rigid3d T = sc.instances[0].T_scene_model;  // scan <- common
    const KdTree tree(sc.cloud.points);
    float d2 = 0;
    tree.Nearest((T * Eigen::Vector3d(0.01, 0.02, cloud::testing::StanfordTestHeight(0.01, 0.02)))
                     .cast<float>(),
                 &d2);
    CHECK(std::sqrt(d2) < 0.0015);
  }
}

TEST_CASE("Stanford layout errors name the field and the file") {
  hribench::testing::TempDir d("stanford");
  BenchmarkLayout L = StanfordLayoutFor(d.path);
  L.patterns.field_prefix = "dataset.layout.";
  L.stanford.conf = "";
  CHECK_THROWS_WITH(LoadBenchmark(L), Contains("dataset.layout.conf: expected the .conf"));
  L.stanford.conf = "missing.conf";
  CHECK_THROWS_WITH(LoadBenchmark(L), Contains("dataset.layout.conf: '"));
  WriteFileAtomic(d.path + "/x.conf", "bmesh nothere.ply 0 0 0 0 0 0 1\n");
  L.stanford.conf = "x.conf";
  CHECK_THROWS_WITH(LoadBenchmark(L), Contains("x.conf:1: bmesh file '"));
  L.patterns.viewpoint = {1, 2};
  CHECK_THROWS_WITH(LoadBenchmark(L), Contains("dataset.layout.viewpoint: expected [x, y, z]"));
}
