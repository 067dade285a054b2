#include "experiments/harness/browser_check.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

std::string Unescape(std::string s) {
  static const std::pair<const char*, const char*> kEntities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [from, to] : kEntities) {
    size_t pos = 0;
    const std::string f = from;
    while ((pos = s.find(f, pos)) != std::string::npos) {
      s.replace(pos, f.size(), to);
      pos += std::string(to).size();
    }
  }
  return s;
}

std::string PercentDecode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string ShellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The script appended to the instrumented copy: measurements as JSON in <pre id="hb-check">.
const char* kProbe = R"(<script>
window.addEventListener('load', function () {
  var de = document.documentElement, iw = window.innerWidth, wide = [];
  var all = document.body.getElementsByTagName('*');
  for (var i = 0; i < all.length; ++i) {
    var r = all[i].getBoundingClientRect();
    if (r.right > iw + 1 && wide.length < 10) {
      var inside = false;  // inside a box that scrolls horizontally on its own
      for (var p = all[i].parentElement; p && p !== document.body; p = p.parentElement) {
        var ox = getComputedStyle(p).overflowX;
        if (ox === 'auto' || ox === 'scroll' || ox === 'hidden') { inside = true; break; }
      }
      if (!inside) wide.push(all[i].tagName.toLowerCase() + (all[i].id ? '#' + all[i].id : '') +
                             ' right edge ' + Math.round(r.right) + ' px');
    }
  }
  var broken = [];
  for (var k = 0; k < document.images.length; ++k) {
    var im = document.images[k];
    if (!(im.complete && im.naturalWidth > 0)) broken.push(im.getAttribute('src'));
  }
  var out = {scrollWidth: de.scrollWidth, innerWidth: iw, images: document.images.length,
             broken: broken, wide: wide};
  var pre = document.createElement('pre');
  pre.id = 'hb-check';
  pre.style.display = 'none';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>
)";

}  // namespace

std::string BrowserCheckOptions::Check() const {
  if (window_width < 320 || window_width > 8000) return "window_width must be in [320, 8000] px";
  if (window_height < 200 || window_height > 8000) return "window_height must be in [200, 8000] px";
  if (timeout_seconds < 1) return "timeout_seconds must be >= 1";
  return "";
}

std::string BrowserCheckResult::Summary() const {
  return StrCat(ok() ? "ok" : "FAILED", ": ", images, " images, ", links, " links, page ",
                scroll_width, " px wide in a ", inner_width, " px window, ", problems.size(),
                " problems (", static_cast<int>(seconds * 10) / 10.0, " s in Chromium)");
}

std::vector<PageTarget> PageTargets(const std::string& html) {
  std::vector<PageTarget> out;
  static const std::regex tag("<(\\w+)\\b[^>]*?\\b(src|href)=\"([^\"]*)\"", std::regex::icase);
  for (auto it = std::sregex_iterator(html.begin(), html.end(), tag); it != std::sregex_iterator();
       ++it) {
    std::string name = (*it)[1].str();
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out.push_back({name == "img" ? "img" : name == "a" ? "a" : "link", Unescape((*it)[3].str())});
  }
  return out;
}

BrowserCheckResult CheckPageInBrowser(const std::string& html_path, const BrowserCheckOptions& o) {
  if (const std::string err = o.Check(); !err.empty()) throw Error("browser check: " + err);
  BrowserCheckResult res;
  const fs::path page = fs::absolute(html_path).lexically_normal();
  const std::string html = ReadFile(page.string());
  const fs::path dir = page.parent_path();

  // 1. Every local target exists.
  std::set<std::string> ids;
  static const std::regex id_re("\\bid=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id_re);
       it != std::sregex_iterator(); ++it)
    ids.insert(Unescape((*it)[1].str()));
  for (const auto& t : PageTargets(html)) {
    const std::string& v = t.value;
    if (t.kind == "img")
      ++res.images;
    else
      ++res.links;
    if (v.empty()) {
      res.problems.push_back("empty " + t.kind + " target");
      continue;
    }
    static const std::regex scheme("^[a-zA-Z][a-zA-Z0-9+.-]*:");
    if (std::regex_search(v, scheme) && v.rfind("file:", 0) != 0) continue;  // http:, mailto:
    if (v[0] == '#') {
      if (!ids.count(PercentDecode(v.substr(1))))
        res.problems.push_back("link " + v + ": no element with id '" + v.substr(1) + "'");
      continue;
    }
    std::string rel = v.substr(0, v.find_first_of("?#"));
    if (rel.rfind("file://", 0) == 0) rel = rel.substr(7);
    const fs::path target = rel[0] == '/' ? fs::path(PercentDecode(rel)) : dir / PercentDecode(rel);
    std::error_code ec;
    if (!fs::exists(target, ec))
      res.problems.push_back((t.kind == "img" ? "image " : "link ") + v + ": " +
                             target.lexically_normal().string() + " does not exist");
    else if (t.kind == "img" && fs::file_size(target, ec) == 0)
      res.problems.push_back("image " + v + ": empty file");
  }

  // 2. Render the instrumented copy.
  std::string chromium = o.chromium;
  if (chromium.empty()) {
    const char* env = std::getenv("HRIBENCH_CHROMIUM");
    chromium = env && *env ? env : "chromium";
  }
  std::string probe_html = html;
  const size_t body_end = probe_html.rfind("</body>");
  probe_html.insert(body_end == std::string::npos ? probe_html.size() : body_end, kProbe);
  const fs::path probe = dir / StrCat(".browser-check-", ::getpid(), ".html");
  WriteFileAtomic(probe.string(), probe_html);
  const std::string profile = (fs::temp_directory_path() / StrCat("hribench-chromium-", ::getpid(),
                                                                  "-", page.filename().string()))
                                  .string();
  std::string cmd =
      StrCat("timeout ", o.timeout_seconds, " ", ShellQuote(chromium),
             " --headless --no-sandbox --disable-gpu --hide-scrollbars --no-first-run "
             "--disable-extensions --allow-file-access-from-files --user-data-dir=",
             ShellQuote(profile), " --window-size=", o.window_width, ",", o.window_height,
             " --virtual-time-budget=10000 --run-all-compositor-stages-before-draw");
  const std::string shot_tmp = o.screenshot.empty() ? "" : o.screenshot + ".tmp.png";
  if (!shot_tmp.empty()) cmd += " --screenshot=" + ShellQuote(fs::absolute(shot_tmp).string());
  cmd += " --dump-dom " + ShellQuote("file://" + probe.string()) + " 2>/dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string dom;
  if (p) {
    char buf[8192];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) dom.append(buf, n);
  }
  const int st = p ? ::pclose(p) : -1;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::error_code ec;
  fs::remove(probe, ec);
  fs::remove_all(profile, ec);
  if (!p) throw Error("browser check: cannot start " + chromium);
  const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (code == 127)
    throw Error("browser check: " + chromium +
                " not found (install Debian's chromium: scripts/setup.sh)");
  const size_t a = dom.find("<pre id=\"hb-check\""), b = dom.find("</pre>", a);
  if (a == std::string::npos || b == std::string::npos) {
    res.problems.push_back(StrCat("Chromium (exit ", code, ") did not render ", page.string(),
                                  code == 124 ? " within the timeout" : ""));
    return res;
  }
  const size_t gt = dom.find('>', a);
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(Unescape(dom.substr(gt + 1, b - gt - 1)));
  } catch (const std::exception& e) {
    res.problems.push_back(std::string("unreadable measurements from Chromium: ") + e.what());
    return res;
  }
  res.rendered = true;
  res.scroll_width = m.value("scrollWidth", 0);
  res.inner_width = m.value("innerWidth", 0);
  for (const auto& s : m.value("broken", nlohmann::json::array()))
    res.problems.push_back("image " + s.get<std::string>() + " did not load in Chromium");
  if (res.scroll_width > res.inner_width) {
    std::string what;
    for (const auto& w : m.value("wide", nlohmann::json::array()))
      what += (what.empty() ? "" : "; ") + w.get<std::string>();
    res.problems.push_back(StrCat("page overflows the window: ", res.scroll_width, " px wide in a ",
                                  res.inner_width, " px window",
                                  what.empty() ? "" : " (" + what + ")"));
  }
  if (!shot_tmp.empty()) {
    if (!fs::exists(shot_tmp, ec) || fs::file_size(shot_tmp, ec) == 0) {
      res.problems.push_back("Chromium wrote no screenshot " + shot_tmp);
    } else {
      fs::rename(shot_tmp, o.screenshot, ec);
      if (ec) res.problems.push_back("cannot move the screenshot to " + o.screenshot);
    }
  }
  return res;
}

}  // namespace hribench::exp
