#include "core/speech/ngram.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "core/util/error.h"

namespace hribench::speech {

std::string NgramOptions::Check() const {
  if (order < 1 || order > 3) return "order: expected 1, 2 or 3";
  if (!(discount > 0 && discount < 1)) return "discount: expected a number in (0, 1)";
  return "";
}

namespace {
using Key = std::vector<std::string>;
std::string Log10(double p) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6f", p > 0 ? std::log10(p) : -99.0);
  return buf;
}
std::string Join(const Key& k) {
  std::string s;
  for (const auto& w : k) s += (s.empty() ? "" : " ") + w;
  return s;
}
}  // namespace

std::string TrainArpa(const std::vector<std::vector<std::string>>& sentences,
                      const NgramOptions& o) {
  const std::string err = o.Check();
  if (!err.empty()) throw Error("NgramOptions: " + err);
  const double d = o.discount;
  std::map<Key, double> c[4];     // c[n][n-gram]
  std::map<Key, double> hist[4];  // hist[n][history of length n-1] = sum of c[n] over words
  for (const auto& s : sentences) {
    Key w = {"<s>"};
    w.insert(w.end(), s.begin(), s.end());
    w.push_back("</s>");
    for (size_t i = 1; i < w.size(); ++i) {
      for (int n = 1; n <= o.order; ++n) {
        if (static_cast<int>(i) + 1 < n) break;
        Key g(w.begin() + static_cast<long>(i) + 1 - n, w.begin() + static_cast<long>(i) + 1);
        c[n][g] += 1;
        hist[n][Key(g.begin(), g.end() - 1)] += 1;
      }
    }
  }
  // Unigrams: discounted counts plus the discounted mass spread uniformly over words and <unk>.
  const double total = hist[1][Key{}];
  const double types = static_cast<double>(c[1].size());
  const double uniform = total > 0 ? d * types / total / (types + 1) : 1.0;
  std::map<Key, double> p[4];
  for (const auto& [g, n] : c[1]) p[1][g] = (n - d) / total + uniform;
  p[1][{"<unk>"}] = uniform;
  std::map<Key, double> bow;  // back-off weight alpha(h), h of length 1..order-1
  // Full probability of order n for the n-gram g: seen -> p[n], else alpha(h) * P_{n-1}.
  std::function<double(int, const Key&)> prob = [&](int n, const Key& g) -> double {
    auto it = p[n].find(g);
    if (it != p[n].end()) return it->second;
    if (n == 1) return uniform;
    auto b = bow.find(Key(g.begin(), g.end() - 1));
    return (b == bow.end() ? 1.0 : b->second) * prob(n - 1, Key(g.begin() + 1, g.end()));
  };
  // Back-off weights for the histories of order n, once the lower orders are final.
  for (int n = 2; n <= o.order; ++n) {
    for (const auto& [g, cnt] : c[n]) p[n][g] = (cnt - d) / hist[n].at(Key(g.begin(), g.end() - 1));
    std::map<Key, std::pair<double, double>> sums;  // h -> (sum P_n seen, sum P_{n-1} seen)
    for (const auto& [g, pr] : p[n]) {
      auto& s = sums[Key(g.begin(), g.end() - 1)];
      s.first += pr;
      s.second += prob(n - 1, Key(g.begin() + 1, g.end()));
    }
    for (const auto& [h, s] : sums) {
      const double num = 1 - s.first, den = 1 - s.second;
      bow[h] = den > 1e-12 ? std::max(num, 1e-12) / den : 1e-12;
    }
  }
  std::string out = "\\data\\\n";
  const size_t n1 = p[1].size() + 1;  // + <s>
  out += "ngram 1=" + std::to_string(n1) + "\n";
  for (int n = 2; n <= o.order; ++n)
    out += "ngram " + std::to_string(n) + "=" + std::to_string(p[n].size()) + "\n";
  for (int n = 1; n <= o.order; ++n) {
    out += "\n\\" + std::to_string(n) + "-grams:\n";
    std::map<Key, double> grams = p[n];
    if (n == 1) grams[{"<s>"}] = 0;
    for (const auto& [g, pr] : grams) {
      out += Log10(pr) + " " + Join(g);
      if (n < o.order) {
        auto b = bow.find(g);
        if (b != bow.end())
          out += " " + Log10(b->second);
        else if (n == 1 && g[0] != "</s>")
          out += " 0.000000";
      }
      out += "\n";
    }
  }
  out += "\n\\end\\\n";
  return out;
}

}  // namespace hribench::speech
