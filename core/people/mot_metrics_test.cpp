// CLEAR-MOT, IDF1 and HOTA against published reference cases and hand-computed ones.
//
// The "py-motmetrics" cases are the inputs and expected outputs of
// https://github.com/cheind/py-motmetrics, motmetrics/tests/test_metrics.py (MIT licence; read at
// commit 9d138d82001e3fc3298398bf5a122633a43fa9b6): test_mota_motp, test_ids,
// test_correct_average (Fig. 3 of Bernardin & Stiefelhagen 2008), test_extract_counts and the
// empty-input cases. Their MOTP is the mean matched distance, as ours is.
#include "core/people/mot_metrics.h"

#include <catch.hpp>
#include <cmath>
#include <limits>

#include "core/people/hungarian.h"

using hribench::people::MotAccumulator;
using hribench::people::MotMetricsOptions;
using hribench::people::MotSummary;
using hribench::people::SolveAssignment;

namespace {
const double NaN = std::numeric_limits<double>::quiet_NaN();

void Add(MotAccumulator& acc, std::vector<int> g, std::vector<int> h,
         std::vector<std::vector<double>> d) {
  REQUIRE(acc.Update(g, h, d).empty());
}

// The sequence of py-motmetrics' test_mota_motp and test_extract_counts.
MotAccumulator MotaMotpSequence(MotMetricsOptions o = {}) {
  MotAccumulator acc(o);
  Add(acc, {}, {1, 2}, {});                            // all FP
  Add(acc, {1, 2}, {}, {});                            // all miss
  Add(acc, {1, 2}, {1, 2}, {{1, 0.5}, {0.3, 1}});      // match
  Add(acc, {1, 2}, {1, 2}, {{0.2, NaN}, {NaN, 0.1}});  // switch
  Add(acc, {1, 2}, {1, 2}, {{5, 1}, {1, 5}});          // keeps history over a better match
  Add(acc, {}, {}, {});                                // no data
  return acc;
}
}  // namespace

TEST_CASE("hungarian: optimal, rectangular, forbidden pairs", "[people]") {
  // Classic 3x3: optimum 5 (0->1, 1->0, 2->2).
  const auto a = SolveAssignment({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}});
  REQUIRE(a == std::vector<int>{1, 0, 2});
  // 2x3 and 3x2.
  REQUIRE(SolveAssignment({{1, 2, 0.5}, {0.1, 5, 5}}) == std::vector<int>{2, 0});
  REQUIRE(SolveAssignment({{1, 0.1}, {2, 5}, {0.5, 5}}) == std::vector<int>{1, -1, 0});
  // Forbidden pairs: the assignment that matches both rows wins over a cheaper single match.
  REQUIRE(SolveAssignment({{0.0, 10.0}, {NaN, NaN}}) == std::vector<int>{0, -1});
  REQUIRE(SolveAssignment({{0.0, 10.0}, {1.0, NaN}}) == std::vector<int>{1, 0});
  REQUIRE(SolveAssignment({}).empty());
}

TEST_CASE("CLEAR-MOT: py-motmetrics test_mota_motp", "[people]") {
  const MotSummary s = MotaMotpSequence().Compute();
  CHECK(s.num_matches == 4);
  CHECK(s.num_false_positives == 2);
  CHECK(s.num_misses == 2);
  CHECK(s.num_switches == 2);
  CHECK(s.num_detections == 6);
  CHECK(s.num_objects == 8);
  CHECK(s.num_predictions == 8);
  CHECK(s.mota == Approx(1.0 - (2 + 2 + 2) / 8.0));
  CHECK(s.motp == Approx(11.1 / 6));
  CHECK(s.num_frames == 6);
}

TEST_CASE("CLEAR-MOT: py-motmetrics test_ids", "[people]") {
  MotAccumulator acc;
  Add(acc, {}, {}, {});
  Add(acc, {1, 2}, {1, 2}, {{1, 0}, {0, 1}});
  Add(acc, {1, 2}, {1, 2}, {{0.4, NaN}, {NaN, 0.4}});
  Add(acc, {1, 2}, {1, 2}, {{0, 1}, {1, 0}});
  Add(acc, {1, 2}, {2, 3}, {{1, 0}, {0.4, 0.7}});
  Add(acc, {1, 3}, {2, 3}, {{1, 0}, {0.4, 0.7}});
  Add(acc, {}, {}, {});
  const MotSummary s = acc.Compute();
  CHECK(s.num_matches == 7);
  CHECK(s.num_false_positives == 0);
  CHECK(s.num_misses == 0);
  CHECK(s.num_switches == 3);
  CHECK(s.num_detections == 10);
  CHECK(s.num_objects == 10);
  CHECK(s.num_predictions == 10);
  CHECK(s.mota == Approx(1.0 - 3 / 10.0));
  CHECK(s.motp == Approx(1.6 / 10));
  CHECK(s.num_frames == 7);
}

TEST_CASE("CLEAR-MOT: py-motmetrics test_correct_average (paper Fig. 3)", "[people]") {
  MotAccumulator acc;
  for (int k = 0; k < 4; ++k) Add(acc, {1, 2, 3, 4}, {}, {});
  for (int k = 0; k < 4; ++k) Add(acc, {4}, {4}, {{0}});
  CHECK(acc.Compute().mota == Approx(0.2));
}

TEST_CASE("IDF1: py-motmetrics test_extract_counts pair counts, and the matching", "[people]") {
  MotAccumulator acc = MotaMotpSequence();
  const auto counts = acc.IdentityPairCounts();
  const std::map<std::pair<int, int>, long> expected = {
      {{1, 1}, 3}, {{1, 2}, 2}, {{2, 1}, 2}, {{2, 2}, 3}};
  CHECK(counts == expected);
  // Hand-computed from those counts: the identity matching (1-1, 2-2) has IDTP 6 of 8 + 8.
  const MotSummary s = acc.Compute();
  CHECK(s.idtp == 6);
  CHECK(s.idfp == 2);
  CHECK(s.idfn == 2);
  CHECK(s.idf1 == Approx(12.0 / 16.0));
}

TEST_CASE("identity metrics with empty ground truth or predictions (py-motmetrics)", "[people]") {
  MotAccumulator only_hyp, only_gt, none;
  for (int k = 0; k < 4; ++k) {
    Add(only_hyp, {}, {1, 2, 3, 4}, {});
    Add(only_gt, {1, 2, 3, 4}, {}, {});
    Add(none, {}, {}, {});
  }
  const MotSummary a = only_hyp.Compute(), b = only_gt.Compute(), c = none.Compute();
  CHECK(a.num_false_positives == 16);
  CHECK(a.idfp == 16);
  CHECK(a.idfn == 0);
  CHECK(a.idtp == 0);
  CHECK(b.num_misses == 16);
  CHECK(b.idfn == 16);
  CHECK(b.idfp == 0);
  CHECK(c.num_frames == 4);
  CHECK(std::isnan(c.mota));
  CHECK(std::isnan(c.motp));
}

TEST_CASE("hand case: one person, tracker switches id half way (Ristani et al. 2016)", "[people]") {
  MotMetricsOptions o;
  o.hota_zero_distance = 1.0;
  MotAccumulator acc(o);
  Add(acc, {7}, {100}, {{0.0}});
  Add(acc, {7}, {100}, {{0.0}});
  Add(acc, {7}, {200}, {{0.0}});
  Add(acc, {7}, {200}, {{0.0}});
  const MotSummary s = acc.Compute();
  CHECK(s.num_switches == 1);
  CHECK(s.mota == Approx(0.75));
  CHECK(s.idtp == 2);
  CHECK(s.idf1 == Approx(0.5));
  // DetA = 1 at every alpha; AssA = (2 * 2/4 + 2 * 2/4) / 4 = 0.5.
  CHECK(s.deta == Approx(1.0));
  CHECK(s.assa == Approx(0.5));
  CHECK(s.hota == Approx(std::sqrt(0.5)));
}

TEST_CASE("HOTA: localisation threshold and a perfect tracker", "[people]") {
  MotMetricsOptions o;
  o.hota_zero_distance = 1.0;
  {
    MotAccumulator acc(o);  // similarity 0.5: matched for alpha 0.05 .. 0.50, 10 of 19 alphas
    for (int k = 0; k < 3; ++k) Add(acc, {1}, {1}, {{0.5}});
    const MotSummary s = acc.Compute();
    CHECK(s.hota == Approx(10.0 / 19.0));
    CHECK(s.mota == Approx(1.0));
    CHECK(s.motp == Approx(0.5));
  }
  {
    MotAccumulator acc(o);
    Add(acc, {1, 2}, {5, 6}, {{0, 3}, {3, 0}});
    Add(acc, {1, 2}, {5, 6}, {{0, 3}, {3, 0}});
    Add(acc, {1}, {5, 9}, {{0, 4}});  // one false positive far away
    const MotSummary s = acc.Compute();
    CHECK(s.assa == Approx(1.0));
    // DetA = TP / (TP + FN + FP) = 5 / 6 at every alpha.
    CHECK(s.deta == Approx(5.0 / 6.0));
    CHECK(s.hota == Approx(std::sqrt(5.0 / 6.0)));
    CHECK(s.num_false_positives == 1);
  }
}

TEST_CASE("max_distance gates matches; bad input is reported", "[people]") {
  MotMetricsOptions o;
  o.max_distance = 0.5;
  MotAccumulator acc(o);
  Add(acc, {1}, {1}, {{0.4}});
  Add(acc, {1}, {1}, {{0.6}});  // too far: a miss and a false positive
  const MotSummary s = acc.Compute();
  CHECK(s.num_matches == 1);
  CHECK(s.num_misses == 1);
  CHECK(s.num_false_positives == 1);
  CHECK(s.mota == Approx(1.0 - 2.0 / 2.0));
  CHECK_FALSE(acc.Update({1, 1}, {}, {}).empty());
  CHECK_FALSE(acc.Update({1}, {2}, {{1.0, 2.0}}).empty());
}
