// Runs pcl_scan_pairs_reference on a synthetic scan pair the test writes itself in the Stanford
// format (.conf + ASCII range-grid PLY with obj_info lines): two range-grid views of an analytic,
// distinctive height field, the second in its own scan frame with a known pose
// (p_common = R(q)^T p_scan + t, sensor towards +z of each scan frame). Catch2 and the standard
// library only (the program is independent of the harness, and so is its test).
#include <unistd.h>

#include <array>
#include <catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using V3 = std::array<double, 3>;

// A height field with bumps of different sizes and a ripple: no two patches alike.
double Height(double x, double y) {
  const double b[][4] = {{0.30, 0.35, 0.10, 0.12},  {0.70, 0.60, 0.07, -0.08},
                         {0.50, 0.80, 0.05, 0.06},  {0.85, 0.25, 0.09, 0.10},
                         {0.15, 0.75, 0.06, -0.05}, {1.05, 0.50, 0.08, 0.09}};
  double z = 0.015 * std::sin(9.0 * x + 1.0) * std::cos(7.0 * y);
  for (const auto& g : b) {
    const double dx = x - g[0], dy = y - g[1];
    z += g[3] * std::exp(-(dx * dx + dy * dy) / (2 * g[2] * g[2]));
  }
  return z;
}

// Rotation matrix of the unit quaternion (x, y, z, w).
std::array<V3, 3> Rot(double x, double y, double z, double w) {
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
           {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
           {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

struct Pose {
  V3 t;
  std::array<double, 4> q;  // x, y, z, w
};

// Samples the surface on a cols x rows grid over [x0, x0 + w] x [0, 1] (common frame), expresses
// the points in the scan frame of `pose` (p_scan = R (p_common - t)) and writes a range-grid PLY.
void WriteScan(const fs::path& file, const Pose& pose, double x0, double w, int cols, int rows,
               double jitter) {
  const auto R = Rot(pose.q[0], pose.q[1], pose.q[2], pose.q[3]);
  std::vector<V3> pts;
  std::vector<int> grid;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if ((r * 7 + c * 3) % 23 == 0) {  // a few holes, like a real range grid
        grid.push_back(-1);
        continue;
      }
      const double x = x0 + w * (c + jitter) / cols, y = (r + jitter) / rows;
      const V3 pc{x, y, Height(x, y)};
      V3 ps{};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) ps[i] += R[i][k] * (pc[k] - pose.t[k]);
      grid.push_back(static_cast<int>(pts.size()));
      pts.push_back(ps);
    }
  std::ofstream out(file);
  out << "ply\nformat ascii 1.0\nobj_info is_cyberware_data 1\nobj_info is_mesh 0\n"
      << "obj_info num_cols " << cols << "\nobj_info num_rows " << rows << "\n"
      << "element vertex " << pts.size() << "\nproperty float x\nproperty float y\n"
      << "property float z\nelement range_grid " << grid.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  char buf[128];
  for (const auto& p : pts) {
    std::snprintf(buf, sizeof buf, "%.7f %.7f %.7f\n", p[0], p[1], p[2]);
    out << buf;
  }
  for (int g : grid) {
    if (g < 0)
      out << "0\n";
    else
      out << "1 " << g << "\n";
  }
}

void WriteConf(const fs::path& file, const std::vector<std::pair<std::string, Pose>>& scans) {
  std::ofstream out(file);
  out << "camera 0 0 1 0 0 0 1\nmesh synthetic_reconstruction 0 0 0 0 0 0 1\n";
  for (const auto& [name, p] : scans)
    out << "bmesh " << name << " " << p.t[0] << " " << p.t[1] << " " << p.t[2] << " " << p.q[0]
        << " " << p.q[1] << " " << p.q[2] << " " << p.q[3] << "\n";
}

// descriptor -> (auc, correspondences) from the program's --json output (one record a line).
std::map<std::string, std::pair<double, long>> ReadJson(const fs::path& file) {
  std::ifstream in(file);
  std::map<std::string, std::pair<double, long>> out;
  std::string line;
  auto value = [&](const std::string& key) {
    const size_t k = line.find("\"" + key + "\": ");
    return k == std::string::npos ? std::string() : line.substr(k + key.size() + 4);
  };
  while (std::getline(in, line)) {
    const std::string d = value("descriptor");
    if (d.size() < 2) continue;
    const std::string name = d.substr(1, d.find('"', 1) - 1);
    out[name] = {std::stod(value("auc")), std::stol(value("correspondences"))};
  }
  return out;
}

// Hamilton product of quaternions given as (x, y, z, w).
std::array<double, 4> Mul(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}

std::array<double, 4> AxisAngle(double x, double y, double z, double deg) {
  const double h = deg * M_PI / 360, s = std::sin(h);
  return {x * s, y * s, z * s, std::cos(h)};
}

// Scan A and scan B see the surface from +z of their own frames, 20 + 10 degrees apart; both scan
// frames sit 2 units below the surface (like a scanner's frame), so that reading the pose with
// the wrong convention moves the scans far apart.
struct Fixture {
  fs::path dir;
  Pose a, b, b_flipped;
  Fixture() {
    dir = fs::temp_directory_path() / ("pcl_scan_pairs_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    a = {{0.5, 0.5, -2.0}, AxisAngle(0, 1, 0, -8)};
    b = {{0.7, 0.4, -2.0}, Mul(AxisAngle(0, 1, 0, 10), AxisAngle(1, 0, 0, 20))};
    // The same view of B in a frame turned 180 degrees about its x axis: its sensor is then on
    // -z of its own frame, against the convention.
    b_flipped = {b.t, Mul(AxisAngle(1, 0, 0, 180), b.q)};
    WriteScan(dir / "synth_0.ply", a, 0.0, 1.0, 70, 70, 0.0);
    WriteScan(dir / "synth_1.ply", b, 0.25, 1.0, 70, 70, 0.37);
    WriteScan(dir / "synthflip_1.ply", b_flipped, 0.25, 1.0, 70, 70, 0.37);
  }
  ~Fixture() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  int Run(const std::string& conf, const std::string& extra, const fs::path& json) const {
    const std::string cmd = std::string(PCL_SCAN_PAIRS_BIN) + " --conf " + (dir / conf).string() +
                            " --pairs 1:0 --scales 10 --points 300 --quiet --json " +
                            json.string() + " " + extra;
    return std::system(cmd.c_str());
  }
};

}  // namespace

TEST_CASE("pcl_scan_pairs_reference: synthetic Stanford scan pair with a known pose") {
  Fixture f;
  WriteConf(f.dir / "synth.conf", {{"synth_0.ply", f.a}, {"synth_1.ply", f.b}});
  REQUIRE(f.Run("synth.conf", "", f.dir / "good.json") == 0);
  const auto good = ReadJson(f.dir / "good.json");
  REQUIRE(good.size() == 3);
  for (const auto& [d, r] : good) {
    INFO(d << " AUC " << r.first << " over " << r.second << " correspondences");
    CHECK(r.second == 300);
    // Chance is ~1/300 per match (AUC ~0.00x); a distinctive surface seen twice gives far more
    // (measured: SHOT 0.33, FPFH 0.63, SI 0.46).
    CHECK(r.first > 0.2);
  }

  SECTION("the pose read as p = R(q) p_scan + t (instead of R(q)^T) loses the ground truth") {
    Pose wa = f.a, wb = f.b;
    for (int k = 0; k < 3; ++k) wa.q[k] = -wa.q[k], wb.q[k] = -wb.q[k];  // inverse rotations
    WriteConf(f.dir / "wrong.conf", {{"synth_0.ply", wa}, {"synth_1.ply", wb}});
    REQUIRE(f.Run("wrong.conf", "", f.dir / "wrong.json") == 0);
    for (const auto& [d, r] : ReadJson(f.dir / "wrong.json")) {
      INFO(d << " AUC " << r.first << " over " << r.second << " correspondences");
      CHECK(r.second < 30);
      CHECK(r.first < 0.05);
    }
  }

  SECTION("a scan whose sensor is not on +z of its frame gets inconsistent normals: AUCs fall") {
    WriteConf(f.dir / "flip.conf", {{"synth_0.ply", f.a}, {"synthflip_1.ply", f.b_flipped}});
    REQUIRE(f.Run("flip.conf", "", f.dir / "flip.json") == 0);
    const auto flip = ReadJson(f.dir / "flip.json");
    REQUIRE(flip.size() == 3);
    for (const auto& [d, r] : flip) {
      INFO(d << " AUC " << r.first << " (consistent normals: " << good.at(d).first << ")");
      CHECK(r.second == 300);  // the same points and ground truth
      CHECK(r.first < 0.5 * good.at(d).first);
    }
    // (measured: SHOT 0, FPFH 0.02, SI 0.002.) Turning every scan's normals the same way is
    // harmless: a viewpoint on -z for both keeps the AUCs.
    REQUIRE(f.Run("synth.conf", "--viewpoint 0,0,-1000", f.dir / "flipped.json") == 0);
    for (const auto& [d, r] : ReadJson(f.dir / "flipped.json")) {
      INFO(d << " AUC " << r.first << " vs " << good.at(d).first);
      CHECK(r.first > 0.7 * good.at(d).first);
    }
  }

  SECTION("a missing scan name is an error") {
    const std::string cmd = std::string(PCL_SCAN_PAIRS_BIN) + " --conf " +
                            (f.dir / "synth.conf").string() + " --pairs 1:7 --quiet 2>/dev/null";
    CHECK(std::system(cmd.c_str()) != 0);
  }
}
