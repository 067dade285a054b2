// Multi-object tracking metrics on per-frame distance matrices:
//  - CLEAR-MOT (Bernardin & Stiefelhagen, "Evaluating Multiple Object Tracking Performance: The
//    CLEAR MOT Metrics", EURASIP JIVP 2008): correspondences of frame t-1 are kept while their
//    distance stays matchable, the rest are assigned by the Hungarian method; a mismatch (ID
//    switch) is a ground-truth object matched to a hypothesis other than the one it was last
//    matched to. MOTA = 1 - (misses + false positives + switches) / ground-truth objects; MOTP =
//    sum of the matched distances / number of matches (a distance: lower is better; metres for our
//    ground-plane positions). Counting follows py-motmetrics (num_matches excludes switches,
//    num_detections = matches + switches), whose published test cases the unit test reproduces.
//  - Identity metrics (Ristani et al., "Performance Measures and a Data Set for Multi-Target,
//    Multi-Camera Tracking", ECCV-W 2016): one global bipartite matching of ground-truth and
//    hypothesis trajectories maximising IDTP; IDF1 = 2 IDTP / (ground-truth + hypothesis
//    detections).
//  - HOTA (Luiten et al., "HOTA: A Higher Order Metric for Evaluating Multi-Object Tracking",
//    IJCV 2021), as TrackEval computes it: similarity S = max(0, 1 - d / hota_zero_distance), 19
//    thresholds alpha = 0.05..0.95, HOTA = mean over alpha of sqrt(DetA * AssA).
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace hribench::people {

struct MotMetricsOptions {
  // Pairs farther apart than this are not matchable for CLEAR-MOT and IDF1 (same unit as the
  // distances; metres in Chapter 7). +inf: only NaN entries are unmatchable (py-motmetrics style).
  double max_distance = 1e300;
  // HOTA similarity S = max(0, 1 - d / hota_zero_distance); <= 0 disables HOTA (reported NaN).
  double hota_zero_distance = 0.0;
  std::string Check() const;
};

struct MotSummary {
  int num_frames = 0;
  long num_objects = 0;      // ground-truth detections over all frames
  long num_predictions = 0;  // hypothesis detections over all frames
  long num_matches = 0;      // matched pairs that are not switches
  long num_switches = 0;     // identity switches (mismatches)
  long num_false_positives = 0;
  long num_misses = 0;
  long num_detections = 0;  // num_matches + num_switches
  double mota = 0.0;        // NaN when there are no ground-truth objects
  double motp = 0.0;        // mean matched distance; NaN without matches
  double precision = 0.0;   // num_detections / num_predictions
  double recall = 0.0;      // num_detections / num_objects
  long idtp = 0, idfp = 0, idfn = 0;
  double idp = 0.0, idr = 0.0, idf1 = 0.0;
  double hota = 0.0, deta = 0.0, assa = 0.0, loca = 0.0;  // NaN when HOTA is disabled
  std::string ToString() const;                           // one line
};

// Collects frames, then computes every metric. Ids are any ints (ground truth and hypotheses have
// separate id spaces); a frame's ids must be distinct.
class MotAccumulator {
 public:
  explicit MotAccumulator(MotMetricsOptions options = {});
  // dist[i][j]: distance of ground-truth object gt_ids[i] to hypothesis hyp_ids[j]; NaN = never
  // matchable. Returns a message (empty = ok) when the sizes disagree or ids repeat.
  std::string Update(const std::vector<int>& gt_ids, const std::vector<int>& hyp_ids,
                     const std::vector<std::vector<double>>& dist);
  MotSummary Compute() const;
  // Frames in which (gt id, hyp id) are both present and matchable: the counts IDF1 matches on.
  std::map<std::pair<int, int>, long> IdentityPairCounts() const;

 private:
  struct Frame {
    std::vector<int> gt, hyp;
    std::vector<std::vector<double>> dist;
  };
  bool Matchable(double d) const;
  MotMetricsOptions options_;
  std::vector<Frame> frames_;
};

}  // namespace hribench::people
