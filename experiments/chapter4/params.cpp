// Parameter schema of the chapter4 experiment (defaults from the option structs of core/).
#include "core/semantic/labeller.h"
#include "core/semantic/lifelong.h"
#include "core/semantic/pcl_segment.h"
#include "core/semantic/segment.h"
#include "core/semantic/voxel_map.h"
#include "experiments/chapter4/tables.h"

namespace hribench::exp::ch4 {

namespace sem = hribench::semantic;

std::vector<ParamSpec> ParamSpecs() {
  std::vector<ParamSpec> s;
  const auto add = [&](const char* key, ParamType t, Value def, std::optional<double> lo,
                       std::optional<double> hi, const char* doc,
                       std::vector<std::string> choices = {}) {
    ParamSpec p;
    p.key = key;
    p.type = t;
    p.default_value = std::move(def);
    p.min = lo;
    p.max = hi;
    p.doc = doc;
    p.choices = std::move(choices);
    s.push_back(std::move(p));
  };
  using L = Value::List;
  const sem::RegionGrowingOptions rg;
  const sem::CpcOptions cpc;
  const sem::SubimageOptions sub;
  const sem::DetectorStandInOptions det;
  const sem::LifelongOptions ll;
  add("dataset.seed", ParamType::kInt, Value(1), 0, 1e9, "layout seed of the synthetic test home");
  add("dataset.appearance_seed", ParamType::kInt, Value(1), 0, 1e9, "colours of the test home");
  add("dataset.frames", ParamType::kInt, Value(531), 2, 100000,
      "frames of the tour (thesis 4.2.1: 531)");
  add("dataset.fps", ParamType::kReal, Value(3.0), 0.1, 100.0,
      "frame rate of the timestamps (s); the thesis's rate is not given");
  add("dataset.image_scale", ParamType::kReal, Value(1.0), 0.25, 1.0,
      "Kinect image size and focal length scale (1: 640x480; 0.5: 320x240, the small profile)");
  add("dataset.frame_step", ParamType::kInt, Value(1), 1, 1000,
      "every n-th frame of the tour is processed (1 = all, as the thesis)");
  add("params.segmenter", ParamType::kEnum, Value("sliding_window"), {}, {},
      "sliding_window, region_growing, cpc (thesis 4.1.2) or detector (STAND-IN for YOLO)",
      sem::SegmenterNames());
  add("params.labeller", ParamType::kEnum, Value("bow_svm"), {}, {},
      "bow_svm: dense SIFT + pyramid + exp-chi2 SVM (the system); oracle: UPPER BOUND",
      sem::LabellerNames());
  add("params.sliding.central_fraction", ParamType::kReal, Value(0.5), 0.05, 1.0,
      "part of each window whose points give the centroid (4.1.2.1)");
  add("params.region.normal_k", ParamType::kInt, Value(rg.normal_k), 3, 1000, "normal neighbours");
  add("params.region.neighbours", ParamType::kInt, Value(rg.neighbours), 3, 1000,
      "region growing neighbours");
  add("params.region.smoothness_deg", ParamType::kReal, Value(rg.smoothness_deg), 0.1, 89.0,
      "deg, smoothness threshold");
  add("params.region.curvature", ParamType::kReal, Value(rg.curvature), 1e-4, 100.0,
      "curvature threshold");
  add("params.region.min_cluster", ParamType::kInt, Value(rg.min_cluster), 1, 1e7, "points");
  add("params.cpc.voxel_resolution", ParamType::kReal, Value(cpc.voxel_resolution), 1e-3, 1.0,
      "m, supervoxel voxel size");
  add("params.cpc.seed_resolution", ParamType::kReal, Value(cpc.seed_resolution), 1e-3, 2.0,
      "m, supervoxel seed spacing");
  add("params.cpc.concavity_tolerance_deg", ParamType::kReal, Value(cpc.concavity_tolerance_deg),
      0.1, 90.0, "deg, LCCP/CPC concavity tolerance");
  add("params.subimage.padding", ParamType::kReal, Value(sub.padding), 0.0, 1.0,
      "padding of 3D segments' sub-images (Fig. 4.4)");
  add("params.subimage.min_side", ParamType::kInt, Value(sub.min_side), 1, 480,
      "px, smaller sub-images of 3D segments are discarded (4.1.2.2)");
  add("params.subimage.min_points", ParamType::kInt, Value(sub.min_points), 1, 1e7,
      "points a 3D segment needs");
  add("params.detector.max_recall", ParamType::kReal, Value(det.max_recall), 0.0, 1.0,
      "detector stand-in: detection probability of a large object");
  add("params.detector.half_recall_pixels", ParamType::kReal, Value(det.half_recall_pixels), 1.0,
      1e6, "detector stand-in: visible pixels at half of max_recall");
  add("params.detector.box_jitter", ParamType::kReal, Value(det.box_jitter), 0.0, 1.0,
      "detector stand-in: box edge std dev (fraction of the box)");
  add("params.detector.false_positives", ParamType::kReal, Value(det.false_positives), 0.0, 50.0,
      "detector stand-in: mean false boxes per frame");
  add("params.oracle.confusion", ParamType::kReal, Value(0.2), 0.0, 1.0,
      "oracle (upper bound): probability its top label is wrong");
  add("params.map.voxel_size", ParamType::kReal, Value(0.1), 0.01, 1.0,
      "m, bin edge of the semantic map (not given in the thesis)");
  add("params.map.alpha", ParamType::kReal, Value(0.6), 0.001, 1.0, "Eq. 4.3 learning rate");
  add("params.map.p_meas", ParamType::kReal, Value(0.8), 0.13, 0.999,
      "log-odds baseline: probability that the observed top label is right");
  add("params.lifelong.tau", ParamType::kReal, Value(ll.tau), 0.01, 1e4,
      "s, short-term window (thesis 4.3.4: 2)");
  add("params.lifelong.k", ParamType::kInt, Value(ll.k), 1, 1000,
      "detections needed in tau (thesis: 3)");
  add("params.lifelong.same_position", ParamType::kReal, Value(ll.same_position), 0.01, 10.0,
      "m, 'approximately the same position' of the short-term check");
  add("params.lifelong.thres", ParamType::kReal, Value(ll.thres), 0.01, 10.0,
      "m, distance threshold of Eqs. 4.6/4.7");
  add("params.lifelong.alpha", ParamType::kReal, Value(ll.alpha), 0.001, 1.0,
      "Eq. 4.7 learning rate (thesis: 0.6)");
  add("params.lifelong.top_m", ParamType::kInt, Value(ll.top_m), 1, 7,
      "top labels of a segment taken as detections (M_i)");
  add("params.search.trials", ParamType::kInt, Value(30), 0, 100000,
      "seeded active-search trials (static, moved, removed in turn)");
  add("params.search.found_radius", ParamType::kReal, Value(0.5), 0.01, 10.0,
      "m, the robot finds the object at a visited place within this distance");
  add("params.revisit.enabled", ParamType::kBool, Value(true), {}, {},
      "second tour of the home with objects moved/removed (passive update)");
  add("params.revisit.move_prob", ParamType::kReal, Value(0.3), 0.0, 1.0,
      "probability a small object is moved before the second tour");
  add("params.revisit.remove_prob", ParamType::kReal, Value(0.15), 0.0, 1.0,
      "probability a small object is removed before the second tour");
  add("params.revisit.min_changes", ParamType::kInt, Value(3), 0, 8, "changes at least");
  add("params.train.homes", ParamType::kIntList, Value(L{101, 102, 103}), 0, 1e9,
      "seeds of the homes whose rendered crops train the bow_svm labeller");
  add("params.train.per_object", ParamType::kInt, Value(8), 1, 1000, "views per object");
  add("params.train.background", ParamType::kInt, Value(20), 0, 10000, "'other' crops per room");
  add("params.train.seed", ParamType::kInt, Value(1), 0, 1e9, "dictionary k-means seed");
  add("params.bow.dictionary", ParamType::kInt, Value(100), 2, 10000, "|D| visual words");
  add("params.bow.svm_c", ParamType::kReal, Value(10.0), 1e-4, 1e6, "C-SVC cost");
  add("params.bow.temperature", ParamType::kReal, Value(0.5), 1e-3, 100.0,
      "softmax temperature over the SVM margins (the distribution replacing P_CNN)");
  return s;
}

}  // namespace hribench::exp::ch4
