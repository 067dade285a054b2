#include "experiments/chapter8/segment.h"

#include <cmath>

#include "core/cloud/kdtree.h"
#include "core/registration/tabletop.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/table.h"

namespace hribench::exp::ch8 {
namespace {
const StageVersion kSegmentStage{"ch8_segment", "2"};
namespace reg = hribench::registration;
using Eigen::Vector3d;
using Eigen::Vector3f;
}  // namespace

SegmentedView SegmentInstance(JobContext& ctx, const cloud::BenchmarkScene& scene,
                              const std::string& scene_hash, const CloudRef& model,
                              const cloud::BenchmarkInstance& inst, double prior_offset_m,
                              uint64_t seed, float crop) {
  Vector3d centroid = Vector3d::Zero();
  for (const auto& p : model.points) centroid += p.cast<double>();
  centroid /= static_cast<double>(model.points.size());
  const Vector3d truth = inst.T_scene_model * centroid;
  const reg::TabletopOptions to;  // up = +z: tabletop scenes are in the robot's base frame
  Rng rng(seed);
  const double a = rng.Uniform(0.0, 2.0 * M_PI);
  const Vector3d h1 = to.up.unitOrthogonal(), h2 = to.up.cross(h1);
  const Vector3d prior = truth + prior_offset_m * (std::cos(a) * h1 + std::sin(a) * h2);
  StageSpec spec{kSegmentStage.name,
                 {{"prior", Value(StrCat(prior.transpose()))}, {"crop", Value(crop)}},
                 {scene_hash, model.hash, StrCat(inst.T_scene_model.matrix())},
                 kSegmentStage.version};
  const Artifact art = ctx.Stage(spec, [&] {
    const reg::TabletopResult r = reg::SegmentTabletop(scene.cloud.points, prior, to);
    std::string status = "ok";
    double on = 0;
    if (r.status != reg::TabletopStatus::kOk) {
      status = StrCat("segmentation ", reg::TabletopStatusName(r.status), ": ", r.why);
    } else {
      std::vector<Vector3f> placed;
      for (const auto& p : model.points)
        placed.push_back((inst.T_scene_model * p.cast<double>()).cast<float>());
      const cloud::KdTree tree(placed);
      size_t k = 0;
      for (int i : r.cluster) k += tree.AnyWithin(scene.cloud.points[i], crop);
      on = static_cast<double>(k) / static_cast<double>(r.cluster.size());
      if (on < 0.5)
        status = StrCat("wrong cluster: ", r.cluster.size(), " points, ", FormatReal(100.0 * on, 1),
                        "% on the object (of ", r.clusters, " clusters; plane at height ",
                        FormatReal(-r.plane.w(), 3), " m, ", r.plane_inliers, " inliers)");
    }
    Writer w;
    w.Vec(std::vector<char>(status.begin(), status.end()));
    w.Vec(r.cluster);
    w.Pod<double>(on);
    return StageOutput{std::move(w).str(), {r.seconds}};
  });
  Reader rd(art.data);
  SegmentedView v;
  const std::vector<char> st = rd.Vec<char>();
  v.status.assign(st.begin(), st.end());
  v.cluster = rd.Vec<int>();
  v.on_object = rd.Pod<double>();
  v.ok = v.status == "ok";
  v.seconds = art.timings.empty() ? 0 : art.timings[0];
  v.prior_error = (prior - truth).norm();
  return v;
}

}  // namespace hribench::exp::ch8
