// Chapter 7's options, bound once to the config keys (experiments/harness/params.h): the defaults
// are those of core/people's option structs, except where the experiment sets its own, and
// `hribench list`'s chapter7 schema is read off BindChapter7Options.
#pragma once

#include <string>

#include "core/people/detection.h"
#include "core/people/mot_metrics.h"
#include "core/people/tracking.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch7 {

inline constexpr const char* kSimulated =
    "SIMULATED data: VLP-16 scans ray cast by `hribench data inlida` (the real InLiDa is not "
    "available).";

// The options of a job.
struct Chapter7Options {
  std::string root;  // required
  int sequence = 1;
  std::string tracker = "nn";
  std::string clustering = "ground2d";  // detector.clustering is set from it
  int background_frames = 10;
  people::DetectorOptions detector;
  people::NearestNeighbourOptions nn;
  people::KalmanOptions kalman;
  people::MotMetricsOptions eval{0.5, 1.0};  // max_distance, hota_zero_distance
  int min_gt_points = 1;
};

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter7Options(ParamBinder& b, Chapter7Options* o);

// The bound values of a job's resolved parameters (what aggregation reads of a job).
Chapter7Options BoundChapter7Options(const ParamMap& params);

// The options of a job's resolved parameters, checked. Throws ConfigError naming the key.
Chapter7Options Chapter7FromParams(const ParamMap& params);

}  // namespace hribench::exp::ch7
