// Moving-least-squares smoothing of a point set through PCL (pcl::MovingLeastSquares): used to
// turn scans merged in a common frame (whose registration residual leaves a layered shell about
// one scan spacing thick) into one smooth surface, as a reconstruction (VRIP, Poisson) would.
// Only pcl_mls.cpp includes PCL.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace hribench::features3d {

struct MlsOptions {
  double radius = 0.0;  // neighbourhood of the local polynomial fit, cloud units (> 0)
  int polynomial_order = 2;
};

struct MlsResult {
  std::vector<Eigen::Vector3f> points;   // the projected query points
  std::vector<Eigen::Vector3f> normals;  // the fitted surface's normals, oriented like `reference`
  std::vector<int> source;               // for each output, the index into `points` it came from
};

// Projects points[queries[i]] onto the local polynomial surface fitted to `points` (all of
// them are the search surface). Queries PCL cannot fit (too few neighbours) are dropped, so
// `source` says which survived. Normals are flipped to agree with reference_normals[queries[i]].
// One thread; deterministic.
MlsResult MlsProject(const std::vector<Eigen::Vector3f>& points,
                     const std::vector<Eigen::Vector3f>& reference_normals,
                     const std::vector<int>& queries, const MlsOptions& options);

}  // namespace hribench::features3d
