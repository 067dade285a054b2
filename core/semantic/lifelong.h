// Lifelong object localisation (thesis 4.3, Fig. 4.9): instead of a map of the whole space, a list
// of possible positions per object of interest, answering "where did I last see that object?".
//
//  - Detection (Eq. 4.4): d = <l, c, p, t>: label, confidence, 3D position (segment centroid, world
//    frame), timestamp (s). Each labelled segment yields its top-M labels as detections.
//  - Short-term validation (4.3.1): the detections of the last tau seconds are kept; when the same
//    label has been detected k times within `same_position` metres of the new detection inside the
//    tau window, the position is valid and goes to the long-term list with the mean confidence of
//    those k detections. Decisions the thesis leaves open, taken here: the validated position is
//    the mean of those detections' positions, and they are consumed (removed from the short-term
//    memory), so the next validation of that place needs k new detections.
//  - Long-term predictions (4.3.2) per object O_j, L(O_j) = {<p, P(p)>}, initially empty. A
//    validated detection (p_i, c_i):
//      Eq. 4.5  <p_s, P(p_s)> = argmin over L(O_j) of ||p_i - p||
//      Eq. 4.6  ||p_i - p_s|| > thres:  L(O_j) = L(O_j) U {<p_i, c_i>}
//      Eq. 4.7  otherwise:  <p_s, P(p_s)> <- <alpha p_i + (1 - alpha) p_s, alpha c_i + (1 - alpha)
//      P(p_s)> Eq. 4.8  if the probabilities then sum to more than 1, every other entry s != i
//      becomes
//               P(p_s) <- (1 - P(p_i)) P(p_s) / sum_{k != i} P(p_k)
//    where i is the entry just added or updated.
//  - Active search (4.3.3): the robot visits the most probable position; if the object is not
//    there, that position's probability becomes zero and the others are updated with Eq. 4.8 (so
//    they sum to 1 again), giving the next candidate; when every position fails the robot falls
//    back to a passive search.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace hribench::semantic {

// Eq. 4.4.
struct ObjectDetection {
  int label = 0;                                       // semantic class index (classes.h)
  float confidence = 0;                                // c_{i,m}, probability of the label
  Eigen::Vector3f position = Eigen::Vector3f::Zero();  // p_i, world frame (m)
  double time = 0;                                     // t_i, seconds
};

struct LifelongOptions {
  double tau = 2.0;            // s, short-term window (thesis 4.3.4: tau = 2 s)
  int k = 3;                   // detections needed in the window (thesis 4.3.4: k = 3)
  double same_position = 0.3;  // m, "approximately the same position" of the short-term check
  double thres = 0.5;          // m, distance threshold of Eqs. 4.6/4.7 (not given in the thesis)
  double alpha = 0.6;          // learning rate of Eq. 4.7 (thesis 4.3.4: alpha = 0.6)
  int top_m = 1;               // M_i, top labels of a segment taken as detections (M_i < N)
  std::string Check() const;
};

// One entry of L(O_j).
struct PositionEntry {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  float probability = 0;
};

// L(O_j) of one object with Eqs. 4.5-4.8.
class PositionList {
 public:
  PositionList(double thres, double alpha) : thres_(thres), alpha_(alpha) {}
  // Integrates a validated detection (Eqs. 4.5-4.8). Returns the index of the entry added or
  // updated.
  size_t Add(const Eigen::Vector3f& p, float confidence);
  // Sets entry i to probability zero and redistributes with Eq. 4.8 (active search, 4.3.3).
  void Reject(size_t i);
  // Index of the most probable entry among those with probability > 0 and not in `skip` (ties:
  // lowest index); -1 if none.
  int Best(const std::vector<bool>& skip = {}) const;
  const std::vector<PositionEntry>& entries() const { return entries_; }
  size_t MemoryBytes() const { return entries_.capacity() * sizeof(PositionEntry); }

 private:
  void Renormalise(size_t i);  // Eq. 4.8 around entry i
  double thres_, alpha_;
  std::vector<PositionEntry> entries_;
};

// Short-term validation + long-term lists of every object of interest.
class LifelongLocaliser {
 public:
  // `objects`: the class indices tracked (others' detections are ignored). Throws on bad options.
  LifelongLocaliser(const LifelongOptions& options, const std::vector<int>& objects);

  // One detection (Eq. 4.4). Returns true when it completed a short-term validation and the
  // long-term list of its object was updated.
  bool Observe(const ObjectDetection& d);
  // The top-M labels of one labelled segment (distribution over classes) as detections.
  int ObserveSegment(const std::vector<float>& probs, const Eigen::Vector3f& centroid, double time);

  // L(O_j) of a tracked class (throws hribench::Error for an untracked one).
  const PositionList& List(int label) const;
  PositionList& MutableList(int label);
  const std::vector<int>& objects() const { return objects_; }
  size_t short_term_size() const { return short_term_.size(); }
  size_t validations() const { return validations_; }
  // Bytes held by the lists and the short-term memory (capacity), measured on the containers.
  size_t MemoryBytes() const;

 private:
  LifelongOptions options_;
  std::vector<int> objects_;
  std::vector<PositionList> lists_;
  std::deque<ObjectDetection> short_term_;
  size_t validations_ = 0;
};

// Active search (4.3.3) for one object: visits the list's positions by decreasing probability;
// `found(position)` tells whether the object is at a visited place. Each failure calls Reject
// (Eq. 4.8). The list is modified as the thesis describes.
struct ActiveSearchResult {
  bool found = false;
  int places_visited = 0;  // including the successful one
  int found_entry = -1;    // index of the entry where it was found
};
ActiveSearchResult ActiveSearch(PositionList* list,
                                const std::function<bool(const Eigen::Vector3f&)>& found);

}  // namespace hribench::semantic
