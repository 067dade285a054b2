// Experiment chapter7_welcoming: the welcoming-visitors use case of thesis 7.1 / 7.3 as a scripted
// run (core/hri/welcoming.h) - one job, one table of the five situations (the thesis's expected
// behaviour beside what our pipeline did), a claim per situation, and a timing table. The face
// recogniser is an ORACLE, the utterances are text (no ASR) and the flat is SYNTHETIC: the report's
// warnings and every claim say so.
#include "core/hri/welcoming.h"

#include <string>
#include <vector>

#include "core/util/error.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"
#include "experiments/harness/params.h"

namespace hribench::exp {
namespace {

using json = nlohmann::json;

struct WelcomingJobOptions {
  std::string person_mesh = "data/meshes/man.off";
  std::string known_request = hri::WelcomingOptions().known_request;
  std::string unknown_request = hri::WelcomingOptions().unknown_request;
  std::string unknown_meeting = hri::WelcomingOptions().unknown_meeting;
};

void Bind(ParamBinder& b, WelcomingJobOptions* o) {
  b.Path("dataset.person_mesh", &o->person_mesh,
         "person mesh of the visitors and the resident (CGAL man.off; scripts/fetch-meshes.sh)");
  b.Str("params.known_request", &o->known_request,
        "what the known visitor says (Spanish; thesis Table 7.2 sentence by default)");
  b.Str("params.unknown_request", &o->unknown_request,
        "the unknown visitor's request for an object (Spanish)");
  b.Str("params.unknown_meeting", &o->unknown_meeting,
        "the unknown visitor's request to meet the resident (Spanish)");
}

class Chapter7Welcoming : public Experiment {
 public:
  std::string name() const override { return "chapter7_welcoming"; }
  std::string description() const override {
    return "The welcoming-visitors use case (thesis 7.3) scripted on simulated VLP-16 scans, the "
           "Kalman tracker, the lifelong object lists and the Spanish parser (face recognition: "
           "oracle)";
  }
  std::vector<ParamSpec> params() const override {
    WelcomingJobOptions o;
    ParamBinder b;
    Bind(b, &o);
    return b.Specs();
  }

  json RunJob(JobContext& ctx) const override {
    WelcomingJobOptions jo;
    ParamBinder b;
    Bind(b, &jo);
    b.Apply(ctx.params());
    hri::WelcomingOptions o;
    o.person_mesh_path = ResolveDataPath(jo.person_mesh);
    o.known_request = jo.known_request;
    o.unknown_request = jo.unknown_request;
    o.unknown_meeting = jo.unknown_meeting;
    o.seed = ctx.seed();
    const hri::WelcomingResult r = hri::RunWelcomingVisitors(o);
    json steps = json::array();
    for (const auto& s : r.steps) {
      steps.push_back({{"step", s.step},
                       {"situation", s.situation},
                       {"utterance", s.utterance},
                       {"cfr", s.cfr},
                       {"expected", s.expected},
                       {"observed", s.observed},
                       {"holds", s.holds}});
      ctx.Log(StrCat("step ", s.step, ": ", s.holds ? "holds" : "DOES NOT HOLD",
                     " (observed: ", s.observed, ")"));
    }
    return {{"steps", steps},
            {"frames", r.frames},
            {"known_detect_s", r.known_detect_s},
            {"unknown_detect_s", r.unknown_detect_s},
            {"ms_per_frame", r.ms_per_frame},
            {"stand_ins", r.stand_ins}};
  }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    Table t;
    t.name = "table_7_3_welcoming_visitors";
    t.title = "Welcoming visitors (thesis 7.3): the behaviour the thesis expects beside ours";
    t.notes =
        "SYNTHETIC flat and people (VLP-16 model ray cast with Embree); face recognition is an "
        "ORACLE on the ground truth; utterances are given as text (no ASR); the object map is the "
        "Chapter 4 lifelong lists fed with ground-truth object positions plus noise and one false "
        "water bottle; navigation is not simulated. Expected rooms come from the ground truth.";
    t.columns = {{"step", "Step", 0, ""},
                 {"situation", "Situation", 0, ""},
                 {"utterance", "Utterance", 0, ""},
                 {"cfr", "CFR (our parser)", 0, ""},
                 {"expected", "Expected (thesis)", 0, ""},
                 {"observed", "Observed (ours)", 0, ""},
                 {"verdict", "Verdict", 0, ""}};
    Table timing;
    timing.name = "table_7_3_welcoming_timing";
    timing.title = "Welcoming visitors: reaction time and per-scan cost on this machine";
    timing.timing = true;
    timing.columns = {{"known_detect_s", "Known visitor: first return to reaction", 1, "s"},
                      {"unknown_detect_s", "Unknown visitor: first return to reaction", 1, "s"},
                      {"ms_per_frame", "Detection + tracking per scan", 2, "ms"},
                      {"frames", "Scans", 0, ""}};
    for (const auto& j : jobs) {
      if (!j.ok) continue;
      for (const auto& s : j.result.at("steps")) {
        const bool holds = s.at("holds").get<bool>();
        t.AddRow({Cell(s.at("step").get<int64_t>()), Cell(s.at("situation").get<std::string>()),
                  Cell(s.at("utterance").get<std::string>()), Cell(s.at("cfr").get<std::string>()),
                  Cell(s.at("expected").get<std::string>()),
                  Cell(s.at("observed").get<std::string>()),
                  Cell(holds ? "holds" : "does not hold")});
        Claim c;
        c.section = "7.3, step " + std::to_string(s.at("step").get<int64_t>());
        c.claim = s.at("situation").get<std::string>() + " -> the robot " +
                  s.at("expected").get<std::string>();
        c.ours = "the robot " + s.at("observed").get<std::string>();
        c.verdict = holds ? Verdict::kHolds : Verdict::kDoesNotHold;
        c.why =
            "scripted run on a SYNTHETIC flat; face recognition is an ORACLE, utterances are text "
            "(no ASR); holds = the same behaviour, with the rooms of the ground truth";
        c.link = t.name;
        out.claims.push_back(c);
      }
      timing.AddRow({Cell(j.result.at("known_detect_s").get<double>()),
                     Cell(j.result.at("unknown_detect_s").get<double>()),
                     Cell(j.result.at("ms_per_frame").get<double>()),
                     Cell(j.result.at("frames").get<int64_t>())});
      std::string w = "**Stand-ins in this use case** (not real implementations):";
      for (const auto& s : j.result.at("stand_ins")) w += "\n- " + s.get<std::string>();
      out.warnings.push_back(w);
      break;  // one job
    }
    out.tables = {t, timing};
    return out;
  }
};

HRIBENCH_REGISTER_EXPERIMENT(Chapter7Welcoming);

}  // namespace
}  // namespace hribench::exp
