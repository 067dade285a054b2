#include "core/speech/parser.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/speech/wordnet.h"
#include "core/util/error.h"

namespace hribench::speech {
namespace {

bool IsPrep(const std::string& t) { return t == "IN" || t == "TO" || t == "RP"; }
bool IsAdverb(const std::string& t) { return t == "RB" || t == "RBR" || t == "RBS" || t == "WRB"; }
bool IsNoun(const std::string& t) {
  return t == "NN" || t == "NNS" || t == "NNP" || t == "NNPS" || t == "PRP";
}
bool IsModifier(const std::string& t) {
  return t == "DT" || t == "PRP$" || t == "JJ" || t == "JJR" || t == "JJS" || t == "CD" ||
         t == "PDT";
}
bool IsClauseLink(const std::string& w) {
  return w == "and" || w == "then" || w == "please" || w == "," || w == "now";
}
// Adjectives that behave as prepositions in locations ("next to", "close to", "near the").
bool IsLocativeHead(const std::string& w) { return w == "next" || w == "close" || w == "near"; }

// English function words (a closed class) for words the training lexicon has not seen.
const std::map<std::string, std::string>& ClosedClass() {
  static const std::map<std::string, std::string> m = [] {
    std::map<std::string, std::string> t;
    for (const char* w :
         {"onto",   "into",    "towards", "toward", "along", "through", "across",  "behind",
          "beside", "between", "under",   "over",   "above", "below",   "beneath", "near",
          "inside", "outside", "upon",    "around", "from",  "with",    "without", "of",
          "on",     "in",      "at",      "by",     "for",   "off",     "out",     "past",
          "via",    "within",  "beyond",  "against"})
      t[w] = "IN";
    t["to"] = "TO";
    for (const char* w : {"up", "down"}) t[w] = "RP";
    for (const char* w : {"here", "there", "away", "back", "forward", "backward", "backwards"})
      t[w] = "RB";
    for (const char* w : {"and", "or", "but"}) t[w] = "CC";
    for (const char* w : {"a", "an", "the", "this", "that", "these", "those", "some", "any", "all",
                          "every", "each", "another"})
      t[w] = "DT";
    for (const char* w :
         {"me", "you", "him", "her", "it", "us", "them", "i", "we", "they", "she", "he"})
      t[w] = "PRP";
    for (const char* w : {"my", "your", "his", "its", "our", "their"}) t[w] = "PRP$";
    for (const char* w :
         {"can", "could", "would", "will", "should", "may", "might", "must", "shall"})
      t[w] = "MD";
    return t;
  }();
  return m;
}

bool IsPerson(const std::string& w) {
  return w == "me" || w == "us" || w == "him" || w == "her" || w == "you";
}

template <typename M>
std::string Argmax(const M& counts) {
  std::string best;
  double n = -1;
  for (const auto& [k, v] : counts)
    if (v > n) n = v, best = k;
  return best;
}

struct Seed {
  const char* lemma;
  const char* action;
};
// Thesis 6.1's examples of each FBM3 frame.
constexpr Seed kThesisVerbs[] = {{"go", "MOTION"},      {"move", "MOTION"}, {"search", "SEARCHING"},
                                 {"find", "SEARCHING"}, {"take", "TAKING"}, {"grab", "TAKING"},
                                 {"remove", "TAKING"},  {"put", "PLACING"}, {"drop", "PLACING"},
                                 {"bring", "BRINGING"}};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Thesis-frame predicates of a training command, by lexical-unit position.
std::vector<std::pair<int, const HuricFrame*>> KeptFrames(const HuricCommand& c) {
  std::vector<std::pair<int, const HuricFrame*>> out;
  for (const auto& f : c.frames)
    if (!ThesisAction(f.name).empty()) out.push_back({f.lexical_unit.front() - 1, &f});
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

}  // namespace

std::string RoleSignature(const std::vector<std::string>& roles);

std::string UrsusOptions::Check() const {
  if (!(attach_threshold >= 0 && attach_threshold <= 1))
    return "attach_threshold: expected a probability in [0, 1]";
  if (!(smoothing > 0)) return "smoothing: expected a positive pseudo-count";
  return "";
}

UrsusParser::UrsusParser(UrsusOptions options) : o_(std::move(options)) {
  const std::string err = o_.Check();
  if (!err.empty()) throw Error("UrsusOptions: " + err);
}

UrsusModel::WordInfo UrsusParser::Tag(const std::string& w) const {
  auto it = m_.words.find(w);
  if (it != m_.words.end()) return it->second;
  auto ends = [&](const char* s) {
    const size_t n = std::char_traits<char>::length(s);
    return w.size() > n + 1 && w.compare(w.size() - n, n, s) == 0;
  };
  if (auto cc = ClosedClass().find(w); cc != ClosedClass().end()) return {cc->second, w};
  if (o_.wordnet) {
    const WordNet::Forms f = WordNet::Get().Lookup(w);
    // A verb that reaches an action of the lexicon through its synonyms is read as that verb
    // ("fetch", also a noun in WordNet); otherwise noun first.
    if (!f.verb.empty() && VerbCounts(f.verb) != nullptr) return {"VB", f.verb};
    if (!f.noun.empty()) return {f.noun == w ? "NN" : "NNS", f.noun};
    if (!f.verb.empty()) return {f.verb == w ? "VB" : ends("ing") ? "VBG" : "VBD", f.verb};
    if (!f.adj.empty()) return {"JJ", f.adj};
    if (!f.adv.empty()) return {"RB", f.adv};
  }
  if (ends("ing")) return {"VBG", w};
  if (ends("ly")) return {"RB", w};
  return {"NN", w};
}

std::vector<Chunk> UrsusParser::ChunkClause(const std::vector<std::string>& words,
                                            const std::vector<std::string>& tags, int begin,
                                            int end) const {
  std::vector<Chunk> chunks;
  int bare = 0;
  for (int i = begin; i < end; ++i) {
    const std::string& t = tags[i];
    const bool prev_noun = i > begin && IsNoun(tags[i - 1]);
    // A preposition, particle or locative head continues into what follows it ("next to the
    // door", "over here", "to me"); a particle closes its chunk ("put down | the paper").
    const bool after_prep = i > begin && (IsPrep(tags[i - 1]) || IsLocativeHead(words[i - 1]));
    const bool after_particle = i > begin && tags[i - 1] == "RP";
    const bool after_cc = i > begin && tags[i - 1] == "CC";
    const bool cut = i == begin || after_particle || t == "CC" || after_cc ||
                     (!after_prep && (IsPrep(t) || IsAdverb(t) || t == "PRP")) ||
                     (prev_noun && (IsModifier(t) || IsLocativeHead(words[i])));
    if (cut)
      chunks.push_back({i, i + 1, "", -1});
    else
      chunks.back().end = i + 1;
  }
  for (Chunk& c : chunks) {
    const std::string& t0 = tags[c.begin];
    const std::string& w0 = words[c.begin];
    for (int i = c.begin; i < c.end; ++i)
      if (IsNoun(tags[i])) c.head = i;
    if (t0 == "RP" && c.end - c.begin == 1) {
      c.cue = "rp:" + w0;
    } else if (IsPrep(t0) || IsAdverb(t0) || IsLocativeHead(w0)) {
      c.cue = w0;
      if (c.end - c.begin == 2 && tags[c.begin + 1] == "PRP")
        c.cue += IsPerson(words[c.begin + 1]) ? " person" : " thing";
    } else if (t0 == "CC") {
      c.cue = w0;
    } else if (c.end - c.begin == 1 && t0 == "PRP") {
      ++bare;
      c.cue = IsPerson(w0) ? "pron:person" : "pron:thing";
    } else {
      c.cue = "_np" + std::to_string(std::min(++bare, 3));
    }
  }
  return chunks;
}

void UrsusParser::Train(const std::vector<HuricCommand>& commands) {
  m_ = UrsusModel();
  synonyms_ = std::make_shared<SynonymCache>();  // they depend on the lexicon
  std::map<std::string, std::map<std::string, int>> pos, lemma;
  for (const auto& c : commands) {
    ++m_.training_commands;
    for (const auto& t : c.tokens) {
      const std::string w = Lower(t.surface);
      ++pos[w][t.pos];
      ++lemma[w][Lower(t.lemma)];
    }
  }
  for (const auto& [w, p] : pos) m_.words[w] = {Argmax(p), Argmax(lemma[w])};
  if (o_.thesis_seed_verbs)
    for (const Seed& s : kThesisVerbs) m_.verb_actions[s.lemma][s.action] += 1;

  for (const auto& c : commands) {
    const std::vector<std::string> words = c.Words();
    std::vector<std::string> tags;
    for (const auto& t : c.tokens) tags.push_back(t.pos);
    for (const auto& f : c.frames)
      m_.verb_actions[Lower(c.tokens[f.lexical_unit.front() - 1].lemma)][ThesisAction(f.name)] += 1;
    const auto kept = KeptFrames(c);
    for (size_t k = 0; k < kept.size(); ++k) {
      const auto& [lu, frame] = kept[k];
      const std::string action = ThesisAction(frame->name);
      const int limit = k + 1 < kept.size() ? kept[k + 1].first : static_cast<int>(words.size());
      const auto chunks = ChunkClause(words, tags, lu + 1, ClauseEnd(words, tags, lu + 1, limit));
      std::vector<std::string> gold_roles;
      for (const auto& e : frame->elements)
        if (const std::string r = ThesisRole(frame->name, e.type); !r.empty())
          gold_roles.push_back(r);
      m_.role_sets[action][RoleSignature(gold_roles)] += 1;
      // Gold arguments (kept roles only) as token index ranges.
      struct Span {
        int first, last;
        std::string role;
      };
      std::vector<Span> spans;
      for (const auto& e : frame->elements) {
        const std::string r = ThesisRole(frame->name, e.type);
        if (!r.empty()) spans.push_back({e.tokens.front() - 1, e.tokens.back() - 1, r});
      }
      for (const Chunk& ch : chunks) {
        std::string label;  // "" none, "^" attach, else role
        for (const Span& s : spans) {
          if (s.first == ch.begin)
            label = s.role;
          else if (s.first < ch.begin && ch.begin <= s.last)
            label = "^";
          else if (ch.begin < s.first && s.first < ch.end)
            label = s.role;
          if (!label.empty()) break;
        }
        for (const std::string& key : CueKeys(chunks, &ch - chunks.data())) {
          m_.cue_roles[{action, key}][label] += 1;
          m_.cue_roles[{"*", key}][label] += 1;
        }
      }
    }
  }
}

const std::map<std::string, double>* UrsusParser::VerbCounts(const std::string& lemma) const {
  if (auto it = m_.verb_actions.find(lemma); it != m_.verb_actions.end()) return &it->second;
  if (!o_.wordnet || lemma.empty()) return nullptr;
  std::lock_guard<std::mutex> lock(synonyms_->mu);
  auto [it, fresh] = synonyms_->counts.try_emplace(lemma);
  if (fresh) {
    // Only a word WordNet knows as a verb (its base form is the lemma here) has verb synonyms.
    const WordNet::Forms f = WordNet::Get().Lookup(lemma);
    if (!f.verb.empty())
      for (const std::string& syn : WordNet::Get().VerbSynonyms(f.verb)) {
        auto known = m_.verb_actions.find(syn);
        if (known == m_.verb_actions.end()) continue;
        double total = 0;
        for (const auto& [a, n] : known->second) total += n;
        for (const auto& [a, n] : known->second) it->second[a] += n / total;
      }
  }
  return it->second.empty() ? nullptr : &it->second;
}

std::vector<int> UrsusParser::Predicates(const std::vector<std::string>& words,
                                         const std::vector<std::string>& tags,
                                         const std::vector<std::string>& lemmas) const {
  std::vector<int> out;
  for (size_t i = 0; i < words.size(); ++i) {
    const std::map<std::string, double>* counts = VerbCounts(lemmas[i]);
    if (counts == nullptr) continue;
    double kept = 0, other = 0;
    for (const auto& [a, n] : *counts) (a.empty() ? other : kept) += n;
    if (kept <= other) continue;
    const bool clause_start = i == 0 || IsClauseLink(words[i - 1]);
    if (tags[i].rfind("VB", 0) == 0 || clause_start) out.push_back(static_cast<int>(i));
  }
  return out;
}

int UrsusParser::ClauseEnd(const std::vector<std::string>& words,
                           const std::vector<std::string>& tags, int begin, int limit) const {
  auto finite = [&](int i) {
    return tags[i] == "MD" || (tags[i].rfind("VB", 0) == 0 && tags[i] != "VBG" && tags[i] != "VBN");
  };
  int end = limit;
  for (int i = begin; i < limit; ++i) {
    const bool relative =
        i > 0 && (tags[i - 1] == "WDT" || tags[i - 1] == "WP" || words[i - 1] == "that");
    if (finite(i) && !relative) {
      end = i;
      break;
    }
    if ((tags[i] == "PRP" || tags[i] == "EX") && i + 1 < limit && finite(i + 1) && i > begin &&
        !IsPrep(tags[i - 1])) {
      end = i;
      break;
    }
  }
  while (end > begin && (IsClauseLink(words[end - 1]) || tags[end - 1] == "CC")) --end;
  return end;
}

std::vector<std::string> UrsusParser::CueKeys(const std::vector<Chunk>& chunks, size_t k) {
  auto kind = [](const std::string& cue) -> std::string {
    if (cue.rfind("_np", 0) == 0) return "_np";
    if (cue.rfind("pron:", 0) == 0) return "_pron";
    if (cue.rfind("rp:", 0) == 0) return "_rp";
    if (cue == "and" || cue == "or" || cue == "but") return "_cc";
    return "_pp";
  };
  const std::string& cue = chunks[k].cue;
  const std::string prev = k == 0 ? "_start" : kind(chunks[k - 1].cue);
  std::vector<std::string> keys = {cue + "<" + prev, cue};
  const size_t sp = cue.find(' ');
  if (sp != std::string::npos) keys.push_back(cue.substr(0, sp));
  keys.push_back(kind(cue) + "<" + prev);
  keys.push_back(kind(cue));
  return keys;
}

const std::map<std::string, double>* UrsusParser::CueCounts(const std::string& action,
                                                            const std::vector<Chunk>& chunks,
                                                            size_t k) const {
  const std::vector<std::string> keys = CueKeys(chunks, k);
  const size_t lexical = keys.size() - 2;  // the last two keys are the chunk kind's
  for (const auto& [from, to] : {std::pair<size_t, size_t>{0, lexical}, {lexical, keys.size()}})
    for (const std::string& a : {action, std::string("*")})
      for (size_t i = from; i < to; ++i) {
        auto it = m_.cue_roles.find({a, keys[i]});
        if (it != m_.cue_roles.end()) return &it->second;
      }
  return nullptr;
}

double UrsusParser::AssignRoles(const std::string& action, const std::vector<Chunk>& chunks,
                                const std::vector<std::string>& words,
                                std::vector<CfrArgument>* args) const {
  const auto& roles = ThesisRoles(action);
  std::set<std::string> filled;
  int last_end = -1;       // end of the last argument (to attach adjacent chunks)
  bool head_found = true;  // whether the last argument has its head yet
  double logp = 0;
  args->clear();
  for (size_t k = 0; k < chunks.size(); ++k) {
    const Chunk& c = chunks[k];
    const std::map<std::string, double>* counts = CueCounts(action, chunks, k);
    double total = 0;
    if (counts)
      for (const auto& [l, n] : *counts) total += n;
    const double options = static_cast<double>(roles.size()) + 2;
    auto prob = [&](const std::string& label) {
      double n = 0;
      if (counts) {
        auto it = counts->find(label);
        if (it != counts->end()) n = it->second;
      }
      return (n + o_.smoothing) / (total + o_.smoothing * options);
    };
    if (last_end == c.begin && prob("^") > o_.attach_threshold) {
      CfrArgument& a = args->back();
      for (int i = c.begin; i < c.end; ++i) a.text += " " + words[i];
      if (!head_found && c.head >= 0) a.head = words[c.head], head_found = true;
      last_end = c.end;
      logp += std::log(prob("^"));
      continue;
    }
    std::string best;  // "" = no argument
    double best_p = prob("");
    for (const auto& r : roles) {
      if (filled.count(r)) continue;
      const double pr = prob(r);
      if (pr > best_p) best_p = pr, best = r;
    }
    logp += std::log(best_p);
    if (best.empty()) {
      last_end = -1;
      continue;
    }
    CfrArgument a;
    a.role = best;
    for (int i = c.begin; i < c.end; ++i) a.text += (i > c.begin ? " " : "") + words[i];
    head_found = c.head >= 0;
    a.head = words[head_found ? c.head : c.end - 1];
    args->push_back(std::move(a));
    filled.insert(best);
    last_end = c.end;
  }
  return logp;
}

std::string RoleSignature(const std::vector<std::string>& roles) {
  std::vector<std::string> r = roles;
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  std::string s;
  for (const auto& x : r) s += (s.empty() ? "" : ",") + x;
  return s;
}

Cfr UrsusParser::Parse(const std::vector<std::string>& words) const {
  std::vector<std::string> tags, lemmas;
  for (const auto& w : words) {
    const auto info = Tag(w);
    // A verb or modal right after a determiner, possessive or adjective is a noun ("the can").
    const bool after_det = !tags.empty() && (tags.back() == "DT" || tags.back() == "PRP$" ||
                                             tags.back().rfind("JJ", 0) == 0);
    const bool verbal = info.pos.rfind("VB", 0) == 0 || info.pos == "MD";
    tags.push_back(after_det && verbal ? "NN" : info.pos);
    lemmas.push_back(info.lemma);
  }
  const std::vector<int> preds = Predicates(words, tags, lemmas);
  Cfr out;
  for (size_t k = 0; k < preds.size(); ++k) {
    const int p = preds[k];
    const int limit = k + 1 < preds.size() ? preds[k + 1] : static_cast<int>(words.size());
    const std::vector<Chunk> chunks =
        ChunkClause(words, tags, p + 1, ClauseEnd(words, tags, p + 1, limit));
    const auto& counts = *VerbCounts(lemmas[p]);
    CommandFrame best;
    double best_score = -1e300;
    for (const std::string& a : ThesisActions()) {
      auto it = counts.find(a);
      if (it == counts.end()) continue;
      std::vector<CfrArgument> args;
      double score = std::log(it->second + o_.smoothing);
      const double labels = AssignRoles(a, chunks, words, &args);
      if (o_.disambiguate) {
        std::vector<std::string> roles;
        for (const auto& x : args) roles.push_back(x.role);
        double n = 0, total = 0;
        if (auto rs = m_.role_sets.find(a); rs != m_.role_sets.end()) {
          for (const auto& [sig, c] : rs->second) total += c;
          if (auto f = rs->second.find(RoleSignature(roles)); f != rs->second.end()) n = f->second;
        }
        const double sets = std::pow(2.0, static_cast<double>(ThesisRoles(a).size()));
        score += labels + std::log((n + o_.smoothing) / (total + o_.smoothing * sets));
      }
      if (score > best_score) best_score = score, best = {a, std::move(args)};
    }
    if (!best.action.empty()) out.push_back(std::move(best));
  }
  return out;
}

void VerbFloor::Train(const std::vector<HuricCommand>& commands) {
  std::map<std::string, std::map<std::string, int>> counts;
  for (const auto& c : commands)
    for (const auto& f : c.frames) ++counts[c.Word(f.lexical_unit.front())][ThesisAction(f.name)];
  word_action_.clear();
  for (const auto& [w, n] : counts) {
    const std::string a = Argmax(n);
    if (!a.empty()) word_action_[w] = a;
  }
}

Cfr VerbFloor::Parse(const std::vector<std::string>& words) const {
  Cfr out;
  for (const auto& w : words) {
    auto it = word_action_.find(w);
    if (it != word_action_.end()) out.push_back({it->second, {}});
  }
  return out;
}

}  // namespace hribench::speech
