#include "core/people/tracking.h"

#include <catch.hpp>
#include <set>

using namespace hribench::people;

namespace {
int IdNear(const std::vector<TrackOutput>& out, const Eigen::Vector2d& p) {
  for (const auto& t : out)
    if ((t.position - p).norm() < 0.3) return t.id;
  return -1;
}
}  // namespace

TEST_CASE("nearest neighbour: parallel walkers keep their ids; a long gap starts a new id",
          "[people]") {
  NearestNeighbourOptions o;
  o.gate = 0.5;
  o.max_missed = 2;
  NearestNeighbourTracker nn(o);
  std::set<int> ids_a, ids_b;
  for (int f = 0; f < 20; ++f) {
    const Eigen::Vector2d a(0.1 * f, 0.0), b(0.1 * f, 2.0);
    const auto out = nn.Step({a, b});
    REQUIRE(out.size() == 2);
    ids_a.insert(IdNear(out, a));
    ids_b.insert(IdNear(out, b));
  }
  CHECK(ids_a.size() == 1);
  CHECK(ids_b.size() == 1);
  CHECK(*ids_a.begin() != *ids_b.begin());
  const int id_a = *ids_a.begin();
  for (int f = 0; f < 3; ++f) nn.Step({});  // longer than max_missed
  const auto out = nn.Step({Eigen::Vector2d(2.0, 0.0)});
  REQUIRE(out.size() == 1);
  CHECK(out[0].id != id_a);
}

TEST_CASE("kalman: birth after min_hits, prediction bridges an occlusion that NN cannot",
          "[people]") {
  KalmanOptions ko;
  ko.gate = 0.3;
  ko.min_hits = 3;
  ko.max_missed = 5;
  NearestNeighbourOptions no;
  no.gate = 0.3;
  no.max_missed = 5;
  KalmanTracker kf(ko);
  NearestNeighbourTracker nn(no);
  const double dt = 0.1, v = 1.5;  // 0.15 m per frame
  std::set<int> kf_ids, nn_ids;
  for (int f = 0; f < 30; ++f) {
    const bool occluded = f >= 12 && f < 15;  // three frames without a detection (0.6 m moved)
    std::vector<Eigen::Vector2d> dets;
    if (!occluded) dets.push_back({v * dt * f, 0.0});
    const auto k = kf.Step(dets, dt);
    const auto n = nn.Step(dets);
    if (f < 2) CHECK(k.empty());  // tentative
    if (f == 2) CHECK(k.size() == 1);
    for (const auto& t : k) kf_ids.insert(t.id);
    for (const auto& t : n) nn_ids.insert(t.id);
    if (!occluded && f >= 2) CHECK(k.size() == 1);
  }
  CHECK(kf_ids.size() == 1);
  CHECK(nn_ids.size() == 2);  // the walker moved beyond the gate during the occlusion
  CHECK(ParseTrackerKind("kalman") == TrackerKind::kKalman);
  CHECK_THROWS_WITH(ParseTrackerKind("sort"), Catch::Contains("nn, kalman"));
}

TEST_CASE("kalman: crossing walkers keep identities", "[people]") {
  KalmanTracker kf;
  std::set<int> ids_a, ids_b;
  for (int f = 0; f < 40; ++f) {
    // Two walkers crossing at (2, 0) at frame 20, 1 m/s, at right angles.
    const Eigen::Vector2d a(0.1 * f, 0.0), b(2.0, -2.0 + 0.1 * f);
    const auto out = kf.Step({a, b}, 0.1);
    if (f < 2 || (a - b).norm() < 0.4) continue;
    ids_a.insert(IdNear(out, a));
    ids_b.insert(IdNear(out, b));
  }
  CHECK(ids_a.size() == 1);
  CHECK(ids_b.size() == 1);
  CHECK(*ids_a.begin() != *ids_b.begin());
}
