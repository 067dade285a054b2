// What an experiment is to the runner (STYLE 6): a registered name, a parameter schema, a job
// function and an aggregation function. One experiment = one .cpp that registers itself with
// HRIBENCH_REGISTER_EXPERIMENT.
#pragma once

#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/util/table.h"
#include "experiments/harness/value.h"

namespace hribench::exp {

enum class ParamType { kInt, kReal, kBool, kString, kEnum, kIntList, kRealList, kStringList };
const char* ParamTypeName(ParamType t);

// One parameter an experiment accepts. `key` is the full dotted key including its section:
// "dataset.root", "params.sbp.scale".
struct ParamSpec {
  std::string key;
  ParamType type = ParamType::kReal;
  Value default_value;               // null = required
  std::optional<double> min, max;    // inclusive range for numbers (each element for lists)
  std::vector<std::string> choices;  // allowed values for kEnum (and each kStringList element)
  std::string doc;                   // meaning, unit, thesis section
  // A file or folder (kString) relative to the working directory, such as dataset.root: a cached
  // job is reused only while the value still resolves to the same canonical absolute path.
  bool is_path = false;
  // Left out of the job hash while the value equals default_value: for a key added after jobs
  // were cached, so jobs at its default keep their hashes (and cached results); any other value
  // is hashed as usual.
  bool hash_only_when_set = false;
};

// A stage request: an expensive intermediate keyed by (name, params, input hashes, code version).
struct StageSpec {
  std::string name;                       // e.g. "dsift", "dictionary", "kernel"
  ParamMap params;                        // only the parameters the stage depends on
  std::vector<std::string> input_hashes;  // content hashes of inputs (files, upstream artifacts)
  std::string code_version;               // bump when the stage's code changes its output
  // Hex SHA-256 of all of the above: the artifact's address in the cache.
  std::string Key() const;
};

// A stage's name and code version, declared once at namespace scope beside the stage's code:
//   const StageVersion kNormalsStage{"normals", "1"};
//   StageSpec spec{kNormalsStage.name, params, inputs, kNormalsStage.version};
// Every job record lists the (name, code version) of the stages the job used, and a cached job
// is reused only while each declared stage it used still has that version: bumping a stage's
// version recomputes the stage *and* every job built on it, not only the stage's own files.
// A stage used at a version other than its declaration is a programming error (the job fails).
// Stages without a declaration are recorded but not checked on reuse.
struct StageVersion {
  StageVersion(std::string name, std::string version);  // registers; one version per name
  std::string name, version;
};
// The declared version of stage `name`, or nullptr.
const std::string* DeclaredStageVersion(const std::string& name);

// The code version of an experiment's jobs themselves (RunJob outside its stages), declared once
// at namespace scope beside RunJob when its result changes so that older records would be wrong
// (a new result field the aggregation reads, a changed metric):
//   const JobVersion kChapter7Jobs{"chapter7", "2"};
// Every job record stores the version it was computed by ("job_version"); a cached record at
// another version is recomputed, with the reason. Undeclared experiments are at version "1", and
// a record without the field (an older hribench) counts as "1", so old caches stay valid until a
// version is declared.
struct JobVersion {
  JobVersion(std::string experiment, std::string version);  // registers; one per experiment
  std::string experiment, version;
};
// The declared job version of `experiment`, "1" when none is declared.
const std::string& DeclaredJobVersion(const std::string& experiment);

// What a stage's compute function returns: the bytes it produced (hashed and passed downstream)
// and, apart from them, how long its parts took. Timings live beside the bytes in the cache but
// outside the content hash, so recomputing an unchanged stage leaves the keys of the stages that
// use it unchanged (a timing inside `data` would change them on every recompute).
struct StageOutput {
  std::string data;
  std::vector<double> timings;  // whatever the stage measures, in the units it documents
};

// A stage's stored output.
struct Artifact {
  std::string key;              // StageSpec::Key()
  std::string content_hash;     // SHA-256 of `data`, for use as an input hash of downstream stages
  std::string data;             // the bytes the stage produced
  std::vector<double> timings;  // StageOutput::timings as measured when it was computed
  bool reused = false;          // true when read from the cache instead of computed
};

class JobContext {
 public:
  virtual ~JobContext() = default;
  // The job's resolved parameters (dataset.* and params.*, defaults filled in).
  virtual const ParamMap& params() const = 0;
  virtual const std::string& job_hash() const = 0;
  // Seed derived from the job hash.
  virtual uint64_t seed() const = 0;
  // Threads this job may use internally (ParallelFor); results must not depend on it.
  virtual int threads() const = 0;
  // Appends a line to the job's log file.
  virtual void Log(const std::string& line) = 0;
  // Returns the artifact for `spec`, computing it with `compute` only if the cache lacks it.
  // Concurrent requests for the same key (threads or processes) compute it once.
  virtual Artifact Stage(const StageSpec& spec, const std::function<StageOutput()>& compute) = 0;
  // True when Stage(spec, ...) would read the artifact instead of computing it (both files are
  // present and --force does not ask for it again; the bytes are verified only when read). For
  // a job that can skip the work behind many stages when the one built on them is cached.
  virtual bool Cached(const StageSpec& spec) = 0;
  // The same for a stage that measures nothing.
  Artifact Stage(const StageSpec& spec, const std::function<std::string()>& compute) {
    return Stage(spec, std::function<StageOutput()>([&] { return StageOutput{compute(), {}}; }));
  }
  // Content hash (hex SHA-256) of a file the job depends on, recorded as one of its inputs, so a
  // cached result is reused only while the file is unchanged. Taken from the runner's hash cache
  // when the file's size, mtime and inode are those it was hashed with. Files read through
  // ReadFile are recorded without this call; it is for files a job keys stages by but reads only
  // when a stage must be computed. Throws hribench::Error when the file cannot be read.
  virtual std::string InputHash(const std::string& path) = 0;
  // Folder for files a job wants to keep beside the tables (previews, plots of one frame).
  virtual std::string run_dir() const = 0;

  // Typed accessors; throw hribench::Error naming the key when absent or of the wrong type.
  const Value& Get(const std::string& key) const;
  int64_t Int(const std::string& key) const { return Get(key).as_int(); }
  double Real(const std::string& key) const { return Get(key).as_real(); }
  bool Bool(const std::string& key) const { return Get(key).as_bool(); }
  const std::string& Str(const std::string& key) const { return Get(key).as_string(); }
  std::vector<double> RealList(const std::string& key) const;
  std::vector<int64_t> IntList(const std::string& key) const;
  std::vector<std::string> StrList(const std::string& key) const;
};

// A 2D plot drawn with gnuplot (PNG and SVG).
struct PlotSeries {
  PlotSeries() = default;
  PlotSeries(std::string label_, std::vector<double> x_, std::vector<double> y_,
             std::vector<double> y_err_ = {}, std::string style_ = "linespoints")
      : label(std::move(label_)),
        x(std::move(x_)),
        y(std::move(y_)),
        y_err(std::move(y_err_)),
        style(std::move(style_)) {}
  std::string label;
  std::vector<double> x, y;
  std::vector<double> y_err;  // optional error bars (same size as y)
  // gnuplot style: lines, points, linespoints, boxes, yerrorbars
  std::string style = "linespoints";
  // Colour: MethodColor(color_key) (experiments/harness/plot_style.h), the label when empty, so a
  // method has the same colour in every figure of every chapter.
  std::string color_key;
  int dash = 0;  // index of the secondary variable's value: dash type and point type (0 = solid)
  // Small multiples: the panel (e.g. "scale 10 mr, noise 0.1 mr") this series is drawn in. A plot
  // whose series name panels is a grid of panels in first-appearance order with one shared legend
  // below them (each label listed once); "" = the single panel of an ordinary plot.
  std::string panel;
  double line_width = 2.0;
  bool in_key = true;  // listed in the legend
};
struct Plot {
  std::string name;  // file stem, e.g. "figure_5_5_relative_repeatability"
  std::string title;
  std::string xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<PlotSeries> series;
  std::vector<std::string> xtics;  // optional categorical x labels (x = 0, 1, 2, ...)
  // Fixed axis ranges (NaN = autoscale with a small margin), e.g. [0, 1] for precision, recall
  // and repeatability so that no axis runs past the meaningful range.
  double xmin = std::numeric_limits<double>::quiet_NaN(), xmax = xmin, ymin = xmin, ymax = xmin;
  int panel_columns = 0;  // small multiples: panels per row (0 = ceil(sqrt(panels)))
  // Legend of a single-panel plot: "outside" (right of the plot, never over data; default),
  // "below" (under the plot, several columns; for long lists) or "inside" (top left).
  std::string key = "outside";
  int width = 1000, height = 640;  // image size in pixels (multi-panel plots size themselves)
  // Several "boxes" series on a categorical axis: side by side in each category's slot (true), or
  // each series' bars at its own x (false: series that fill different categories, e.g. ours and
  // the thesis's).
  bool group_bars = true;
};

// A quantitative claim of the thesis that a run checks, as the report's summary shows it first.
// Every chapter states its claims this way (AggregateOutput::claims); the run index
// (results/index.html) counts their verdicts.
enum class Verdict { kHolds, kDoesNotHold, kNotChecked };
const char* VerdictName(Verdict v);  // "holds", "does not hold", "not checked"
struct Claim {
  std::string
      section;  // thesis section (and figure/table) it is stated in, e.g. "5.1.4.2, Fig. 5.12"
  std::string
      claim;  // the claim in the thesis's words, e.g. "The best results are obtained with SI"
  std::string thesis;  // the thesis's number or statement of the quantity ("" when it gives none)
  std::string ours;    // our number(s), e.g. "mean AUC SI 0.412, SBP 0.233, ..."
  Verdict verdict = Verdict::kNotChecked;
  // Why: the test applied ("similar = within 0.1"), why it was not checked (data sanity failed,
  // not in this sweep), caveats (simulated data).
  std::string why;
  std::string link;  // name of the table or plot the numbers come from ("" when none)
};

// One job's outcome as aggregation sees it.
struct JobOutcome {
  ParamMap params;
  std::vector<std::string> swept_keys;  // the keys the plan's grid varies (Job::swept_keys)
  std::string hash;
  bool ok = false;
  nlohmann::json result;  // what the job function returned (ok only)
  std::string error;      // failure message (not ok)
};

// What aggregation produces: tables, plots and prose for the report.
struct AggregateOutput {
  // Further files for the run folder, {relative path: bytes} (e.g. per-utterance listings).
  // Built from the jobs' results, so a run whose jobs all come from the cache has them too.
  std::map<std::string, std::string> files;
  std::vector<Table> tables;
  std::vector<Plot> plots;
  // The thesis's quantitative claims this run checks, with verdicts (the report's first table).
  std::vector<Claim> claims;
  // Data-sanity and other warnings a reader must see before any number (Markdown paragraphs),
  // shown right after the claims.
  std::vector<std::string> warnings;
  // Further Markdown paragraphs for the report (observations that are not thesis claims).
  std::vector<std::string> findings;
};

class Experiment {
 public:
  virtual ~Experiment() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<ParamSpec> params() const = 0;
  // Runs one job. Returns a JSON object of results (metrics, small arrays). Throws on failure.
  virtual nlohmann::json RunJob(JobContext& ctx) const = 0;
  // Builds tables and plots from all jobs of the run (in grid order; failed ones have ok=false).
  virtual AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const = 0;
  // The stages a job will request, for executors that schedule stages ahead of jobs (Slurm).
  // Optional: the local executor computes stages lazily inside jobs.
  virtual std::vector<StageSpec> PlannedStages(const ParamMap& job_params) const { return {}; }
};

// Registry of experiments by name.
void RegisterExperiment(std::function<std::unique_ptr<Experiment>()> factory);
std::unique_ptr<Experiment> CreateExperiment(const std::string& name);  // nullptr if unknown
std::vector<std::string> ExperimentNames();                             // sorted

// `hribench data NAME --config FILE [--out DIR]`: dataset generators register themselves here.
struct DataCommandArgs {
  std::string config_path;             // may be empty (generator defaults)
  std::string out_dir;                 // may be empty (generator decides, under data/)
  std::vector<std::string> overrides;  // key=value
  int threads = 0;
};
struct DataCommand {
  std::string name;
  std::string description;
  std::function<int(const DataCommandArgs&)> run;  // returns the exit code
};
void RegisterDataCommand(DataCommand cmd);
const DataCommand* FindDataCommand(const std::string& name);
std::vector<std::string> DataCommandNames();

// `hribench bench NAME [--json FILE]`: benchmark programs report figures measured in one run.
struct BenchFigure {
  std::string name;
  double value = 0.0;
  std::string unit;  // "ms", "x" (a ratio), "jobs/s", ...
};
class BenchContext {
 public:
  void Report(const std::string& name, double value, const std::string& unit) {
    figures.push_back({name, value, unit});
  }
  std::vector<BenchFigure> figures;
  int threads = 1;
  bool quick = false;  // smaller problem sizes (CI smoke runs)
};
struct Bench {
  std::string name;
  std::string description;
  std::function<void(BenchContext&)> run;  // throws on failure
};
void RegisterBench(Bench bench);
const Bench* FindBench(const std::string& name);
std::vector<std::string> BenchNames();

namespace internal {
struct Registrar {
  explicit Registrar(std::function<void()> f) { f(); }
};
}  // namespace internal

}  // namespace hribench::exp

#define HRIBENCH_CONCAT_INNER(a, b) a##b
#define HRIBENCH_CONCAT(a, b) HRIBENCH_CONCAT_INNER(a, b)
// Registers an Experiment subclass with a default constructor.
#define HRIBENCH_REGISTER_EXPERIMENT(Class)                                             \
  static ::hribench::exp::internal::Registrar HRIBENCH_CONCAT(hribench_reg_, __LINE__)( \
      [] { ::hribench::exp::RegisterExperiment([] { return std::make_unique<Class>(); }); })
// Runs arbitrary registration code at static-initialisation time (data commands, benches).
#define HRIBENCH_REGISTER(code) \
  static ::hribench::exp::internal::Registrar HRIBENCH_CONCAT(hribench_reg_, __LINE__)([] { code; })
