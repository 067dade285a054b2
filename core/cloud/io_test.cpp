#include "core/cloud/io.h"

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::cloud;
using Catch::Contains;

namespace {

std::string TmpDir() {
  const auto d = std::filesystem::temp_directory_path() / "hribench_io_test";
  std::filesystem::create_directories(d);
  return d.string();
}

Mesh RandomMesh(uint64_t seed, int nv, int nf, bool colors) {
  Rng rng(seed);
  Mesh m;
  for (int i = 0; i < nv; ++i) {
    m.vertices.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    if (colors)
      m.vertex_colors.push_back(Rgb(rng.UniformInt(256), rng.UniformInt(256), rng.UniformInt(256)));
  }
  for (int f = 0; f < nf; ++f) {
    int a = static_cast<int>(rng.UniformInt(nv)), b = (a + 1) % nv, c = (a + 2) % nv;
    m.faces.emplace_back(a, b, c);
  }
  return m;
}

void RequireSame(const Mesh& a, const Mesh& b) {
  REQUIRE(a.vertices.size() == b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) REQUIRE(a.vertices[i] == b.vertices[i]);  // exact
  REQUIRE(a.faces == b.faces);
  REQUIRE(a.vertex_colors == b.vertex_colors);
}

}  // namespace

TEST_CASE("OFF round trip is exact and COFF keeps colours") {
  for (bool colors : {false, true}) {
    const Mesh m = RandomMesh(7, 200, 150, colors);
    const std::string text = FormatOff(m);
    CHECK(text.rfind(colors ? "COFF\n" : "OFF\n", 0) == 0);
    const MeshReadResult r = ParseOff(text, "mem.off");
    RequireSame(m, r.mesh);
    CHECK(r.dropped_nan == 0);
    CHECK(r.format == (colors ? "coff" : "off"));
  }
}

TEST_CASE("OFF: counts on the header line, comments, quads become two triangles, float colours") {
  const auto r = ParseOff(
      "COFF 4 1 0\n# c\n0 0 0 1.0 0.5 0 1\n1 0 0 0 0 0 1\n1 1 0 0 0 0 1\n"
      "0 1 0 0 0 0 1\n4 0 1 2 3 255 0 0\n",
      "q.off");
  REQUIRE(r.mesh.faces.size() == 2);
  CHECK(r.mesh.faces[0] == Eigen::Vector3i(0, 1, 2));
  CHECK(r.mesh.faces[1] == Eigen::Vector3i(0, 2, 3));
  CHECK(r.mesh.vertex_colors[0] == Rgb(255, 128, 0));
  CHECK(r.mesh.name == "q");
}

TEST_CASE("OFF errors name the file and line") {
  CHECK_THROWS_WITH(ParseOff("OFF\n3 1 0\n0 0 0\n1 0 0\n", "t.off"),
                    Contains("t.off:4: truncated: expected 3 vertices, got 2"));
  CHECK_THROWS_WITH(ParseOff("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "t.off"),
                    Contains("t.off:6: face 0: vertex index 3 out of range [0, 3)"));
  CHECK_THROWS_WITH(ParseOff("OFF\n3 1 0\n0 0 0\n1 zz 0\n0 1 0\n3 0 1 2\n", "t.off"),
                    Contains("t.off:4: y: expected a number, got 'zz'"));
  CHECK_THROWS_WITH(ParseOff("PLY\n", "t.off"), Contains("t.off:1: expected an OFF header"));
  CHECK_THROWS_WITH(ParseOff("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off"),
                    Contains("t.off:6: truncated: expected 2 faces, got 1"));
  CHECK_THROWS_WITH(ParseOff("OFF\n99999999 0 0\n", "t.off"), Contains("exceed what the file"));
}

TEST_CASE("NaN vertices are dropped and counted, with the faces that used them") {
  const auto r = ParseOff("OFF\n4 2 0\n0 0 0\nnan 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n", "n.off");
  CHECK(r.dropped_nan == 1);
  CHECK(r.dropped_faces == 1);
  REQUIRE(r.mesh.vertices.size() == 3);
  REQUIRE(r.mesh.faces.size() == 1);
  CHECK(r.mesh.faces[0] == Eigen::Vector3i(0, 1, 2));  // remapped past the dropped vertex
  CHECK(r.mesh.vertices[1] == Eigen::Vector3f(1, 1, 0));
}

TEST_CASE("PLY round trip in all three encodings, with normals and colours") {
  const Mesh m = RandomMesh(11, 300, 250, true);
  std::vector<Eigen::Vector3f> normals;
  for (const auto& v : m.vertices) normals.push_back(v.normalized());
  for (PlyFormat f :
       {PlyFormat::kAscii, PlyFormat::kBinaryLittleEndian, PlyFormat::kBinaryBigEndian}) {
    const std::string bytes = FormatPly(m, normals, f);
    const MeshReadResult r = ParsePly(bytes, "m.ply");
    RequireSame(m, r.mesh);
    REQUIRE(r.normals.size() == normals.size());
    for (size_t i = 0; i < normals.size(); ++i) REQUIRE(r.normals[i] == normals[i]);
    CHECK(r.format == std::string("ply-") + PlyFormatName(f));
    CHECK(ParsePlyFormat(PlyFormatName(f)) == f);
  }
  // Little and big endian differ in bytes (the swap really happens).
  CHECK(FormatPly(m, {}, PlyFormat::kBinaryLittleEndian) !=
        FormatPly(m, {}, PlyFormat::kBinaryBigEndian));
  CHECK_THROWS_WITH(ParsePlyFormat("binary"),
                    Contains("ascii, binary_little_endian, binary_big_endian"));
}

TEST_CASE("PLY reads other property types, skips unknown elements, errors carry line or byte") {
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nproperty float confidence\nelement face 1\n"
      "property list uchar uint vertex_index\nelement edge 1\nproperty int a\nproperty int b\n"
      "end_header\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n0 1\n";
  const auto r = ParsePly(ascii, "a.ply");
  CHECK(r.mesh.vertices.size() == 3);
  CHECK(r.mesh.faces.size() == 1);
  std::string bad = ascii;
  bad.replace(bad.find("3 0 1 2"), 7, "3 0 1 5");
  CHECK_THROWS_WITH(ParsePly(bad, "a.ply"),
                    Contains("a.ply:17: face 0: vertex index 5 out of range"));
  CHECK_THROWS_WITH(
      ParsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float y\nend_header\n0\n",
               "b.ply"),
      Contains("b.ply:3: element vertex: expected properties x, y and z"));
  CHECK_THROWS_WITH(ParsePly("ply\nformat ascii 1.0\nelement vertex 1\n", "c.ply"),
                    Contains("no end_header"));

  Mesh m = RandomMesh(3, 10, 4, false);
  std::string bin = FormatPly(m, {}, PlyFormat::kBinaryLittleEndian);
  const size_t header = bin.find("end_header\n") + 11;
  CHECK_THROWS_WITH(ParsePly(bin.substr(0, bin.size() - 3), "t.ply"), Contains("t.ply: byte "));
  CHECK_THROWS_WITH(ParsePly(bin.substr(0, bin.size() - 3), "t.ply"), Contains("truncated"));
  // Corrupt the first face's first index (after the vertices and its count byte).
  const size_t face0 = header + 10 * 12 + 1;
  bin[face0] = 100;
  CHECK_THROWS_WITH(ParsePly(bin, "t.ply"),
                    Contains(StrCat("t.ply: byte ", face0 - 1, ": face 0: vertex index 100")));
}

TEST_CASE(".xf: round trip, rigid check, last row, line numbers") {
  Rigid3d T = Rigid3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.1, -2.5, 3e-3);
  const Rigid3d U = ParseXf(FormatXf(T), "t.xf");
  CHECK((U.matrix() - T.matrix()).cwiseAbs().maxCoeff() == 0.0);  // %.17g is exact
  CHECK_THROWS_WITH(ParseXf("1 0 0 0\n0 1 0 0\n0 0 1.01 0\n0 0 0 1\n", "s.xf"),
                    Contains("s.xf:1: rotation block is not a rotation"));
  CHECK_THROWS_WITH(ParseXf("-1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", "m.xf"),  // a reflection
                    Contains("det = -1"));
  CHECK_THROWS_WITH(ParseXf("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n", "l.xf"),
                    Contains("l.xf:4: last row: expected 0 0 0 1"));
  CHECK_THROWS_WITH(ParseXf("1 0 0 0\n0 1 0\n", "r.xf"),
                    Contains("r.xf:2: row 2: expected 4 numbers, got 3"));
  CHECK_THROWS_WITH(ParseXf("1 0 0 0\n0 1 0 0\n", "r.xf"), Contains("truncated"));
  // Within tolerance passes; a looser tolerance accepts what the default rejects.
  CHECK_NOTHROW(ParseXf("1 0 0 0\n0 1 0 0\n0 0 1.00001 0\n0 0 0 1\n", "ok.xf"));
  CHECK_NOTHROW(ParseXf("1 0 0 0\n0 1 0 0\n0 0 1.01 0\n0 0 0 1\n", "ok.xf", 0.05));
}

TEST_CASE("PCD through PCL: all encodings round trip; NaN points are dropped and counted") {
  const std::string dir = TmpDir();
  PointCloud c;
  Rng rng(5);
  for (int i = 0; i < 500; ++i) {
    c.points.emplace_back(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(0, 3));
    c.normals.push_back(c.points.back().normalized());
    c.colors.push_back(Rgb(i % 256, (3 * i) % 256, 7));
  }
  for (PcdFormat f : {PcdFormat::kAscii, PcdFormat::kBinary, PcdFormat::kBinaryCompressed}) {
    const std::string path = dir + "/c_" + PcdFormatName(f) + ".pcd";
    WritePcd(path, c, f);
    const CloudReadResult r = ReadPcd(path);
    REQUIRE(r.cloud.size() == c.size());
    for (size_t i = 0; i < c.size(); ++i) {
      REQUIRE(r.cloud.points[i] == c.points[i]);
      REQUIRE(r.cloud.normals[i] == c.normals[i]);
      REQUIRE(r.cloud.colors[i] == c.colors[i]);
    }
    CHECK(r.format == std::string("pcd-") + PcdFormatName(f));
  }
  PointCloud withnan;
  withnan.points = {{0, 0, 1}, {NAN, 0, 0}, {1, 1, 1}, {0, INFINITY, 2}};
  WritePcd(dir + "/nan.pcd", withnan, PcdFormat::kBinary);
  const CloudReadResult r = ReadCloud(dir + "/nan.pcd");
  CHECK(r.dropped_nan == 2);
  REQUIRE(r.cloud.size() == 2);
  CHECK(r.cloud.points[1] == Eigen::Vector3f(1, 1, 1));
}

TEST_CASE("PCD header errors name the file and line, truncated data the byte offset") {
  const std::string dir = TmpDir();
  const std::string head =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 10\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 10\nDATA binary\n";
  WriteFileAtomic(dir + "/trunc.pcd", head + std::string(50, '\0'));
  CHECK_THROWS_WITH(ReadPcd(dir + "/trunc.pcd"),
                    Contains(StrCat("trunc.pcd: byte ", head.size(), ": truncated binary data")));
  std::string bad = head;
  bad.replace(bad.find("TYPE F F F"), 10, "TYPE F Q F");
  WriteFileAtomic(dir + "/type.pcd", bad);
  CHECK_THROWS_WITH(ReadPcd(dir + "/type.pcd"),
                    Contains("type.pcd:5: TYPE: expected F, I or U, got 'Q'"));
  std::string pts = head;
  pts.replace(pts.find("POINTS 10"), 9, "POINTS 11");
  WriteFileAtomic(dir + "/pts.pcd", pts);
  CHECK_THROWS_WITH(ReadPcd(dir + "/pts.pcd"), Contains("WIDTH * HEIGHT = 10 but POINTS = 11"));
}

TEST_CASE("Files on disk: Read* dispatch by extension, unknown extensions are rejected") {
  const std::string dir = TmpDir();
  const Mesh m = RandomMesh(9, 50, 40, false);
  WriteOff(dir + "/m.off", m);
  WritePly(dir + "/m.PLY", m);
  RequireSame(ReadMesh(dir + "/m.off").mesh, m);
  RequireSame(ReadMesh(dir + "/m.PLY").mesh, m);
  const CloudReadResult c = ReadCloud(dir + "/m.off");
  CHECK(c.cloud.size() == 50);
  CHECK(c.faces.size() == m.faces.size());
  CHECK_THROWS_WITH(ReadMesh(dir + "/m.stl"), Contains("expected .off, .ply or .pcd"));
  CHECK_THROWS_WITH(ReadMesh(dir + "/missing.off"), Contains("missing.off"));
}

TEST_CASE("PLY: an element declared twice is rejected (fuzzer finding)") {
  CHECK_THROWS_WITH(
      ParsePly(
          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
          "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
          "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
          "0 0 0 0 0 1\n1 1 1\n",
          "twice.ply"),
      Contains("twice.ply:10: element vertex declared twice (first on line 3)"));
}

TEST_CASE("PLY: a binary element without properties and a huge count is skipped (fuzzer finding)") {
  // Each instance is zero bytes long; the CI fuzzer found that looping over the count hung.
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nelement junk 9223372036854775807\nend_header\n";
  const float xyz[3] = {1.0f, 2.0f, 3.0f};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  const auto r = ParsePly(ply, "junk.ply");  // Before the fix: a hang (ctest TIMEOUT fails it).
  REQUIRE(r.mesh.vertices.size() == 1);
  CHECK(r.mesh.vertices[0].z() == 3.0);
}

TEST_CASE("PCD: VIEWPOINT gives the sensor position; a PCD loads as a point model") {
  const std::string dir = (std::filesystem::temp_directory_path() / "hribench_io_vp").string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  PointCloud c;
  c.points = {{0, 0, 1}, {0.1f, 0, 1}, {0, 0.1f, 1}};
  WritePcd(dir + "/default.pcd", c);  // PCL writes the identity VIEWPOINT: no information
  CHECK_FALSE(ReadPcd(dir + "/default.pcd").viewpoint.has_value());
  WriteFileAtomic(dir + "/vp.pcd",
                  "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                  "WIDTH 3\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS 3\nDATA ascii\n"
                  "0 0 1\n0.1 0 1\nnan nan nan\n");
  const CloudReadResult r = ReadPcd(dir + "/vp.pcd");
  REQUIRE(r.viewpoint.has_value());
  CHECK(*r.viewpoint == Eigen::Vector3f(1, 2, 3));
  const MeshReadResult m = ReadMesh(dir + "/vp.pcd");
  CHECK(m.mesh.vertices.size() == 2);  // the NaN point dropped
  CHECK(m.mesh.faces.empty());
  CHECK(m.dropped_nan == 1);
  CHECK(m.mesh.name == "vp");
  REQUIRE(m.viewpoint.has_value());
  std::filesystem::remove_all(dir);
}
