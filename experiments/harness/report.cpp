#include "experiments/harness/report.h"

#include <algorithm>
#include <cstdio>
#include <regex>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/outputs.h"

namespace hribench::exp {

namespace {

// Reference table for `t`, or an error note when it cannot be read.
struct Reference {
  bool wanted = false;
  bool found = false;
  Table table;
  std::string path;
  std::string note;
};

Reference LoadReference(const Table& t, const std::string& reference_dir) {
  Reference r;
  if (t.thesis_reference.empty()) return r;
  r.wanted = true;
  r.path = (reference_dir.empty() ? std::string(".") : reference_dir) + "/" + t.thesis_reference +
           ".csv";
  if (!FileExists(r.path)) {
    r.note = "Thesis reference table '" + t.thesis_reference + "' not found (" + r.path + ").";
    return r;
  }
  try {
    r.table = ReadCsvTable(r.path);
    r.found = true;
  } catch (const Error& e) {
    r.note = "Thesis reference table '" + t.thesis_reference + "' could not be read: " + e.what();
  }
  return r;
}

// Provenance fields for the summary: (label, value text), first present key wins.
std::vector<std::pair<std::string, std::string>> ProvenanceSummary(const nlohmann::json& p) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!p.is_object()) return out;
  const std::vector<std::pair<std::string, std::vector<std::string>>> fields = {
      {"commit", {"git_commit", "commit"}},
      {"dirty", {"git_dirty", "dirty"}},
      {"machine", {"machine", "hostname"}},
      {"cores", {"cores", "hardware_threads"}},
      {"threads", {"threads"}},
      {"wall time (s)", {"wall_seconds", "wall_time_s", "wall_time"}},
      {"started", {"start", "started"}},
      {"finished", {"end", "finished"}},
      {"version", {"hribench_version", "version"}},
      {"compiler", {"compiler"}},
      {"config", {"config"}},
      {"jobs", {"jobs"}}};
  for (const auto& [label, keys] : fields) {
    for (const auto& k : keys) {
      if (!p.contains(k)) continue;
      const auto& v = p[k];
      std::string text;
      if (v.is_string()) {
        text = v.get<std::string>();
      } else if (v.is_object() && label == "machine") {  // {"host","system","release","arch"}
        for (const char* f : {"host", "system", "release", "arch"})
          if (v.contains(f) && v[f].is_string()) text += (text.empty() ? "" : " ") + v[f].get<std::string>();
      } else if (v.is_object()) {  // flat objects such as jobs: "total 3, computed 3, ..."
        for (auto it = v.begin(); it != v.end(); ++it)
          text += (text.empty() ? "" : ", ") + it.key() + " " +
                  (it.value().is_string() ? it.value().get<std::string>() : it.value().dump());
      } else if (v.is_number_float()) {
        char buf[32];
        std::snprintf(buf, sizeof(buf), "%.2f", v.get<double>());
        text = buf;
      } else {
        text = v.dump();
      }
      out.emplace_back(label, text);
      break;
    }
  }
  return out;
}

std::string Fence(const std::string& body) {
  size_t longest = 0, run = 0;
  for (char c : body) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return std::string(std::max<size_t>(3, longest + 1), '`');
}

std::string MdText(const std::string& s) {  // inline text in Markdown headings / paragraphs
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '\n') out += ' ';
    else out += c;
  }
  return out;
}

// The provenance record without the per-job lists (seeds, job_times), which are in provenance.json.
std::string ProvenanceDump(const nlohmann::json& p) {
  nlohmann::json q = p;
  if (q.is_object())
    for (const char* k : {"seeds", "job_times"})
      if (q.contains(k)) q[k] = "(" + std::to_string(q[k].size()) + " entries, see provenance.json)";
  return q.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string HtmlTable(const Table& t) {
  std::string h = "<table>\n<thead><tr>";
  for (const auto& c : t.columns) {
    std::string label = c.label.empty() ? c.name : c.label;
    if (!c.unit.empty()) label += " (" + c.unit + ")";
    h += "<th>" + HtmlEscape(label) + "</th>";
  }
  h += "</tr></thead>\n<tbody>\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    h += "<tr>";
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const auto k = t.rows[r][c].kind;
      const bool num = k == Cell::Kind::kInt || k == Cell::Kind::kReal;
      std::string cell = HtmlEscape(t.Format(r, c));
      cell = std::regex_replace(cell, std::regex("\n"), "<br>");
      h += std::string(num ? "<td class=\"num\">" : "<td>") + cell + "</td>";
    }
    h += "</tr>\n";
  }
  return h + "</tbody>\n</table>\n";
}

// Escaped Markdown paragraph with **bold**, `code` and line breaks rendered.
std::string HtmlParagraph(const std::string& md) {
  std::string s = HtmlEscape(md);
  s = std::regex_replace(s, std::regex("`([^`]+)`"), "<code>$1</code>");
  s = std::regex_replace(s, std::regex("\\*\\*([^*]+)\\*\\*"), "<strong>$1</strong>");
  s = std::regex_replace(s, std::regex("\n"), "<br>\n");
  return "<p>" + s + "</p>\n";
}

const char* kCss =
    R"(body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:1em auto;max-width:1400px;padding:0 1em;color:#222;line-height:1.4}
h1{border-bottom:2px solid #444;margin:.2em 0 .3em;font-size:1.7em}h2{border-bottom:1px solid #bbb;margin-top:1.6em}h2#claims{margin-top:.6em}
table{border-collapse:collapse;margin:.5em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .6em;vertical-align:top}
th{background:#eee}td.num{text-align:right;font-variant-numeric:tabular-nums}
tbody tr:nth-child(even){background:#fafafa}
.pair{display:flex;flex-wrap:wrap;gap:2em;align-items:flex-start}
.side{flex:1 1 0;min-width:320px;overflow-x:auto}
.side h4{margin:.3em 0}.ours h4{color:#1a5fb4}.thesis h4{color:#a51d2d}
.note{background:#fff4ce;border-left:4px solid #e5a50a;padding:.4em .8em}
.error{background:#fde2e1;border-left:4px solid #c01c28;padding:.4em .8em}
.notes{color:#555;font-size:.9em}
pre{background:#f4f4f4;padding:.8em;overflow-x:auto}
figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
.lead{margin-top:0}
.wide{overflow-x:auto}
table.claims{width:100%;font-size:.84em;line-height:1.3}table.claims td{overflow-wrap:break-word}
table.claims td:nth-child(1){white-space:nowrap}table.claims td:nth-child(2){width:24%}
table.claims td:nth-child(3){width:12%}table.claims td:nth-child(4){width:26%}
.sec{color:#666;font-size:.92em}
.v{display:inline-block;padding:.05em .5em;border-radius:.8em;font-weight:bold;white-space:nowrap}
.v.holds{background:#d4f4dd;color:#146c2e}.v.fails{background:#fde2e1;color:#a51d2d}
.v.unchecked{background:#eee;color:#555}
nav.toc{margin:1.5em 0;padding:.4em .8em;background:#f4f6fa;border:1px solid #dde}
figure img{height:auto}
dl.prov{display:grid;grid-template-columns:max-content auto;gap:.2em 1em}dl.prov dt{font-weight:bold}dl.prov dd{margin:0}
)";

const char* VerdictClass(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kDoesNotHold:
      return "fails";
    case Verdict::kNotChecked:
      return "unchecked";
  }
  return "unchecked";
}

// "2 hold, 1 does not hold, 3 not checked (of 6 claims)."
std::string VerdictCounts(const std::vector<Claim>& claims) {
  if (claims.empty()) return "This run checks no quantitative claim of the thesis.";
  size_t n[3] = {0, 0, 0};
  for (const auto& c : claims) ++n[static_cast<int>(c.verdict)];
  return std::to_string(n[0]) + " hold, " + std::to_string(n[1]) + " do not hold, " +
         std::to_string(n[2]) + " not checked (of " + std::to_string(claims.size()) + " claims).";
}

// Markdown table cell: no pipes or newlines.
std::string MdCell(const std::string& s) {
  std::string out;
  for (char c : MdText(s)) {
    if (c == '|')
      out += "\\|";
    else
      out += c;
  }
  return out;
}

// "figure_5_12_precision_recall_random_views" -> "Fig. 5.12", "table_5_1_best_selection" ->
// "Table 5.1"; other names unchanged.
std::string ShortLink(const std::string& name) {
  std::smatch m;
  static const std::regex re("^(figure|table)_(\\d+)_(\\d+)_.*");
  if (std::regex_match(name, m, re))
    return std::string(m[1].str() == "figure" ? "Fig. " : "Table ") + m[2].str() + "." + m[3].str();
  static const std::regex plain("^(figure|table)_(\\d+)_(.*)$");
  if (std::regex_match(name, m, plain)) {
    std::string words = m[3].str();
    std::replace(words.begin(), words.end(), '_', ' ');
    return std::string(m[1].str() == "figure" ? "figure: " : "table: ") + words;
  }
  return name;
}

}  // namespace

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kDoesNotHold:
      return "does not hold";
    case Verdict::kNotChecked:
      return "not checked";
  }
  return "not checked";
}

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string ReportMarkdown(const ReportInput& in) {
  std::string m = "# " + MdText(in.title.empty() ? in.experiment : in.title) + "\n\n";
  m += "Experiment `" + in.experiment + "`";
  if (!in.description.empty()) m += ": " + MdText(in.description);
  m += "\n\n## Thesis claims checked by this run\n\n" + VerdictCounts(in.claims) + "\n\n";
  if (!in.claims.empty()) {
    m += "| section | claim (thesis) | thesis | ours | verdict | why | source |\n";
    m += "|---|---|---|---|---|---|---|\n";
    for (const auto& c : in.claims)
      m += "| " + MdCell(c.section) + " | " + MdCell(c.claim) + " | " + MdCell(c.thesis) + " | " +
           MdCell(c.ours) + " | **" + VerdictName(c.verdict) + "** | " + MdCell(c.why) + " | " +
           (c.link.empty() ? std::string() : "`" + MdCell(c.link) + "`") + " |\n";
  }

  m += "\n## Warnings\n\n";
  if (in.warnings.empty()) m += "None.\n";
  for (const auto& w : in.warnings) m += "> " + MdText(w) + "\n\n";

  m += "\n## Failed jobs\n\n";
  if (in.failed_jobs.empty()) m += "None.\n";
  for (const auto& f : in.failed_jobs) m += "- " + MdText(f) + "\n";

  m += "\n## Figures\n";
  if (in.plots.empty()) m += "\nThis run produced no plots.\n";
  for (const auto& p : in.plots) {
    const std::string title = MdText(p.title.empty() ? p.name : p.title);
    m += "\n### " + title + "\n\n![" + title + "](plots/" + p.name + ".png)\n\n";
    m += "[SVG](plots/" + p.name + ".svg), data `plots/" + p.name + ".dat`, script `plots/" +
         p.name + ".gp`\n";
  }

  m += "\n## Tables\n";
  if (in.tables.empty()) m += "\nThis run produced no tables.\n";
  for (const auto& t : in.tables) {
    m += "\n### " + MdText(t.title.empty() ? t.name : t.title) + "\n\n";
    m += "File: `tables/" + t.name + ".csv`\n\n";
    const Reference ref = LoadReference(t, in.reference_dir);
    m += "#### hribench (this run)\n\n" + MarkdownPipeTable(t);
    if (!t.notes.empty()) m += "\n" + t.notes + "\n";
    if (ref.wanted) {
      m += "\n#### Thesis (reference): `" + t.thesis_reference + "`\n\n";
      m += ref.found ? MarkdownPipeTable(ref.table) : "> **Note:** " + MdText(ref.note) + "\n";
    }
  }

  m += "\n## Other findings\n\n";
  if (in.findings.empty()) m += "None.\n";
  for (const auto& f : in.findings) m += f + "\n\n";

  m += "\n## Provenance\n\n";
  const auto prov = ProvenanceSummary(in.provenance);
  if (prov.empty()) m += "No provenance recorded.\n";
  for (const auto& [k, v] : prov) m += "- **" + k + "**: " + MdText(v) + "\n";

  const std::string fence = Fence(in.config_text);
  m += "\n## Resolved configuration\n\n" + fence + "yaml\n" + in.config_text;
  if (!in.config_text.empty() && in.config_text.back() != '\n') m += "\n";
  m += fence + "\n";
  if (!in.provenance.is_null()) {
    const std::string pj = ProvenanceDump(in.provenance);
    const std::string pf = Fence(pj);
    m += "\n## Provenance record\n\n" + pf + "json\n" + pj + "\n" + pf + "\n";
  }
  return m;
}

std::string ReportHtml(const ReportInput& in) {
  const std::string title = in.title.empty() ? in.experiment : in.title;
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += "<title>" + HtmlEscape(title) + "</title>\n<style>\n" + kCss + "</style>\n</head>\n<body>\n";
  h += "<h1>" + HtmlEscape(title) + "</h1>\n";
  h += "<p class=\"lead\">Experiment <code>" + HtmlEscape(in.experiment) + "</code>";
  if (!in.description.empty()) h += ": " + HtmlEscape(in.description);
  const auto prov = ProvenanceSummary(in.provenance);
  std::string brief;
  for (const auto& [k, v] : prov)
    if (k == "commit" || k == "started" || k == "config")
      brief += (brief.empty() ? "" : " &middot; ") + HtmlEscape(k) + " " +
               HtmlEscape(k == "commit" ? v.substr(0, 10) : v);
  if (!brief.empty()) h += "<br><span class=\"notes\">" + brief + "</span>";
  h += "</p>\n";

  h += "<h2 id=\"claims\">Thesis claims checked by this run</h2>\n";
  h += "<p>" + HtmlEscape(VerdictCounts(in.claims)) + "</p>\n";
  if (!in.claims.empty()) {
    h += "<div class=\"wide\"><table class=\"claims\">\n<thead><tr><th>verdict</th><th>claim "
         "(thesis's words, section)</th><th>thesis</th><th>ours</th><th>why, source</th></tr>"
         "</thead>\n<tbody>\n";
    for (const auto& c : in.claims) {
      h += "<tr><td><span class=\"v " + std::string(VerdictClass(c.verdict)) + "\">" +
           VerdictName(c.verdict) + "</span></td><td>" + HtmlEscape(c.claim) +
           "<br><span class=\"sec\">" + HtmlEscape(c.section) + "</span></td><td>" +
           HtmlEscape(c.thesis) + "</td><td>" + HtmlEscape(c.ours) + "</td><td>" +
           HtmlEscape(c.why);
      if (!c.link.empty())
        h += " <span class=\"sec\">(<a href=\"#" + HtmlEscape(c.link) + "\">" +
             HtmlEscape(ShortLink(c.link)) + "</a>)</span>";
      h += "</td></tr>\n";
    }
    h += "</tbody>\n</table></div>\n";
  }

  h += "<h2 id=\"warnings\">Warnings</h2>\n";
  if (in.warnings.empty()) h += "<p>None.</p>\n";
  for (const auto& w : in.warnings) h += "<div class=\"error\">" + HtmlParagraph(w) + "</div>\n";

  h += "<h2 id=\"failed\">Failed jobs</h2>\n";
  if (in.failed_jobs.empty()) {
    h += "<p>None.</p>\n";
  } else {
    h += "<ul class=\"error\">\n";
    for (const auto& f : in.failed_jobs) h += "<li>" + HtmlEscape(f) + "</li>\n";
    h += "</ul>\n";
  }

  h += "<nav class=\"toc\"><strong>Contents:</strong> <a href=\"#figures\">Figures (" +
       std::to_string(in.plots.size()) + ")</a> &middot; <a href=\"#tables\">Tables (" +
       std::to_string(in.tables.size()) +
       ")</a> &middot; <a href=\"#findings\">Other findings</a> &middot; <a "
       "href=\"#provenance\">Provenance</a> &middot; <a href=\"#config\">Configuration</a></nav>\n";

  h += "<h2 id=\"figures\">Figures</h2>\n";
  if (in.plots.empty()) h += "<p>This run produced no plots.</p>\n";
  for (const auto& p : in.plots) {
    const std::string pt = HtmlEscape(p.title.empty() ? p.name : p.title);
    const std::string stem = "plots/" + HtmlEscape(p.name);
    h += "<figure id=\"" + HtmlEscape(p.name) + "\">\n<img src=\"" + stem + ".png\" alt=\"" + pt +
         "\">\n<figcaption>" + pt + " (<a href=\"" + stem + ".svg\">SVG</a>, <a href=\"" + stem +
         ".dat\">data</a>, <a href=\"" + stem +
         ".gp\">gnuplot script</a>)</figcaption>\n</figure>\n";
  }

  h += "<h2 id=\"tables\">Tables</h2>\n";
  if (in.tables.empty()) h += "<p>This run produced no tables.</p>\n";
  std::set<std::string> plot_names;
  for (const auto& p : in.plots) plot_names.insert(p.name);
  for (const auto& t : in.tables) {
    // A table that has a plot of the same name (its data) gets its own anchor; links go to the
    // plot.
    const std::string id = plot_names.count(t.name) ? "table-" + t.name : t.name;
    h += "<h3 id=\"" + HtmlEscape(id) + "\">" + HtmlEscape(t.title.empty() ? t.name : t.title) +
         "</h3>\n";
    h += "<p class=\"notes\">File: <a href=\"tables/" + HtmlEscape(t.name) + ".csv\">tables/" +
         HtmlEscape(t.name) + ".csv</a></p>\n";
    const Reference ref = LoadReference(t, in.reference_dir);
    h += "<div class=\"pair\">\n<div class=\"side ours\">\n<h4>hribench (this run)</h4>\n" +
         HtmlTable(t);
    if (!t.notes.empty()) h += "<p class=\"notes\">" + HtmlEscape(t.notes) + "</p>\n";
    h += "</div>\n";
    if (ref.wanted) {
      h += "<div class=\"side thesis\">\n<h4>Thesis (reference): <code>" +
           HtmlEscape(t.thesis_reference) + "</code></h4>\n";
      h += ref.found ? HtmlTable(ref.table)
                     : "<p class=\"note\"><strong>Note:</strong> " + HtmlEscape(ref.note) + "</p>\n";
      h += "</div>\n";
    }
    h += "</div>\n";
  }

  h += "<h2 id=\"findings\">Other findings</h2>\n";
  if (in.findings.empty()) h += "<p>None.</p>\n";
  for (const auto& f : in.findings) h += HtmlParagraph(f);

  h += "<h2 id=\"provenance\">Provenance</h2>\n";
  if (prov.empty()) {
    h += "<p>No provenance recorded.</p>\n";
  } else {
    h += "<dl class=\"prov\">\n";
    for (const auto& [k, v] : prov)
      h += "<dt>" + HtmlEscape(k) + "</dt><dd>" + HtmlEscape(v) + "</dd>\n";
    h += "</dl>\n";
  }

  h += "<h2 id=\"config\">Resolved configuration</h2>\n<pre>" + HtmlEscape(in.config_text) +
       "</pre>\n";
  if (!in.provenance.is_null())
    h += "<details><summary>Provenance record</summary>\n<pre>" +
         HtmlEscape(ProvenanceDump(in.provenance)) + "</pre>\n</details>\n";
  h += "</body>\n</html>\n";
  return h;
}

nlohmann::json ClaimsJson(const ReportInput& in) {
  nlohmann::json j;
  j["title"] = in.title.empty() ? in.experiment : in.title;
  j["experiment"] = in.experiment;
  j["claims"] = nlohmann::json::array();
  for (const auto& c : in.claims)
    j["claims"].push_back({{"section", c.section},
                           {"claim", c.claim},
                           {"thesis", c.thesis},
                           {"ours", c.ours},
                           {"verdict", VerdictName(c.verdict)},
                           {"why", c.why},
                           {"link", c.link}});
  j["warnings"] = in.warnings;
  j["failed_jobs"] = in.failed_jobs.size();
  return j;
}

void WriteReport(const ReportInput& in, const std::string& run_dir) {
  WriteFileAtomic(
      run_dir + "/claims.json",
      ClaimsJson(in).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  WriteFileAtomic(run_dir + "/report.md", ReportMarkdown(in));
  WriteFileAtomic(run_dir + "/report.html", ReportHtml(in));
}

}  // namespace hribench::exp
