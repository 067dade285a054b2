// The averaged-perceptron BIO tagger: gold tags from frames, a toy pattern learned from a few
// commands (frames and arguments of unseen nouns), same output for the same seed, bad options.
#include "core/speech/bio_tagger.h"

#include <catch.hpp>
#include <sstream>

using namespace hribench::speech;

namespace {

// A command from "word/POS/lemma ..." and frames given as (frame, lexical unit ids,
// {(element type, token ids)}).
struct ToyFrame {
  std::string name;
  std::vector<int> lu;
  std::vector<std::pair<std::string, std::vector<int>>> elements;
};
HuricCommand Toy(const std::string& tagged, const std::vector<ToyFrame>& frames) {
  HuricCommand c;
  std::istringstream in(tagged);
  int id = 1;
  for (std::string t; in >> t; ++id) {
    const size_t a = t.find('/'), b = t.find('/', a + 1);
    c.tokens.push_back({id, t.substr(0, a), t.substr(b + 1), t.substr(a + 1, b - a - 1)});
    c.sentence += (c.sentence.empty() ? "" : " ") + t.substr(0, a);
  }
  for (const auto& f : frames) {
    HuricFrame hf{f.name, f.lu, {}};
    for (const auto& [type, ids] : f.elements) hf.elements.push_back({type, ids.back(), ids});
    c.frames.push_back(hf);
  }
  return c;
}

std::vector<HuricCommand> ToyCorpus() {
  std::vector<HuricCommand> cs;
  for (const char* n : {"kitchen", "bedroom", "bathroom", "garden", "hall"})
    cs.push_back(Toy(std::string("go/VB/go to/TO/to the/DT/the ") + n + "/NN/" + n,
                     {{"Motion", {1}, {{"Goal", {2, 3, 4}}}}}));
  for (const char* n : {"cup", "book", "phone", "mug", "bottle"})
    for (const char* r : {"table", "sofa"})
      cs.push_back(Toy(std::string("bring/VB/bring the/DT/the ") + n + "/NN/" + n +
                           " to/TO/to the/DT/the " + r + "/NN/" + r,
                       {{"Bringing", {1}, {{"Theme", {2, 3}}, {"Goal", {4, 5, 6}}}}}));
  for (const char* n : {"keys", "glasses", "remote", "wallet"})
    cs.push_back(Toy(std::string("find/VB/find the/DT/the ") + n + "/NN/" + n,
                     {{"Locating", {1}, {{"Sought_entity", {2, 3}}}}}));
  return cs;
}

std::vector<std::string> Split(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

}  // namespace

TEST_CASE("bio tagger: gold tags of a command") {
  const HuricCommand c = ToyCorpus()[5];  // bring the cup to the table
  const std::vector<std::string> want = {"B-V:BRINGING", "B-theme", "I-theme",
                                         "B-goal",       "I-goal",  "I-goal"};
  CHECK(BioTagger::GoldTags(c) == want);
}

TEST_CASE("bio tagger learns a toy pattern") {
  BioTagger t;
  t.Train(ToyCorpus());
  // Nouns never seen in these positions: the frames and spans come from the context.
  CHECK(FormatCfr(t.Parse(Split("go to the garage"))) == "MOTION(goal:\"to the garage\")");
  CHECK(FormatCfr(t.Parse(Split("bring the keys to the kitchen"))) ==
        "BRINGING(theme:\"the keys\", goal:\"to the kitchen\")");
  CHECK(FormatCfr(t.Parse(Split("find the cup"))) == "SEARCHING(theme:\"the cup\")");
  const Cfr c = t.Parse(Split("bring the book to the sofa"));
  REQUIRE(c.size() == 1);
  REQUIRE(c[0].args.size() == 2);
  CHECK(c[0].args[0].head == "book");
  CHECK(c[0].args[1].head == "sofa");
  // Untrained: every word O, no frame.
  CHECK(BioTagger().Parse(Split("go to the kitchen")).empty());
}

TEST_CASE("bio tagger is deterministic for a seed") {
  const std::vector<HuricCommand> corpus = ToyCorpus();
  BioTagger a, b, c(BioTaggerOptions{10, 7});
  a.Train(corpus);
  b.Train(corpus);
  c.Train(corpus);
  for (const char* s : {"go to the garage", "bring the keys to the kitchen", "find the book",
                        "the to go bring find", "bring me the cup"}) {
    CHECK(a.Tag(Split(s)) == b.Tag(Split(s)));
    CHECK(c.Tag(Split(s)).size() == Split(s).size());
  }
}

TEST_CASE("bio tagger options are checked") {
  CHECK(BioTaggerOptions{}.Check().empty());
  CHECK(BioTaggerOptions{0, 1}.Check().find("epochs") != std::string::npos);
  CHECK_THROWS(BioTagger(BioTaggerOptions{0, 1}));
}
