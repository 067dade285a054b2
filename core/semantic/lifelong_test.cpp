#include "core/semantic/lifelong.h"

#include <catch.hpp>

#include "core/semantic/classes.h"

using namespace hribench::semantic;
using V = Eigen::Vector3f;

TEST_CASE("Eqs. 4.5-4.8 match hand-computed values") {
  PositionList l(/*thres=*/0.5, /*alpha=*/0.6);
  CHECK(l.Add(V(0, 0, 0), 0.7f) == 0);  // Eq. 4.6 on an empty list
  CHECK(l.entries()[0].probability == Approx(0.7));
  CHECK(l.Add(V(2, 0, 0), 0.5f) == 1);               // new position; sum 1.2 > 1 -> Eq. 4.8
  CHECK(l.entries()[0].probability == Approx(0.5));  // (1 - 0.5) * 0.7 / 0.7
  CHECK(l.entries()[1].probability == Approx(0.5));
  CHECK(l.Add(V(0.2f, 0, 0), 0.9f) == 0);              // known position (0.2 <= thres): Eq. 4.7
  CHECK(l.entries()[0].position.x() == Approx(0.12));  // 0.6 * 0.2 + 0.4 * 0
  CHECK(l.entries()[0].probability == Approx(0.74));   // 0.6 * 0.9 + 0.4 * 0.5
  CHECK(l.entries()[1].probability == Approx(0.26));   // (1 - 0.74) * 0.5 / 0.5
  l.Reject(0);                                         // active search miss
  CHECK(l.entries()[0].probability == 0.f);
  CHECK(l.entries()[1].probability == Approx(1.0));
  CHECK(l.Best() == 1);
}

TEST_CASE("Eq. 4.8 applies only when the sum exceeds 1, proportionally") {
  PositionList l(0.5, 0.6);
  l.Add(V(0, 0, 0), 0.5f);
  l.Add(V(1, 0, 0), 0.3f);  // sum 0.8: unchanged
  CHECK(l.entries()[0].probability == Approx(0.5));
  CHECK(l.entries()[1].probability == Approx(0.3));
  l.Add(V(0, 1, 0), 0.6f);  // sum 1.4: others share 0.4 in proportion 5:3
  CHECK(l.entries()[0].probability == Approx(0.25));
  CHECK(l.entries()[1].probability == Approx(0.15));
  CHECK(l.entries()[2].probability == Approx(0.6));
  CHECK(l.Best() == 2);
}

TEST_CASE("short-term validation needs k detections in tau at one place") {
  LifelongOptions o;  // tau 2 s, k 3, same_position 0.3 m
  const int laptop = static_cast<int>(SemanticClass::kLaptop);
  const int mug = static_cast<int>(SemanticClass::kCoffeeMug);
  LifelongLocaliser loc(o, {laptop});
  CHECK_FALSE(loc.Observe({mug, 0.9f, V(1, 1, 1), 0.0}));  // untracked class
  CHECK_FALSE(loc.Observe({laptop, 0.6f, V(1, 1, 1), 0.0}));
  CHECK_FALSE(loc.Observe({laptop, 0.9f, V(3, 1, 1), 0.2}));  // elsewhere
  CHECK_FALSE(loc.Observe({laptop, 0.7f, V(1.1f, 1, 1), 0.5}));
  CHECK(loc.Observe({laptop, 0.8f, V(1, 1.1f, 1), 1.0}));
  const auto& e = loc.List(laptop).entries();
  REQUIRE(e.size() == 1);
  CHECK(e[0].probability == Approx(0.7));  // mean confidence of the three
  CHECK(e[0].position.x() == Approx(1.1f / 3 + 2.f / 3));
  CHECK(loc.validations() == 1);
  // Consumed: the next one needs three new detections; detections tau apart never validate.
  LifelongLocaliser slow(o, {laptop});
  CHECK_FALSE(slow.Observe({laptop, 0.9f, V(0, 0, 0), 0.0}));
  CHECK_FALSE(slow.Observe({laptop, 0.9f, V(0, 0, 0), 2.5}));
  CHECK_FALSE(slow.Observe({laptop, 0.9f, V(0, 0, 0), 5.0}));
  CHECK(slow.List(laptop).entries().empty());
  CHECK_THROWS(slow.List(mug));
}

TEST_CASE("top-M labels of a segment become detections") {
  LifelongOptions o;
  o.k = 1;
  o.top_m = 2;
  const int laptop = static_cast<int>(SemanticClass::kLaptop);
  const int table = static_cast<int>(SemanticClass::kTable);
  LifelongLocaliser loc(o, {laptop, table});
  std::vector<float> p(kNumClasses, 0.f);
  p[table] = 0.6f;
  p[laptop] = 0.3f;
  p[0] = 0.1f;
  CHECK(loc.ObserveSegment(p, V(1, 2, 0.8f), 0.0) == 2);
  CHECK(loc.List(laptop).entries()[0].probability == Approx(0.3));
  CHECK(loc.List(table).entries()[0].probability == Approx(0.6));
  CHECK(loc.MemoryBytes() > 0);
}

TEST_CASE("active search visits by probability and redistributes with Eq. 4.8") {
  PositionList l(0.5, 0.6);
  l.Add(V(0, 0, 0), 0.5f);
  l.Add(V(2, 0, 0), 0.3f);
  l.Add(V(4, 0, 0), 0.2f);
  const auto r = ActiveSearch(&l, [](const V& p) { return p.x() > 3; });
  CHECK(r.found);
  CHECK(r.places_visited == 3);
  CHECK(r.found_entry == 2);
  CHECK(l.entries()[2].probability == Approx(1.0));
  PositionList m(0.5, 0.6);
  m.Add(V(0, 0, 0), 0.5f);
  m.Add(V(2, 0, 0), 0.3f);
  const auto miss = ActiveSearch(&m, [](const V&) { return false; });
  CHECK_FALSE(miss.found);
  CHECK(miss.places_visited == 2);
  PositionList empty(0.5, 0.6);
  CHECK(ActiveSearch(&empty, [](const V&) { return true; }).places_visited == 0);
}
