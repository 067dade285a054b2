// `hribench bench people-clustering` (issue 17): on the frames of sequence 4 of the simulated
// InLiDa data (people close to the sensor, where clustering dominated the pipeline), the
// clustering of the thesis (ground plane) and of the 3D ablation with EuclideanClusters against
// EuclideanClustersReference (the algorithm it replaced) on the same points, in the same run, and
// the whole per-frame pipeline (background + outliers + clustering + nearest-neighbour tracking)
// as a share of the 100 ms VLP-16 period. Reads data/inlida/sequence_4 (the full data,
// `hribench data inlida --config configs/datasets/inlida.yaml`), else data/inlida-small's
// (the figure `full_data` says which; stderr names the folder). Throws if the two clusterings of
// any frame differ.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/cloud/io.h"
#include "core/people/detection.h"
#include "core/people/tracking.h"
#include "core/synth/inlida.h"
#include "core/util/error.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
namespace pp = hribench::people;

std::vector<Eigen::Vector3f> ToWorldPoints(const PointCloud& c, const Eigen::Matrix4d& T) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(c.points.size());
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  for (const auto& p : c.points) out.push_back(R * p + t);
  return out;
}

void PeopleClusteringBench(BenchContext& ctx) {
  std::string dir = ResolveDataPath("data/inlida/sequence_4");
  bool full = true;
  if (!fs::exists(fs::path(dir) / "sequence.json")) {
    dir = ResolveDataPath("data/inlida-small/sequence_4");
    full = false;
    if (!fs::exists(fs::path(dir) / "sequence.json"))
      throw Error(
          "bench people-clustering: neither data/inlida/sequence_4 nor "
          "data/inlida-small/sequence_4 exists (hribench data inlida --config "
          "configs/datasets/inlida.yaml)");
  }
  std::fprintf(stderr, "people-clustering: %s (%s)\n", dir.c_str(),
               full ? "full data" : "small data: data/inlida absent");
  const synth::InlidaSequence seq = synth::ReadInlidaSequence(dir);
  // The struct defaults, which are the chapter's (`hribench list`: params.detector.*, nn.*).
  pp::DetectorOptions det;
  const pp::NearestNeighbourOptions nn;

  // The background of configs/chapter7.yaml's 20 agent-free frames (fewer if the data has fewer).
  const int bg_frames = std::min(20, seq.background_frames);
  pp::BackgroundModel bg(det.background);
  for (int k = 0; k < bg_frames; ++k)
    bg.AddFrame(ToWorldPoints(cloud::ReadPcd(seq.BackgroundPath(k)).cloud, seq.T_world_sensor));
  bg.Build();
  const int frames = ctx.quick ? std::min(seq.frames, 200) : seq.frames;
  pp::NearestNeighbourTracker tracker(nn);
  double pipe_ms = 0, bg_ms = 0, out_ms = 0, cl_ms = 0, track_ms = 0, worst_ms = 0;
  double old2 = 0, new2 = 0, old3 = 0, new3 = 0;
  long long kept_points = 0;
  for (int f = 0; f < frames; ++f) {
    const auto pts = ToWorldPoints(cloud::ReadPcd(seq.FramePath(f)).cloud, seq.T_world_sensor);
    Eigen::Vector2d robot;
    const Eigen::Vector2d* rp = nullptr;
    for (const auto& g : seq.gt[f])
      if (g.id == 0) rp = &(robot = g.ground);
    det.clustering = pp::ClusteringMode::kGround2D;
    const pp::DetectionResult r = pp::DetectPeople(pts, bg, det, rp);
    Timer t;
    std::vector<Eigen::Vector2d> dets;
    for (const auto& d : r.detections) dets.push_back(d.position);
    tracker.Step(dets);
    const double tr = t.Millis();
    const double frame_ms = r.background_ms + r.outlier_ms + r.clustering_ms + tr;
    pipe_ms += frame_ms;
    worst_ms = std::max(worst_ms, frame_ms);
    bg_ms += r.background_ms;
    out_ms += r.outlier_ms;
    cl_ms += r.clustering_ms;
    track_ms += tr;
    // The points the clustering saw (untimed run with a trace): foreground returns not outliers.
    pp::DetectionTrace trace;
    pp::DetectPeople(pts, bg, det, rp, &trace);
    std::vector<Eigen::Vector3f> kept;
    for (size_t i = 0; i < trace.foreground.size(); ++i)
      if (trace.cluster_of[i] >= 0) kept.push_back(trace.foreground[i]);
    kept_points += static_cast<long long>(kept.size());
    for (bool use_z : {false, true}) {
      t.Restart();
      const auto a = pp::EuclideanClustersReference(kept, det.cluster_tolerance, use_z);
      const double ta = t.Millis();
      t.Restart();
      const auto b = pp::EuclideanClusters(kept, det.cluster_tolerance, use_z);
      const double tb = t.Millis();
      if (a != b)
        throw Error(StrCat("bench people-clustering: frame ", f, " (", use_z ? "3d" : "ground2d",
                           "): EuclideanClusters differs from the reference"));
      (use_z ? old3 : old2) += ta;
      (use_z ? new3 : new2) += tb;
    }
  }
  const double n = frames;
  ctx.Report("full_data", full ? 1 : 0, "1 = data/inlida, 0 = data/inlida-small");
  ctx.Report("frames", n, "frames of sequence 4");
  ctx.Report("clustered_points_per_frame", kept_points / n, "points");
  ctx.Report("ground2d_reference_ms_per_frame", old2 / n, "ms");
  ctx.Report("ground2d_new_ms_per_frame", new2 / n, "ms");
  ctx.Report("ground2d_speedup", old2 / new2, "x (reference / new)");
  ctx.Report("3d_reference_ms_per_frame", old3 / n, "ms");
  ctx.Report("3d_new_ms_per_frame", new3 / n, "ms");
  ctx.Report("3d_speedup", old3 / new3, "x (reference / new)");
  ctx.Report("pipeline_background_ms_per_frame", bg_ms / n, "ms");
  ctx.Report("pipeline_outliers_ms_per_frame", out_ms / n, "ms");
  ctx.Report("pipeline_clustering_ms_per_frame", cl_ms / n, "ms (ground2d, new, + detections)");
  ctx.Report("pipeline_tracking_ms_per_frame", track_ms / n, "ms (nearest neighbour)");
  ctx.Report("pipeline_ms_per_frame", pipe_ms / n, "ms");
  ctx.Report("pipeline_worst_frame_ms", worst_ms, "ms");
  ctx.Report("pipeline_period_share", pipe_ms / n / 100.0, "x of the 100 ms period");
  ctx.Report("pipeline_target_ratio", pipe_ms / n / 10.0, "x of the 10 ms target");
}

HRIBENCH_REGISTER(RegisterBench(
    {"people-clustering",
     "people clustering on sequence 4: new vs reference algorithm, pipeline ms/frame (issue 17)",
     PeopleClusteringBench}));

}  // namespace
}  // namespace hribench::exp
