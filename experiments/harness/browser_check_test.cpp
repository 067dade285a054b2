// The reports in a real browser (headless Chromium, Debian's `chromium`, installed by
// scripts/setup.sh): a toy run's report and the run index render with every image and link
// resolved and nothing wider than the window, a screenshot of the top lands in the run folder; and
// the check fails when an image or a link is broken or the page overflows. The latest report of
// every chapter in the source tree's results/runs/ (make check writes them) is checked too.
#include "experiments/harness/browser_check.h"

#include <catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/index.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

bool HaveChromium() {
  const char* env = std::getenv("HRIBENCH_CHROMIUM");
  const std::string c = env && *env ? env : "chromium";
  return std::system(("command -v '" + c + "' > /dev/null 2>&1").c_str()) == 0;
}

bool IsPng(const std::string& path) {
  if (!fs::exists(path)) return false;
  const std::string s = ReadFile(path);
  return s.size() > 8 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

bool AnyContains(const std::vector<std::string>& v, const std::string& what) {
  for (const auto& s : v)
    if (s.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("PageTargets finds images and links with entities decoded") {
  const auto t = PageTargets(
      "<p><img src=\"plots/a&amp;b.png\" alt=\"x\"> <a href=\"#claims\">c</a>"
      "<a class=\"k\" href=\"tables/t.csv\">t</a><link rel=\"x\" href=\"s.css\"></p>");
  REQUIRE(t.size() == 4);
  CHECK(t[0].kind == "img");
  CHECK(t[0].value == "plots/a&b.png");
  CHECK(t[1].kind == "a");
  CHECK(t[1].value == "#claims");
  CHECK(t[2].value == "tables/t.csv");
  CHECK(t[3].kind == "link");
}

TEST_CASE("a toy report renders in Chromium; broken images, links and overflow fail") {
  if (!HaveChromium()) FAIL("chromium is not installed (scripts/setup.sh installs it)");
  testing::TempDir d("hribench-browser");
  const std::string results = d.path + "/results";
  const std::string run = results + "/runs/toy/20260101-000000";
  const auto r = testing::RunHribench(StrCat("run ", HRIBENCH_SOURCE_DIR,
                                             "/configs/toy.yaml work_ms=0 --quiet --out ", run,
                                             " --cache ", d.path, "/cache"));
  INFO(r.out);
  REQUIRE(r.code == 0);
  REQUIRE(fs::exists(run + "/report.html"));
  REQUIRE(fs::exists(results + "/index.html"));  // the runner rebuilt the index
  CHECK_THAT(ReadFile(results + "/index.html"),
             Catch::Contains("runs/toy/20260101-000000/report.html"));
  const std::string html = ReadFile(run + "/report.html");
  // The claims come first: before the figures, tables and provenance.
  CHECK(html.find("id=\"claims\"") < html.find("id=\"figures\""));
  CHECK(html.find("id=\"figures\"") < html.find("id=\"tables\""));
  CHECK(html.find("id=\"tables\"") < html.find("id=\"provenance\""));
  CHECK_THAT(html, Catch::Contains("value = x^2 * y for every job"));

  SECTION("the report and the index pass; screenshot written") {
    BrowserCheckOptions o;
    o.screenshot = run + "/screenshot.png";
    const auto res = CheckPageInBrowser(run + "/report.html", o);
    INFO(res.Summary());
    for (const auto& p : res.problems) INFO(p);
    CHECK(res.ok());
    CHECK(res.images >= 1);
    CHECK(res.links >= 5);
    CHECK(res.inner_width == 1280);
    CHECK(IsPng(run + "/screenshot.png"));
    const auto idx = CheckPageInBrowser(results + "/index.html", BrowserCheckOptions{});
    INFO(idx.Summary());
    CHECK(idx.ok());
    // The command the Makefile runs: exit 0, screenshot copied under the config's name.
    const auto cmd = testing::RunHribench(
        StrCat("report ", results, " --check --screenshots ", d.path, "/shots"));
    INFO(cmd.out);
    CHECK(cmd.code == 0);
    CHECK(IsPng(d.path + "/shots/toy.png"));
  }
  SECTION("a broken image fails, in the browser and on disk") {
    fs::remove(run + "/plots/toy_value.png");
    const auto res = CheckPageInBrowser(run + "/report.html", BrowserCheckOptions{});
    CHECK_FALSE(res.ok());
    CHECK(AnyContains(res.problems, "did not load in Chromium"));
    CHECK(AnyContains(res.problems, "toy_value.png: "));
    const auto cmd = testing::RunHribench(StrCat("report ", results, " --check"));
    CHECK(cmd.code == 1);
    CHECK_THAT(cmd.out, Catch::Contains("problem: image plots/toy_value.png"));
  }
  SECTION("a broken link and a missing anchor fail") {
    std::string h = std::regex_replace(html, std::regex("tables/toy_results\\.csv\""),
                                       "tables/no_such_table.csv\"");
    h = std::regex_replace(h, std::regex("href=\"#toy_results\""), "href=\"#nowhere\"");
    WriteFileAtomic(run + "/report.html", h);
    const auto res = CheckPageInBrowser(run + "/report.html", BrowserCheckOptions{});
    CHECK_FALSE(res.ok());
    CHECK(AnyContains(res.problems, "no_such_table.csv"));
    CHECK(AnyContains(res.problems, "no element with id 'nowhere'"));
  }
  SECTION("a page wider than the window fails") {
    std::string h = html;
    h.insert(h.find("</h1>"), "<span style=\"display:inline-block;width:2600px\">wide</span>");
    WriteFileAtomic(run + "/report.html", h);
    const auto res = CheckPageInBrowser(run + "/report.html", BrowserCheckOptions{});
    INFO(res.Summary());
    CHECK_FALSE(res.ok());
    CHECK(AnyContains(res.problems, "page overflows the window"));
    CHECK(res.scroll_width > 2600);
  }
}

TEST_CASE("the latest report of every chapter in results/runs renders in Chromium") {
  const fs::path runs = fs::path(HRIBENCH_SOURCE_DIR) / "results" / "runs";
  std::vector<fs::path> reports;
  std::error_code ec;
  if (fs::is_directory(runs, ec))
    for (const auto& cfg : fs::directory_iterator(runs, ec))
      if (fs::exists(cfg.path() / "latest" / "report.html", ec))
        reports.push_back(fs::canonical(cfg.path() / "latest", ec));
  if (reports.empty()) {
    WARN("no results/runs/*/latest/report.html yet (make check writes them); nothing to check");
    return;
  }
  if (!HaveChromium()) FAIL("chromium is not installed (scripts/setup.sh installs it)");
  for (const auto& run : reports) {
    BrowserCheckOptions o;
    o.screenshot = (run / "screenshot.png").string();
    const auto res = CheckPageInBrowser((run / "report.html").string(), o);
    INFO(run.string() << ": " << res.Summary());
    for (const auto& p : res.problems) INFO(p);
    CHECK(res.ok());
  }
}
