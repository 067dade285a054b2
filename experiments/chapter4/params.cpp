// Parameter schema of the chapter4 experiment, one binding for both directions (schema and job
// options). The keys, ranges, docs and defaults are those of the schema before the binder:
// `hribench list`, the canonical defaults and so every job hash depend on them, byte for byte.
#include <cmath>

#include "core/semantic/lifelong.h"
#include "core/semantic/pcl_segment.h"
#include "core/semantic/segment.h"
#include "core/semantic/voxel_map.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "experiments/chapter4/options.h"
#include "experiments/chapter4/tables.h"

namespace hribench::exp::ch4 {

namespace sem = hribench::semantic;

Chapter4Options::Chapter4Options() {
  setup.map.voxel_size = 0.1;
  setup.map.num_classes = sem::kNumClasses;
  setup.revisit_variant.move_prob = 0.3;
  setup.revisit_variant.remove_prob = 0.15;
  setup.revisit_variant.min_changes = 3;
  views.per_object = 8;
  bow.dictionary.seed = 1;
}

namespace {

template <typename E>
EnumNames<E> NamesOf(const std::vector<std::string>& names, E (*from)(const std::string&)) {
  EnumNames<E> out;
  for (const std::string& n : names) out.emplace_back(n, from(n));
  return out;
}

}  // namespace

void BindChapter4Options(ParamBinder& b, Chapter4Options* o) {
  Setup& s = o->setup;
  b.Int("dataset.seed", &s.home.seed, 0, 1e9, "layout seed of the synthetic test home");
  b.Int("dataset.appearance_seed", &s.appearance_seed, 0, 1e9, "colours of the test home");
  b.Int("dataset.frames", &s.tour.frames, 2, 100000, "frames of the tour (thesis 4.2.1: 531)");
  b.Real("dataset.fps", &s.tour.fps, 0.1, 100.0,
         "frame rate of the timestamps (s); the thesis's rate is not given");
  b.Real("dataset.image_scale", &o->image_scale, 0.25, 1.0,
         "Kinect image size and focal length scale (1: 640x480; 0.5: 320x240, the small profile)");
  b.Int("dataset.frame_step", &s.frame_step, 1, 1000,
        "every n-th frame of the tour is processed (1 = all, as the thesis)");
  b.Enum("params.segmenter", &s.segmenter, NamesOf(sem::SegmenterNames(), sem::SegmenterFromName),
         "sliding_window, region_growing, cpc (thesis 4.1.2) or detector (STAND-IN for YOLO)");
  b.Enum("params.labeller", &s.labeller, NamesOf(sem::LabellerNames(), sem::LabellerFromName),
         "bow_svm: dense SIFT + pyramid + exp-chi2 SVM (the system); oracle: UPPER BOUND");
  b.Real("params.sliding.central_fraction", &s.sliding.central_fraction, 0.05, 1.0,
         "part of each window whose points give the centroid (4.1.2.1)");
  b.Int("params.region.normal_k", &s.region.normal_k, 3, 1000, "normal neighbours");
  b.Int("params.region.neighbours", &s.region.neighbours, 3, 1000, "region growing neighbours");
  b.Real("params.region.smoothness_deg", &s.region.smoothness_deg, 0.1, 89.0,
         "deg, smoothness threshold");
  b.Real("params.region.curvature", &s.region.curvature, 1e-4, 100.0, "curvature threshold");
  b.Int("params.region.min_cluster", &s.region.min_cluster, 1, 1e7, "points");
  b.Real("params.cpc.voxel_resolution", &s.cpc.voxel_resolution, 1e-3, 1.0,
         "m, supervoxel voxel size");
  b.Real("params.cpc.seed_resolution", &s.cpc.seed_resolution, 1e-3, 2.0,
         "m, supervoxel seed spacing");
  b.Real("params.cpc.concavity_tolerance_deg", &s.cpc.concavity_tolerance_deg, 0.1, 90.0,
         "deg, LCCP/CPC concavity tolerance");
  b.Real("params.subimage.padding", &s.subimage.padding, 0.0, 1.0,
         "padding of 3D segments' sub-images (Fig. 4.4)");
  b.Int("params.subimage.min_side", &s.subimage.min_side, 1, 480,
        "px, smaller sub-images of 3D segments are discarded (4.1.2.2)");
  b.Int("params.subimage.min_points", &s.subimage.min_points, 1, 1e7, "points a 3D segment needs");
  b.Real("params.detector.max_recall", &s.detector.max_recall, 0.0, 1.0,
         "detector stand-in: detection probability of a large object");
  b.Real("params.detector.half_recall_pixels", &s.detector.half_recall_pixels, 1.0, 1e6,
         "detector stand-in: visible pixels at half of max_recall");
  b.Real("params.detector.box_jitter", &s.detector.box_jitter, 0.0, 1.0,
         "detector stand-in: box edge std dev (fraction of the box)");
  b.Real("params.detector.false_positives", &s.detector.false_positives, 0.0, 50.0,
         "detector stand-in: mean false boxes per frame");
  b.Real("params.oracle.confusion", &s.oracle.confusion, 0.0, 1.0,
         "oracle (upper bound): probability its top label is wrong");
  b.Real("params.map.voxel_size", &s.map.voxel_size, 0.01, 1.0,
         "m, bin edge of the semantic map (not given in the thesis)");
  b.Real("params.map.alpha", &s.map.alpha, 0.001, 1.0, "Eq. 4.3 learning rate");
  b.Real("params.map.p_meas", &s.map.p_meas, 0.13, 0.999,
         "log-odds baseline: probability that the observed top label is right");
  b.Real("params.lifelong.tau", &s.lifelong.tau, 0.01, 1e4,
         "s, short-term window (thesis 4.3.4: 2)");
  b.Int("params.lifelong.k", &s.lifelong.k, 1, 1000, "detections needed in tau (thesis: 3)");
  b.Real("params.lifelong.same_position", &s.lifelong.same_position, 0.01, 10.0,
         "m, 'approximately the same position' of the short-term check");
  b.Real("params.lifelong.thres", &s.lifelong.thres, 0.01, 10.0,
         "m, distance threshold of Eqs. 4.6/4.7");
  b.Real("params.lifelong.alpha", &s.lifelong.alpha, 0.001, 1.0,
         "Eq. 4.7 learning rate (thesis: 0.6)");
  b.Int("params.lifelong.top_m", &s.lifelong.top_m, 1, 7,
        "top labels of a segment taken as detections (M_i)");
  b.Int("params.search.trials", &s.trials, 0, 100000,
        "seeded active-search trials (static, moved, removed in turn)");
  b.Real("params.search.found_radius", &s.found_radius, 0.01, 10.0,
         "m, the robot finds the object at a visited place within this distance");
  b.Bool("params.revisit.enabled", &s.revisit,
         "second tour of the home with objects moved/removed (passive update)");
  b.Real("params.revisit.move_prob", &s.revisit_variant.move_prob, 0.0, 1.0,
         "probability a small object is moved before the second tour");
  b.Real("params.revisit.remove_prob", &s.revisit_variant.remove_prob, 0.0, 1.0,
         "probability a small object is removed before the second tour");
  b.Int("params.revisit.min_changes", &s.revisit_variant.min_changes, 0, 8, "changes at least");
  b.IntList("params.train.homes", &o->train_homes, 0, 1e9,
            "seeds of the homes whose rendered crops train the bow_svm labeller");
  b.Int("params.train.per_object", &o->views.per_object, 1, 1000, "views per object");
  b.Int("params.train.background", &o->views.background, 0, 10000, "'other' crops per room");
  b.Int("params.train.segment_frames", &o->train_segment_frames, 0, 100000,
        "0: train on rendered object views; n > 0: on the sub-images the job's segmenter cuts "
        "from n frames of each training home's tour (labelled by their majority instance)");
  b.Int("params.train.seed", &o->bow.dictionary.seed, 0, 1e9, "dictionary k-means seed");
  b.Int("params.bow.dictionary", &o->bow.dictionary.size, 2, 10000, "|D| visual words");
  b.Real("params.bow.svm_c", &o->bow.svm.c, 1e-4, 1e6, "C-SVC cost");
  b.Real("params.bow.temperature", &o->bow.temperature, 1e-3, 100.0,
         "softmax temperature over the SVM margins (the distribution replacing P_CNN)");
}

std::vector<ParamSpec> ParamSpecs() {
  Chapter4Options o;
  ParamBinder b;
  BindChapter4Options(b, &o);
  return b.Specs();
}

Chapter4Options Chapter4FromParams(const ParamMap& params, uint64_t job_seed, int threads) {
  Chapter4Options o;
  ParamBinder b;
  BindChapter4Options(b, &o);
  b.Apply(params);
  Setup& s = o.setup;
  s.tour.seed = s.home.seed;
  synth::PinholeCamera& cam = s.tour.kinect.camera;
  cam.width = static_cast<int>(std::lround(cam.width * o.image_scale));
  cam.height = static_cast<int>(std::lround(cam.height * o.image_scale));
  cam.fx *= o.image_scale;
  cam.fy *= o.image_scale;
  cam.cx = (cam.width - 1) / 2.0;
  cam.cy = (cam.height - 1) / 2.0;
  s.detector.seed = DeriveSeed(job_seed, "detector");
  s.oracle.seed = DeriveSeed(job_seed, "oracle");
  s.revisit_variant.seed = DeriveSeed(job_seed, "revisit");
  s.seed = job_seed;
  for (const std::string& e : {s.home.Check(), s.tour.Check(), s.sliding.Check(), s.region.Check(),
                               s.cpc.Check(), s.subimage.Check(), s.detector.Check(),
                               s.oracle.Check(), s.lifelong.Check(), s.revisit_variant.Check()})
    if (!e.empty()) throw ConfigError("params: " + e);
  o.bow.threads = threads;
  if (s.labeller == sem::LabellerKind::kBowSvm)
    if (auto e = o.bow.Check(); !e.empty()) throw ConfigError("params.bow: " + e);
  return o;
}

}  // namespace hribench::exp::ch4
