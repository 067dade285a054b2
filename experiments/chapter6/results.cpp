#include "experiments/chapter6/results.h"

#include "core/util/error.h"

namespace hribench::exp::ch6 {

const std::vector<std::string>& Corpora() {
  static const std::vector<std::string> c = {"RC", "GG", "S4R"};
  return c;
}

std::string NluLabel(const std::string& nlu) {
  if (nlu == "bio") return "ours (averaged-perceptron BIO tagger), not LU4R";
  return nlu == "ursus" ? "URSUS-style rules (ours)" : "verb-lexicon floor (ours)";
}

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
    const Ch6Jobs::Key key = {AsrRowLabel(o), o.nlu};
    if (!g.by_system.count(key)) g.order.push_back(key);
    g.by_system[key][j.result.at("corpus").get<std::string>()] = &j.result;
    g.all.emplace_back(o, &j.result);
  }
  return g;
}

}  // namespace hribench::exp::ch6
