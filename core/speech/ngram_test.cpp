#include "core/speech/ngram.h"

#include <catch.hpp>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "core/util/error.h"

using namespace hribench;
using namespace hribench::speech;

namespace {
// A minimal ARPA reader and back-off evaluator, to check the written model independently.
struct Arpa {
  std::map<std::string, std::pair<double, double>> g;  // "w1 w2" -> (log10 p, log10 bow)
  double P(const std::vector<std::string>& ctx, const std::string& w) const {
    for (size_t k = 0; k <= ctx.size(); ++k) {  // longest context first
      std::string key;
      for (size_t i = k; i < ctx.size(); ++i) key += ctx[i] + " ";
      key += w;
      auto it = g.find(key);
      if (it == g.end()) continue;
      double lp = it->second.first;
      for (size_t j = 0; j < k; ++j) {  // back-off weights of the dropped contexts
        std::string h;
        for (size_t i = j; i < ctx.size(); ++i) h += (h.empty() ? "" : " ") + ctx[i];
        auto b = g.find(h);
        if (b != g.end()) lp += b->second.second;
      }
      return std::pow(10.0, lp);
    }
    return 0;
  }
};
Arpa Read(const std::string& text, int* order) {
  Arpa a;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (line.size() > 2 && line[0] == '\\' && line.find("-grams:") != std::string::npos) {
      n = line[1] - '0';
      *order = n;
      continue;
    }
    if (n == 0 || line.empty() || line[0] == '\\') continue;
    std::istringstream ls(line);
    double lp;
    ls >> lp;
    std::vector<std::string> w(n);
    for (auto& x : w) ls >> x;
    double bow = 0;
    ls >> bow;
    std::string key;
    for (const auto& x : w) key += (key.empty() ? "" : " ") + x;
    a.g[key] = {lp, bow};
  }
  return a;
}
}  // namespace

TEST_CASE("ngram: every conditional distribution of the ARPA model sums to one") {
  const std::vector<std::vector<std::string>> s = {{"go", "to", "the", "kitchen"},
                                                   {"go", "to", "the", "bedroom"},
                                                   {"bring", "me", "the", "mug"},
                                                   {"take", "the", "mug", "to", "the", "kitchen"}};
  const std::string arpa = TrainArpa(s);
  CHECK(arpa.rfind("\\data\\\nngram 1=", 0) == 0);
  CHECK(arpa.find("\\3-grams:") != std::string::npos);
  CHECK(arpa == TrainArpa(s));  // deterministic
  int order = 0;
  const Arpa a = Read(arpa, &order);
  REQUIRE(order == 3);
  std::set<std::string> vocab = {"</s>", "<unk>"};
  for (const auto& x : s) vocab.insert(x.begin(), x.end());
  for (const std::vector<std::string>& ctx : std::vector<std::vector<std::string>>{
           {"<s>", "go"}, {"to", "the"}, {"the", "mug"}, {"kitchen", "go"}, {"the"}, {"<s>"}}) {
    double sum = 0;
    for (const auto& w : vocab) sum += a.P(ctx, w);
    INFO(ctx.back());
    CHECK(sum == Approx(1.0).epsilon(1e-4));
  }
  // Seen continuations beat unseen ones.
  CHECK(a.P({"to", "the"}, "kitchen") > a.P({"to", "the"}, "bring"));
  CHECK(a.P({"to", "the"}, "kitchen") > 0.3);
}

TEST_CASE("ngram: options are checked") {
  NgramOptions o;
  o.discount = 1.5;
  CHECK(o.Check().find("discount") != std::string::npos);
  CHECK_THROWS_WITH(TrainArpa({{"a"}}, o), Catch::Contains("discount"));
}
