#include "core/image/imageclef.h"

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/util/fs.h"

using namespace hribench;
using namespace hribench::imageclef;
namespace fs = std::filesystem;

namespace {

std::string TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hribench_imageclef_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

ImageU8 Gradient(int w, int h) {
  ImageU8 im(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      im.at(x, y, 0) = static_cast<uint8_t>(x * 255 / (w - 1));
      im.at(x, y, 1) = static_cast<uint8_t>(y * 255 / (h - 1));
      im.at(x, y, 2) = 90;
    }
  return im;
}

}  // namespace

TEST_CASE("categories of both editions") {
  REQUIRE(Categories(Edition::k2012).size() == 9u);
  REQUIRE(Categories(Edition::k2013).size() == 10u);
  REQUIRE(Categories(Edition::k2012)[6] == "VisioConference");  // the real files' spelling
  REQUIRE(CategoryIndex(Edition::k2012, "VisioConference") == 6);
  REQUIRE(CategoryIndex(Edition::k2012, "VideoConference") == 6);  // thesis spelling: an alias
  REQUIRE(CategoryIndex(Edition::k2013, "VideoConference") == -1);
  REQUIRE(CategoryIndex(Edition::k2013, "VisioConference") == 7);
  REQUIRE(EditionFromName("2013") == Edition::k2013);
  REQUIRE_THROWS_WITH(EditionFromName("2014"), Catch::Contains("2012, 2013"));
}

TEST_CASE("patterns expand sequence and zero-padded frame number") {
  REQUIRE(ExpandPattern("{seq}/visual/rgb_{n}.jpg", "training1", 7, 5) == "training1/visual/rgb_00007.jpg");
  REQUIRE(ExpandPattern("{seq}/{seq}.txt", "test1", 0, 5) == "test1/test1.txt");
  LayoutPatterns p;
  REQUIRE(p.Check().empty());
  p.depth = "{seq}/depth/depth.png";
  REQUIRE(p.Check().find("{n}") != std::string::npos);
}

TEST_CASE("ground-truth lists: parsing and errors naming file and line") {
  const auto g = ParseGroundTruth("rgb_00001.jpg: Corridor\n\n# comment\nrgb_00002.jpg:Toilet\r\n",
                                  "gt.txt", Edition::k2012);
  REQUIRE(g.size() == 2u);
  REQUIRE(g[0].number == 1);
  REQUIRE(g[1].label == "Toilet");
  REQUIRE(g[1].category == 8);
  REQUIRE(g[1].line == 4);
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb_00001.jpg: Corridor\nrgb_00002.jpg Corridor\n", "gt.txt", Edition::k2012),
                      Catch::StartsWith("gt.txt:2: malformed"));
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb_00001.jpg: Kitchen\n", "gt.txt", Edition::k2012),
                      Catch::StartsWith("gt.txt:1: unknown room 'Kitchen'") && Catch::Contains("LoungeArea"));
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb_00001.jpg: Hall\n", "a.txt", Edition::k2012),
                      Catch::StartsWith("a.txt:1: unknown room 'Hall'"));
  REQUIRE(ParseGroundTruth("rgb_00001.jpg: Hall\n", "a.txt", Edition::k2013).size() == 1u);
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb.jpg: Toilet\n", "gt.txt", Edition::k2012),
                      Catch::StartsWith("gt.txt:1: image name 'rgb.jpg' has no frame number"));
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb_1.jpg: Toilet\nrgb_01.jpg: Toilet\n", "gt.txt", Edition::k2012),
                      Catch::StartsWith("gt.txt:2: frame 1 already listed on line 1"));
  REQUIRE_THROWS_WITH(ParseGroundTruth("rgb_1.jpg: Student Office\n", "gt.txt", Edition::k2012),
                      Catch::StartsWith("gt.txt:1: malformed"));
  REQUIRE(FormatGroundTruth({{"rgb_00001.jpg", "Corridor"}}) == "rgb_00001.jpg: Corridor\n");
}

TEST_CASE("run files: 00001 Room, blank = not classified, errors with line") {
  const std::vector<RunEntry> e = {{1, "Corridor"}, {2, ""}, {10, "Toilet"}};
  const std::string text = FormatRunFile(e);
  REQUIRE(text == "00001 Corridor\n00002\n00010 Toilet\n");
  const auto back = ParseRunFile(text, "run.txt", Edition::k2012);
  REQUIRE(back.size() == 3u);
  REQUIRE(back[1].label.empty());
  REQUIRE(back[2].frame == 10);
  REQUIRE_THROWS_WITH(ParseRunFile("00001 Corridor\n0000x Toilet\n", "run.txt", Edition::k2012),
                      Catch::StartsWith("run.txt:2: malformed run line"));
  REQUIRE_THROWS_WITH(ParseRunFile("00001 Secretary\n", "run.txt", Edition::k2012),
                      Catch::StartsWith("run.txt:1: unknown room 'Secretary'"));
  REQUIRE_THROWS_WITH(ParseRunFile("00001\n00001 Toilet\n", "run.txt", Edition::k2012),
                      Catch::StartsWith("run.txt:2: frame 1 already listed"));
  const std::string dir = TempDir("run");
  WriteRunFile(dir + "/r.txt", e);
  REQUIRE(ReadRunFile(dir + "/r.txt", Edition::k2012).size() == 3u);
  REQUIRE_THROWS_WITH(ReadRunFile(dir + "/missing.txt", Edition::k2012), Catch::Contains("missing.txt"));
}

TEST_CASE("2012: real participant files spell the room VisioConference, and they parse") {
  // Lines as in the RobotVision@ImageCLEF 2012 ground truth and a participant's run file.
  const auto g = ParseGroundTruth(
      "rgb_00001.jpg: VisioConference\nrgb_00002.jpg: Corridor\nrgb_00003.jpg: VideoConference\n",
      "training1.txt", Edition::k2012);
  REQUIRE(g.size() == 3u);
  REQUIRE(g[0].category == 6);
  REQUIRE(g[0].label == "VisioConference");
  REQUIRE(g[2].category == 6);
  const auto run = ParseRunFile("00001 VisioConference\n00002 Corridor\n00003\n", "run.txt",
                                Edition::k2012);
  REQUIRE(run.size() == 3u);
  REQUIRE(CategoryIndex(Edition::k2012, run[0].label) == g[0].category);
  // Other spellings are still errors that list the real name.
  REQUIRE_THROWS_WITH(ParseRunFile("00001 Video Conference\n", "run.txt", Edition::k2012),
                      Catch::Contains("VisioConference"));
}

TEST_CASE("image codecs round trip: PNG exact, JPEG close, 16-bit depth exact") {
  const std::string dir = TempDir("codec");
  const ImageU8 im = Gradient(64, 48);
  WritePng(dir + "/a.png", im);
  REQUIRE(ReadRgb(dir + "/a.png").data == im.data);
  WriteJpeg(dir + "/a.jpg", im, 95);
  const ImageU8 j = ReadRgb(dir + "/a.jpg");
  REQUIRE(j.width == 64);
  double err = 0;
  for (size_t i = 0; i < im.data.size(); ++i) err += std::abs(int(j.data[i]) - int(im.data[i]));
  REQUIRE(err / im.data.size() < 3.0);
  // Channel order survives (R is the x gradient).
  REQUIRE(j.at(63, 0, 0) > 240);
  REQUIRE(j.at(0, 47, 1) > 240);
  ImageU16 d(20, 10, 1, 0);
  for (size_t i = 0; i < d.data.size(); ++i) d.data[i] = static_cast<uint16_t>(i * 311);
  WritePng16(dir + "/d.png", d);
  REQUIRE(ReadDepth16(dir + "/d.png").data == d.data);
  REQUIRE_THROWS_WITH(ReadDepth16(dir + "/a.png"), Catch::Contains("16-bit"));
  REQUIRE_THROWS_WITH(ReadRgb(dir + "/nope.jpg"), Catch::Contains("nope.jpg"));
  // Same image, same bytes.
  REQUIRE(EncodeJpeg(im, 90) == EncodeJpeg(im, 90));
}

TEST_CASE(
    "images are decoded strictly: truncated, corrupt and empty files are errors naming them") {
  const std::string dir = TempDir("strict");
  const ImageU8 im = Gradient(64, 48);
  const std::string jpg = EncodeJpeg(im, 90);
  const std::string png = EncodePng(im);
  auto write = [&](const std::string& name, const std::string& bytes) {
    WriteFileAtomic(dir + "/" + name, bytes);
    return dir + "/" + name;
  };
  // Cut to 50% and 16%: OpenCV alone decodes these without a word.
  for (double keep : {0.5, 0.16}) {
    const std::string p = write("cut.jpg", jpg.substr(0, static_cast<size_t>(jpg.size() * keep)));
    REQUIRE_THROWS_WITH(ReadRgb(p), Catch::StartsWith(p + ": corrupt or truncated JPEG ("));
    const std::string q = write("cut.png", png.substr(0, static_cast<size_t>(png.size() * keep)));
    REQUIRE_THROWS_WITH(ReadRgb(q), Catch::StartsWith(q + ": truncated PNG"));
  }
  // A stray marker in the middle of the entropy-coded data: libjpeg only warns ("Corrupt JPEG
  // data: premature end of data segment") and fills the rest with grey; an error here.
  std::string bad = jpg;
  bad.insert(bad.size() / 2, "\xFF\xD3");
  REQUIRE_THROWS_WITH(ReadRgb(write("bad.jpg", bad)),
                      Catch::Contains("bad.jpg: corrupt or truncated JPEG"));
  std::string badpng = png;
  badpng[badpng.size() / 2] = static_cast<char>(badpng[badpng.size() / 2] ^ 0x55);
  REQUIRE_THROWS_WITH(ReadRgb(write("bad.png", badpng)),
                      Catch::Contains("bad.png: corrupt PNG (CRC mismatch in chunk IDAT"));
  REQUIRE_THROWS_WITH(
      ReadRgb(write("empty.jpg", "")),
      Catch::Equals(dir + "/empty.jpg: empty file (0 bytes); expected a JPEG or PNG image"));
  REQUIRE_THROWS_WITH(ReadRgb(write("text.jpg", "hello")),
                      Catch::Contains("text.jpg: not a JPEG or PNG image"));
  // Intact files still decode, to the same pixels as before.
  REQUIRE(ReadRgb(write("ok.png", png)).data == im.data);
  REQUIRE(ReadRgb(write("ok.jpg", jpg)).width == 64);
}

TEST_CASE("LoadSequence resolves files and names list and line of a missing file") {
  const std::string root = TempDir("seq");
  const LayoutPatterns p = DefaultPatterns(Edition::k2012);
  const ImageU8 im = Gradient(16, 12);
  ImageU16 d(16, 12, 1, 1000);
  std::vector<std::pair<std::string, std::string>> gt;
  for (int n = 1; n <= 3; ++n) {
    WriteJpeg(root + "/" + ExpandPattern(p.visual, "training1", n, p.digits), im, 90);
    WritePng(root + "/" + ExpandPattern(p.depth, "training1", n, p.digits), im);
    WritePng16(root + "/" + ExpandPattern(p.raw_depth, "training1", n, p.digits), d);
    gt.emplace_back(fs::path(ExpandPattern(p.visual, "training1", n, p.digits)).filename().string(),
                    n == 2 ? "Toilet" : "Corridor");
  }
  WriteFileAtomic(root + "/training1/training1.txt", FormatGroundTruth(gt));
  const Sequence s = LoadSequence(root, "training1", Edition::k2012, p);
  REQUIRE(s.frames.size() == 3u);
  REQUIRE(s.frames[1].label == "Toilet");
  REQUIRE(ReadRgb(s.frames[2].depth_path).width == 16);
  REQUIRE(ReadDepth16(s.frames[0].raw_depth_path).data == d.data);
  fs::remove(s.frames[1].depth_path);
  REQUIRE_THROWS_WITH(LoadSequence(root, "training1", Edition::k2012, p),
                      Catch::StartsWith(s.list_path + ":2: missing depth image") &&
                          Catch::Contains("depth_00002.png"));
  REQUIRE(LoadSequence(root, "training1", Edition::k2012, p, false).frames.size() == 3u);
  REQUIRE_THROWS_WITH(LoadSequence(root, "test1", Edition::k2012, p),
                      Catch::Contains("test1.txt") && Catch::Contains("does not exist"));
}

TEST_CASE("2013 clouds: organised 640x480 XYZRGB round trip and shape checks") {
  const std::string dir = TempDir("pcd");
  PointCloud c;
  c.width = 640;
  c.height = 480;
  c.points.assign(640 * 480, Eigen::Vector3f(0.5f, -0.25f, 2.0f));
  c.colors.assign(640 * 480, Rgb(10, 20, 30));
  c.points[5] = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
  for (bool compressed : {false, true}) {
    const std::string path = dir + (compressed ? "/c.pcd" : "/b.pcd");
    WriteCloud2013(path, c, compressed);
    const PointCloud r = ReadCloud2013(path);
    REQUIRE(r.width == 640);
    REQUIRE(r.height == 480);
    REQUIRE(std::isnan(r.points[5].x()));
    REQUIRE(r.points[6].z() == 2.0f);
    REQUIRE(r.colors[6][2] == 30);
    REQUIRE_THROWS_WITH(ReadCloud2013(path, 320, 240), Catch::Contains("expected an organised 320x240"));
  }
  REQUIRE_THROWS_WITH(ReadCloud2013(dir + "/none.pcd"), Catch::Contains("none.pcd"));
}
