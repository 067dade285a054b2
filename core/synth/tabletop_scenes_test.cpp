// The tabletop generator on generated shapes: byte-identical output for a seed at 1 and 2 threads,
// the loader reads it back, every listed model stands on the table (lowest point at its height)
// upright by its resting rotation, and the resting rotation picks the flat side of a slab.
#include "core/synth/tabletop_scenes.h"

#include <unistd.h>

#include <catch.hpp>
#include <filesystem>

#include "core/cloud/benchmark.h"
#include "core/synth/tombari_test_options.h"
#include "core/synth/vlp16.h"
#include "core/util/fs.h"

using namespace hribench;
using namespace hribench::synth;
namespace fs = std::filesystem;

namespace {

TabletopScenesOptions SmallOptions(const std::string& dir) {
  TabletopScenesOptions o;
  for (int i = 0; i < 3; ++i) {
    Mesh m = GridSphereMesh(24, [&](double th, double ph) {
      const double r = 1.0 + 0.2 * std::sin(3 * th + i) * std::cos(2 * ph);
      return Eigen::Vector3d(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph),
                             r * std::cos(th) * (1.0 + 0.4 * i));
    });
    const std::string p = dir + "/blob" + std::to_string(i) + ".off";
    WriteFileAtomic(p, cloud::FormatOff(m));
    o.model_paths.push_back(p);
  }
  o.scenes = 2;
  o.camera = {160, 120, 131.25, 131.25, 79.5, 59.5};
  o.min_visible_pixels = 20;
  return o;
}

}  // namespace

TEST_CASE("Resting rotation lays a slab on its largest face") {
  const Mesh slab = MakeBox({-0.1f, -0.02f, -0.05f}, {0.1f, 0.02f, 0.05f});
  const Eigen::Matrix3d R = RestingRotation(slab);
  // The thin axis (y) ends up vertical.
  CHECK(std::abs(std::abs((R * Eigen::Vector3d::UnitY()).z()) - 1.0) < 1e-9);
}

TEST_CASE("Tabletop scenes: deterministic, loadable, objects on the table") {
  const std::string d =
      (fs::temp_directory_path() / ("hribench-tabletop-test-" + std::to_string(::getpid())))
          .string();
  fs::remove_all(d);
  fs::create_directories(d);
  TabletopScenesOptions o = SmallOptions(d);
  const TabletopScenesSummary a = GenerateTabletopScenes(o, d + "/a");
  o.threads = 2;
  const TabletopScenesSummary b = GenerateTabletopScenes(o, d + "/b");
  REQUIRE(a.files == b.files);
  for (const auto& f : a.files) CHECK(ReadFile(d + "/a/" + f) == ReadFile(d + "/b/" + f));
  REQUIRE(a.instances > 0);
  cloud::BenchmarkLayout layout;
  layout.root = d + "/a";
  layout.name = "tabletop";
  const cloud::BenchmarkDataset ds = cloud::LoadBenchmark(layout);
  REQUIRE(ds.scenes.size() == 2);
  for (const auto& s : ds.scenes) {
    for (const auto& inst : s.instances) {
      float zmin = 1e9f;
      for (const auto& v : ds.models[inst.model_index].mesh.vertices)
        zmin = std::min(zmin, static_cast<float>((inst.T_scene_model * v.cast<double>()).z()));
      CHECK(std::abs(zmin - o.table_height) < 2e-3);
    }
    // The scene config's viewpoint (the camera) is above the table, in front of it.
    CHECK(s.viewpoint.z() > o.table_height);
    CHECK(s.viewpoint.y() < 0);
    // The table top is seen: many points at its height.
    int on_table = 0;
    for (const auto& p : s.cloud.points) on_table += std::abs(p.z() - o.table_height) < 0.01;
    CHECK(on_table > 500);
  }
  fs::remove_all(d);
}
