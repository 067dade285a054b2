#include "core/speech/nlu_score.h"

#include <catch.hpp>

using namespace hribench::speech;

namespace {
Cfr P(const std::string& s) { return ParseCfr(s, "test"); }
}  // namespace

TEST_CASE("AcC: frames matched one-to-one by action, precision over system, recall over gold") {
  NluScorer s;
  // 1: correct single frame. 2: a sequence, system finds one of two. 3: wrong action.
  // 4: system outputs nothing (not interpretable).
  s.Add(P("MOTION(goal:\"to the kitchen\")"), P("MOTION(goal:\"to the kitchen\")"));
  s.Add(P("TAKING(theme:\"the box\") # BRINGING(theme:\"it\", goal:\"to the bedroom\")"),
        P("BRINGING(theme:\"the box\")"));
  s.Add(P("SEARCHING(theme:\"for the glass\")"), P("TAKING(theme:\"the glass\")"));
  s.Add(P("PLACING(theme:\"the jar\")"), P(""));
  const auto& r = s.scores();
  CHECK(r.action.gold == 5);
  CHECK(r.action.sys == 3);
  CHECK(r.action.tp == 2);
  CHECK(r.action.Precision() == Approx(200.0 / 3));
  CHECK(r.action.Recall() == Approx(40.0));
  CHECK(r.AcC() == Approx(2 * (200.0 / 3) * 40.0 / (200.0 / 3 + 40.0)));
}

TEST_CASE("AgC: mean of per-(action, role) F1; exact span versus head only") {
  const Cfr gold =
      P("BRINGING(theme:\"the red mug\"@mug, goal:\"to the kitchen\"@kitchen, "
        "beneficiary:\"me\")");
  const Cfr sys =
      P("BRINGING(theme:\"the mug\"@mug, goal:\"to the kitchen\"@kitchen, source:\"from the "
        "table\"@table)");
  NluScorer exact(ArgMatch::kExact), head(ArgMatch::kHead);
  exact.Add(gold, sys);
  head.Add(gold, sys);
  // Classes: theme, goal, beneficiary (gold only), source (system only).
  const auto& e = exact.scores();
  REQUIRE(e.arg_classes.size() == 4);
  CHECK(e.arg_classes.at({"BRINGING", "goal"}).F1() == Approx(100.0));
  CHECK(e.arg_classes.at({"BRINGING", "theme"}).F1() == Approx(0.0));
  CHECK(e.AgC() == Approx(25.0));
  // Head only: "the mug" has the gold head "mug": theme is correct too.
  CHECK(head.scores().arg_classes.at({"BRINGING", "theme"}).F1() == Approx(100.0));
  CHECK(head.scores().AgC() == Approx(50.0));
  CHECK(e.args_micro.tp == 1);
  CHECK(e.args_micro.Precision() == Approx(100.0 / 3));
}

TEST_CASE("AgC: arguments of an unmatched frame never count, gold arguments matched once") {
  NluScorer s;
  // Right argument under the wrong action: the frame does not match, so neither does its theme.
  s.Add(P("TAKING(theme:\"the box\")"), P("BRINGING(theme:\"the box\")"));
  CHECK(s.scores().args_micro.tp == 0);
  CHECK(s.scores().AgC() == Approx(0.0));
  NluScorer t;
  // Two identical system arguments against one gold: one is correct, P = 50, R = 100.
  t.Add(P("MOTION(goal:\"to the door\")"), P("MOTION(goal:\"to the door\", goal:\"to the door\")"));
  const Prf& g = t.scores().arg_classes.at({"MOTION", "goal"});
  CHECK(g.tp == 1);
  CHECK(g.Precision() == Approx(50.0));
  CHECK(g.Recall() == Approx(100.0));
  CHECK_THROWS_WITH(ArgMatchFromString("span"), Catch::Contains("exact, head"));
}
