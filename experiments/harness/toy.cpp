// "toy": a tiny experiment that exercises the runner itself (grid, stages, cache, failures,
// resume). Used by the runner's tests, `hribench bench runner` and the Slurm integration test.
// Each job squares x through a cached stage (shared by all jobs with the same x), optionally
// busy-waits work_ms, and draws one number from its seed.
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <thread>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

// The one stage of a toy job: x^2, shared by every job with the same x.
const StageVersion kSquareStage{"toy_square", "1"};
StageSpec SquareStage(int64_t x) {
  return {kSquareStage.name, {{"params.x", Value(x)}}, {}, kSquareStage.version};
}

class ToyExperiment : public Experiment {
 public:
  std::string name() const override { return "toy"; }
  std::string description() const override {
    return "Runner self-test: value = x^2 * y through a cached stage, plus a seeded draw.";
  }
  std::vector<ParamSpec> params() const override {
    return {
        {"dataset.name", ParamType::kString, Value("none"), {}, {}, {}, "label only"},
        {"dataset.file",
         ParamType::kString,
         Value(""),
         {},
         {},
         {},
         "optional text file holding a number added to value (tests input fingerprints)",
         /*is_path=*/true},
        {"params.x", ParamType::kInt, Value(1), -1000000, 1000000, {}, "the number squared"},
        {"params.y", ParamType::kReal, Value(1.0), {}, {}, {}, "multiplier"},
        {"params.work_ms", ParamType::kInt, Value(0), 0, 600000, {}, "sleep per job (ms)"},
        {"params.fail_on",
         ParamType::kInt,
         Value(-1),
         {},
         {},
         {},
         "the job with x == fail_on throws (tests failure handling); -1: none"},
        {"params.mode",
         ParamType::kEnum,
         Value("stage"),
         {},
         {},
         {"stage", "direct"},
         "stage: x^2 through a cached stage; direct: computed in the job"},
    };
  }

  nlohmann::json RunJob(JobContext& ctx) const override {
    if (const char* trace = std::getenv("HRIBENCH_TOY_TRACE"); trace && *trace) {
      const int fd = ::open(trace, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
      if (fd >= 0) {
        const std::string line = "start " + ctx.job_hash() + "\n";
        (void)!::write(fd, line.data(), line.size());
        ::close(fd);
      }
    }
    const int64_t x = ctx.Int("params.x");
    if (x == ctx.Int("params.fail_on"))
      throw Error(StrCat("toy: job with x=", x, " fails on purpose (params.fail_on)"));
    // Like fail_on, but outside the job's parameters (so not in its hash): a test can make a job
    // fail, then "fix" it and rerun the very same job (the Slurm integration test does).
    if (const char* f = std::getenv("HRIBENCH_TOY_FAIL_X"); f && *f && std::to_string(x) == f)
      throw Error(StrCat("toy: job with x=", x, " fails on purpose (HRIBENCH_TOY_FAIL_X)"));
    int64_t sq = x * x;
    if (ctx.Str("params.mode") == "stage") {
      const StageSpec spec = SquareStage(x);
      // The stage's timing is kept beside its bytes, outside its content hash (StageOutput).
      const Artifact a = ctx.Stage(spec, [&] {
        Timer t;
        std::string data = std::to_string(x * x);
        return StageOutput{std::move(data), {t.Seconds()}};
      });
      sq = std::stoll(a.data);
    }
    if (const int64_t ms = ctx.Int("params.work_ms"); ms > 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    double offset = 0;
    if (const std::string& file = ctx.Str("dataset.file"); !file.empty()) {
      const std::string text = ReadFile(file);
      try {
        offset = std::stod(text);
      } catch (const std::exception&) {
        throw Error(StrCat(file, ": expected a number (dataset.file), got '", text, "'"));
      }
    }
    Rng rng(ctx.seed());
    return {{"x", x},
            {"value", static_cast<double>(sq) * ctx.Real("params.y") + offset},
            {"draw", rng.Uniform()}};
  }

  std::vector<StageSpec> PlannedStages(const ParamMap& p) const override {
    if (p.at("params.mode").as_string() != "stage") return {};
    return {SquareStage(p.at("params.x").as_int())};
  }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    Table t;
    t.name = "toy_results";
    t.title = "Toy experiment: value = x^2 * y and a seeded draw per job";
    t.columns = {{"x", "x", 0, ""},
                 {"y", "y", 3, ""},
                 {"value", "value", 3, ""},
                 {"draw", "seeded draw", 6, ""},
                 {"status", "status", 0, ""}};
    Plot p;
    p.name = "toy_value";
    p.title = "value by x";
    p.xlabel = "x";
    p.ylabel = "value";
    std::map<double, PlotSeries> by_y;  // one line per y
    for (const auto& j : jobs) {
      const int64_t x = j.params.at("params.x").as_int();
      const double y = j.params.at("params.y").as_real();
      if (j.ok) {
        t.AddRow({Cell(x), Cell(y), Cell(j.result.at("value").get<double>()),
                  Cell(j.result.at("draw").get<double>()), Cell("ok")});
        PlotSeries& s = by_y[y];
        s.label = "y = " + Value(y).ToString();
        s.x.push_back(static_cast<double>(x));
        s.y.push_back(j.result.at("value").get<double>());
      } else {
        t.AddRow({Cell(x), Cell(y), Cell::Empty(), Cell::Empty(), Cell("missing")});
      }
    }
    for (auto& [y, s] : by_y) p.series.push_back(std::move(s));
    out.tables.push_back(std::move(t));
    out.plots.push_back(std::move(p));
    out.findings.push_back(StrCat("The toy sweep has ", jobs.size(), " jobs."));
    // A claim as every chapter states them (the report's first table).
    Claim c;
    c.section = "runner self-test";
    c.claim = "value = x^2 * y for every job";
    c.thesis = "x^2 * y";
    size_t ok = 0, exact = 0;
    for (const auto& j : jobs) {
      if (!j.ok) continue;
      ++ok;
      const double x = static_cast<double>(j.params.at("params.x").as_int());
      exact += std::abs(j.result.at("value").get<double>() -
                        x * x * j.params.at("params.y").as_real()) < 1e-9;
    }
    c.ours = StrCat(exact, " of ", ok, " finished jobs");
    c.verdict = ok == 0       ? Verdict::kNotChecked
                : exact == ok ? Verdict::kHolds
                              : Verdict::kDoesNotHold;
    c.why = ok == 0 ? "no job finished" : "|value - x^2 y| < 1e-9";
    c.link = "toy_results";
    out.claims.push_back(c);
    return out;
  }
};

HRIBENCH_REGISTER_EXPERIMENT(ToyExperiment);

}  // namespace
}  // namespace hribench::exp
