// A tiny dataset in the Stanford range-scan format, written by tests (the real scans may not be
// committed): a bumpy height field z = h(x, y) seen from above by NumScans() "scanners", each
// scan in its own frame (T_common_scan = [R(q)^T | t], the Stanford convention) with the scanner
// on the +z side of the surface in that frame, as ASCII range-grid PLYs with obj_info lines and a
// range_grid element, plus a .conf. Scans are sampled on jittered grids, so no two share points.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "core/cloud/stanford.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/rng.h"

namespace hribench::cloud::testing {

inline double StanfordTestHeight(double x, double y) {
  return 0.006 * std::sin(90.0 * x) * std::cos(70.0 * y) + 0.004 * std::sin(160.0 * x * y + 1.0);
}

inline int NumStanfordTestScans() { return 3; }

// Pose of scan k: a tilt of 12 degrees per scan about x, a small translation.
inline StanfordScanEntry StanfordTestPose(int k) {
  StanfordScanEntry e;
  e.file = StrCat("scan_", k * 12, ".ply");
  e.t = Eigen::Vector3d(0.001 * k, -0.002 * k, 0.0005 * k);
  // T_common_scan.linear() = R(q)^T: choose R(q)^T = rotation by +angle about x.
  const Eigen::Matrix3d Rt =
      Eigen::AngleAxisd(k * 12.0 * M_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  e.q = Eigen::Quaterniond(Eigen::Matrix3d(Rt.transpose()));
  return e;
}

// Writes the scans and `<dir>/test.conf`; `spacing` is the grid step (m) over a 0.1 m square.
inline void WriteStanfordTestData(const std::string& dir, double spacing = 0.0015,
                                  uint64_t seed = 3) {
  Rng rng(seed);
  std::string conf = "camera 0 0 0.5 0 0 0 1\n";
  for (int k = 0; k < NumStanfordTestScans(); ++k) {
    const StanfordScanEntry e = StanfordTestPose(k);
    const Rigid3d T_common_scan = StanfordPose(e);
    const Rigid3d T_scan_common = T_common_scan.inverse();
    const int n = static_cast<int>(0.1 / spacing);
    std::vector<Eigen::Vector3f> pts;
    std::string grid;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const double x = -0.05 + (c + rng.Uniform(0.2, 0.8)) * spacing;
        const double y = -0.05 + (r + rng.Uniform(0.2, 0.8)) * spacing;
        const Eigen::Vector3d p(x, y, StanfordTestHeight(x, y));
        grid += StrCat("1 ", pts.size(), "\n");
        pts.push_back((T_scan_common * p).cast<float>());
      }
    std::string ply =
        StrCat("ply\nformat ascii 1.0\nobj_info is_cyberware_data 1\nobj_info num_cols ", n,
               "\nobj_info num_rows ", n, "\nelement vertex ", pts.size(),
               "\nproperty float x\nproperty float y\nproperty float z\n"
               "element range_grid ",
               n * n, "\nproperty list uchar int vertex_indices\nend_header\n");
    for (const auto& p : pts) ply += StrCat(p.x(), " ", p.y(), " ", p.z(), "\n");
    ply += grid;
    WriteFileAtomic(dir + "/" + e.file, ply);
    const Eigen::Quaterniond& q = e.q;
    conf += StrCat("bmesh ", e.file, " ", e.t.x(), " ", e.t.y(), " ", e.t.z(), " ", q.x(), " ",
                   q.y(), " ", q.z(), " ", q.w(), "\n");
  }
  WriteFileAtomic(dir + "/test.conf", conf);
}

}  // namespace hribench::cloud::testing
