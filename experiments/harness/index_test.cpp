// The run index: every run folder listed once, newest first, with status and claim verdicts.
#include "experiments/harness/index.h"

#include <catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

void MakeRun(const std::string& results, const std::string& config, const std::string& folder,
             const std::string& start, size_t failed, bool report, const std::string& verdicts) {
  const std::string d = results + "/runs/" + config + "/" + folder;
  fs::create_directories(d);
  nlohmann::json prov = {{"start", start},
                         {"experiment", "chapter5"},
                         {"git_commit", "0123456789abcdef"},
                         {"git_dirty", false},
                         {"failed", nlohmann::json::array()}};
  for (size_t i = 0; i < failed; ++i) prov["failed"].push_back("job: boom");
  WriteFileAtomic(d + "/provenance.json", prov.dump());
  if (!report) return;
  WriteFileAtomic(d + "/report.html", "<html></html>");
  nlohmann::json claims = {
      {"title", "Chapter 5 <small>"}, {"claims", nlohmann::json::array()}, {"warnings", {"w"}}};
  for (char v : verdicts)
    claims["claims"].push_back({{"claim", "c"},
                                {"section", "5.1"},
                                {"verdict", v == 'h'   ? "holds"
                                            : v == 'f' ? "does not hold"
                                                       : "not checked"}});
  WriteFileAtomic(d + "/claims.json", claims.dump());
}

}  // namespace

TEST_CASE("ScanRuns lists every run newest first with status and verdicts") {
  testing::TempDir t("hribench-index");
  const std::string r = t.path + "/results";
  MakeRun(r, "chapter5-small", "20261215-100000", "2026-12-15T10:00:00Z", 0, true, "hhf");
  MakeRun(r, "chapter5-small", "20261215-120000", "2026-12-15T12:00:00Z", 2, true, "hn");
  MakeRun(r, "chapter3", "20261214-090000", "2026-12-14T09:00:00Z", 0, false, "");
  fs::create_directory_symlink("20261215-120000", r + "/runs/chapter5-small/latest");
  fs::create_directories(r + "/runs/chapter3/not-a-run");
  const auto runs = ScanRuns(r);
  REQUIRE(runs.size() == 3);  // "latest" and the empty folder skipped
  CHECK(runs[0].folder == "20261215-120000");
  CHECK(runs[0].status == "2 failed jobs");
  CHECK(runs[0].holds == 1);
  CHECK(runs[0].unchecked == 1);
  CHECK(runs[1].folder == "20261215-100000");
  CHECK(runs[1].ok);
  CHECK(runs[1].holds == 2);
  CHECK(runs[1].fails == 1);
  CHECK(runs[1].warnings == 1);
  CHECK(runs[1].profile == "small");
  CHECK(runs[1].commit == "0123456789");
  CHECK(runs[2].config == "chapter3");
  CHECK(runs[2].profile == "default");
  CHECK(runs[2].status == "no report");
  CHECK_FALSE(runs[2].ok);

  const std::string path = WriteRunIndex(r);
  const std::string html = ReadFile(path);
  CHECK(html.find("runs/chapter5-small/20261215-120000/report.html") <
        html.find("runs/chapter5-small/20261215-100000/report.html"));
  CHECK(html.find("Chapter 5 &lt;small&gt;") != std::string::npos);
  CHECK(html.find("runs/chapter3/20261214-090000/") != std::string::npos);
  CHECK(html.find("3 run folders") != std::string::npos);
  // Rebuilt from a run folder's path; a folder outside results/runs is left alone.
  fs::remove(path);
  CHECK(UpdateRunIndexFor(r + "/runs/chapter3/20261214-090000/") == r + "/index.html");
  CHECK(fs::exists(path));
  CHECK(UpdateRunIndexFor(t.path + "/elsewhere").empty());
}
