// End-to-end: `hribench data rooms` (through the registry, as the CLI calls it) writes the 2012
// and 2013 layouts; the ImageCLEF loaders read them back; a second run with the same seed is
// byte-identical.
#include <catch.hpp>
#include <filesystem>
#include <map>

#include "core/image/imageclef.h"
#include "core/synth/kinect.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "experiments/harness/experiment.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

std::string Tmp(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hribench_data_rooms_test_" + name);
  fs::remove_all(p);
  return p.string();
}

// Relative path -> SHA-256 of every file under `root`.
std::map<std::string, std::string> Digest(const std::string& root) {
  std::map<std::string, std::string> d;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) d[fs::relative(e.path(), root).string()] = Sha256File(e.path().string());
  }
  return d;
}

int Run(const std::string& config, const std::string& out, std::vector<std::string> overrides) {
  const DataCommand* cmd = FindDataCommand("rooms");
  REQUIRE(cmd != nullptr);
  DataCommandArgs a;
  a.config_path = config;
  a.out_dir = out;
  a.overrides = std::move(overrides);
  a.threads = 2;
  return cmd->run(a);
}

const std::string kSrc = HRIBENCH_SOURCE_DIR;

}  // namespace

TEST_CASE("rooms 2012: layout readable by the loader, exact counts, byte-identical reruns") {
  const std::string a = Tmp("2012a"), b = Tmp("2012b");
  const std::vector<std::string> ov = {"sequences=[training1,test1]", "frame_scale=0.005", "min_frames=1"};
  REQUIRE(Run(kSrc + "/configs/datasets/imageclef2012-synth-small.yaml", a, ov) == 0);
  const imageclef::LayoutPatterns p = imageclef::DefaultPatterns(imageclef::Edition::k2012);
  for (const std::string seq : {"training1", "test1"}) {
    const imageclef::Sequence s = imageclef::LoadSequence(a, seq, imageclef::Edition::k2012, p);
    // Table 2.1 x 0.005, at least 1: training1 2+1+1+2+2+3+1+1+1, test1 3+1+1+2+2+3+1+1+1.
    std::map<std::string, int> n;
    for (const auto& f : s.frames) ++n[f.label];
    REQUIRE(n.size() == 9u);
    REQUIRE(n["StudentOffice"] == 3);
    REQUIRE(n["Corridor"] == (seq == "test1" ? 3 : 2));
    REQUIRE(s.frames.size() == (seq == "test1" ? 15u : 14u));
    const ImageU8 rgb = imageclef::ReadRgb(s.frames[0].visual_path);
    REQUIRE(rgb.width == 640);
    REQUIRE(rgb.height == 480);
    const ImageU16 d = imageclef::ReadDepth16(s.frames[0].raw_depth_path);
    REQUIRE(d.width == 640);
    // The colour-coded depth image is the openkinect colour map of the raw depth, pixel for pixel.
    const ImageU8 colour = imageclef::ReadRgb(s.frames[0].depth_path);
    REQUIRE(colour.height == 480);
    REQUIRE(colour.data == synth::ColourCodeDepth(d).data);
    size_t missing = 0;
    for (uint16_t x : d.data) missing += x == 0;
    REQUIRE(missing > 0);
    REQUIRE(missing < d.data.size() / 2);
    // Frames are numbered 1..N in order.
    for (size_t i = 0; i < s.frames.size(); ++i) REQUIRE(s.frames[i].number == static_cast<int>(i + 1));
  }
  REQUIRE(FileExists(a + "/resolved_config.txt"));
  REQUIRE(FileExists(a + "/training1/poses.txt"));
  REQUIRE(Run(kSrc + "/configs/datasets/imageclef2012-synth-small.yaml", b, ov) == 0);
  const auto da = Digest(a), db = Digest(b);
  REQUIRE(da.size() > 80u);
  REQUIRE(da == db);
  // Another seed changes the images.
  const std::string c = Tmp("2012c");
  std::vector<std::string> ov2 = ov;
  ov2.push_back("seed=2");
  REQUIRE(Run(kSrc + "/configs/datasets/imageclef2012-synth-small.yaml", c, ov2) == 0);
  REQUIRE(Sha256File(c + "/training1/visual/rgb_00001.jpg") != da.at("training1/visual/rgb_00001.jpg"));
}

TEST_CASE("rooms 2013: organised 640x480 XYZRGB PCDs with labels") {
  const std::string a = Tmp("2013");
  REQUIRE(Run(kSrc + "/configs/datasets/imageclef2013-synth-small.yaml", a,
              {"sequences=[training1]", "frame_scale=0.001", "min_frames=1"}) == 0);
  const imageclef::LayoutPatterns p = imageclef::DefaultPatterns(imageclef::Edition::k2013);
  const imageclef::Sequence s = imageclef::LoadSequence(a, "training1", imageclef::Edition::k2013, p);
  REQUIRE(s.frames.size() == 10u);  // one per category
  const PointCloud c = imageclef::ReadCloud2013(s.frames[3].cloud_path);
  size_t valid = 0;
  for (const auto& pt : c.points) valid += std::isfinite(pt.z()) && pt.z() >= 0.5f && pt.z() <= 10.f;
  REQUIRE(valid > c.size() / 3);
  REQUIRE(imageclef::ReadRgb(s.frames[3].visual_path).width == 640);
  // Compressed PCDs are byte-identical on a rerun too.
  const std::string b = Tmp("2013b");
  REQUIRE(Run(kSrc + "/configs/datasets/imageclef2013-synth-small.yaml", b,
              {"sequences=[training1]", "frame_scale=0.001", "min_frames=1"}) == 0);
  REQUIRE(Digest(a) == Digest(b));
}

TEST_CASE("rooms config errors name the key") {
  REQUIRE_THROWS_WITH(Run("", Tmp("bad"), {"layout=imageclef2014"}), Catch::Contains("imageclef2013"));
  REQUIRE_THROWS_WITH(Run("", Tmp("bad"), {"layout=imageclef2013", "sequences=[test1]"}),
                      Catch::Contains("test1"));
  REQUIRE_THROWS_WITH(Run("", Tmp("bad"), {"frame_scal=0.1"}), Catch::Contains("frame_scale"));
}
