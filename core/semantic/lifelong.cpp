#include "core/semantic/lifelong.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace hribench::semantic {

std::string LifelongOptions::Check() const {
  if (!(tau > 0)) return "tau: expected > 0 (s)";
  if (k < 1) return "k: expected >= 1";
  if (!(same_position > 0)) return "same_position: expected > 0 (m)";
  if (!(thres > 0)) return "thres: expected > 0 (m)";
  if (!(alpha > 0 && alpha <= 1)) return "alpha: expected in (0, 1]";
  if (top_m < 1) return "top_m: expected >= 1";
  return "";
}

size_t PositionList::Add(const Eigen::Vector3f& p, float c) {
  // Eq. 4.5: nearest stored position.
  size_t s = entries_.size();
  float best = 0;
  for (size_t j = 0; j < entries_.size(); ++j) {
    const float d = (p - entries_[j].position).norm();
    if (s == entries_.size() || d < best) {
      best = d;
      s = j;
    }
  }
  size_t i;
  if (s == entries_.size() || best > thres_) {  // Eq. 4.6
    entries_.push_back({p, c});
    i = entries_.size() - 1;
  } else {  // Eq. 4.7
    const float a = static_cast<float>(alpha_);
    entries_[s].position = a * p + (1.f - a) * entries_[s].position;
    entries_[s].probability = a * c + (1.f - a) * entries_[s].probability;
    i = s;
  }
  double sum = 0;
  for (const auto& e : entries_) sum += e.probability;
  if (sum > 1.0) Renormalise(i);  // Eq. 4.8
  return i;
}

void PositionList::Renormalise(size_t i) {
  double others = 0;
  for (size_t k = 0; k < entries_.size(); ++k)
    if (k != i) others += entries_[k].probability;
  if (others <= 0) return;  // nothing to redistribute over
  const double remaining = 1.0 - entries_[i].probability;
  for (size_t s = 0; s < entries_.size(); ++s) {
    if (s == i) continue;
    entries_[s].probability = static_cast<float>(remaining * entries_[s].probability / others);
  }
}

void PositionList::Reject(size_t i) {
  HRIBENCH_CHECK(i < entries_.size());
  entries_[i].probability = 0.f;
  Renormalise(i);
}

int PositionList::Best(const std::vector<bool>& skip) const {
  int best = -1;
  for (size_t j = 0; j < entries_.size(); ++j) {
    if (j < skip.size() && skip[j]) continue;
    if (!(entries_[j].probability > 0)) continue;
    if (best < 0 || entries_[j].probability > entries_[static_cast<size_t>(best)].probability)
      best = static_cast<int>(j);
  }
  return best;
}

LifelongLocaliser::LifelongLocaliser(const LifelongOptions& options,
                                     const std::vector<int>& objects)
    : options_(options), objects_(objects) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error("LifelongOptions: " + err);
  for (size_t j = 0; j < objects.size(); ++j) lists_.emplace_back(options.thres, options.alpha);
}

const PositionList& LifelongLocaliser::List(int label) const {
  for (size_t j = 0; j < objects_.size(); ++j)
    if (objects_[j] == label) return lists_[j];
  throw Error(StrCat("lifelong localisation: class ", label, " is not tracked"));
}
PositionList& LifelongLocaliser::MutableList(int label) {
  return const_cast<PositionList&>(static_cast<const LifelongLocaliser*>(this)->List(label));
}

bool LifelongLocaliser::Observe(const ObjectDetection& d) {
  const auto it = std::find(objects_.begin(), objects_.end(), d.label);
  if (it == objects_.end()) return false;
  // Forget detections older than tau.
  while (!short_term_.empty() && short_term_.front().time < d.time - options_.tau)
    short_term_.pop_front();
  short_term_.push_back(d);
  std::vector<size_t> same;
  for (size_t j = 0; j < short_term_.size(); ++j) {
    const ObjectDetection& o = short_term_[j];
    if (o.label == d.label && (o.position - d.position).norm() <= options_.same_position)
      same.push_back(j);
  }
  if (static_cast<int>(same.size()) < options_.k) return false;
  // The k most recent consistent detections (the new one included) validate the position.
  same.erase(same.begin(), same.end() - options_.k);
  double conf = 0;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  for (size_t j : same) {
    conf += short_term_[j].confidence;
    pos += short_term_[j].position.cast<double>();
  }
  conf /= options_.k;
  pos /= options_.k;
  for (auto j = same.rbegin(); j != same.rend(); ++j)
    short_term_.erase(short_term_.begin() + static_cast<std::ptrdiff_t>(*j));
  lists_[static_cast<size_t>(it - objects_.begin())].Add(pos.cast<float>(),
                                                         static_cast<float>(conf));
  ++validations_;
  return true;
}

int LifelongLocaliser::ObserveSegment(const std::vector<float>& probs,
                                      const Eigen::Vector3f& centroid, double time) {
  std::vector<int> order(probs.size());
  for (size_t c = 0; c < probs.size(); ++c) order[c] = static_cast<int>(c);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return probs[a] > probs[b]; });
  int validated = 0;
  const int m = std::min<int>(options_.top_m, static_cast<int>(probs.size()));
  for (int r = 0; r < m; ++r) {
    ObjectDetection d;
    d.label = order[r];
    d.confidence = probs[order[r]];
    d.position = centroid;
    d.time = time;
    validated += Observe(d) ? 1 : 0;
  }
  return validated;
}

size_t LifelongLocaliser::MemoryBytes() const {
  size_t b =
      sizeof(*this) + objects_.capacity() * sizeof(int) + lists_.capacity() * sizeof(PositionList);
  for (const auto& l : lists_) b += l.MemoryBytes();
  b += short_term_.size() * sizeof(ObjectDetection);
  return b;
}

ActiveSearchResult ActiveSearch(PositionList* list,
                                const std::function<bool(const Eigen::Vector3f&)>& found) {
  ActiveSearchResult r;
  std::vector<bool> visited(list->entries().size(), false);
  while (true) {
    const int b = list->Best(visited);
    if (b < 0) return r;
    ++r.places_visited;
    visited[static_cast<size_t>(b)] = true;
    if (found(list->entries()[static_cast<size_t>(b)].position)) {
      r.found = true;
      r.found_entry = b;
      return r;
    }
    list->Reject(static_cast<size_t>(b));
  }
}

}  // namespace hribench::semantic
