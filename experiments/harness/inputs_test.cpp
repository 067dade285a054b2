// End-to-end tests of what the cache sees, through the real `hribench` executable on the toy
// experiment: input files fingerprinted by content (a changed file recomputes its jobs, a touched
// one does not, a relative path from another working directory is another input), cache reads
// verified (a damaged stage file, a hand-edited job record), non-finite results, failures listed
// before aggregation, and run folders that never mix two runs.
#include "experiments/harness/inputs.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <utime.h>

#include <catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/parallel.h"
#include "core/util/read_observer.h"
#include "tests/test_util.h"

using namespace hribench;
namespace fs = std::filesystem;
using testing::RunHribench;
using testing::TempDir;

namespace {

std::string Write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  WriteFileAtomic(path, text);
  return path;
}

size_t Count(const std::string& haystack, const std::string& needle) {
  size_t n = 0;
  for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1))
    ++n;
  return n;
}

std::vector<std::string> FilesUnder(const std::string& dir, const std::string& ext) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("The hash cache: an unchanged size, mtime and inode is not rehashed; readers record") {
  TempDir d("hribench-inputs-test");
  const std::string f = Write(d.path + "/data/../data/frame.txt", "aaaa");
  const std::string canon = fs::canonical(f).string();
  exp::InputRecord first;
  {
    exp::InputHashes h(d.path + "/cache");
    first = h.Fingerprint(f);
    CHECK(first.path == canon);  // canonical absolute path, ".." resolved
    CHECK(first.sha256 == Sha256Hex("aaaa"));
  }
  // Rewrite in place (same inode), same size, mtime put back: the identity is unchanged, so a new
  // process (a new InputHashes on the same cache) takes the hash from the cache, without reading.
  struct stat st;
  REQUIRE(::stat(f.c_str(), &st) == 0);
  {
    std::FILE* out = std::fopen(f.c_str(), "r+");
    REQUIRE(out);
    std::fputs("bbbb", out);
    std::fclose(out);
  }
  const struct timespec back[2] = {st.st_atim, st.st_mtim};  // to the nanosecond
  REQUIRE(::utimensat(AT_FDCWD, f.c_str(), back, 0) == 0);
  exp::InputHashes h(d.path + "/cache");
  CHECK(h.Fingerprint(f).sha256 == Sha256Hex("aaaa"));
  CHECK(h.Changed({first}).empty());
  // Another mtime: rehashed.
  struct utimbuf later = {st.st_atime + 5, st.st_mtime + 5};
  REQUIRE(::utime(f.c_str(), &later) == 0);
  exp::InputHashes h2(d.path + "/cache");
  CHECK(h2.Fingerprint(f).sha256 == Sha256Hex("bbbb"));
  CHECK(h2.Changed({first}) == std::vector<std::string>{canon});
  // ReadFile reports to the observer of its thread, and ParallelFor carries it to its workers.
  std::vector<std::string> more;
  for (int i = 0; i < 6; ++i) more.push_back(Write(StrCat(d.path, "/p", i, ".txt"), StrCat(i)));
  exp::InputRecorder rec(&h2, nullptr);
  {
    ScopedReadObserver observe(&rec);
    ReadFile(f);
    ParallelFor(more.size(), 3, [&](size_t i) { ReadFile(more[i]); });
  }
  ReadFile(Write(d.path + "/unseen.txt", "x"));  // no observer: not recorded
  const auto seen = rec.Sorted();
  REQUIRE(seen.size() == 7);
  CHECK(seen[0].path == canon);
  CHECK(seen[0].sha256 == Sha256Hex("bbbb"));
  CHECK(seen[6].sha256 == Sha256Hex("5"));
}

TEST_CASE("Input files are fingerprinted by content: changed recomputes, touched does not") {
  TempDir d("hribench-inputs-test");
  const std::string data = Write(d.path + "/data/offset.txt", "10");
  const std::string cfg =
      Write(d.path + "/in.yaml", "experiment: toy\ndataset:\n  file: " + data +
                                     "\nsweep:\n  x: [1, 2, 3]\noutputs:\n  plots: false\n");
  const std::string run = "run " + cfg + " --jobs 2 --cache " + d.path + "/c --out ";
  testing::RunResult a = RunHribench(run + d.path + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  CHECK_THAT(ReadFile(d.path + "/r1/tables/toy_results.csv"), Catch::Contains("\n1,1.000,11.000,"));
  // The job record names the file it read, canonical and with its content hash.
  const auto records = FilesUnder(d.path + "/c/jobs", ".json");
  REQUIRE(records.size() == 3);
  const auto rec = nlohmann::json::parse(ReadFile(records[0]));
  REQUIRE(rec.contains("inputs"));
  CHECK(rec["inputs"]["count"] == 1);

  // A new mtime with the same content: one rehash, nothing recomputed.
  struct stat st;
  REQUIRE(::stat(data.c_str(), &st) == 0);
  struct utimbuf later = {st.st_atime + 100, st.st_mtime + 100};
  REQUIRE(::utime(data.c_str(), &later) == 0);
  testing::RunResult b = RunHribench(run + d.path + "/r2");
  INFO(b.out);
  REQUIRE(b.code == 0);
  CHECK_THAT(b.out, Catch::Contains("3 jobs (3 cached, 0 to run)"));
  CHECK_THAT(b.out, !Catch::Contains("changed since cached"));

  // Same size, other content: the run says which input changed and which jobs it invalidated,
  // and gives the tables of a fresh cache.
  Write(data, "20");
  testing::RunResult c = RunHribench(run + d.path + "/r3");
  INFO(c.out);
  REQUIRE(c.code == 0);
  CHECK_THAT(c.out, Catch::Contains("inputs: 1 changed since cached; 3 cached jobs invalidated"));
  CHECK_THAT(c.out, Catch::Contains("changed: " + fs::canonical(data).string()));
  CHECK_THAT(c.out, Catch::Contains("3 computed, 0 reused"));
  CHECK_THAT(ReadFile(d.path + "/r3/tables/toy_results.csv"), Catch::Contains("\n1,1.000,21.000,"));
  testing::RunResult fresh = RunHribench("run " + cfg + " --jobs 1 --quiet --cache " + d.path +
                                         "/fresh --out " + d.path + "/rf");
  REQUIRE(fresh.code == 0);
  CHECK(ReadFile(d.path + "/r3/tables/toy_results.csv") ==
        ReadFile(d.path + "/rf/tables/toy_results.csv"));
}

TEST_CASE("A relative path run from another working directory is another input") {
  TempDir d("hribench-inputs-test");
  Write(d.path + "/a/data/offset.txt", "1");
  Write(d.path + "/b/data/offset.txt", "2");
  const std::string cfg = Write(d.path + "/rel.yaml",
                                "experiment: toy\ndataset:\n  file: data/offset.txt\n"
                                "sweep:\n  x: [3]\noutputs:\n  plots: false\n  report: false\n");
  const std::string args = "run " + cfg + " --jobs 1 --cache " + d.path + "/c --out ";
  testing::RunResult a = RunHribench(args + d.path + "/ra", "cd '" + d.path + "/a' &&");
  INFO(a.out);
  REQUIRE(a.code == 0);
  testing::RunResult b = RunHribench(args + d.path + "/rb", "cd '" + d.path + "/b' &&");
  INFO(b.out);
  REQUIRE(b.code == 0);
  CHECK_THAT(b.out, Catch::Contains("dataset.file 'data/offset.txt' now resolves to"));
  CHECK_THAT(ReadFile(d.path + "/ra/tables/toy_results.csv"), Catch::Contains("\n3,1.000,10.000,"));
  CHECK_THAT(ReadFile(d.path + "/rb/tables/toy_results.csv"), Catch::Contains("\n3,1.000,11.000,"));
}

TEST_CASE("Cache reads are verified: a damaged stage file and an edited job record recompute") {
  TempDir d("hribench-inputs-test");
  const std::string cfg = Write(d.path + "/v.yaml",
                                "experiment: toy\nsweep:\n  x: [1, 2, 3]\n"
                                "outputs:\n  plots: false\n  report: false\n");
  const std::string cache = d.path + "/c";
  testing::RunResult a =
      RunHribench("run " + cfg + " --quiet --cache " + cache + " --out " + d.path + "/r1");
  REQUIRE(a.code == 0);
  const std::string table = ReadFile(d.path + "/r1/tables/toy_results.csv");
  // Same size, other bytes: only the content hash can tell.
  std::string bin;
  for (const auto& f : FilesUnder(cache + "/stages/toy_square", ".bin"))
    if (ReadFile(f) == "4") bin = f;
  REQUIRE(!bin.empty());
  WriteFileAtomic(bin, "5");
  // y=2: every job runs again and asks for its stage.
  testing::RunResult b =
      RunHribench("run " + cfg + " y=2 --cache " + cache + " --out " + d.path + "/r2");
  INFO(b.out);
  REQUIRE(b.code == 0);
  CHECK_THAT(b.out, Catch::Contains(bin + ": content does not match the sidecar's content_hash"));
  CHECK_THAT(b.out, Catch::Contains("stages: 1 computed, 2 reused"));
  CHECK_THAT(ReadFile(d.path + "/r2/tables/toy_results.csv"), Catch::Contains("\n2,2.000,8.000,"));
  CHECK(ReadFile(bin) == "4");

  // A hand-edited job record (another value, still valid JSON) is detected and recomputed.
  bool edited = false;
  for (const auto& f : FilesUnder(cache + "/jobs", ".json")) {
    auto j = nlohmann::json::parse(ReadFile(f));
    if (j["params"]["params.y"] != "1.0" || j["result"]["x"] != 2) continue;
    j["result"]["value"] = 99.0;
    WriteFileAtomic(f, j.dump());
    edited = true;
  }
  REQUIRE(edited);
  testing::RunResult c =
      RunHribench("run " + cfg + " --cache " + cache + " --out " + d.path + "/r3");
  INFO(c.out);
  REQUIRE(c.code == 0);
  CHECK_THAT(c.out, Catch::Contains("job record fails its checksum"));
  CHECK_THAT(c.out, Catch::Contains("1 computed, 2 reused"));
  CHECK(ReadFile(d.path + "/r3/tables/toy_results.csv") == table);
}

TEST_CASE("A non-finite result fails its job with the field; the other jobs' tables are written") {
  TempDir d("hribench-inputs-test");
  const std::string cfg = Write(d.path + "/nf.yaml",
                                "experiment: toy\nparams:\n  y: 1e308\nsweep:\n  x: [1, 1000000]\n"
                                "outputs:\n  plots: false\n");
  const std::string cache = d.path + "/c";
  for (int attempt = 0; attempt < 2; ++attempt) {  // never cached as ok: fails again
    testing::RunResult r = RunHribench("run " + cfg + " --cache " + cache + " --out " + d.path +
                                       "/r" + std::to_string(attempt));
    INFO(r.out);
    CHECK(r.code == 1);
    CHECK_THAT(r.out, Catch::Contains("result field 'value' is inf, not a finite number"));
    CHECK_THAT(r.out, Catch::Contains("x=1000000"));
    const std::string csv =
        ReadFile(d.path + "/r" + std::to_string(attempt) + "/tables/toy_results.csv");
    CHECK_THAT(csv, Catch::Contains(",ok\n") && Catch::Contains("\n1000000,"));
    CHECK_THAT(csv, Catch::Contains(",missing"));
    CHECK(FilesUnder(cache + "/jobs", ".json").size() == 1);
  }
  // inf and nan are refused at validation.
  for (const char* v : {"y=inf", "y=.nan", "y=-.inf"}) {
    testing::RunResult r = RunHribench("run " + cfg + " " + v + " --dry-run");
    CHECK(r.code == 2);
    CHECK_THAT(r.out,
               Catch::Contains("'params.y': value") && Catch::Contains("expected a finite number"));
  }
}

TEST_CASE("Failures are listed first, once per shared cause, also under --quiet") {
  TempDir d("hribench-inputs-test");
  const std::string cfg = Write(d.path + "/f.yaml",
                                "experiment: toy\nparams:\n  fail_on: 2\nsweep:\n  x: [1, 2, 3]\n"
                                "outputs:\n  plots: false\n");
  testing::RunResult q =
      RunHribench("run " + cfg + " --quiet --cache " + d.path + "/c --out " + d.path + "/rq");
  CHECK(q.code == 1);
  CHECK_THAT(q.out, Catch::Contains("1 of 3 jobs failed") && Catch::Contains("fails on purpose"));
  CHECK_THAT(ReadFile(d.path + "/rq/failed.txt"), Catch::Contains("fails on purpose"));

  // One cause shared by every job (a dataset file that does not exist): printed once, counted.
  const std::string missing = d.path + "/nothere.txt";
  testing::RunResult s =
      RunHribench("run " + cfg + " fail_on=-1 dataset.file=" + missing + " x=1,2,3,4,5 --cache " +
                  d.path + "/c --out " + d.path + "/rs");
  INFO(s.out);
  CHECK(s.code == 1);
  CHECK_THAT(s.out, Catch::Contains("failed: 5 jobs: " + missing + ": cannot open file"));
  CHECK(Count(s.out, missing + ": cannot open file") == 1);

  // Aggregation fails (its tables folder is a file): the failed jobs were listed before.
  fs::remove_all(d.path + "/rq/tables");
  Write(d.path + "/rq/tables", "not a folder");
  testing::RunResult a =
      RunHribench("run " + cfg + " --cache " + d.path + "/c --out " + d.path + "/rq");
  INFO(a.out);
  CHECK(a.code == 1);
  const size_t listed = a.out.find("fails on purpose");
  const size_t agg = a.out.find("aggregation failed");
  CHECK(listed != std::string::npos);
  REQUIRE(agg != std::string::npos);
  CHECK(listed < agg);
  CHECK_THAT(a.out, Catch::Contains("with 1 failed jobs"));
}

TEST_CASE("--out never mixes two runs in one folder") {
  TempDir d("hribench-inputs-test");
  const std::string cfg =
      Write(d.path + "/o.yaml", "experiment: toy\nsweep:\n  x: [1, 2]\noutputs:\n  plots: false\n");
  const std::string run = "run " + cfg + " --quiet --cache " + d.path + "/c --out ";
  REQUIRE(RunHribench(run + d.path + "/r").code == 0);
  CHECK(RunHribench(run + d.path + "/r").code == 0);  // the same config again: a resume
  testing::RunResult other = RunHribench(run + d.path + "/r y=3");
  CHECK(other.code == 2);
  CHECK_THAT(other.out,
             Catch::Contains("--out " + d.path + "/r: folder holds a run of another config"));
  Write(d.path + "/misc/notes.txt", "mine");
  testing::RunResult misc = RunHribench(run + d.path + "/misc");
  CHECK(misc.code == 2);
  CHECK_THAT(misc.out, Catch::Contains("is not a hribench run folder"));
  CHECK(ReadFile(d.path + "/misc/notes.txt") == "mine");
}
