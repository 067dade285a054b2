// Baseline (issue 15): PCL 1.13's SampleConsensusPrerejective (Buch et al. 2013) on FPFH
// descriptors (33 floats) at given keypoints. Only pcl_prerejective.cpp includes PCL.
//
// Determinism: PCL draws its samples with the C library's rand(). Every call holds one process-
// wide mutex and calls srand(options.seed) first, so a call's result depends on its seed only
// (never on --jobs), provided nothing else in the process calls rand() concurrently (hribench's
// own code never does; the other PCL code it calls does not either).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/types.h"

namespace hribench::registration {

struct PrerejectiveOptions {
  int max_iterations = 20000;          // PCL setMaximumIterations
  int correspondence_randomness = 3;   // k nearest features to draw from (setCorrespondenceRandomness)
  double similarity_threshold = 0.9;   // polygonal edge similarity (setSimilarityThreshold)
  double inlier_distance = 0.0;        // setMaxCorrespondenceDistance, cloud units
  double inlier_fraction = 0.1;        // setInlierFraction: accepted if inliers >= this x model kps
  unsigned seed = 1;                   // srand() before align (see above)
  std::string Check() const;
};

struct PrerejectiveResult {
  bool ok = false;  // PCL hasConverged()
  Rigid3d T_view_model = Rigid3d::Identity();
  int inliers = 0;
  std::string message;
  std::string Summary() const;
};

// model/view: keypoint positions and their FPFH rows (33 floats each, row-major); rows whose
// `valid` flag is 0 are dropped before PCL sees them.
PrerejectiveResult FpfhPrerejective(const std::vector<Eigen::Vector3f>& model_points,
                                    const std::vector<float>& model_fpfh,
                                    const std::vector<uint8_t>& model_valid,
                                    const std::vector<Eigen::Vector3f>& view_points,
                                    const std::vector<float>& view_fpfh,
                                    const std::vector<uint8_t>& view_valid,
                                    const PrerejectiveOptions& options);

}  // namespace hribench::registration
