#include "core/speech/huric.h"

#include <catch.hpp>

#include "core/speech/xml.h"
#include "core/util/error.h"

using namespace hribench;
using namespace hribench::speech;

namespace {
const std::string kRoot = std::string(HRIBENCH_SOURCE_DIR) + "/third_party/huric/en";

// The README's example (HuRIC 2.1 format: frameElement type/semanticHead with token children).
const char* kExample = R"(<?xml version="1.0" encoding="UTF-8"?>
<huricExample id="2650">
  <commands><command>
    <sentence>take the mug next to the keyboard</sentence>
    <tokens>
      <token id="1" lemma="take" pos="VB" surface="take"/>
      <token id="2" lemma="the" pos="DT" surface="the"/>
      <token id="3" lemma="mug" pos="NN" surface="Mug"/>
      <token id="4" lemma="next" pos="JJ" surface="next"/>
      <token id="5" lemma="to" pos="TO" surface="to"/>
      <token id="6" lemma="the" pos="DT" surface="the"/>
      <token id="7" lemma="keyboard" pos="NN" surface="keyboard"/>
    </tokens>
    <semantics><frames>
      <!-- a comment -->
      <frame name="Bringing">
        <lexicalUnit><token id="1"/></lexicalUnit>
        <frameElements>
          <frameElement type="Goal" semanticHead="7">
            <token id="4"/><token id="5"/><token id="6"/><token id="7"/>
          </frameElement>
          <frameElement type="Theme" semanticHead="3"><token id="2"/><token id="3"/></frameElement>
          <frameElement type="Agent" semanticHead="3"><token id="3"/></frameElement>
        </frameElements>
      </frame>
      <frame name="Being_located">
        <lexicalUnit><token id="4"/></lexicalUnit>
      </frame>
    </frames></semantics>
  </command></commands>
</huricExample>)";
}  // namespace

TEST_CASE("xml: entities, attributes, errors with line numbers") {
  auto e = ParseXml("<a x='1 &amp; 2'>t&lt;&#65;&#x42;<b/><![CDATA[<raw>]]></a>", "mem");
  REQUIRE(e->name == "a");
  CHECK(*e->Attr("x") == "1 & 2");
  CHECK(e->text == "t<AB<raw>");
  CHECK(e->Child("b") != nullptr);
  try {
    ParseXml("<a>\n<b>\n</a>", "bad.hrc");
    FAIL("no error");
  } catch (const Error& err) {
    CHECK(std::string(err.what()).find("bad.hrc:3") != std::string::npos);
    CHECK(std::string(err.what()).find("</a> closes <b>") != std::string::npos);
  }
  CHECK_THROWS_AS(ParseXml("<a x=1/>", "m"), Error);
  CHECK_THROWS_AS(ParseXml("<a>&bogus;</a>", "m"), Error);
  CHECK_THROWS_AS(ParseXml("<a></a><b/>", "m"), Error);
  CHECK_THROWS_AS(ParseXml("<a x='1' x='2'/>", "m"), Error);
}

TEST_CASE("huric: parses the README example and maps it to the thesis CFR") {
  const HuricCommand c = ParseHuric(kExample, "example.hrc", "Test");
  CHECK(c.id == "2650");
  REQUIRE(c.tokens.size() == 7);
  CHECK(c.tokens[2].pos == "NN");
  REQUIRE(c.frames.size() == 2);
  CHECK(c.frames[0].elements[0].semantic_head == 7);
  const Cfr gold = GoldCfr(c);
  // Being_located is not an FBM3 frame, Agent not a BRINGING argument; arguments by position.
  REQUIRE(gold.size() == 1);
  CHECK(FormatCfr(gold) == "BRINGING(theme:\"the mug\", goal:\"next to the keyboard\")");
  CHECK(gold[0].args[0].head == "mug");
  CHECK(gold[0].args[1].head == "keyboard");
}

TEST_CASE("huric: bad files name the file, line and field") {
  std::string bad = kExample;
  bad.replace(bad.find("<token id=\"3\""), 13, "<token id=\"9\"");
  try {
    ParseHuric(bad, "x.hrc", "T");
    FAIL("no error");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK(m.find("x.hrc:") != std::string::npos);
    CHECK(m.find("expected id 3") != std::string::npos);
  }
  std::string no_type = kExample;
  no_type.replace(no_type.find("type=\"Goal\""), 11, "kind=\"Goal\"");
  CHECK_THROWS_WITH(ParseHuric(no_type, "y.hrc", "T"),
                    Catch::Contains("y.hrc:") && Catch::Contains("'type'"));
  CHECK_THROWS_WITH(ReadHuricSubset(kRoot, "NoSuchSubset"), Catch::Contains("NoSuchSubset"));
}

TEST_CASE("huric: the vendored corpus reads whole, with the subset sizes of HuRIC 2.1") {
  const std::vector<std::pair<std::string, size_t>> sizes = {
      {"Robocup", 167}, {"S4R", 87},      {"Simpleset", 41}, {"Rockin1", 116},
      {"Rockin2", 120}, {"Release1", 83}, {"Release2", 42}};
  size_t total = 0;
  int repaired = 0;
  for (const auto& [subset, n] : sizes) {
    const auto cmds = ReadHuricSubset(kRoot, subset);
    CHECK(cmds.size() == n);
    total += cmds.size();
    for (const auto& c : cmds) {
      repaired += c.repaired_heads;
      for (const auto& f : GoldCfr(c))
        for (const auto& a : f.args) {
          INFO(c.file);
          CHECK(!a.text.empty());
          CHECK(a.text.find(a.head) != std::string::npos);
        }
    }
  }
  CHECK(total == 656);
  CHECK(repaired == 17);  // 12 heads 0 or past the sentence, 5 outside their span
}

TEST_CASE("cfr: format and parse round trip, errors") {
  const std::string s =
      "TAKING(theme:\"the box\") # BRINGING(theme:\"it\", goal:\"to the bedroom\")";
  const Cfr c = ParseCfr(s, "t");
  REQUIRE(c.size() == 2);
  CHECK(c[1].args[1].head == "bedroom");
  CHECK(FormatCfr(c) == s);
  CHECK(ParseCfr("MOTION(goal:\"to the living room\"@room)", "t")[0].args[0].head == "room");
  CHECK(ParseCfr("", "t").empty());
  CHECK_THROWS_WITH(ParseCfr("MOTION(goal \"x\")", "case7"),
                    Catch::Contains("case7") && Catch::Contains("':'"));
}

TEST_CASE("huric: Table 6.1 statistics of the subsets standing in for RC, GG, S4R") {
  // Counted by hand from the files (python, xml.etree) when the mapping was chosen.
  const auto rc = ComputeCorpusStats(ReadHuricSubset(kRoot, FindThesisCorpus("RC").subset));
  CHECK(rc.commands == 167);
  CHECK(rc.used == 107);
  CHECK(rc.distinct_transcriptions == 107);
  const auto gg = ComputeCorpusStats(ReadHuricSubset(kRoot, FindThesisCorpus("GG").subset));
  CHECK(gg.commands == 41);
  CHECK(gg.used == 28);
  const auto s4r = ComputeCorpusStats(ReadHuricSubset(kRoot, FindThesisCorpus("S4R").subset));
  CHECK(s4r.commands == 87);
  CHECK(s4r.used == 75);
  CHECK(s4r.frames >= s4r.used);
  CHECK_THROWS_WITH(FindThesisCorpus("XX"), Catch::Contains("RC, GG, S4R"));
}
