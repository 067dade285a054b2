// Checks a report as a reader's browser shows it: renders an HTML page in headless Chromium
// (Debian's `chromium`) and reports what a reader would find broken.
//  - every <img src> and <a href> that points into the run folder resolves to a file (or, for
//    "#id", to an element of the page), checked on the file system;
//  - every image loaded and decoded in the browser (naturalWidth > 0);
//  - nothing overflows the page width at the window width (document scrollWidth <= innerWidth;
//    wide tables scroll inside their own box);
//  - optionally a screenshot of the top of the page (the first window_height pixels).
// The page itself carries no script: Chromium loads an instrumented copy written beside it (same
// folder, so relative links resolve the same) whose appended script records the measurements into
// the DOM that --dump-dom prints; the copy is removed afterwards.
#pragma once

#include <string>
#include <vector>

namespace hribench::exp {

struct BrowserCheckOptions {
  std::string chromium;       // executable; "" = $HRIBENCH_CHROMIUM, else "chromium" on PATH
  int window_width = 1280;    // px, a laptop browser window
  int window_height = 900;    // px, the screenshot's height ("the top of the report")
  std::string screenshot;     // PNG path to write ("" = none)
  int timeout_seconds = 90;   // per Chromium run
  std::string Check() const;  // "" when valid, else a message
};

struct BrowserCheckResult {
  bool rendered = false;              // Chromium ran and the measurements came back
  std::vector<std::string> problems;  // one line per broken image/link/overflow; empty = fine
  int scroll_width = 0, inner_width = 0;
  int images = 0, links = 0;  // how many were checked
  double seconds = 0;         // wall time of the Chromium run
  bool ok() const { return rendered && problems.empty(); }
  std::string Summary() const;  // one line
};

// Local targets (images and links) of an HTML document: the values of src="..." and href="..."
// attributes, HTML entities decoded; kind = "img" or "a" (other tags' src/href are "link").
struct PageTarget {
  std::string kind, value;
};
std::vector<PageTarget> PageTargets(const std::string& html);

// Checks `html_path`. Throws hribench::Error when the file cannot be read or Chromium cannot be
// started; a page Chromium renders with problems is a result with problems, not a throw.
BrowserCheckResult CheckPageInBrowser(const std::string& html_path, const BrowserCheckOptions& o);

}  // namespace hribench::exp
