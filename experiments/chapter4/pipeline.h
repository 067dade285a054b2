// The Chapter 4 pipeline of one job (thesis 4.1-4.3), on the synthetic home: render the tour,
// segment every frame, label every sub-image, fuse into the voxel maps (Eq. 4.3 and the two
// baselines on the same observations) and the lifelong lists (Eqs. 4.4-4.8), then evaluate against
// the ground truth. Plain structs in, plain structs out; YAML stays in chapter4.cpp.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/semantic/classes.h"
#include "core/semantic/labeller.h"
#include "core/semantic/lifelong.h"
#include "core/semantic/pcl_segment.h"
#include "core/semantic/segment.h"
#include "core/semantic/voxel_map.h"
#include "core/synth/home.h"

namespace hribench::exp::ch4 {

constexpr int kRules = 3;  // thesis, log_odds, counting (UpdateRule order)

struct Setup {
  synth::HomeOptions home;
  uint64_t appearance_seed = 1;
  synth::TourOptions tour;
  int frame_step = 1;  // every frame_step-th frame of the tour is processed
  semantic::SegmenterKind segmenter = semantic::SegmenterKind::kSlidingWindow;
  semantic::SlidingWindowOptions sliding;
  semantic::RegionGrowingOptions region;
  semantic::CpcOptions cpc;
  semantic::SubimageOptions subimage;
  semantic::DetectorStandInOptions detector;
  semantic::LabellerKind labeller = semantic::LabellerKind::kBowSvm;
  semantic::OracleOptions oracle;
  semantic::VoxelMapOptions map;  // bounds set from the home; rule ignored (all three run)
  semantic::LifelongOptions lifelong;
  double found_radius = 0.5;  // m, active search: the object is "at" a visited place
  int trials = 30;            // seeded active-search trials (static / moved / removed)
  bool revisit = true;        // second tour of a changed home (passive update)
  synth::HomeVariant revisit_variant;
  uint64_t seed = 1;
};

// One labelled segment, in the world frame.
struct Observation {
  int frame = 0;
  double time = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  std::vector<int64_t> bins;  // map bins it updates
  std::vector<float> probs;   // over semantic::kNumClasses
  int truth_class = 0;        // class of the majority instance (other for background)
  int truth_instance = -1;
};

struct TourStats {
  int frames = 0;
  size_t subimages = 0;
  double render_s = 0, segment_s = 0, predict_s = 0;  // sums over frames
};

// Segments one rendered frame with setup.segmenter (the detector stand-in reads `instance`).
std::vector<semantic::Segment> SegmentFrame(const PointCloud& cloud,
                                            const std::vector<int16_t>& instance,
                                            const Setup& setup, const std::vector<bool>& detectable,
                                            uint64_t seed);

// Segment-like training crops: every processed frame (`frames` of them, evenly spaced over the
// tour) of `scene`'s tour is segmented with setup.segmenter, and each sub-image is cut out and
// labelled with the class of its majority instance (background: other). 'other' crops are kept
// at most as many as the object crops (every n-th, deterministic).
void SegmentCrops(const synth::HomeScene& scene, const Setup& setup, int frames, uint64_t seed,
                  int threads, std::vector<ImageU8>* crops, std::vector<int>* labels);

// Renders and processes the tour over `scene`: frames are rendered, segmented and labelled
// `threads` at a time, and `sink` receives each frame's observations in frame order (so the
// map and list updates, done by the sink, do not depend on `threads`). `time_offset` is added to
// the timestamps.
void RunTour(const synth::HomeScene& scene, const Setup& setup, const semantic::BowSvmLabeller* bow,
             const semantic::SemanticVoxelMap& grid, double time_offset, uint64_t tour_seed,
             int threads, TourStats* stats,
             const std::function<void(const std::vector<Observation>&)>& sink);

// Voxel map quality of one map against the scene's ground truth.
struct MapQuality {
  std::array<int64_t, semantic::kNumClasses> tp{}, fp{}, fn{}, gt{}, predicted{};
  int64_t false_object_voxels = 0;  // object class predicted where the truth is free or other
  int64_t observed = 0;             // bins updated at least once
  // confusion[g][p]: g in classes + free (kNumClasses), p in classes + unobserved.
  std::vector<std::vector<int64_t>> confusion;
};
// Ground-truth class per bin: the class with most surface samples (objects and shell, 1 cm
// spacing; shell = other), -1 free.
std::vector<int8_t> TruthBins(const synth::HomeScene& scene, const semantic::SemanticVoxelMap& m);
MapQuality EvaluateMap(const semantic::SemanticVoxelMap& map, const std::vector<int8_t>& truth);

// Lifelong localisation of one tracked class against the scene's present instances.
struct LocalisationQuality {
  int cls = 0;
  int entries = 0;
  int instances = 0;
  double top1_error = -1;  // m, best entry to the nearest present instance (-1: empty list)
  double mean_rank = 0;    // over instances found in the list (1 = most probable)
  int not_in_list = 0;     // instances with no entry within found_radius
  // "later-visited rooms get higher probability": pairs of instances in rooms with different last
  // visits, both in the list: how often the later room's entry is more probable.
  int later_higher = 0, later_lower = 0;
};
LocalisationQuality EvaluateLocalisation(const semantic::PositionList& list, int cls,
                                         const synth::HomeScene& scene,
                                         const std::vector<int>& room_last_visit,
                                         double found_radius);

// Active search trials on copies of the lists (4.3.3).
struct SearchTrial {
  int kind = 0;  // 0 static, 1 moved, 2 removed
  int cls = 0;
  int object = -1;
  bool found = false;
  int places_visited = 0;
  int list_size = 0;
};
std::vector<SearchTrial> RunSearchTrials(const semantic::LifelongLocaliser& loc,
                                         const synth::HomeLayout& layout, const Setup& setup);

}  // namespace hribench::exp::ch4
