#include "experiments/harness/index.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "core/util/fs.h"
#include "experiments/harness/browser_check.h"
#include "experiments/harness/report.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

nlohmann::json ReadJsonOrNull(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) return nullptr;
  try {
    return nlohmann::json::parse(ReadFile(p.string()));
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::string Profile(const std::string& config) {
  for (const char* p : {"small", "full", "tiny", "default"}) {
    const std::string suffix = std::string("-") + p;
    if (config.size() > suffix.size() &&
        config.compare(config.size() - suffix.size(), suffix.size(), suffix) == 0)
      return p;
  }
  return "default";
}

RunSummary Summarise(const fs::path& dir) {
  RunSummary r;
  r.config = dir.parent_path().filename().string();
  r.folder = dir.filename().string();
  r.profile = Profile(r.config);
  r.start = r.folder;
  const nlohmann::json prov = ReadJsonOrNull(dir / "provenance.json");
  const nlohmann::json claims = ReadJsonOrNull(dir / "claims.json");
  size_t failed = 0;
  if (prov.is_object()) {
    r.experiment = prov.value("experiment", "");
    if (prov.contains("start") && prov["start"].is_string()) r.start = prov["start"];
    if (prov.contains("git_commit") && prov["git_commit"].is_string())
      r.commit = prov["git_commit"].get<std::string>().substr(0, 10);
    if (prov.value("git_dirty", false)) r.commit += "+dirty";
    if (prov.contains("failed") && prov["failed"].is_array()) failed = prov["failed"].size();
  }
  std::error_code ec;
  if (failed == 0 && fs::is_regular_file(dir / "failed.txt", ec)) {
    const std::string text = ReadFile((dir / "failed.txt").string());
    failed = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  }
  const bool report = fs::is_regular_file(dir / "report.html", ec);
  if (claims.is_object()) {
    r.title = claims.value("title", "");
    for (const auto& c : claims.value("claims", nlohmann::json::array())) {
      const std::string v = c.value("verdict", "");
      if (v == "holds")
        ++r.holds;
      else if (v == "does not hold")
        ++r.fails;
      else
        ++r.unchecked;
      r.claim_lines.push_back(v + ": " + c.value("claim", "") + " (" + c.value("section", "") +
                              ")");
    }
    r.warnings = static_cast<int>(claims.value("warnings", nlohmann::json::array()).size());
  }
  if (!prov.is_object())
    r.status = report ? "no provenance" : "running or killed (no provenance yet)";
  else if (!report)
    r.status = failed ? std::to_string(failed) + " failed jobs, no report" : "no report";
  else if (failed)
    r.status = std::to_string(failed) + " failed job" + (failed == 1 ? "" : "s");
  else
    r.status = "ok";
  r.ok = r.status == "ok";
  return r;
}

}  // namespace

std::vector<RunSummary> ScanRuns(const std::string& results_dir) {
  std::vector<RunSummary> runs;
  std::error_code ec;
  const fs::path root = fs::path(results_dir) / "runs";
  if (!fs::is_directory(root, ec)) return runs;
  for (const auto& cfg : fs::directory_iterator(root, ec)) {
    if (!cfg.is_directory(ec) || cfg.is_symlink(ec)) continue;
    for (const auto& run : fs::directory_iterator(cfg.path(), ec)) {
      if (run.is_symlink(ec) || !run.is_directory(ec)) continue;  // "latest"
      const fs::path p = run.path();
      if (!fs::exists(p / "provenance.json", ec) && !fs::exists(p / "config.resolved.yaml", ec))
        continue;  // not a run folder
      runs.push_back(Summarise(p));
    }
  }
  std::sort(runs.begin(), runs.end(), [](const RunSummary& a, const RunSummary& b) {
    if (a.start != b.start) return a.start > b.start;
    if (a.config != b.config) return a.config < b.config;
    return a.folder > b.folder;
  });
  return runs;
}

std::string RunIndexHtml(const std::vector<RunSummary>& runs) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
      "<title>hribench: every run</title>\n<style>\n"
      "body{font-family:\"DejaVu Sans\",Helvetica,Arial,sans-serif;margin:2em auto;"
      "max-width:1400px;padding:0 1em;color:#222;line-height:1.4}\n"
      "h1{border-bottom:2px solid #444}table{border-collapse:collapse;width:100%;font-size:.9em}\n"
      "th,td{border:1px solid #ccc;padding:.3em .6em;vertical-align:top;text-align:left}\n"
      "th{background:#eee}tbody tr:nth-child(even){background:#fafafa}td{overflow-wrap:anywhere}\n"
      "td:nth-child(1),td:nth-child(2),td:nth-child(5){white-space:nowrap}\n"
      ".v{display:inline-block;padding:0 "
      ".5em;border-radius:.8em;font-weight:bold;margin-right:.3em;"
      "white-space:nowrap}\n.holds{background:#d4f4dd;color:#146c2e}.fails{background:#fde2e1;"
      "color:#a51d2d}.unchecked{background:#eee;color:#555}.warn{background:#fff4ce;color:#7a5300}"
      "\n"
      ".bad{color:#a51d2d;font-weight:bold}.notes{color:#555;font-size:.9em}\n"
      "details summary{cursor:pointer;color:#1a5fb4}\n</style>\n</head>\n<body>\n"
      "<h1>hribench: every run</h1>\n";
  h += "<p class=\"notes\">" + std::to_string(runs.size()) +
       " run folders under <code>results/runs/&lt;config&gt;/&lt;time&gt;/</code>, newest first. "
       "Rebuilt after every run and by <code>hribench report</code>. Verdicts: the thesis claims "
       "each run checks (holds / does not hold / not checked).</p>\n";
  if (runs.empty()) return h + "<p>No runs yet.</p>\n</body>\n</html>\n";
  h += "<table>\n<thead><tr><th>started (UTC)</th><th>config</th><th>profile</th><th>experiment"
       "</th><th>commit</th><th>status</th><th>claims</th><th>report</th></tr></thead>\n<tbody>\n";
  for (const auto& r : runs) {
    const std::string rel = "runs/" + r.config + "/" + r.folder + "/";
    std::string when = r.start;  // "2026-12-15T16:31:10Z" -> "2026-12-15 16:31:10"
    if (when.size() == 20 && when[10] == 'T' && when.back() == 'Z') {
      when[10] = ' ';
      when.pop_back();
    }
    h += "<tr><td>" + HtmlEscape(when) + "</td><td>" + HtmlEscape(r.config) + "</td><td>" +
         HtmlEscape(r.profile) + "</td><td>" + HtmlEscape(r.experiment) + "</td><td><code>" +
         HtmlEscape(r.commit) + "</code></td><td" + (r.ok ? "" : " class=\"bad\"") + ">" +
         HtmlEscape(r.status) + "</td><td>";
    if (r.claim_lines.empty()) {
      h += r.title.empty() ? "" : "<span class=\"notes\">none checked</span>";
    } else {
      h += "<details><summary><span class=\"v holds\">" + std::to_string(r.holds) +
           " hold</span><span class=\"v fails\">" + std::to_string(r.fails) +
           " do not</span><span class=\"v unchecked\">" + std::to_string(r.unchecked) +
           " not checked</span></summary><ul>";
      for (const auto& l : r.claim_lines) h += "<li>" + HtmlEscape(l) + "</li>";
      h += "</ul></details>";
    }
    if (r.warnings > 0)
      h += "<span class=\"v warn\">" + std::to_string(r.warnings) + " data warning" +
           (r.warnings == 1 ? "" : "s") + "</span>";
    h += "</td><td>";
    if (!r.title.empty() || r.ok)
      h += "<a href=\"" + HtmlEscape(rel) + "report.html\">" +
           HtmlEscape(r.title.empty() ? "report" : r.title) + "</a>";
    else
      h += "<a href=\"" + HtmlEscape(rel) + "\">folder</a>";
    h += "</td></tr>\n";
  }
  return h + "</tbody>\n</table>\n</body>\n</html>\n";
}

std::string WriteRunIndex(const std::string& results_dir) {
  const std::string path = results_dir + "/index.html";
  WriteFileAtomic(path, RunIndexHtml(ScanRuns(results_dir)));
  return path;
}

std::string UpdateRunIndexFor(const std::string& run_dir) {
  try {
    fs::path run = fs::absolute(fs::path(run_dir)).lexically_normal();
    if (run.filename().empty()) run = run.parent_path();  // "…/<time>/"
    const fs::path runs = run.parent_path().parent_path();
    if (runs.filename() != "runs") return "";
    return WriteRunIndex(runs.parent_path().string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: results/index.html not rebuilt: %s\n", e.what());
    return "";
  }
}

int ReportCommand(const ReportCommandOptions& o) {
  const auto runs = ScanRuns(o.results_dir);
  const std::string index = WriteRunIndex(o.results_dir);
  std::printf("%s: %zu runs\n", index.c_str(), runs.size());
  if (!o.check) return 0;
  // (page, run folder or "", config) to check.
  std::vector<std::tuple<std::string, std::string, std::string>> pages = {{index, "", ""}};
  // The newest run of each config that has a report (runs are sorted newest first).
  std::error_code ec;
  std::set<std::string> configs;
  std::vector<RunSummary> newest;
  for (const auto& r : runs) {
    const fs::path run = fs::path(o.results_dir) / "runs" / r.config / r.folder;
    if (!fs::exists(run / "report.html", ec) || !configs.insert(r.config).second) continue;
    newest.push_back(r);
  }
  std::sort(newest.begin(), newest.end(),
            [](const RunSummary& a, const RunSummary& b) { return a.config < b.config; });
  for (const auto& r : newest) {
    const fs::path run = fs::absolute(fs::path(o.results_dir) / "runs" / r.config / r.folder);
    pages.emplace_back((run / "report.html").string(), run.string(), r.config);
  }
  for (const auto& d : o.run_dirs) {
    fs::path run = fs::absolute(d).lexically_normal();
    if (run.filename().empty()) run = run.parent_path();
    pages.emplace_back((run / "report.html").string(), run.string(),
                       run.parent_path().filename().string());
  }
  int bad = 0;
  for (const auto& [page, run, config] : pages) {
    BrowserCheckOptions bo;
    bo.chromium = o.chromium;
    if (!run.empty()) bo.screenshot = run + "/screenshot.png";
    BrowserCheckResult r;
    try {
      if (!fs::exists(page, ec)) {
        r.problems.push_back(page + " does not exist");
      } else {
        r = CheckPageInBrowser(page, bo);
      }
    } catch (const std::exception& e) {
      r.problems.push_back(e.what());
    }
    std::printf("%s: %s\n", page.c_str(), r.Summary().c_str());
    for (const auto& p : r.problems) std::printf("  problem: %s\n", p.c_str());
    if (!r.ok()) ++bad;
    if (r.ok() && !o.screenshots_dir.empty() && !run.empty()) {
      std::string name = config;
      for (const char* suffix : {"-small", "-full", "-tiny"}) {
        const std::string sfx = suffix;
        if (name.size() > sfx.size() &&
            name.compare(name.size() - sfx.size(), sfx.size(), sfx) == 0)
          name.resize(name.size() - sfx.size());
      }
      fs::create_directories(o.screenshots_dir, ec);
      const std::string to = o.screenshots_dir + "/" + name + ".png";
      WriteFileAtomic(to, ReadFile(bo.screenshot));
      std::printf("  screenshot: %s\n", to.c_str());
    }
  }
  std::printf("browser check: %zu pages, %d with problems\n", pages.size(), bad);
  return bad ? 1 : 0;
}

}  // namespace hribench::exp
