// Tests of the Slurm executor that need no cluster: array chunking, parsing of scontrol/squeue
// output, manifest validation, the task plan (stages first, cached work left out), and the task
// and aggregation commands run directly (as sbatch would run them) against a local run's tables.
// The real-cluster test is scripts/slurm-integration.sh.
#include "experiments/harness/slurm.h"

#include <sys/wait.h>
#include <unistd.h>

#include <catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "tests/test_util.h"
#include "core/util/hash.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

using Result = testing::RunResult;
using testing::HribenchBin;
inline std::string Bin() { return HribenchBin(); }
inline Result Run(const std::string& args, const std::string& env = "") {
  return testing::RunHribench(args, env);
}
struct TempDir : testing::TempDir {
  TempDir() : testing::TempDir("hribench-slurm-test") {}
};

std::string Message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no exception)";
}

// A manifest for `plan` written by hand the way RunSlurm writes it (minus the submission).
SlurmManifest WriteManifest(const Plan& plan, const std::string& cfg, const std::string& cache,
                            const std::string& run_dir) {
  SlurmManifest m;
  MakeDirs(run_dir + "/slurm");
  m.path = run_dir + "/slurm/manifest.json";
  m.experiment = plan.experiment->name();
  m.config = cfg;
  m.config_name = plan.config_name;
  m.resolved_config = run_dir + "/config.resolved.yaml";
  WriteFileAtomic(m.resolved_config, plan.resolved_yaml);
  m.resolved_sha256 = Sha256File(m.resolved_config);
  m.cache = cache;
  m.run_dir = run_dir;
  m.hribench = fs::absolute(Bin()).string();
  m.workdir = fs::current_path().string();
  for (const Job& j : plan.jobs) m.all_jobs.push_back(j.hash);
  m.tasks = PlanSlurmTasks(plan, cache);
  WriteFileAtomic(m.path, ManifestToJson(m).dump(1) + "\n");
  return m;
}

}  // namespace

TEST_CASE("ChunkTasks: stage tasks first, then job tasks, no chunk above MaxArraySize") {
  auto c = ChunkTasks(3, 10, 4);
  REQUIRE(c.size() == 4);
  CHECK(c[0].kind == SlurmTask::Kind::kStage);
  CHECK((c[0].offset == 0 && c[0].count == 3 && c[0].chunk == 0));
  CHECK(c[1].kind == SlurmTask::Kind::kJob);
  CHECK((c[1].offset == 3 && c[1].count == 4 && c[1].chunk == 0));
  CHECK((c[2].offset == 7 && c[2].count == 4 && c[2].chunk == 1));
  CHECK((c[3].offset == 11 && c[3].count == 2 && c[3].chunk == 2));
  // Every task is in exactly one chunk.
  size_t covered = 0;
  for (const auto& x : c) covered += x.count;
  CHECK(covered == 13);
  CHECK(ChunkTasks(0, 0, 1001).empty());
  CHECK(ChunkTasks(0, 1001, 1001).size() == 1);
  CHECK(ChunkTasks(0, 1002, 1001).size() == 2);
  CHECK(ChunkTasks(0, 5, 1).size() == 5);
  CHECK(ArraySpec(4, 0) == "0-3");
  CHECK(ArraySpec(1, 2) == "0-0%2");
  CHECK(ArraySpec(1000, 16) == "0-999%16");
}

TEST_CASE("CheckSlurmOptions accepts Slurm's --time/--mem formats and names a bad option") {
  for (const char* t : {"30", "30:00", "2:00:00", "1-0", "1-12:30", "2-00:00:00", "UNLIMITED"}) {
    SlurmOptions o;
    o.time = t;
    CHECK_NOTHROW(CheckSlurmOptions(o));
  }
  for (const char* m : {"500", "500M", "4G", "1T"}) {
    SlurmOptions o;
    o.mem = m;
    CHECK_NOTHROW(CheckSlurmOptions(o));
  }
  SlurmOptions o;
  o.time = "1h";
  CHECK_THAT(Message([&] { CheckSlurmOptions(o); }),
             Catch::StartsWith("<command line>: --time '1h': expected minutes, MM:SS"));
  o.time = "1:2:3:4";
  CHECK_THROWS_AS(CheckSlurmOptions(o), ConfigError);
  o.time = "";
  o.mem = "4GB";
  CHECK_THAT(Message([&] { CheckSlurmOptions(o); }),
             Catch::StartsWith("<command line>: --mem '4GB': expected a size"));
  o.mem = "";
  o.partition = "a b";
  CHECK_THROWS_AS(CheckSlurmOptions(o), ConfigError);
}

TEST_CASE("ParseMaxArraySize reads scontrol show config; garbage is an error") {
  const std::string conf =
      "Configuration data as of 2026-12-12T12:30:00\nAccountingStorageType   = "
      "accounting_storage/none\nMaxArraySize            = 4\nMaxJobCount             = 10000\n";
  CHECK(ParseMaxArraySize(conf) == 4);
  CHECK(ParseMaxArraySize("MaxArraySize = 1001") == 1001);
  CHECK_THAT(Message([] { ParseMaxArraySize("MaxJobCount = 3\n"); }),
             Catch::Contains("no MaxArraySize line"));
  CHECK_THAT(Message([] { ParseMaxArraySize("MaxArraySize = lots\n"); }),
             Catch::Contains("expected a positive integer, got 'lots'"));
  CHECK_THAT(Message([] { ParseMaxArraySize("MaxArraySize = 0\n"); }),
             Catch::Contains("positive integer"));
}

TEST_CASE("ParseSqueue keeps ID STATE lines, array tasks expanded") {
  const auto q = ParseSqueue(
      "12_0 RUNNING\n12_3 PENDING\n13 PENDING\n\nslurm_load_jobs error: x\n"
      "  14_[5-9%2] PENDING  \n");
  CHECK(q.size() == 4);
  CHECK(q.at("12_0") == "RUNNING");
  CHECK(q.at("12_3") == "PENDING");
  CHECK(q.at("13") == "PENDING");
  CHECK(q.at("14_[5-9%2]") == "PENDING");
  CHECK(ParseSqueue("").empty());
}

TEST_CASE("PlanSlurmTasks: one stage task per uncached stage, cached jobs and stages left out") {
  TempDir d;
  const std::string cfg = d.path + "/sweep.yaml";
  WriteFileAtomic(cfg,
                  "experiment: toy\nsweep:\n  x: [1,2,3]\n  y: [1,2]\noutputs:\n"
                  "  plots: false\n");
  const std::string cache = d.path + "/cache";
  Plan plan = MakePlan(cfg, {});
  REQUIRE(plan.jobs.size() == 6);
  auto tasks = PlanSlurmTasks(plan, cache);
  REQUIRE(tasks.size() == 6);
  // Grid order: (1,1) (1,2) (2,1) (2,2) (3,1) (3,2); the first job of each x computes its stage.
  for (size_t i = 0; i < 3; ++i) {
    CHECK(tasks[i].kind == SlurmTask::Kind::kStage);
    CHECK(tasks[i].job_index == 2 * i);
    CHECK(tasks[i + 3].kind == SlurmTask::Kind::kJob);
    CHECK(tasks[i + 3].job_index == 2 * i + 1);
  }
  CHECK(tasks[0].stages.size() == 1);
  CHECK(tasks[0].stages[0].rfind("toy_square:", 0) == 0);
  CHECK(tasks[0].params.at("params.x") == "1");
  // mode=direct plans no stage: every task is a job task.
  for (const auto& t : PlanSlurmTasks(MakePlan(cfg, {"mode=direct"}), cache))
    CHECK(t.kind == SlurmTask::Kind::kJob);
  // After a local run of y=1, its 3 jobs are cached and so are the 3 stages: only job tasks left.
  Result r =
      Run("run " + cfg + " y=1 --quiet --jobs 2 --cache " + cache + " --out " + d.path + "/local");
  REQUIRE(r.code == 0);
  tasks = PlanSlurmTasks(plan, cache);
  REQUIRE(tasks.size() == 3);
  for (const auto& t : tasks) {
    CHECK(t.kind == SlurmTask::Kind::kJob);
    CHECK(t.params.at("params.y") == "2.0");
  }
}

TEST_CASE("Manifest: round trip, and every bad field is named with the file") {
  TempDir d;
  const std::string cfg = d.path + "/sweep.yaml";
  WriteFileAtomic(cfg, "experiment: toy\nsweep:\n  x: [1,2]\n");
  const Plan plan = MakePlan(cfg, {});
  const SlurmManifest m = WriteManifest(plan, cfg, d.path + "/cache", d.path + "/run");
  const SlurmManifest back = ReadManifest(m.path);
  CHECK(ManifestToJson(back) == ManifestToJson(m));
  CHECK(back.tasks.size() == 2);

  const nlohmann::json good = ManifestToJson(m);
  const std::string f = "/x/manifest.json";
  auto bad = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return Message([&] { ManifestFromJson(j, f); });
  };
  CHECK(bad([](auto& j) { j.erase("cache"); }) == f + ": missing field 'cache'");
  CHECK(bad([](auto& j) { j["format"] = "v0"; }) ==
        f + ": field 'format': expected 'hribench-slurm-manifest/1', got 'v0'");
  CHECK(bad([](auto& j) { j["cache"] = "rel/cache"; }) ==
        f + ": field 'cache': expected an absolute path, got 'rel/cache'");
  CHECK(bad([](auto& j) { j.erase("workdir"); }) == f + ": missing field 'workdir'");
  CHECK(bad([](auto& j) { j["threads"] = 0; }) == f + ": field 'threads': expected 1..4096, got 0");
  CHECK(bad([](auto& j) { j["threads"] = "2"; }) ==
        f + ": field 'threads': expected a non-negative integer, got \"2\"");
  CHECK_THAT(bad([](auto& j) { j["tasks"][1]["hash"] = "abc"; }),
             Catch::StartsWith(f + ": tasks[1]: field 'hash' abc is not job 1 of 'all_jobs'"));
  CHECK(bad([](auto& j) { j["tasks"][0]["kind"] = "stag"; }) ==
        f + ": tasks[0]: field 'kind': expected stage or job, got 'stag'");
  CHECK(bad([](auto& j) { j["tasks"][0]["kind"] = "job"; }) ==
        f + ": tasks[1]: stage task after a job task (stages come first)");
  CHECK(bad([](auto& j) { j["tasks"][0]["params"]["params.x"] = 1; }) ==
        f + ": tasks[0]: field 'params.params.x': expected a canonical string");
  CHECK(Message([&] { ReadManifest(d.path + "/none.json"); }) ==
        d.path + "/none.json: manifest not found");
  WriteFileAtomic(d.path + "/broken.json", "{\"format\": ");
  CHECK_THAT(Message([&] { ReadManifest(d.path + "/broken.json"); }),
             Catch::StartsWith(d.path + "/broken.json: manifest is not valid JSON"));
}

TEST_CASE("hribench job: tasks and aggregation run outside Slurm give the local run's tables") {
  TempDir d;
  const std::string cfg = d.path + "/sweep.yaml";
  WriteFileAtomic(cfg,
                  "experiment: toy\nparams:\n  y: 1.5\nsweep:\n  x: [1,2,3]\n  y: [1,2]\n"
                  "outputs:\n  plots: false\n");
  Result local =
      Run("run " + cfg + " --quiet --jobs 2 --cache " + d.path + "/c1 --out " + d.path + "/local");
  REQUIRE(local.code == 0);
  const Plan plan = MakePlan(cfg, {});
  const std::string run = d.path + "/slurm-run";
  const SlurmManifest m = WriteManifest(plan, cfg, d.path + "/c2", run);
  REQUIRE(m.tasks.size() == 6);
  // Bad index: clear error naming the manifest.
  Result oob = Run("job --manifest " + m.path + " --index 6");
  CHECK(oob.code == 1);
  CHECK_THAT(oob.out, Catch::Contains(m.path + ": --index 6 out of range (the manifest has 6 "
                                               "tasks)"));
  // One task made to fail (outside its parameters), the others succeed.
  for (size_t i = 0; i < m.tasks.size(); ++i) {
    Result t =
        Run("job --manifest " + m.path + " --index " + std::to_string(i), "HRIBENCH_TOY_FAIL_X=2");
    const bool x2 = m.tasks[i].params.at("params.x") == "2";
    CHECK(t.code == (x2 ? 1 : 0));
    CHECK_THAT(t.out, Catch::Contains(x2 ? "FAILED: toy: job with x=2 fails on purpose" : "ok: "));
    CHECK_THAT(t.out, Catch::Contains("job log " + run + "/logs/"));
  }
  Result agg = Run("job --manifest " + m.path + " --aggregate");
  CHECK(agg.code == 1);
  CHECK_THAT(agg.out, Catch::Contains("6 jobs into " + run + ": 2 without a result"));
  CHECK_THAT(ReadFile(run + "/tables/toy_results.csv"), Catch::Contains("2,1.000,,,missing"));
  // Rerun the failed tasks without the failure: now every table equals the local run's.
  for (size_t i = 0; i < m.tasks.size(); ++i)
    REQUIRE(Run("job --manifest " + m.path + " --index " + std::to_string(i)).code == 0);
  agg = Run("job --manifest " + m.path + " --aggregate");
  CHECK(agg.code == 0);
  for (const char* ext : {".csv", ".md", ".tex", ".json"}) {
    const std::string t = std::string("/tables/toy_results") + ext;
    CHECK(ReadFile(d.path + "/local" + t) == ReadFile(run + t));
  }
  const auto done = nlohmann::json::parse(ReadFile(run + "/slurm/aggregate.json"));
  CHECK(done.at("missing") == 0);
  CHECK(done.at("slurm_job_id") == "local");
  // A resolved config edited after submission is refused, naming the file.
  WriteFileAtomic(m.resolved_config, plan.resolved_yaml + "# edited\n");
  Result tampered = Run("job --manifest " + m.path + " --index 0");
  CHECK(tampered.code == 1);
  CHECK_THAT(tampered.out, Catch::Contains(m.resolved_config + ": changed since submission"));
}

TEST_CASE("hribench CLI: slurm options need --backend slurm; status needs a slurm run folder") {
  TempDir d;
  const std::string cfg = d.path + "/sweep.yaml";
  WriteFileAtomic(cfg, "experiment: toy\nsweep:\n  x: [1,2]\noutputs:\n  plots: false\n");
  Result r = Run("run " + cfg + " --partition debug --cache " + d.path + "/c");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("--partition needs --backend slurm"));
  Result b = Run("run " + cfg + " --backend slrum");
  CHECK(b.code == 2);
  Result t = Run("run " + cfg + " --backend slurm --time 2h --cache " + d.path + "/c");
  CHECK(t.code == 2);
  CHECK_THAT(t.out, Catch::Contains("--time '2h': expected minutes"));
  Result s = Run("status " + d.path);
  CHECK(s.code == 1);
  CHECK_THAT(s.out, Catch::Contains(d.path + "/slurm/submitted.json: not found"));
  Result j = Run("job --manifest " + d.path + "/m.json");
  CHECK(j.code == 2);
  CHECK_THAT(j.out, Catch::Contains("give --index I or --aggregate"));
  // Dry run: the task plan, nothing submitted, no run folder.
  Result dry = Run("run " + cfg + " --backend slurm --dry-run --cache " + d.path + "/c --out " +
                   d.path + "/run");
  CHECK(dry.code == 0);
  CHECK_THAT(dry.out, Catch::Contains("would submit 2 stage tasks and 0 job tasks"));
  CHECK(!fs::exists(d.path + "/run"));
  // Everything cached: no Slurm needed at all; aggregated in place with the local tables.
  REQUIRE(Run("run " + cfg + " --quiet --cache " + d.path + "/c --out " + d.path + "/l").code == 0);
  Result cached =
      Run("run " + cfg + " --backend slurm --cache " + d.path + "/c --out " + d.path + "/s");
  CHECK(cached.code == 0);
  CHECK_THAT(cached.out, Catch::Contains("submitted 0 tasks"));
  CHECK(ReadFile(d.path + "/l/tables/toy_results.csv") ==
        ReadFile(d.path + "/s/tables/toy_results.csv"));
  // Not a Slurm host (no scontrol/sbatch on PATH): a clear error, and nothing half-submitted.
  Result none =
      Run("run " + cfg + " x=7 --backend slurm --cache " + d.path + "/c --out " + d.path + "/n",
          "PATH=/nonexistent");
  CHECK(none.code == 1);
  CHECK_THAT(none.out, Catch::Contains("scontrol not found: is this a Slurm submit host?"));
  CHECK(!fs::exists(d.path + "/n"));
  Result st = Run("status " + d.path + "/s");
  CHECK(st.code == 0);
  CHECK_THAT(st.out, Catch::Contains("jobs with a valid result: 2/2"));
}
