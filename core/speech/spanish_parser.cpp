#include "core/speech/spanish_parser.h"

#include <map>
#include <set>
#include <sstream>

namespace hribench::speech {

namespace {

// UTF-8 lower case for ASCII and the Spanish capitals (Á É Í Ó Ú Ü Ñ: 0xC3 0x81..0x9C).
std::string Lower(const std::string& s) {
  std::string o;
  for (size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 'A' && c <= 'Z') {
      o.push_back(static_cast<char>(c + 32));
    } else if (c == 0xC3 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) >= 0x80 &&
               static_cast<unsigned char>(s[i + 1]) <= 0x9E) {
      o.push_back(static_cast<char>(c));
      o.push_back(static_cast<char>(static_cast<unsigned char>(s[++i]) + 0x20));
    } else {
      o.push_back(static_cast<char>(c));
    }
  }
  return o;
}

bool Capitalised(const std::string& s) {
  if (s.empty()) return false;
  const unsigned char c = static_cast<unsigned char>(s[0]);
  if (c >= 'A' && c <= 'Z') return true;
  return c == 0xC3 && s.size() > 1 && static_cast<unsigned char>(s[1]) >= 0x80 &&
         static_cast<unsigned char>(s[1]) <= 0x9E;
}

// Strips ASCII punctuation and the inverted marks (¿ = C2 BF, ¡ = C2 A1).
std::string StripPunctuation(const std::string& w) {
  std::string o;
  for (size_t i = 0; i < w.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(w[i]);
    if (c == 0xC2 && i + 1 < w.size() &&
        (static_cast<unsigned char>(w[i + 1]) == 0xBF ||
         static_cast<unsigned char>(w[i + 1]) == 0xA1)) {
      ++i;
      continue;
    }
    if (c < 0x80 && std::string(".,;:!?\"'()").find(static_cast<char>(c)) != std::string::npos)
      continue;
    o.push_back(static_cast<char>(c));
  }
  return o;
}

bool EndsWith(const std::string& s, const std::string& e) {
  return s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

// Verb forms (with enclitics as written) of the two actions.
const std::set<std::string>& MeetingVerbs() {
  static const std::set<std::string> v = {"ver",     "veo",     "vengo",      "venir",    "vine",
                                          "quedado", "quedar",  "quedé",      "visitar",  "visito",
                                          "vengo",   "conocer", "reunir",     "reunirme", "hablar",
                                          "hablo",   "saludar", "encontrarme"};
  return v;
}
const std::set<std::string>& LocatingVerbs() {
  static const std::set<std::string> v = {
      "quiero",   "querer",    "quería", "quisiera", "tráeme",  "traer",     "trae",
      "traiga",   "tráigame",  "dame",   "dar",      "deme",    "apetece",   "apetecer",
      "necesito", "necesitar", "busco",  "buscar",   "búscame", "encuentra", "encontrar",
      "tienes",   "hay",       "coger",  "cojo",     "llévame", "llevar",    "está"};
  return v;
}
const std::map<std::string, std::string>& ClosedClass() {
  static const std::map<std::string, std::string> m = {
      {"a", "ADP"},      {"con", "ADP"},   {"de", "ADP"},  {"en", "ADP"},    {"para", "ADP"},
      {"por", "ADP"},    {"al", "ADP"},    {"del", "ADP"}, {"el", "DET"},    {"la", "DET"},
      {"los", "DET"},    {"las", "DET"},   {"un", "DET"},  {"una", "DET"},   {"unos", "DET"},
      {"unas", "DET"},   {"mi", "DET"},    {"tu", "DET"},  {"su", "DET"},    {"me", "PRON"},
      {"te", "PRON"},    {"se", "PRON"},   {"le", "PRON"}, {"lo", "PRON"},   {"yo", "PRON"},
      {"poco", "PRON"},  {"algo", "PRON"}, {"y", "CCONJ"}, {"o", "CCONJ"},   {"que", "SCONJ"},
      {"he", "AUX"},     {"ha", "AUX"},    {"has", "AUX"}, {"hemos", "AUX"}, {"hoy", "NOUN"},
      {"mañana", "NOUN"}};
  return m;
}
// Object phrases (lower-case words) of the four objects the robot knows, longest first.
const std::vector<std::pair<std::vector<std::string>, std::string>>& ObjectPhrases() {
  static const std::vector<std::pair<std::vector<std::string>, std::string>> p = {
      {{"botella", "de", "agua"}, "water bottle"},
      {{"vaso", "de", "agua"}, "water bottle"},
      {{"taza", "de", "café"}, "coffee mug"},
      {{"ordenador", "portátil"}, "laptop"},
      {{"agua"}, "water bottle"},
      {{"botella"}, "water bottle"},
      {{"taza"}, "coffee mug"},
      {{"café"}, "coffee mug"},
      {{"portátil"}, "laptop"},
      {{"ordenador"}, "laptop"},
      {{"libro"}, "book"}};
  return p;
}
const std::set<std::string>& ObjectNouns() {
  static const std::set<std::string> s = [] {
    std::set<std::string> r;
    for (const auto& [words, _] : ObjectPhrases())
      for (const auto& w : words)
        if (!ClosedClass().count(w)) r.insert(w);
    return r;
  }();
  return s;
}

}  // namespace

SpanishParse ParseSpanishCommand(const std::string& utterance) {
  SpanishParse out;
  std::istringstream in(utterance);
  for (std::string w; in >> w;) {
    w = StripPunctuation(w);
    if (w.empty()) continue;
    SpanishToken t;
    t.surface = w;
    t.lower = Lower(w);
    t.ner = "O";
    const bool first = out.tokens.empty();
    auto cc = ClosedClass().find(t.lower);
    if (!first && Capitalised(w)) {
      t.pos = "PROPN";
      t.ner = "PERSON";
    } else if (MeetingVerbs().count(t.lower) || LocatingVerbs().count(t.lower)) {
      t.pos = "VERB";
    } else if (cc != ClosedClass().end()) {
      t.pos = cc->second;
      if (t.lower == "hoy" || t.lower == "mañana") t.ner = "DATE";
    } else if (ObjectNouns().count(t.lower)) {
      t.pos = "NOUN";
    } else if (EndsWith(t.lower, "ar") || EndsWith(t.lower, "er") || EndsWith(t.lower, "ir")) {
      t.pos = "VERB";
    } else {
      t.pos = "NOUN";  // an open-class word the lexicon does not know
    }
    out.tokens.push_back(t);
  }
  bool meeting_verb = false, locating_verb = false;
  for (const auto& t : out.tokens) {
    meeting_verb |= t.pos == "VERB" && MeetingVerbs().count(t.lower) > 0;
    locating_verb |= t.pos == "VERB" && LocatingVerbs().count(t.lower) > 0;
  }
  // The person: the first run of PERSON tokens ("María José").
  std::string person;
  for (size_t i = 0; i < out.tokens.size(); ++i) {
    if (out.tokens[i].ner != "PERSON") continue;
    for (size_t j = i; j < out.tokens.size() && out.tokens[j].ner == "PERSON"; ++j)
      person += (person.empty() ? "" : " ") + out.tokens[j].surface;
    break;
  }
  if (meeting_verb && !person.empty()) {
    out.cfr.push_back({"MEETING", {{"party_2", person, person}}});
    return out;
  }
  if (!locating_verb && !meeting_verb) return out;
  for (size_t i = 0; i < out.tokens.size(); ++i)
    for (const auto& [words, cls] : ObjectPhrases()) {
      if (i + words.size() > out.tokens.size()) continue;
      bool match = true;
      for (size_t k = 0; k < words.size() && match; ++k)
        match = out.tokens[i + k].lower == words[k];
      if (!match) continue;
      out.cfr.push_back({"LOCATING", {{"sought_entity", cls, cls}}});
      return out;
    }
  return out;
}

std::string FormatUseCaseCfr(const Cfr& cfr) {
  if (cfr.empty()) return "NO_INTERPRETATION";
  std::string s;
  for (const auto& f : cfr) {
    if (!s.empty()) s += " # ";
    s += f.action + "(";
    for (size_t i = 0; i < f.args.size(); ++i)
      s += (i ? ", " : "") + f.args[i].role + "=\"" + f.args[i].text + "\"";
    s += ")";
  }
  return s;
}

}  // namespace hribench::speech
