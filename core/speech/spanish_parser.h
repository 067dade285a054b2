// The Spanish command parser of the welcoming-visitors use case (thesis 7.2.4.1, Tables 7.2 and
// 7.3): a rule-based system on part-of-speech and named-entity tags. The verb decides the action
// - MEETING (FrameNet Meet_with; argument party_2, the person) or LOCATING (argument
// sought_entity, the object class) - and nouns or proper nouns fill the argument.
//
// The thesis tagged with Stanford CoreNLP's Spanish models (not packaged in Debian). Here the tags
// come from a hand-written lexicon (closed-class words, the use case's verbs and the names of the
// four objects the robot knows: water bottle, coffee mug, book, laptop; 7.2.3) and two rules: a
// capitalised word that does not start the sentence is PROPN with NER PERSON (cloud recognisers
// capitalise names, as Table 7.3's transcriptions show), and an unknown word ending in -ar/-er/-ir
// is an infinitive VERB. It is a stand-in for CoreNLP, labelled so wherever its output is shown.
#pragma once

#include <string>
#include <vector>

#include "core/speech/cfr.h"

namespace hribench::speech {

struct SpanishToken {
  std::string surface;  // as written (UTF-8), punctuation stripped
  std::string lower;    // lower-cased, accents kept
  std::string pos;      // Universal POS: VERB, AUX, ADP, DET, PRON, NOUN, PROPN, CCONJ, SCONJ, X
  std::string ner;      // O, PERSON, DATE
};

struct SpanishParse {
  std::vector<SpanishToken> tokens;
  Cfr cfr;  // one frame, or empty: no interpretation
};

// Tokens, tags and the frame of one utterance (deterministic; never throws on text).
SpanishParse ParseSpanishCommand(const std::string& utterance);

// The thesis's notation of Tables 7.2/7.3: MEETING(party_2="Juan"),
// LOCATING(sought_entity="coffee mug"), or NO_INTERPRETATION for an empty Cfr.
std::string FormatUseCaseCfr(const Cfr& cfr);

}  // namespace hribench::speech
