#include "experiments/chapter6/results.h"

#include "core/util/error.h"
#include "experiments/harness/text.h"

namespace hribench::exp::ch6 {

const std::vector<std::string>& Corpora() {
  static const std::vector<std::string> c = {"RC", "GG", "S4R"};
  return c;
}

std::string NluLabel(const std::string& nlu_key) {
  // A row key is the NLU system, then its non-default options when the sweep varied them.
  const size_t bracket = nlu_key.find(" [");
  const std::string nlu = nlu_key.substr(0, bracket);
  const std::string variant = bracket == std::string::npos ? "" : nlu_key.substr(bracket);
  if (nlu == "bio") return "ours (averaged-perceptron BIO tagger), not LU4R" + variant;
  return (nlu == "ursus" ? "URSUS-style rules (ours)" : "verb-lexicon floor (ours)") + variant;
}

namespace {
// " [key=value, ...]" of the parser options that differ from the defaults ("" for the defaults),
// so that a sweep over params.ursus.* gives one table row per setting instead of one merged row.
std::string UrsusVariant(const speech::UrsusOptions& u) {
  const speech::UrsusOptions d;
  std::vector<std::string> parts;
  if (u.attach_threshold != d.attach_threshold)
    parts.push_back(StrCat("attach_threshold=", u.attach_threshold));
  if (u.smoothing != d.smoothing) parts.push_back(StrCat("smoothing=", u.smoothing));
  if (u.disambiguate != d.disambiguate)
    parts.push_back(StrCat("disambiguate=", u.disambiguate ? "true" : "false"));
  if (u.thesis_seed_verbs != d.thesis_seed_verbs)
    parts.push_back(StrCat("thesis_seed_verbs=", u.thesis_seed_verbs ? "true" : "false"));
  if (u.wordnet != d.wordnet) parts.push_back(StrCat("wordnet=", u.wordnet ? "true" : "false"));
  return parts.empty() ? "" : " [" + Join(parts, ", ") + "]";
}
}  // namespace

std::string AsrLabel(const std::string& asr) {
  if (asr == "gold") return "Gold";
  if (asr == "ps_jsgf") return "pocketsphinx, JSGF grammar of the domain";
  return asr == "ps_generic" ? "pocketsphinx, generic en-us LM" : "pocketsphinx, domain trigram LM";
}

std::string AsrRowLabel(const Chapter6Options& o) {
  if (o.asr == "gold") return "Gold";
  return StrCat(AsrLabel(o.asr), " [", o.voice, ", ", o.condition, "]");
}

const nlohmann::json* Ch6Jobs::Find(const Key& key, const std::string& corpus) const {
  auto s = by_system.find(key);
  if (s == by_system.end()) return nullptr;
  auto c = s->second.find(corpus);
  return c == s->second.end() ? nullptr : c->second;
}

Ch6Jobs GroupJobs(const std::vector<JobOutcome>& jobs) {
  Ch6Jobs g;
  for (const auto& j : jobs) {
    if (!j.ok) continue;
    const Chapter6Options o = Chapter6FromParams(j.params);
    const Ch6Jobs::Key key = {AsrRowLabel(o),
                              o.nlu == "ursus" ? o.nlu + UrsusVariant(o.ursus) : o.nlu};
    if (!g.by_system.count(key)) g.order.push_back(key);
    g.by_system[key][j.result.at("corpus").get<std::string>()] = &j.result;
    g.all.emplace_back(o, &j.result);
  }
  return g;
}

}  // namespace hribench::exp::ch6
