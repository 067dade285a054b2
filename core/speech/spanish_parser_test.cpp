// The CFR columns of thesis Tables 7.2 and 7.3, from the sentences and transcriptions as printed.
// The lexicon was written for the use case's verbs and objects, so these rows check the rules
// (verb decides, nouns / proper nouns fill, no argument = no interpretation), not a tagger
// trained elsewhere; the last cases are sentences the thesis does not print.
#include "core/speech/spanish_parser.h"

#include <catch.hpp>

using namespace hribench::speech;

namespace {
std::string Parsed(const std::string& s) { return FormatUseCaseCfr(ParseSpanishCommand(s).cfr); }
}  // namespace

TEST_CASE("spanish parser: Table 7.2 sentences give the thesis's CFR") {
  CHECK(Parsed("Vengo a ver a Juan") == "MEETING(party_2=\"Juan\")");
  CHECK(Parsed("He quedado hoy con María") == "MEETING(party_2=\"María\")");
  CHECK(Parsed("Quiero una taza de café") == "LOCATING(sought_entity=\"coffee mug\")");
  CHECK(Parsed("Me apetece un poco de agua") == "LOCATING(sought_entity=\"water bottle\")");
}

TEST_CASE("spanish parser: Table 7.3 transcriptions give the thesis's CFR, errors included") {
  CHECK(Parsed("tráeme una botella de agua") == "LOCATING(sought_entity=\"water bottle\")");
  CHECK(Parsed("quiero que cortar y") == "NO_INTERPRETATION");
  CHECK(Parsed("quiero el portátil") == "LOCATING(sought_entity=\"laptop\")");
  CHECK(Parsed("quiero ver animal") == "NO_INTERPRETATION");
  CHECK(Parsed("quiero ver a Raphael") == "MEETING(party_2=\"Raphael\")");
  CHECK(Parsed("quiero ver a Ismael") == "MEETING(party_2=\"Ismael\")");
}

TEST_CASE("spanish parser: tags the rules use, and sentences the thesis does not print") {
  const SpanishParse p = ParseSpanishCommand("He quedado hoy con María");
  REQUIRE(p.tokens.size() == 5);
  CHECK(p.tokens[0].pos == "AUX");
  CHECK(p.tokens[1].pos == "VERB");
  CHECK(p.tokens[2].ner == "DATE");
  CHECK(p.tokens[3].pos == "ADP");
  CHECK(p.tokens[4].pos == "PROPN");
  CHECK(p.tokens[4].ner == "PERSON");
  CHECK(p.tokens[4].lower == "maría");
  CHECK(Parsed("¿Dónde está el libro?") == "LOCATING(sought_entity=\"book\")");
  CHECK(Parsed("Vengo a ver a María José.") == "MEETING(party_2=\"María José\")");
  CHECK(Parsed("Tráeme el ordenador portátil, por favor") == "LOCATING(sought_entity=\"laptop\")");
  CHECK(Parsed("Quiero una silla") == "NO_INTERPRETATION");  // not an object the robot knows
  CHECK(Parsed("Juan") == "NO_INTERPRETATION");              // a name without a verb
  CHECK(Parsed("") == "NO_INTERPRETATION");
  // A name and an object: the meeting verb decides.
  CHECK(Parsed("Vengo a ver a Juan con un libro") == "MEETING(party_2=\"Juan\")");
}
