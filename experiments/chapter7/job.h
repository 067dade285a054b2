// One job of the chapter7 experiment = one (sequence, tracker, clustering) of the simulated
// InLiDa-like data (thesis 7.2.1). The detection stage (background model from the sequence's
// agent-free scans, background removal, outliers, ground-plane or 3D clustering, robot exclusion)
// is cached and shared by both trackers; then the thesis's nearest-neighbour tracker or the
// constant-velocity Kalman + Hungarian baseline; then CLEAR-MOT, IDF1 and HOTA against the
// per-frame ground truth (people with at least eval.min_gt_points returns; the robot, id 0, is not
// a person). A frame that cannot be read (corrupt or truncated PCD) is an error naming the file in
// the job's log and results; the other frames' results are kept. Timings go to the timing table
// only (measured, not byte-identical).
#pragma once

#include <nlohmann/json.hpp>

#include "experiments/harness/experiment.h"

namespace hribench::exp::ch7 {

// The job's result: Table 7.1's statistics of the sequence's ground truth, the tracking and
// detection metrics, bird's-eye data for the figures and the per-frame stage times (ms).
nlohmann::json RunChapter7Job(JobContext& ctx);

}  // namespace hribench::exp::ch7
