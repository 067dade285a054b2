// The Stanford 3D Scanning Repository's range-scan format (issue 12): a `.conf` file that places
// range images (ASCII or binary PLY with `obj_info` lines, vertices and a `range_grid` element,
// no faces; io.h reads them) in one common frame.
//
//   camera tx ty tz qx qy qz qw          viewer camera of the scanalyze session (ignored)
//   mesh   NAME tx ty tz qx qy qz qw     pose of a reconstruction NAME (ignored by the loader)
//   bmesh  FILE tx ty tz qx qy qz qw     one range image FILE (relative to the .conf's folder)
//
// Pose convention, measured on the data (docs/datasets.md, ../shared/notes/measured-facts.md):
// with q read as (qx, qy, qz, qw), a scan point p goes into the common frame as
//   p_common = R(q)^T p + t,   i.e. T_common_scan = [R(q)^T | t].
// With R(q) instead of R(q)^T the median scan-to-scan distance of overlapping neighbours is tens
// of millimetres instead of about 0.5 mm (bunny, dragon). StanfordPoseConvention::kRotationAsIs
// is offered for data written the other way.
//
// Sensor: a scan's points are in the scanner's frame; the Cyberware range images look along the
// scan frame's z axis, the scanner on the +z side of the surface, far away (an orthographic-like
// view). Normals of a scan are oriented towards `kStanfordScanViewpoint` in the scan frame
// (measured: docs/datasets.md gives the normal agreement of scan pairs under each candidate).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/types.h"

namespace hribench::cloud {

enum class StanfordPoseConvention {
  kTransposed,    // p_common = R(q)^T p + t (what the Stanford data fit)
  kRotationAsIs,  // p_common = R(q) p + t
};

struct StanfordScanEntry {
  std::string file;  // as written in the .conf (relative to its folder)
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // (qx, qy, qz, qw) as written
  int line = 0;                                           // line in the .conf
};

struct StanfordConf {
  std::vector<StanfordScanEntry> scans;   // bmesh lines, in file order
  std::vector<StanfordScanEntry> meshes;  // mesh lines (file = NAME)
};

// Parses a .conf. Unknown keywords are an error naming the line; `camera` is accepted and
// ignored. Quaternions must have a finite, non-zero norm (normalised on read).
StanfordConf ParseStanfordConf(std::string_view text, const std::string& label);

// T_common_scan of an entry under the convention.
Rigid3d StanfordPose(const StanfordScanEntry& e,
                     StanfordPoseConvention c = StanfordPoseConvention::kTransposed);

// Where the scanner is, in a scan's own frame, for orienting normals (see the top of the file).
inline Eigen::Vector3f StanfordScanViewpoint() { return Eigen::Vector3f(0.f, 0.f, 1.0e3f); }

}  // namespace hribench::cloud
