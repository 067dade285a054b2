#include "core/speech/parser.h"

#include <algorithm>
#include <catch.hpp>
#include <sstream>

#include "core/speech/nlu_score.h"
#include "core/speech/wordnet.h"
#include "core/util/error.h"

using namespace hribench;
using namespace hribench::speech;

namespace {
const std::string kRoot = std::string(HRIBENCH_SOURCE_DIR) + "/third_party/huric/en";
const std::vector<std::string> kSubsets = {"Robocup", "S4R",      "Simpleset", "Rockin1",
                                           "Rockin2", "Release1", "Release2"};

std::vector<std::string> Words(const std::string& s) {
  std::istringstream is(s);
  std::vector<std::string> w;
  std::string x;
  while (is >> x) w.push_back(x);
  return w;
}

std::vector<HuricCommand> AllBut(const std::string& held_out) {
  std::vector<HuricCommand> out;
  for (const auto& s : kSubsets)
    if (s != held_out)
      for (auto& c : ReadHuricSubset(kRoot, s)) out.push_back(std::move(c));
  return out;
}
}  // namespace

TEST_CASE("parser: options are checked") {
  UrsusOptions o;
  CHECK(o.Check().empty());
  o.smoothing = 0;
  CHECK(o.Check().find("smoothing") != std::string::npos);
  CHECK_THROWS_WITH(UrsusParser(o), Catch::Contains("smoothing"));
}

TEST_CASE("parser: thesis 6.1 examples, trained without the Robocup subset") {
  UrsusParser p;
  p.Train(AllBut("Robocup"));
  // The thesis's own CFR examples (Section 6.1).
  CHECK(FormatCfr(p.Parse(Words("go to the living room"))) ==
        "MOTION(goal:\"to the living room\")");
  CHECK(FormatCfr(p.Parse(Words("bring the garbage from the dining room to the kitchen"))) ==
        "BRINGING(theme:\"the garbage\", source:\"from the dining room\", goal:\"to the "
        "kitchen\")");
  CHECK(FormatCfr(p.Parse(Words("take the box and bring it to the bedroom"))) ==
        "TAKING(theme:\"the box\") # BRINGING(theme:\"it\", goal:\"to the bedroom\")");
  CHECK(FormatCfr(p.Parse(Words("put the can on the counter"))) ==
        "PLACING(theme:\"the can\", goal:\"on the counter\")");
  const Cfr bring = p.Parse(Words("bring me the mobile phone"));
  CHECK(FormatCfr(bring) == "BRINGING(beneficiary:\"me\", theme:\"the mobile phone\")");
  REQUIRE(bring.size() == 1);
  CHECK(bring[0].args[1].head == "phone");
  // No FBM3 verb: not interpretable.
  CHECK(p.Parse(Words("what time is it")).empty());
  CHECK(p.Parse({}).empty());
}

TEST_CASE("parser: chunks and cues") {
  UrsusParser p;
  p.Train(AllBut("S4R"));
  const auto w = Words("bring me the red mug next to the keyboard");
  std::vector<std::string> tags;
  for (const auto& x : w) tags.push_back(p.Tag(x).pos);
  const auto chunks = p.ChunkClause(w, tags, 1, static_cast<int>(w.size()));
  REQUIRE(chunks.size() == 3);
  CHECK(chunks[0].cue == "pron:person");
  CHECK(chunks[1].cue == "_np2");
  CHECK(w[chunks[1].head] == "mug");
  CHECK(chunks[2].cue == "next");
  CHECK(w[chunks[2].head] == "keyboard");
}

// The bar of issue 16 on gold transcriptions, leave-one-subset-out: AcC >= 95, AgC >= 70 on each
// of the thesis's three corpora, and above the verb-lexicon floor.
TEST_CASE("parser: leave-one-subset-out beats the verb floor and meets the targets") {
  for (const std::string held_out : {"Robocup", "Simpleset", "S4R"}) {
    const auto train = AllBut(held_out);
    UrsusParser p;
    p.Train(train);
    VerbFloor floor;
    floor.Train(train);
    NluScorer ursus, base;
    for (const auto& c : ReadHuricSubset(kRoot, held_out)) {
      const Cfr gold = GoldCfr(c);
      if (gold.empty()) continue;
      ursus.Add(gold, p.Parse(c.Words()));
      base.Add(gold, floor.Parse(c.Words()));
    }
    INFO(held_out << ": URSUS " << ursus.scores().Summary() << "; floor "
                  << base.scores().Summary());
    CHECK(ursus.scores().AcC() >= 95.0);
    CHECK(ursus.scores().AgC() >= 70.0);
    CHECK(ursus.scores().AcC() > base.scores().AcC());
    CHECK(base.scores().AgC() == 0.0);  // the floor has no arguments
  }
}

TEST_CASE("parser: training twice gives the same parses") {
  UrsusParser a, b;
  a.Train(AllBut("Simpleset"));
  b.Train(AllBut("Simpleset"));
  for (const auto& c : ReadHuricSubset(kRoot, "Simpleset"))
    CHECK(FormatCfr(a.Parse(c.Words())) == FormatCfr(b.Parse(c.Words())));
}

TEST_CASE("wordnet: base forms per part of speech and verb synonyms") {
  const WordNet& wn = WordNet::Get();
  CHECK(wn.Lookup("fetched").verb == "fetch");
  CHECK(wn.Lookup("cups").noun == "cup");
  CHECK(wn.Lookup("cups").adj.empty());
  CHECK(wn.Lookup("quickly").adv == "quickly");
  CHECK_FALSE(wn.Lookup("xqzzt").any());
  CHECK_FALSE(wn.Lookup("two words").any());
  const std::vector<std::string> travel = wn.VerbSynonyms("travel");
  CHECK(std::find(travel.begin(), travel.end(), "go") != travel.end());
  CHECK(std::find(travel.begin(), travel.end(), "travel") == travel.end());
  CHECK(std::is_sorted(travel.begin(), travel.end()));
  const std::vector<std::string> seek = wn.VerbSynonyms("seek");
  CHECK(std::find(seek.begin(), seek.end(), "search") != seek.end());
  CHECK(wn.VerbSynonyms("xqzzt").empty());
}

TEST_CASE("parser: verbs the lexicon lacks reach an action through WordNet synonyms") {
  const auto train = AllBut("Robocup");
  UrsusOptions no_wordnet;
  no_wordnet.wordnet = false;
  UrsusParser with, without(no_wordnet);
  with.Train(train);
  without.Train(train);
  for (const char* verb : {"travel", "seek"}) REQUIRE(with.model().verb_actions.count(verb) == 0);
  const Cfr travel = with.Parse(Words("travel to the kitchen"));
  REQUIRE(travel.size() == 1);
  CHECK(travel[0].action == "MOTION");
  CHECK(without.Parse(Words("travel to the kitchen")).empty());
  const Cfr seek = with.Parse(Words("seek the keys in the bedroom"));
  REQUIRE(seek.size() == 1);
  CHECK(seek[0].action == "SEARCHING");
  CHECK(without.Parse(Words("seek the keys in the bedroom")).empty());
  // Unseen words are tagged from WordNet (a noun, a verb's base form), not by suffix.
  CHECK(with.Tag("tumblers").pos == "NNS");
  CHECK(with.Tag("tumblers").lemma == "tumbler");
  CHECK(without.Tag("tumblers").pos == "NN");
  CHECK(with.Tag("xqzzting").pos == "VBG");  // not in WordNet: the suffix guess
}
