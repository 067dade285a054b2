// Chapter 7's options (options.h).
#include "experiments/chapter7/options.h"

#include "core/util/error.h"

namespace hribench::exp::ch7 {

namespace pp = hribench::people;

void BindChapter7Options(ParamBinder& b, Chapter7Options* o) {
  pp::DetectorOptions& d = o->detector;
  b.RequiredStr("dataset.root", &o->root,
                "folder written by `hribench data inlida` (sequence_<k>/ inside)");
  b.Int("dataset.sequence", &o->sequence, 1, 6, "Table 7.1 sequence (1..6)");
  b.Choice("params.tracker", &o->tracker, pp::TrackerKindNames(),
           "nn: the thesis's nearest-neighbour tracker; kalman: CV Kalman + Hungarian baseline");
  b.Choice("params.clustering", &o->clustering, pp::ClusteringModeNames(),
           "ground2d: the thesis's ground-plane clustering; 3d: the ablation");
  b.Int("params.background_frames", &o->background_frames, 1, 100000,
        "agent-free scans that build the background model (the first N of background/)");
  b.Real("params.detector.voxel_size", &d.background.voxel_size, 0.01, 2.0,
         "m, background voxel edge");
  b.Int("params.detector.min_hits", &d.background.min_hits, 1, 100000,
        "background scans that must hit a voxel");
  b.Int("params.detector.dilation", &d.background.dilation, 0, 5,
        "voxels of margin around the background");
  b.Real("params.detector.outlier_radius", &d.outlier_radius, 0.01, 5.0,
         "m, outlier neighbourhood radius");
  b.Int("params.detector.outlier_min_neighbors", &d.outlier_min_neighbors, 0, 1000,
        "neighbours a foreground return needs to be kept");
  b.Real("params.detector.cluster_tolerance", &d.cluster_tolerance, 0.01, 5.0,
         "m, Euclidean clustering distance (thesis 7.2.1 step 2)");
  b.Int("params.detector.min_cluster_points", &d.min_cluster_points, 1, 1000000,
        "smallest cluster that is a detection");
  b.Int("params.detector.max_cluster_points", &d.max_cluster_points, 1, 10000000,
        "largest cluster that is a detection");
  b.Real("params.detector.robot_radius", &d.robot_radius, 0.0, 5.0,
         "m, clusters this close to the robot pose are the robot (thesis 7.2.1)");
  b.Real("params.nn.gate", &o->nn.gate, 0.01, 10.0,
         "m, nearest-neighbour distance threshold between consecutive frames");
  b.Int("params.nn.max_missed", &o->nn.max_missed, 0, 1000,
        "frames a nearest-neighbour track survives undetected");
  b.Real("params.kalman.accel_sigma", &o->kalman.accel_sigma, 0.001, 100.0,
         "m/s^2, CV model white-noise acceleration");
  b.Real("params.kalman.measurement_sigma", &o->kalman.measurement_sigma, 0.001, 10.0,
         "m, centroid noise");
  b.Real("params.kalman.gate", &o->kalman.gate, 0.01, 10.0, "m, predicted-to-detection gate");
  b.Int("params.kalman.min_hits", &o->kalman.min_hits, 1, 100, "hits for birth");
  b.Int("params.kalman.max_missed", &o->kalman.max_missed, 0, 1000, "misses for death");
  b.Real("params.eval.max_distance", &o->eval.max_distance, 0.01, 10.0,
         "m, a track is a match of a person within this ground-plane distance (CLEAR-MOT, IDF1)");
  b.Real("params.eval.hota_zero_distance", &o->eval.hota_zero_distance, 0.01, 10.0,
         "m, HOTA similarity max(0, 1 - d / this)");
  b.Int("params.eval.min_gt_points", &o->min_gt_points, 0, 100000,
        "people with fewer returns are not in the evaluated ground truth (not perceived)");
}

Chapter7Options BoundChapter7Options(const ParamMap& params) {
  Chapter7Options o;
  ParamBinder b;
  BindChapter7Options(b, &o);
  b.Apply(params);
  return o;
}

Chapter7Options Chapter7FromParams(const ParamMap& params) {
  Chapter7Options o = BoundChapter7Options(params);
  o.detector.clustering = pp::ParseClusteringMode(o.clustering);
  if (auto e = o.detector.Check(); !e.empty()) throw ConfigError("params.detector." + e);
  if (auto e = o.nn.Check(); !e.empty()) throw ConfigError("params." + e);
  if (auto e = o.kalman.Check(); !e.empty()) throw ConfigError("params." + e);
  return o;
}

}  // namespace hribench::exp::ch7
