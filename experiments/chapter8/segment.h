// params.view = segmented (thesis 8.2.2.2): the object's view is the cluster that the tabletop
// segmentation (core/registration/tabletop.h: plane RANSAC, points on/below it removed, 2.4 x 2.4
// x 1.5 m crop, Euclidean clusters, the one nearest the prediction) picks in the whole scene. The
// prediction is the ground-truth position of the model (its placed centroid) moved by
// params.prior_offset_m in a seeded random horizontal direction (the thesis's prediction comes
// from Chapter 4's object localisation; this stands in for its error). A cached stage, shared by
// every method and refinement of a run.
#pragma once

#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "experiments/chapter8/stages.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch8 {

struct SegmentedView {
  bool ok = false;     // a cluster was found and it is the instance's
  std::string status;  // "ok", or why not ("segmentation no_plane: ...", "wrong cluster: ...")
  std::vector<int> cluster;  // indices into the scene's points
  double seconds = 0;        // segmentation wall time (of the stage's computation)
  double prior_error = 0;    // m, prediction to the ground-truth position
  double on_object = 0;      // fraction of the cluster's points within `crop` of the placed model
};

// `scene_hash`: CloudHash of the scene's points. `crop`: oracle distance that decides whether a
// cluster point belongs to the object (scene units). `seed` draws the prior's direction.
SegmentedView SegmentInstance(JobContext& ctx, const cloud::BenchmarkScene& scene,
                              const std::string& scene_hash, const CloudRef& model,
                              const cloud::BenchmarkInstance& inst, double prior_offset_m,
                              uint64_t seed, float crop);

}  // namespace hribench::exp::ch8
