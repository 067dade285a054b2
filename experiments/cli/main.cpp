// hribench command line (thin main, STYLE 7): parse, fill option structs, call the library.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/log.h"
#include "core/util/parallel.h"
#include "experiments/chapter3/select_command.h"
#include "experiments/harness/check.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/index.h"
#include "experiments/harness/runner.h"
#include "experiments/harness/slurm.h"

using namespace hribench;
using namespace hribench::exp;

namespace {

int ListCommand() {
  for (const auto& name : ExperimentNames()) {
    auto e = CreateExperiment(name);
    std::printf("%s\n  %s\n", name.c_str(), e->description().c_str());
    for (const auto& p : e->params()) {
      std::string extra;
      if (p.min || p.max)
        extra = StrCat(" [", p.min ? Value(*p.min).ToString() : "", "..",
                       p.max ? Value(*p.max).ToString() : "", "]");
      if (!p.choices.empty()) {
        extra += " {";
        for (size_t i = 0; i < p.choices.size(); ++i) extra += (i ? "," : "") + p.choices[i];
        extra += "}";
      }
      std::printf("    %-36s %-16s default %s%s\n      %s\n", p.key.c_str(), ParamTypeName(p.type),
                  p.default_value.is_null() ? "(required)" : p.default_value.ToString().c_str(),
                  extra.c_str(), p.doc.c_str());
    }
  }
  std::printf("\ndata generators (hribench data NAME):\n");
  for (const auto& n : DataCommandNames())
    std::printf("  %-12s %s\n", n.c_str(), FindDataCommand(n)->description.c_str());
  std::printf("\nbenchmarks (hribench bench NAME):\n");
  for (const auto& n : BenchNames())
    std::printf("  %-12s %s\n", n.c_str(), FindBench(n)->description.c_str());
  return 0;
}

int BenchCommand(const std::string& name, const std::string& json_path, int threads, bool quick) {
  const Bench* b = FindBench(name);
  if (!b) {
    std::string names;
    for (const auto& n : BenchNames()) names += " " + n;
    const std::string near = NearestName(name, BenchNames());
    std::fprintf(stderr, "unknown benchmark '%s'%s; available:%s\n", name.c_str(),
                 near.empty() ? "" : (" (did you mean '" + near + "'?)").c_str(), names.c_str());
    return 2;
  }
  BenchContext ctx;
  ctx.threads = threads > 0 ? threads : 1;
  ctx.quick = quick;
  b->run(ctx);
  size_t w = 6;
  for (const auto& f : ctx.figures) w = std::max(w, f.name.size());
  std::printf("%-*s  %14s  %s\n", static_cast<int>(w), "figure", "value", "unit");
  for (const auto& f : ctx.figures)
    std::printf("%-*s  %14.4f  %s\n", static_cast<int>(w), f.name.c_str(), f.value,
                f.unit.c_str());
  if (!json_path.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& f : ctx.figures) j.push_back({{"name", f.name}, {"value", f.value},
                                                    {"unit", f.unit}});
    WriteFileAtomic(json_path, nlohmann::json({{"bench", name}, {"figures", j}}).dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hribench: reproduce the benchmarks of the thesis from YAML configs"};
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "debug logging");

  RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a sweep declared in a YAML config");
  run_cmd->add_option("config", run.config_path, "config file (configs/*.yaml)")->required();
  run_cmd->add_option("overrides", run.overrides,
                      "key=value sets a parameter, key=a,b,c sweeps it (keys relative to params "
                      "unless they start with dataset. or params.)");
  run_cmd->add_option("-j,--jobs", run.jobs, "worker threads (default: all cores)");
  run_cmd->add_option("-o,--out", run.out_dir, "run folder (default results/runs/<config>/<time>)");
  run_cmd->add_option("--cache", run.cache_dir, "cache folder (default $HRIBENCH_CACHE or "
                      "results/cache)");
  run_cmd->add_flag("--dry-run", run.dry_run, "print the jobs and exit");
  run_cmd->add_flag("--force", run.force, "recompute cached jobs and stages");
  run_cmd->add_flag("--fail-fast", run.fail_fast, "stop after the first failed job");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress output");
  std::string backend = "local";
  SlurmOptions slurm;
  run_cmd->add_option("--backend", backend,
                      "local (thread pool) or slurm (job arrays, docs/slurm.md)")
      ->check(CLI::IsMember({"local", "slurm"}));
  const std::vector<CLI::Option*> slurm_opts = {
      run_cmd->add_option("--partition", slurm.partition, "slurm: partition (sbatch --partition)"),
      run_cmd->add_option("--max-parallel", slurm.max_parallel,
                          "slurm: at most N tasks at once (array %N)")
          ->check(CLI::PositiveNumber),
      run_cmd->add_option("--time", slurm.time, "slurm: time limit per task (sbatch --time)"),
      run_cmd->add_option("--mem", slurm.mem, "slurm: memory per task (sbatch --mem)"),
      run_cmd->add_flag("--wait", slurm.wait, "slurm: wait until every submitted task is over")};

  std::string job_manifest;
  long job_index = -1;
  bool job_aggregate = false;
  auto* job_cmd = app.add_subcommand("job", "run one task of a Slurm manifest (used by sbatch)");
  job_cmd->add_option("--manifest", job_manifest, "<run>/slurm/manifest.json")->required();
  auto* job_index_opt = job_cmd->add_option("--index", job_index, "task index in the manifest");
  auto* job_agg_opt = job_cmd->add_flag("--aggregate", job_aggregate,
                                        "build tables and report from the results that exist");
  job_index_opt->excludes(job_agg_opt);

  std::string status_run;
  auto* status_cmd = app.add_subcommand("status", "done/pending/running/failed of a Slurm run");
  status_cmd->add_option("run", status_run, "run folder")->required();

  app.add_subcommand("list", "list experiments, data generators and benchmarks");

  std::string bench_name, bench_json;
  int bench_threads = 1;
  bool bench_quick = false;
  auto* bench_cmd = app.add_subcommand("bench", "run a benchmark program");
  bench_cmd->add_option("name", bench_name, "benchmark name (see hribench list)")->required();
  bench_cmd->add_option("--json", bench_json, "also write the figures as JSON");
  bench_cmd->add_option("--threads", bench_threads, "threads for benchmarks that use them");
  bench_cmd->add_flag("--quick", bench_quick, "smaller problem sizes (smoke test)");

  CheckOptions check;
  auto* check_cmd = app.add_subcommand("check", "compare a run's tables with golden tables");
  check_cmd->add_option("run", check.run_dir, "run folder")->required();
  check_cmd->add_option("--against", check.golden_dir, "golden folder")->required();

  std::string golden_run, golden_dir;
  auto* golden_cmd = app.add_subcommand("golden", "copy a run's tables into a golden folder");
  golden_cmd->add_option("run", golden_run, "run folder")->required();
  golden_cmd->add_option("--into", golden_dir, "golden folder")->required();

  DataCommandArgs data;
  std::string data_name;
  auto* data_cmd = app.add_subcommand("data", "generate a dataset");
  data_cmd->add_option("name", data_name, "generator name (see hribench list)")->required();
  data_cmd->add_option("--config", data.config_path, "dataset config (configs/datasets/*.yaml)");
  data_cmd->add_option("--out", data.out_dir, "output folder");
  data_cmd->add_option("overrides", data.overrides, "key=value overrides");
  data_cmd->add_option("-j,--jobs", data.threads, "threads");

  ReportCommandOptions report;
  auto* report_cmd = app.add_subcommand(
      "report", "rebuild RESULTS/index.html: every run of every chapter, newest first");
  report_cmd->add_option("results", report.results_dir, "results folder (default: results)");
  report_cmd->add_flag("--check", report.check,
                       "render the index and every latest report in headless Chromium: images, "
                       "links, page width; screenshot in each run folder");
  report_cmd->add_option("--run", report.run_dirs, "also check this run folder's report");
  report_cmd->add_option("--screenshots", report.screenshots_dir,
                         "copy each report's screenshot to DIR/<config>.png (docs/screenshots)");

  std::string select_table, select_out;
  auto* select_cmd = app.add_subcommand("select", "apply the descriptor-selection rule "
                                        "(Algorithm 1) to an accuracy table");
  select_cmd->add_option("--table", select_table, "CSV with columns descriptor,size,accuracy")
      ->required();
  select_cmd->add_option("--out", select_out, "write the selected rows as CSV");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  SetLogLevel(verbose ? LogLevel::kDebug : LogLevel::kInfo);

  try {
    if (*run_cmd && backend == "slurm") return RunSlurm(run, slurm);
    if (*run_cmd) {
      for (const CLI::Option* o : slurm_opts)
        if (o->count() > 0)
          throw ConfigError(StrCat("<command line>: ", o->get_name(), " needs --backend slurm"));
      return RunLocal(run);
    }
    if (*job_cmd) {
      if (job_aggregate) return RunSlurmAggregate(job_manifest);
      if (job_index < 0)
        throw ConfigError("<command line>: hribench job: give --index I or --aggregate");
      return RunSlurmTask(job_manifest, job_index);
    }
    if (*status_cmd) return SlurmStatus(status_run, std::cout);
    if (app.got_subcommand("list")) return ListCommand();
    if (*report_cmd) return ReportCommand(report);
    if (*bench_cmd) return BenchCommand(bench_name, bench_json, bench_threads, bench_quick);
    if (*check_cmd) {
      const CheckReport r = CheckAgainstGolden(check);
      for (const auto& e : r.errors) std::fprintf(stderr, "error: %s\n", e.c_str());
      for (const auto& d : r.differences) std::fprintf(stderr, "differs: %s\n", d.c_str());
      std::printf("check %s against %s: %d tables, %d cells compared, %zu differences, %zu "
                  "errors: %s\n",
                  check.run_dir.c_str(), check.golden_dir.c_str(), r.tables_compared,
                  r.cells_compared, r.differences.size(), r.errors.size(),
                  r.ok() ? "OK" : "REGRESSION");
      return r.ok() ? 0 : 1;
    }
    if (*golden_cmd) {
      WriteGolden(golden_run, golden_dir);
      std::printf("golden tables written to %s\n", golden_dir.c_str());
      return 0;
    }
    if (*data_cmd) {
      const DataCommand* d = FindDataCommand(data_name);
      if (!d) {
        const std::string near = NearestName(data_name, DataCommandNames());
        std::string names;
        for (const auto& n : DataCommandNames()) names += " " + n;
        std::fprintf(stderr, "unknown data generator '%s'%s; available:%s\n", data_name.c_str(),
                     near.empty() ? "" : (" (did you mean '" + near + "'?)").c_str(),
                     names.c_str());
        return 2;
      }
      return d->run(data);
    }
    if (*select_cmd) return RunSelectCommand(select_table, select_out, std::cout, std::cerr);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
