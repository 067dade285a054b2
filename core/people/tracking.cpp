#include "core/people/tracking.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "core/people/hungarian.h"
#include "core/util/error.h"

namespace hribench::people {

const char* TrackerKindName(TrackerKind k) {
  return k == TrackerKind::kNearestNeighbour ? "nn" : "kalman";
}
std::vector<std::string> TrackerKindNames() { return {"nn", "kalman"}; }
TrackerKind ParseTrackerKind(const std::string& name) {
  if (name == "nn") return TrackerKind::kNearestNeighbour;
  if (name == "kalman") return TrackerKind::kKalman;
  throw Error(StrCat("tracker: unknown kind '", name, "', expected one of: nn, kalman"));
}

std::string NearestNeighbourOptions::Check() const {
  if (!(gate > 0)) return "nn.gate: expected > 0";
  if (max_missed < 0) return "nn.max_missed: expected >= 0";
  return "";
}

std::string KalmanOptions::Check() const {
  if (!(accel_sigma > 0)) return "kalman.accel_sigma: expected > 0";
  if (!(measurement_sigma > 0)) return "kalman.measurement_sigma: expected > 0";
  if (!(initial_speed_sigma > 0)) return "kalman.initial_speed_sigma: expected > 0";
  if (!(gate > 0)) return "kalman.gate: expected > 0";
  if (min_hits < 1) return "kalman.min_hits: expected >= 1";
  if (max_missed < 0) return "kalman.max_missed: expected >= 0";
  return "";
}

NearestNeighbourTracker::NearestNeighbourTracker(NearestNeighbourOptions o) : options_(o) {
  HRIBENCH_CHECK_MSG(options_.Check().empty(), options_.Check());
}

std::vector<TrackOutput> NearestNeighbourTracker::Step(const std::vector<Eigen::Vector2d>& dets) {
  std::vector<std::tuple<double, int, int>> pairs;  // distance, track, detection
  for (int t = 0; t < static_cast<int>(tracks_.size()); ++t)
    for (int d = 0; d < static_cast<int>(dets.size()); ++d) {
      const double dist = (tracks_[t].position - dets[d]).norm();
      if (dist < options_.gate) pairs.emplace_back(dist, t, d);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> t_used(tracks_.size(), 0), d_used(dets.size(), 0);
  std::vector<TrackOutput> out;
  for (const auto& [dist, t, d] : pairs) {
    if (t_used[t] || d_used[d]) continue;
    t_used[t] = d_used[d] = 1;
    tracks_[t].position = dets[d];
    tracks_[t].missed = 0;
  }
  std::vector<Track> next;
  for (size_t t = 0; t < tracks_.size(); ++t) {
    if (!t_used[t] && ++tracks_[t].missed > options_.max_missed) continue;
    next.push_back(tracks_[t]);
  }
  for (size_t d = 0; d < dets.size(); ++d)
    if (!d_used[d]) next.push_back({next_id_++, dets[d], 0});
  tracks_ = std::move(next);
  for (const Track& t : tracks_)
    if (t.missed == 0) out.push_back({t.id, t.position});
  return out;
}

KalmanTracker::KalmanTracker(KalmanOptions o) : options_(o) {
  HRIBENCH_CHECK_MSG(options_.Check().empty(), options_.Check());
}

std::vector<TrackOutput> KalmanTracker::Step(const std::vector<Eigen::Vector2d>& dets, double dt) {
  HRIBENCH_CHECK_MSG(dt > 0, "KalmanTracker::Step: dt must be > 0");
  // Predict (constant velocity, white-noise acceleration: Q = G G^T sigma_a^2).
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt;
  Eigen::Matrix<double, 4, 2> G;
  G << 0.5 * dt * dt, 0, 0, 0.5 * dt * dt, dt, 0, 0, dt;
  const Eigen::Matrix4d Q = G * G.transpose() * options_.accel_sigma * options_.accel_sigma;
  for (Track& t : tracks_) {
    t.x = F * t.x;
    t.P = F * t.P * F.transpose() + Q;
  }
  // Associate.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<std::vector<double>> cost(tracks_.size(), std::vector<double>(dets.size(), nan));
  for (size_t t = 0; t < tracks_.size(); ++t)
    for (size_t d = 0; d < dets.size(); ++d) {
      const double dist = (tracks_[t].x.head<2>() - dets[d]).norm();
      if (dist < options_.gate) cost[t][d] = dist;
    }
  const std::vector<int> a = SolveAssignment(cost);
  // Update.
  const double r2 = options_.measurement_sigma * options_.measurement_sigma;
  Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
  H(0, 0) = H(1, 1) = 1;
  const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * r2;
  std::vector<char> d_used(dets.size(), 0);
  std::vector<char> updated(tracks_.size(), 0);
  for (size_t t = 0; t < tracks_.size(); ++t) {
    if (a.empty() || a[t] < 0) continue;
    Track& tr = tracks_[t];
    const Eigen::Vector2d y = dets[a[t]] - H * tr.x;
    const Eigen::Matrix2d S = H * tr.P * H.transpose() + R;
    const Eigen::Matrix<double, 4, 2> K = tr.P * H.transpose() * S.inverse();
    tr.x += K * y;
    tr.P = (Eigen::Matrix4d::Identity() - K * H) * tr.P;
    ++tr.hits;
    tr.missed = 0;
    if (tr.hits >= options_.min_hits) tr.confirmed = true;
    d_used[a[t]] = 1;
    updated[t] = 1;
  }
  std::vector<Track> next;
  for (size_t t = 0; t < tracks_.size(); ++t) {
    Track& tr = tracks_[t];
    if (!updated[t]) {
      ++tr.missed;
      tr.hits = 0;
      // Tentative tracks die at their first miss; confirmed ones after max_missed.
      if (!tr.confirmed || tr.missed > options_.max_missed) continue;
    }
    next.push_back(tr);
  }
  for (size_t d = 0; d < dets.size(); ++d) {
    if (d_used[d]) continue;
    Track tr;
    tr.id = next_id_++;
    tr.x << dets[d].x(), dets[d].y(), 0, 0;
    tr.P = Eigen::Matrix4d::Zero();
    tr.P(0, 0) = tr.P(1, 1) = r2;
    tr.P(2, 2) = tr.P(3, 3) = options_.initial_speed_sigma * options_.initial_speed_sigma;
    tr.confirmed = options_.min_hits <= 1;
    next.push_back(tr);
  }
  tracks_ = std::move(next);
  std::vector<TrackOutput> out;
  for (const Track& t : tracks_)
    if (t.confirmed && t.missed == 0) out.push_back({t.id, t.x.head<2>()});
  return out;
}

}  // namespace hribench::people
