#include "core/speech/wer.h"

#include <unistd.h>

#include <catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "core/util/fs.h"
#include "core/util/rng.h"

using namespace hribench;
using namespace hribench::speech;

namespace {
std::vector<std::string> W(const std::string& s) { return NormaliseWords(s); }
const char* kSclite = "/usr/lib/sctk/bin/sclite";
}  // namespace

TEST_CASE("wer: hand-made alignments") {
  auto a = AlignWords(W("a b c d"), W("a x c"));
  CHECK(a.correct == 2);
  CHECK(a.substitutions == 1);
  CHECK(a.deletions == 1);
  CHECK(a.insertions == 0);
  // Equal error counts: a deletion and an insertion rather than two substitutions (sclite's split).
  a = AlignWords(W("a b"), W("b c"));
  CHECK(a.errors() == 2);
  CHECK(a.substitutions == 0);
  CHECK(a.deletions == 1);
  CHECK(a.insertions == 1);
  a = AlignWords({}, W("x y"));
  CHECK(a.insertions == 2);
  a = AlignWords(W("Bring me the mug."), W("bring me the mug"));
  CHECK(a.errors() == 0);
  WerCounter c;
  c.Add(W("go to the kitchen"), W("go to the kitchen"));
  c.Add(W("bring me the red mug"), W("bring the mug to me"));
  CHECK(c.totals().errors() == 4);
  CHECK(c.Wer() == Approx(100.0 * 4 / 9));
  CHECK(c.Ser() == Approx(50.0));
}

// Our alignment against NIST sclite (package sctk) on hand-made and seeded random pairs: the same
// C/S/D/I per utterance.
TEST_CASE("wer: same counts as NIST sclite") {
  REQUIRE(::access(kSclite, X_OK) == 0);  // installed by scripts/setup.sh (package sctk)
  const std::vector<std::string> vocab = {"go",  "to",  "the",   "kitchen", "bring", "me", "a",
                                          "mug", "red", "table", "on",      "find",  "it"};
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> pairs = {
      {W("a b c d"), W("a x c")},
      {W("bring me the red mug"), W("bring the mug to me")},
      {W("a b"), W("b c")},
      {W("go to the kitchen"), W("go to the kitchen")},
      {W("x"), W("y z w v")}};
  Rng rng(16);
  for (int k = 0; k < 2000; ++k) {
    std::vector<std::string> r, h;
    const int n = 1 + static_cast<int>(rng.UniformInt(uint64_t{9}));
    for (int i = 0; i < n; ++i) r.push_back(vocab[rng.UniformInt(vocab.size())]);
    for (const auto& w : r) {  // a noisy copy: keep, substitute, delete, insert
      const double u = rng.Uniform();
      if (u < 0.6)
        h.push_back(w);
      else if (u < 0.75)
        h.push_back(vocab[rng.UniformInt(vocab.size())]);
      else if (u < 0.9) {
      } else {
        h.push_back(vocab[rng.UniformInt(vocab.size())]);
        h.push_back(w);
      }
    }
    if (h.empty()) h.push_back("mug");
    pairs.push_back({r, h});
  }
  const auto dir =
      std::filesystem::temp_directory_path() / ("hribench_wer_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream ref(dir / "ref.trn"), hyp(dir / "hyp.trn");
  auto join = [](const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += x + " ";
    return s;
  };
  for (size_t i = 0; i < pairs.size(); ++i) {
    ref << join(pairs[i].first) << "(spk_" << i << ")\n";
    hyp << join(pairs[i].second) << "(spk_" << i << ")\n";
  }
  ref.close();
  hyp.close();
  const std::string out = (dir / "sclite.pra").string();
  const std::string cmd = std::string(kSclite) + " -r " + (dir / "ref.trn").string() + " trn -h " +
                          (dir / "hyp.trn").string() + " trn -i spu_id -o pra stdout > " + out +
                          " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::istringstream pra(ReadFile(out));
  std::string line;
  std::map<size_t, std::array<int, 4>> sc;
  const std::regex id_re(R"(^id: \(spk_(\d+)\))");
  const std::regex score_re(R"(^Scores: \(#C #S #D #I\) (\d+) (\d+) (\d+) (\d+))");
  size_t current = 0;
  std::smatch m;
  while (std::getline(pra, line)) {
    if (std::regex_search(line, m, id_re)) current = std::stoul(m[1]);
    if (std::regex_search(line, m, score_re))
      sc[current] = {std::stoi(m[1]), std::stoi(m[2]), std::stoi(m[3]), std::stoi(m[4])};
  }
  REQUIRE(sc.size() == pairs.size());
  int mismatches = 0;
  WerCounter ours;
  long sclite_err = 0, sclite_n = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const WordAlignment a = AlignWords(pairs[i].first, pairs[i].second);
    ours.Add(pairs[i].first, pairs[i].second);
    const auto& s = sc[i];
    sclite_err += s[1] + s[2] + s[3];
    sclite_n += s[0] + s[1] + s[2];
    if (a.correct != s[0] || a.substitutions != s[1] || a.deletions != s[2] ||
        a.insertions != s[3]) {
      ++mismatches;
      UNSCOPED_INFO("pair " << i << ": ours " << a.correct << " " << a.substitutions << " "
                            << a.deletions << " " << a.insertions << ", sclite " << s[0] << " "
                            << s[1] << " " << s[2] << " " << s[3]);
    }
  }
  CHECK(mismatches == 0);
  CHECK(ours.totals().errors() == sclite_err);
  CHECK(ours.totals().ref_words() == sclite_n);
  std::filesystem::remove_all(dir);
}
