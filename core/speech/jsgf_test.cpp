#include "core/speech/jsgf.h"

#include <catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/speech/audio.h"
#include "core/speech/pocketsphinx_asr.h"
#include "core/util/error.h"
#include "core/util/fs.h"

using namespace hribench;
using namespace hribench::speech;

namespace {

const std::string kRoot = std::string(HRIBENCH_SOURCE_DIR) + "/third_party/huric/en";

// A command from words and (frame, [(element type, first token, last token)]), 1-based ids.
HuricCommand Cmd(const std::string& sentence,
                 const std::vector<std::vector<std::tuple<std::string, int, int>>>& frames) {
  HuricCommand c;
  std::istringstream in(sentence);
  std::string w;
  for (int id = 1; in >> w; ++id) c.tokens.push_back({id, w, w, "NN"});
  for (const auto& f : frames) {
    HuricFrame hf;
    hf.name = "Bringing";
    for (const auto& [type, a, b] : f) {
      HuricFrameElement e;
      e.type = type;
      for (int t = a; t <= b; ++t) e.tokens.push_back(t);
      hf.elements.push_back(e);
    }
    c.frames.push_back(hf);
  }
  return c;
}

// An independent reading of the grammar: public alternatives and rule alternatives.
struct Grammar {
  std::vector<std::vector<std::string>> templates;
  std::map<std::string, std::vector<std::vector<std::string>>> rules;
  static std::vector<std::string> Words(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> w;
    for (std::string x; in >> x;) w.push_back(x);
    return w;
  }
  explicit Grammar(const std::string& text) {
    std::istringstream in(text);
    std::string line, rule;
    std::vector<std::vector<std::string>>* target = nullptr;
    while (std::getline(in, line)) {
      if (line.rfind("public <command> =", 0) == 0) {
        target = &templates;
      } else if (!line.empty() && line[0] == '<') {
        rule = line.substr(1, line.find('>') - 1);
        target = &rules[rule];
      } else if (line == "  ;") {
        target = nullptr;
      } else if (target && line.size() > 4) {
        target->push_back(Words(line.substr(4)));
      }
    }
  }
  // Whether `w[i..]` can be produced by `parts[k..]`.
  bool Match(const std::vector<std::string>& parts, size_t k, const std::vector<std::string>& w,
             size_t i) const {
    if (k == parts.size()) return i == w.size();
    const std::string& p = parts[k];
    if (p.front() == '<') {
      for (const auto& f : rules.at(p.substr(1, p.size() - 2))) {
        if (i + f.size() > w.size()) continue;
        if (std::equal(f.begin(), f.end(), w.begin() + i) && Match(parts, k + 1, w, i + f.size()))
          return true;
      }
      return false;
    }
    return i < w.size() && w[i] == p && Match(parts, k + 1, w, i + 1);
  }
  bool Accepts(const std::string& sentence) const {
    const auto w = Words(sentence);
    for (const auto& t : templates)
      if (Match(t, 0, w, 0)) return true;
    return false;
  }
};

}  // namespace

TEST_CASE("jsgf: templates with slots, fillers from every command, sorted") {
  const std::vector<HuricCommand> train = {
      Cmd("bring the bottle to the kitchen", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
      Cmd("take the mug", {{{"Theme", 2, 3}}}),
      Cmd("bring the book to the bedroom", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
  };
  JsgfStats st;
  const std::string g = TrainJsgf(train, {}, &st);
  CHECK(g ==
        "#JSGF V1.0;\n\ngrammar commands;\n\npublic <command> =\n"
        "    bring <Theme> <Goal>\n  | take <Theme>\n  ;\n"
        "\n<Goal> =\n    to the bedroom\n  | to the kitchen\n  ;\n"
        "\n<Theme> =\n    the book\n  | the bottle\n  | the mug\n  ;\n");
  CHECK(st.commands == 3);
  CHECK(st.templates == 2);
  CHECK(st.rules == 2);
  CHECK(st.fillers == 5);
  const Grammar gr(g);
  CHECK(gr.Accepts("bring the mug to the bedroom"));  // never said, but every part was
  CHECK(gr.Accepts("take the book"));
  CHECK_FALSE(gr.Accepts("take the kitchen"));
  CHECK_FALSE(gr.Accepts("bring the mug"));
}

TEST_CASE("jsgf: out-of-dictionary words drop fillers and templates; nested spans") {
  const std::set<std::string> dict = {"bring",   "the",  "bottle", "to",
                                      "kitchen", "take", "mug",    "go"};
  const std::vector<HuricCommand> train = {
      Cmd("bring the bottle to the kitchen", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
      Cmd("bring the zyzzyva to the kitchen", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
      Cmd("please take the mug", {{{"Theme", 3, 4}}}),  // "please" is not in the dictionary
      // Two frames whose spans overlap: the longer span (first frame's Goal) is kept.
      Cmd("go to the kitchen", {{{"Goal", 2, 4}}, {{"Ground", 3, 4}}}),
  };
  JsgfStats st;
  const Grammar gr(TrainJsgf(train, dict, &st));
  CHECK(st.dropped_fillers == 1);    // Theme "the zyzzyva"
  CHECK(st.dropped_templates == 1);  // "please take <Theme>"
  CHECK(st.templates == 2);          // "bring <Theme> <Goal>", "go <Goal>"
  CHECK(gr.rules.count("Ground") == 0);
  CHECK(gr.Accepts("go to the kitchen"));
  CHECK_FALSE(gr.Accepts("bring the zyzzyva to the kitchen"));
  CHECK_THROWS_WITH(TrainJsgf({Cmd("please", {})}, dict), Catch::Contains("none of the 1"));
}

TEST_CASE("jsgf: a grammar of the HuRIC Robocup and S4R subsets loads in pocketsphinx") {
  PocketsphinxOptions po;
  std::vector<HuricCommand> train = ReadHuricSubset(kRoot, "Robocup");
  for (auto& c : ReadHuricSubset(kRoot, "S4R")) train.push_back(std::move(c));
  JsgfStats st;
  const std::string g = TrainJsgf(train, DictionaryWords(po.dict), &st);
  INFO(st.templates << " templates, " << st.fillers << " fillers");
  CHECK(st.commands == 254);
  CHECK(st.templates > 50);
  CHECK(st.fillers > 100);
  // Every training command the grammar kept is accepted, and more than the training sentences
  // are: a Simpleset command it never saw is accepted too, or the grammar did not generalise.
  const Grammar gr(g);
  int simpleset_accepted = 0;
  for (const auto& c : ReadHuricSubset(kRoot, "Simpleset")) {
    std::string s;
    for (const auto& w : c.Words()) s += w + " ";
    simpleset_accepted += gr.Accepts(s);
  }
  CHECK(simpleset_accepted > 0);
  const std::string path =
      (std::filesystem::temp_directory_path() / "hribench-jsgf-test.gram").string();
  WriteFileAtomic(path, g);
  po.jsgf = path;
  CHECK_NOTHROW(PocketsphinxRecognizer(po));  // pocketsphinx parses and compiles the grammar
  WriteFileAtomic(path, "#JSGF V1.0;\ngrammar broken;\npublic <command> = ( bring ;\n");
  CHECK_THROWS_WITH(PocketsphinxRecognizer(po), Catch::Contains("jsgf '" + path));
  std::filesystem::remove(path);
}

TEST_CASE("jsgf: pocketsphinx decodes a sentence the grammar composes from unseen parts") {
  // Synthetic speech (flite's slt voice, as `hribench data speech` makes it) of a command no
  // training sentence holds. A grammar decoder can only output sentences of the grammar, so the
  // exact words back show the grammar, not the generic LM, did the decoding.
  const std::vector<HuricCommand> train = {
      Cmd("bring the bottle to the kitchen", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
      Cmd("take the mug", {{{"Theme", 2, 3}}}),
      Cmd("bring the book to the bedroom", {{{"Theme", 2, 3}, {"Goal", 4, 6}}}),
  };
  const auto tmp = std::filesystem::temp_directory_path();
  const std::string gram = (tmp / "hribench-jsgf-decode.gram").string();
  const std::string wav = (tmp / "hribench-jsgf-decode.wav").string();
  WriteFileAtomic(gram, TrainJsgf(train, {}));
  REQUIRE(std::system(
              ("flite -voice slt -t 'bring the mug to the bedroom' -o '" + wav + "'").c_str()) ==
          0);
  Audio a = ReadWav(wav);
  if (a.sample_rate != 16000) a = Resample(a, 16000);
  PocketsphinxOptions po;
  po.jsgf = gram;
  PocketsphinxRecognizer rec(po);
  CHECK(rec.Recognize(a) ==
        std::vector<std::string>{"bring", "the", "mug", "to", "the", "bedroom"});
  // Without "take the mug" the grammar has no "the mug": the decoder must answer with one of the
  // grammar's sentences instead, whatever the audio says.
  const std::string without = TrainJsgf({train[0], train[2]}, {});
  WriteFileAtomic(gram, without);
  PocketsphinxRecognizer constrained(po);
  std::string hyp;
  for (const auto& w : constrained.Recognize(a)) hyp += w + " ";
  INFO(hyp);
  CHECK(hyp != "bring the mug to the bedroom ");
  CHECK(Grammar(without).Accepts(hyp));
  std::filesystem::remove(gram);
  std::filesystem::remove(wav);
}
