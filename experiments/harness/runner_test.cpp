// End-to-end runner tests through the real `hribench` executable (HRIBENCH_BIN, set by ctest):
// exit codes, determinism across --jobs, resume after SIGKILL, failure handling.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/util/fs.h"
#include "core/util/hash.h"
#include "tests/test_util.h"

using namespace hribench;
namespace fs = std::filesystem;

namespace {

using testing::HribenchBin;
using testing::RunHribench;
using testing::TempDir;

// Starts hribench in the background with HRIBENCH_TOY_TRACE set; returns its pid.
pid_t Spawn(const std::vector<std::string>& args, const std::string& trace) {
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::setenv("HRIBENCH_TOY_TRACE", trace.c_str(), 1);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    std::vector<char*> argv;
    std::string bin = HribenchBin();
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

std::set<std::string> ResultFiles(const std::string& cache) {
  std::set<std::string> s;
  if (!fs::exists(cache + "/jobs")) return s;
  for (const auto& e : fs::recursive_directory_iterator(cache + "/jobs"))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename().string()[0] != '.')
      s.insert(e.path().stem().string());
  return s;
}

std::vector<std::string> Starts(const std::string& trace) {
  std::vector<std::string> v;
  if (!fs::exists(trace)) return v;
  std::ifstream in(trace);
  std::string word, hash;
  while (in >> word >> hash) v.push_back(hash);
  return v;
}

std::string WriteConfig(const TempDir& d, const std::string& text,
                        const std::string& name = "sweep") {
  const std::string p = d.path + "/" + name + ".yaml";
  WriteFileAtomic(p, text);
  return p;
}

}  // namespace

TEST_CASE("hribench run: same tables with --jobs 1 and --jobs 2, and a cached rerun") {
  TempDir d("hribench-runner-test");
  const auto cfg =
      WriteConfig(d,
                  "experiment: toy\nparams:\n  y: 1.5\nsweep:\n  x: [1,2,3,4,5,6,7,8]\n"
                  "outputs:\n  plots: false\n");
  testing::RunResult a = RunHribench("run " + cfg + " --jobs 1 --quiet --cache " + d.path +
                                     "/c1 --out " + d.path + "/r1");
  REQUIRE(a.code == 0);
  testing::RunResult b = RunHribench("run " + cfg + " --jobs 2 --quiet --cache " + d.path +
                                     "/c2 --out " + d.path + "/r2");
  REQUIRE(b.code == 0);
  for (const char* ext : {".csv", ".md", ".tex", ".json"}) {
    const std::string t = std::string("/tables/toy_results") + ext;
    CHECK(ReadFile(d.path + "/r1" + t) == ReadFile(d.path + "/r2" + t));
  }
  CHECK(ReadFile(d.path + "/r1/tables/toy_results.csv").find("\n8,1.500,96.000,") !=
        std::string::npos);
  for (const char* f : {"/config.resolved.yaml", "/provenance.json", "/results.jsonl",
                        "/report.html", "/report.md"})
    CHECK(fs::exists(d.path + "/r1" + f));
  testing::RunResult c =
      RunHribench("run " + cfg + " --jobs 2 --cache " + d.path + "/c1 --out " + d.path + "/r3");
  REQUIRE(c.code == 0);
  CHECK_THAT(c.out, Catch::Contains("8 jobs (8 cached, 0 to run)"));
  CHECK_THAT(c.out, Catch::Contains("0 computed, 8 reused"));
  CHECK(ReadFile(d.path + "/r1/tables/toy_results.csv") ==
        ReadFile(d.path + "/r3/tables/toy_results.csv"));
  // The stage toy_square is shared by jobs with the same x: a new y reuses it.
  testing::RunResult e = RunHribench("run " + cfg + " y=2.5 --jobs 2 --cache " + d.path +
                                     "/c1 --out " + d.path + "/r4");
  REQUIRE(e.code == 0);
  CHECK_THAT(e.out, Catch::Contains("stages: 0 computed, 8 reused"));
  // Stage timings live in the sidecar, outside the content hash: recomputing (--force) an
  // unchanged stage keeps its key and content hash, so downstream keys do not change.
  auto sidecars = [&]() {
    std::map<std::string, nlohmann::json> m;
    for (const auto& f : fs::recursive_directory_iterator(d.path + "/c1/stages/toy_square")) {
      if (f.path().extension() != ".json") continue;
      const auto j = nlohmann::json::parse(ReadFile(f.path().string()));
      m[j.at("key").get<std::string>()] = j;
    }
    return m;
  };
  const auto before = sidecars();
  REQUIRE(before.size() == 8);
  for (const auto& [key, j] : before) {
    CHECK(j.at("timings").size() == 1);
    const std::string bin =
        d.path + "/c1/stages/toy_square/" + key.substr(0, 2) + "/" + key + ".bin";
    CHECK(j.at("content_hash").get<std::string>() == hribench::Sha256Hex(ReadFile(bin)));
  }
  testing::RunResult f = RunHribench("run " + cfg + " --force --jobs 2 --quiet --cache " + d.path +
                                     "/c1 --out " + d.path + "/r5");
  REQUIRE(f.code == 0);
  const auto after = sidecars();
  REQUIRE(after.size() == 8);
  for (const auto& [key, j] : before)
    CHECK(after.at(key).at("content_hash") == j.at("content_hash"));
}

TEST_CASE("A cached job is reused only while the stages it used keep their code versions") {
  TempDir d("hribench-stage-version-test");
  const auto cfg = WriteConfig(d,
                               "experiment: toy\nparams:\n  y: 1.5\nsweep:\n  x: [1,2]\n"
                               "outputs:\n  plots: false\n");
  const std::string cache = d.path + "/c";
  REQUIRE(
      RunHribench("run " + cfg + " --quiet --cache " + cache + " --out " + d.path + "/r1").code ==
      0);
  std::vector<std::string> records;
  for (const auto& e : fs::recursive_directory_iterator(cache + "/jobs"))
    if (e.is_regular_file() && e.path().extension() == ".json" &&
        e.path().filename().string()[0] != '.')
      records.push_back(e.path().string());
  std::sort(records.begin(), records.end());
  REQUIRE(records.size() == 2);
  // Each record names the stages its job used with their code versions.
  nlohmann::json rec = nlohmann::json::parse(ReadFile(records[0]));
  REQUIRE(rec.contains("stages"));
  CHECK(rec.at("stages") == nlohmann::json{{"toy_square", "1"}});
  // Re-sealed the way the runner seals records (SHA-256 of the record without its checksum).
  auto seal = [](nlohmann::json r) {
    r.erase("checksum");
    const std::string sum = Sha256Hex(r.dump());
    r["checksum"] = sum;
    return r.dump() + "\n";
  };
  // Record 0 as if made when toy_square was at version 0; record 1 as an older hribench wrote
  // it (no "stages"): the first is recomputed with the reason, the second reused.
  rec["stages"]["toy_square"] = "0";
  WriteFileAtomic(records[0], seal(rec));
  nlohmann::json old = nlohmann::json::parse(ReadFile(records[1]));
  old.erase("stages");
  WriteFileAtomic(records[1], seal(old));
  testing::RunResult b =
      RunHribench("run " + cfg + " --cache " + cache + " --out " + d.path + "/r2");
  REQUIRE(b.code == 0);
  CHECK_THAT(b.out, Catch::Contains("2 jobs (1 cached, 1 to run)"));
  CHECK_THAT(b.out,
             Catch::Contains("stage toy_square is at code version 1, the job used version 0"));
  CHECK(ReadFile(d.path + "/r1/tables/toy_results.csv") ==
        ReadFile(d.path + "/r2/tables/toy_results.csv"));
  CHECK(nlohmann::json::parse(ReadFile(records[0])).at("stages").at("toy_square") == "1");

  // The job code's own version (JobVersion; the toy declares none, so "1"): a record computed by
  // another version is recomputed with the reason; one without the field (older hribench) is
  // reused.
  nlohmann::json r0 = nlohmann::json::parse(ReadFile(records[0]));
  CHECK(r0.at("job_version") == "1");
  r0["job_version"] = "0";
  WriteFileAtomic(records[0], seal(r0));
  nlohmann::json r1 = nlohmann::json::parse(ReadFile(records[1]));
  r1.erase("job_version");
  WriteFileAtomic(records[1], seal(r1));
  testing::RunResult c =
      RunHribench("run " + cfg + " --cache " + cache + " --out " + d.path + "/r3");
  REQUIRE(c.code == 0);
  CHECK_THAT(c.out, Catch::Contains("2 jobs (1 cached, 1 to run)"));
  CHECK_THAT(c.out, Catch::Contains(
                        "the toy experiment's job code is at version 1, the record was computed "
                        "by version 0"));
  CHECK(ReadFile(d.path + "/r1/tables/toy_results.csv") ==
        ReadFile(d.path + "/r3/tables/toy_results.csv"));
}

TEST_CASE("hribench run: --dry-run lists jobs; config errors exit 2 with FILE:LINE:COL") {
  TempDir d("hribench-runner-test");
  const auto cfg = WriteConfig(d, "experiment: toy\nsweep:\n  x: [1,2,3]\n");
  testing::RunResult r = RunHribench("run " + cfg + " y=1,2 --dry-run");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("6 jobs"));
  CHECK_THAT(r.out, Catch::Contains("x=3 y=2"));
  const auto bad = WriteConfig(d, "experiment: toy\nparams:\n  x: 1.5\n", "bad");
  testing::RunResult b = RunHribench("run " + bad);
  CHECK(b.code == 2);
  CHECK_THAT(b.out, Catch::Contains(bad + ":3:6: 'params.x': expected an integer, got '1.5'"));
  testing::RunResult o = RunHribench("run " + cfg + " sclae=3");
  CHECK(o.code == 2);
  CHECK_THAT(o.out, Catch::Contains("unknown key 'params.sclae'"));
  testing::RunResult u = RunHribench("run");
  CHECK(u.code == 2);
  // A required key (chapter5's dataset.root) may come from the command line or the sweep section;
  // missing everywhere, it is an error naming the key.
  const auto noroot = WriteConfig(d, "experiment: chapter5\nparams:\n  scale: 6\n", "noroot");
  testing::RunResult m = RunHribench("run " + noroot + " --dry-run");
  CHECK(m.code == 2);
  CHECK_THAT(m.out, Catch::Contains("required key 'dataset.root' is missing"));
  testing::RunResult c = RunHribench("run " + noroot + " dataset.root=data/x --dry-run");
  CHECK(c.code == 0);
  CHECK_THAT(c.out, Catch::Contains("1 jobs"));
  const auto swept =
      WriteConfig(d, "experiment: chapter5\nsweep:\n  dataset.root: [data/a, data/b]\n", "swept");
  testing::RunResult w = RunHribench("run " + swept + " --dry-run");
  CHECK(w.code == 0);
  CHECK_THAT(w.out, Catch::Contains("2 jobs"));
}

TEST_CASE(
    "hribench run: a failed job does not stop the others, is listed, and sets the exit code") {
  TempDir d("hribench-runner-test");
  const auto cfg = WriteConfig(d,
                               "experiment: toy\nparams:\n  fail_on: 3\nsweep:\n  x: [1,2,3,4,5]\n"
                               "outputs:\n  plots: false\n");
  testing::RunResult r =
      RunHribench("run " + cfg + " --jobs 2 --cache " + d.path + "/c --out " + d.path + "/r");
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("4 computed, 0 reused, 1 failed"));
  CHECK_THAT(r.out, Catch::Contains("fails on purpose"));
  CHECK_THAT(r.out, Catch::Contains("/logs/"));
  CHECK(ResultFiles(d.path + "/c").size() == 4);
  const std::string csv = ReadFile(d.path + "/r/tables/toy_results.csv");
  CHECK_THAT(csv, Catch::Contains("3,1.000,,,missing"));
  // The log named in the output exists and holds the error.
  bool found = false;
  for (const auto& e : fs::directory_iterator(d.path + "/r/logs")) {
    const std::string log = ReadFile(e.path().string());
    if (log.find("fails on purpose") != std::string::npos) found = true;
  }
  CHECK(found);
  // Run again into the same folder: only the failed job runs, and its log keeps the first attempt
  // (appended, not truncated).
  testing::RunResult again =
      RunHribench("run " + cfg + " --jobs 2 --cache " + d.path + "/c --out " + d.path + "/r");
  CHECK(again.code == 1);
  int attempts = 0;
  for (const auto& e : fs::directory_iterator(d.path + "/r/logs")) {
    const std::string log = ReadFile(e.path().string());
    if (log.find("=== run again at ") == std::string::npos) continue;
    ++attempts;
    CHECK(log.find("fails on purpose") != log.rfind("fails on purpose"));  // both attempts
  }
  CHECK(attempts == 1);
  // --fail-fast with one thread stops scheduling after the failure.
  testing::RunResult f = RunHribench("run " + cfg + " --jobs 1 --fail-fast --cache " + d.path +
                                     "/c2 --out " + d.path + "/r2");
  CHECK(f.code == 1);
  CHECK_THAT(f.out, Catch::Contains("2 computed, 0 reused, 1 failed, 2 skipped"));
}

TEST_CASE("hribench run survives SIGKILL at several points: no finished job reruns, same tables") {
  TempDir d("hribench-runner-test");
  const auto cfg =
      WriteConfig(d,
                  "experiment: toy\nparams:\n  work_ms: 250\nsweep:\n"
                  "  x: [1,2,3,4,5,6,7,8,9,10,11,12,13,14]\noutputs:\n  plots: false\n");
  // Reference: uninterrupted.
  testing::RunResult ref = RunHribench("run " + cfg + " --jobs 2 --quiet --cache " + d.path +
                                       "/ref --out " + d.path + "/rref");
  REQUIRE(ref.code == 0);
  const std::string cache = d.path + "/cache";
  const std::string trace = d.path + "/trace.txt";
  int total_kills = 0;
  for (int delay_ms : {150, 300, 420, 600}) {
    const std::set<std::string> before = ResultFiles(cache);
    const size_t starts_before = Starts(trace).size();
    const pid_t pid = Spawn({"run", cfg, "--jobs", "2", "--cache", cache, "--out",
                             d.path + "/rk" + std::to_string(delay_ms)},
                            trace);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int st = 0;
    ::waitpid(pid, &st, 0);
    if (WIFSIGNALED(st)) ++total_kills;
    const std::vector<std::string> starts = Starts(trace);
    for (size_t i = starts_before; i < starts.size(); ++i)
      CHECK(before.count(starts[i]) == 0);  // a finished job never starts again
  }
  CHECK(total_kills >= 3);
  const std::set<std::string> before = ResultFiles(cache);
  CHECK(before.size() < 14);  // the kills really interrupted the sweep
  const size_t starts_before = Starts(trace).size();
  testing::RunResult fin =
      RunHribench("run " + cfg + " --jobs 2 --cache " + cache + " --out " + d.path + "/rfinal",
                  "HRIBENCH_TOY_TRACE='" + trace + "'");
  REQUIRE(fin.code == 0);
  CHECK_THAT(fin.out, Catch::Contains(std::to_string(before.size()) + " reused"));
  const std::vector<std::string> starts = Starts(trace);
  for (size_t i = starts_before; i < starts.size(); ++i) CHECK(before.count(starts[i]) == 0);
  CHECK(starts.size() - starts_before == 14 - before.size());
  CHECK(ReadFile(d.path + "/rref/tables/toy_results.csv") ==
        ReadFile(d.path + "/rfinal/tables/toy_results.csv"));
  CHECK(ReadFile(d.path + "/rref/tables/toy_results.json") ==
        ReadFile(d.path + "/rfinal/tables/toy_results.json"));
}

TEST_CASE("Two runners on one cache compute every job once and agree") {
  TempDir d("hribench-runner-test");
  const auto cfg = WriteConfig(d,
                               "experiment: toy\nparams:\n  work_ms: 60\nsweep:\n"
                               "  x: [1,2,3,4,5,6,7,8,9,10]\noutputs:\n  plots: false\n");
  const std::string cache = d.path + "/cache";
  const std::string trace = d.path + "/trace.txt";
  const pid_t a =
      Spawn({"run", cfg, "--jobs", "2", "--cache", cache, "--out", d.path + "/ra"}, trace);
  const pid_t b =
      Spawn({"run", cfg, "--jobs", "2", "--cache", cache, "--out", d.path + "/rb"}, trace);
  int sa = 0, sb = 0;
  ::waitpid(a, &sa, 0);
  ::waitpid(b, &sb, 0);
  REQUIRE(WIFEXITED(sa));
  REQUIRE(WIFEXITED(sb));
  CHECK(WEXITSTATUS(sa) == 0);
  CHECK(WEXITSTATUS(sb) == 0);
  const std::vector<std::string> starts = Starts(trace);
  const std::set<std::string> unique(starts.begin(), starts.end());
  CHECK(starts.size() == 10);  // each job ran in exactly one of the two runners
  CHECK(unique.size() == 10);
  CHECK(ReadFile(d.path + "/ra/tables/toy_results.csv") ==
        ReadFile(d.path + "/rb/tables/toy_results.csv"));
}

TEST_CASE("hribench list shows the registered experiments with parameters") {
  testing::RunResult r = RunHribench("list");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("toy") && Catch::Contains("params.work_ms"));
}
