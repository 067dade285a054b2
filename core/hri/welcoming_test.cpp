// The welcoming-visitors script (thesis 7.3): every step behaves as the thesis expects on the
// synthetic flat, the run is deterministic, and the verdicts follow the pipeline (a visitor the
// face oracle does not know is refused; a request the parser cannot read is not acted on).
#include "core/hri/welcoming.h"

#include <catch.hpp>
#include <filesystem>

#include "core/util/error.h"

using namespace hribench;
using namespace hribench::hri;

namespace {
WelcomingOptions Options() {
  WelcomingOptions o;
  o.person_mesh_path = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes/man.off";
  if (!std::filesystem::exists(o.person_mesh_path))
    FAIL("data/meshes/man.off missing: run scripts/fetch-meshes.sh");
  return o;
}
std::string Dump(const WelcomingResult& r) {
  std::string s;
  for (const auto& st : r.steps)
    s += std::to_string(st.step) + " [" + st.cfr + "] expected: " + st.expected +
         " | observed: " + st.observed + "\n";
  return s;
}
}  // namespace

TEST_CASE("welcoming visitors: the five steps of thesis 7.3 hold on the synthetic flat") {
  const WelcomingResult r = RunWelcomingVisitors(Options());
  INFO(Dump(r));
  REQUIRE(r.steps.size() == 5);
  for (const auto& s : r.steps) CHECK(s.holds);
  CHECK(r.steps[0].observed == "approaches the visitor in the hall and welcomes Juan");
  CHECK(r.steps[1].cfr == "LOCATING(sought_entity=\"coffee mug\")");
  CHECK(r.steps[1].observed == "takes Juan to the kitchen (the coffee mug)");
  CHECK(r.steps[3].observed == "refuses to let them in");
  CHECK(r.steps[4].observed == "accompanies the visitor to the kitchen (Ismael)");
  // The robot reacts within a second of the first lidar return (thesis: "immediately").
  CHECK(r.known_detect_s >= 0);
  CHECK(r.known_detect_s < 1.0);
  CHECK(r.unknown_detect_s >= 0);
  CHECK(r.unknown_detect_s < 1.0);
  CHECK(r.stand_ins.size() >= 4);
  CHECK(r.stand_ins[0].find("ORACLE") != std::string::npos);
  // Deterministic: the same options give the same steps.
  const WelcomingResult again = RunWelcomingVisitors(Options());
  CHECK(Dump(again) == Dump(r));
  CHECK(again.known_detect_s == r.known_detect_s);
}

TEST_CASE("welcoming visitors: verdicts follow the pipeline, not the script") {
  WelcomingOptions o = Options();
  o.known_people = {"Ismael"};  // the oracle's gallery lacks Juan
  const WelcomingResult r = RunWelcomingVisitors(o);
  INFO(Dump(r));
  CHECK_FALSE(r.steps[0].holds);
  CHECK(r.steps[0].observed == "approaches the visitor in the hall and greets an unknown visitor");
  CHECK_FALSE(r.steps[1].holds);
  CHECK(r.steps[1].observed == "refuses to let them in");
  CHECK(r.steps[4].holds);  // meeting Ismael still works

  WelcomingOptions bad = Options();
  bad.known_request = "quiero que cortar y";  // Table 7.3's misrecognised transcription
  const WelcomingResult b = RunWelcomingVisitors(bad);
  CHECK(b.steps[1].cfr == "NO_INTERPRETATION");
  CHECK_FALSE(b.steps[1].holds);
  CHECK(b.steps[1].observed == "asks the visitor to repeat (no interpretation)");

  WelcomingOptions wrong = Options();
  wrong.person_mesh_path = "/nonexistent/man.off";
  CHECK_THROWS_AS(RunWelcomingVisitors(wrong), Error);
  wrong = Options();
  wrong.background_frames = 0;
  CHECK_THROWS_WITH(RunWelcomingVisitors(wrong), Catch::Contains("background_frames"));
}
