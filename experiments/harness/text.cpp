#include "experiments/harness/text.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "core/util/error.h"

namespace hribench::exp {

std::string Hex12(const std::string& hash) { return hash.substr(0, 12); }

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string IsoTime(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm;
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string IsoNow() { return IsoTime(std::chrono::system_clock::now()); }

std::string FormatDuration(double s) {
  if (s < 0 || !std::isfinite(s)) return "--:--";
  const long t = static_cast<long>(s + 0.5);
  char buf[32];
  if (t >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%02ld:%02ld", t / 60, t % 60);
  }
  return buf;
}

std::vector<std::string> SplitNonEmpty(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i <= s.size()) {
    const size_t j = std::min(s.find(sep, i), s.size());
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j + 1;
  }
  return out;
}

double NumberArg(const std::string& command, const std::string& key, const std::string& text,
                 bool positive) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) ||
      (positive && !(v > 0)))
    throw ConfigError(StrCat(command, ": ", key, "='", text, "': expected a ",
                             positive ? "positive number" : "number"));
  return v;
}

std::string Trim(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  return s.substr(i);
}

std::string Join(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

nlohmann::json ParamsJson(const ParamMap& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : m) j[k] = v.Canonical();
  return j;
}

std::string SweptText(const ParamMap& params, const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) {
    auto it = params.find(k);
    if (it == params.end()) continue;
    s += (s.empty() ? "" : " ") + (k.rfind("params.", 0) == 0 ? k.substr(7) : k) + "=" +
         it->second.ToString();
  }
  return s;
}

}  // namespace hribench::exp
