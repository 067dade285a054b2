#include "core/people/mot_challenge.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>

#include "core/util/error.h"

namespace hribench::people {

namespace {

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

double Number(const std::string& path, int line, int field, const std::string& text) {
  const std::string t = Trim(text);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v))
    throw Error(StrCat(path, ":", line, ": field ", field, " is '", t,
                       "', expected a finite number (MOTChallenge: frame, id, x, y, width, "
                       "height, confidence, ...)"));
  return v;
}

int Integer(const std::string& path, int line, int field, const std::string& text,
            const char* what) {
  const double v = Number(path, line, field, text);
  if (v != std::floor(v) || std::fabs(v) > 1e9)
    throw Error(StrCat(path, ":", line, ": field ", field, " (", what, ") is '", Trim(text),
                       "', expected an integer"));
  return static_cast<int>(v);
}

}  // namespace

std::map<int, std::vector<MotBox>> ReadMotChallenge(const std::string& path,
                                                    double min_confidence) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot read the MOTChallenge file");
  std::map<int, std::vector<MotBox>> frames;
  std::map<int, std::set<int>> ids;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (Trim(text).empty()) continue;
    const std::vector<std::string> f = Split(text, ',');
    if (f.size() < 6)
      throw Error(StrCat(path, ":", line, ": ", f.size(),
                         " fields, expected at least 6 (frame, id, x, y, width, height)"));
    const int frame = Integer(path, line, 1, f[0], "frame");
    MotBox b;
    b.id = Integer(path, line, 2, f[1], "id");
    b.x = Number(path, line, 3, f[2]);
    b.y = Number(path, line, 4, f[3]);
    b.w = Number(path, line, 5, f[4]);
    b.h = Number(path, line, 6, f[5]);
    if (f.size() > 6) b.confidence = Number(path, line, 7, f[6]);
    if (b.w < 0 || b.h < 0)
      throw Error(
          StrCat(path, ":", line, ": width ", b.w, " and height ", b.h, ", expected both >= 0"));
    if (b.confidence < min_confidence) continue;
    if (!ids[frame].insert(b.id).second)
      throw Error(StrCat(path, ":", line, ": id ", b.id, " appears twice in frame ", frame));
    frames[frame].push_back(b);
  }
  return frames;
}

double IouDistance(const MotBox& a, const MotBox& b) {
  const double ix = std::max(0.0, std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x));
  const double iy = std::max(0.0, std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y));
  const double inter = ix * iy;
  const double uni = a.w * a.h + b.w * b.h - inter;
  if (!(uni > 0)) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 - inter / uni;
}

MotSummary EvaluateMotChallenge(const std::map<int, std::vector<MotBox>>& gt,
                                const std::map<int, std::vector<MotBox>>& hyp,
                                double max_distance) {
  MotMetricsOptions o;
  o.max_distance = max_distance;
  o.hota_zero_distance = 1.0;  // S = 1 - d = IoU
  MotAccumulator acc(o);
  std::set<int> frames;
  for (const auto& [f, _] : gt) frames.insert(f);
  for (const auto& [f, _] : hyp) frames.insert(f);
  static const std::vector<MotBox> kNone;
  for (int f : frames) {
    auto g = gt.find(f);
    auto h = hyp.find(f);
    const std::vector<MotBox>& gb = g == gt.end() ? kNone : g->second;
    const std::vector<MotBox>& hb = h == hyp.end() ? kNone : h->second;
    std::vector<int> gid, hid;
    for (const auto& b : gb) gid.push_back(b.id);
    for (const auto& b : hb) hid.push_back(b.id);
    std::vector<std::vector<double>> d(gb.size(), std::vector<double>(hb.size()));
    for (size_t i = 0; i < gb.size(); ++i)
      for (size_t j = 0; j < hb.size(); ++j) d[i][j] = IouDistance(gb[i], hb[j]);
    const std::string err = acc.Update(gid, hid, d);
    HRIBENCH_CHECK(err.empty());  // ids are distinct per frame (ReadMotChallenge)
  }
  return acc.Compute();
}

}  // namespace hribench::people
