#include "core/speech/bio_tagger.h"

#include <algorithm>
#include <limits>
#include <numeric>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::speech {
namespace {

bool IsNounTag(const std::string& t) {
  return t == "NN" || t == "NNS" || t == "NNP" || t == "NNPS" || t == "PRP";
}
bool IsPrepTag(const std::string& t) { return t == "IN" || t == "TO"; }
bool IsVerbTag(const std::string& t) { return t.rfind("VB", 0) == 0; }

// "B-theme" -> ("B", "theme").
std::pair<char, std::string> SplitTag(const std::string& t) {
  if (t == "O") return {'O', ""};
  return {t[0], t.substr(2)};
}

}  // namespace

std::string BioTaggerOptions::Check() const {
  if (epochs < 1 || epochs > 1000) return "epochs: expected 1..1000, got " + std::to_string(epochs);
  return "";
}

BioTagger::BioTagger(BioTaggerOptions options) : o_(options) {
  if (const std::string err = o_.Check(); !err.empty()) throw Error("BioTaggerOptions." + err);
  tags_.push_back("O");
  for (const auto& a : ThesisActions()) {
    tags_.push_back("B-V:" + a);
    tags_.push_back("I-V:" + a);
  }
  std::vector<std::string> roles;
  for (const auto& a : ThesisActions())
    for (const auto& r : ThesisRoles(a))
      if (std::find(roles.begin(), roles.end(), r) == roles.end()) roles.push_back(r);
  for (const auto& r : roles) {
    tags_.push_back("B-" + r);
    tags_.push_back("I-" + r);
  }
  const int T = static_cast<int>(tags_.size());
  for (int t = 0; t < T; ++t) tag_id_[tags_[t]] = t;
  allowed_.assign(static_cast<size_t>((T + 1) * T), 1);
  for (int p = -1; p < T; ++p)
    for (int t = 0; t < T; ++t) {
      const auto [bt, lt] = SplitTag(tags_[t]);
      if (bt != 'I') continue;
      const bool ok = p >= 0 && SplitTag(tags_[p]).first != 'O' && SplitTag(tags_[p]).second == lt;
      allowed_[static_cast<size_t>((p + 1) * T + t)] = ok;
    }
}

std::vector<std::string> BioTagger::GoldTags(const HuricCommand& c) {
  std::vector<std::string> tags(c.tokens.size(), "O");
  std::vector<int> owner(c.tokens.size(), -1);  // which span labelled the token
  int span = 0;
  auto label = [&](const std::vector<int>& ids, const std::string& name) {
    int prev = -2;
    for (int id : ids) {
      const int i = id - 1;
      if (i < 0 || i >= static_cast<int>(tags.size()) || owner[i] >= 0) {
        prev = -2;
        continue;
      }
      tags[i] = (prev == i - 1 ? "I-" : "B-") + name;
      owner[i] = span;
      prev = i;
    }
    ++span;
  };
  for (const auto& f : c.frames) {
    const std::string action = ThesisAction(f.name);
    if (action.empty()) continue;
    label(f.lexical_unit, "V:" + action);
    for (const auto& e : f.elements) {
      const std::string role = ThesisRole(f.name, e.type);
      if (!role.empty()) label(e.tokens, role);
    }
  }
  // An I- tag whose previous word belongs to another span starts a span of its own.
  for (size_t i = 0; i < tags.size(); ++i)
    if (tags[i][0] == 'I' && (i == 0 || owner[i - 1] != owner[i])) tags[i][0] = 'B';
  return tags;
}

std::vector<std::vector<std::string>> BioTagger::FeatureStrings(
    const std::vector<std::string>& words) const {
  const int n = static_cast<int>(words.size());
  std::vector<std::string> pos(n), lemma(n);
  for (int i = 0; i < n; ++i) {
    const UrsusModel::WordInfo wi = lexicon_.Tag(words[i]);
    pos[i] = wi.pos;
    lemma[i] = wi.lemma;
  }
  auto at = [&](const std::vector<std::string>& v, int i) -> std::string {
    return i < 0 ? "<s>" : i >= n ? "</s>" : v[i];
  };
  std::vector<std::vector<std::string>> out(n);
  std::string verb = "<none>", prep = "<none>";
  for (int i = 0; i < n; ++i) {
    std::vector<std::string>& f = out[i];
    f.push_back("b");
    for (int d = -2; d <= 2; ++d) {
      const std::string k = std::to_string(d);
      f.push_back("w" + k + "=" + at(words, i + d));
      f.push_back("p" + k + "=" + at(pos, i + d));
      if (d >= -1 && d <= 1) f.push_back("l" + k + "=" + at(lemma, i + d));
    }
    f.push_back("pp=" + at(pos, i - 1) + "_" + pos[i]);
    f.push_back("pn=" + pos[i] + "_" + at(pos, i + 1));
    f.push_back("s3=" + (words[i].size() > 3 ? words[i].substr(words[i].size() - 3) : words[i]));
    if (i == 0) f.push_back("first");
    if (i == n - 1) f.push_back("last");
    f.push_back("verb=" + verb);
    f.push_back("prep=" + prep);
    f.push_back("verb_w=" + verb + "_" + words[i]);
    if (IsVerbTag(pos[i])) {
      verb = lemma[i];
      prep = "<none>";
    } else if (IsPrepTag(pos[i])) {
      prep = words[i];
    }
  }
  return out;
}

std::vector<std::vector<int>> BioTagger::Features(const std::vector<std::string>& words,
                                                  bool grow) {
  if (!grow) return FeaturesConst(words);
  std::vector<std::vector<int>> out;
  for (const auto& fs : FeatureStrings(words)) {
    out.emplace_back();
    for (const auto& f : fs) {
      auto [it, added] = feature_id_.emplace(f, static_cast<int>(feature_id_.size()));
      out.back().push_back(it->second);
    }
  }
  return out;
}

std::vector<std::vector<int>> BioTagger::FeaturesConst(
    const std::vector<std::string>& words) const {
  std::vector<std::vector<int>> out;
  for (const auto& fs : FeatureStrings(words)) {
    out.emplace_back();
    for (const auto& f : fs) {
      auto it = feature_id_.find(f);
      if (it != feature_id_.end()) out.back().push_back(it->second);
    }
  }
  return out;
}

std::vector<int> BioTagger::Viterbi(const std::vector<std::vector<int>>& feats,
                                    const std::vector<double>& w,
                                    const std::vector<double>& trans) const {
  const int T = static_cast<int>(tags_.size());
  const int n = static_cast<int>(feats.size());
  if (n == 0) return {};
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  std::vector<double> score(static_cast<size_t>(n * T), kNone);
  std::vector<int> back(static_cast<size_t>(n * T), -1);
  for (int i = 0; i < n; ++i)
    for (int t = 0; t < T; ++t) {
      double e = 0;
      for (int f : feats[i]) e += w[static_cast<size_t>(f) * T + t];
      if (i == 0) {
        if (allowed_[t]) score[t] = e + trans[t];
        continue;
      }
      for (int p = 0; p < T; ++p) {
        const size_t pt = static_cast<size_t>((p + 1) * T + t);
        const double prev = score[static_cast<size_t>((i - 1) * T + p)];
        if (!allowed_[pt] || prev == kNone) continue;
        const double s = prev + trans[pt] + e;
        if (s > score[static_cast<size_t>(i * T + t)]) {
          score[static_cast<size_t>(i * T + t)] = s;
          back[static_cast<size_t>(i * T + t)] = p;
        }
      }
    }
  std::vector<int> best(n);
  int t = 0;
  for (int k = 1; k < T; ++k)
    if (score[static_cast<size_t>((n - 1) * T + k)] > score[static_cast<size_t>((n - 1) * T + t)])
      t = k;
  for (int i = n - 1; i >= 0; --i) {
    best[i] = t;
    t = back[static_cast<size_t>(i * T + t)];
  }
  return best;
}

void BioTagger::Train(const std::vector<HuricCommand>& commands) {
  lexicon_ = UrsusParser();
  lexicon_.Train(commands);
  feature_id_.clear();
  std::vector<std::vector<std::vector<int>>> feats;
  std::vector<std::vector<int>> gold;
  for (const auto& c : commands) {
    if (c.tokens.empty()) continue;
    feats.push_back(Features(c.Words(), true));
    gold.emplace_back();
    for (const auto& t : GoldTags(c)) gold.back().push_back(tag_id_.at(t));
  }
  const size_t T = tags_.size();
  std::vector<double> w(feature_id_.size() * T, 0.0), u(w.size(), 0.0);
  std::vector<double> tr((T + 1) * T, 0.0), tu(tr.size(), 0.0);
  std::vector<size_t> order(feats.size());
  std::iota(order.begin(), order.end(), 0);
  Rng rng(o_.seed);
  double c = 1;
  for (int epoch = 0; epoch < o_.epochs; ++epoch) {
    rng.Shuffle(order);
    for (size_t k : order) {
      const std::vector<int> pred = Viterbi(feats[k], w, tr);
      const std::vector<int>& g = gold[k];
      int gp = -1, pp = -1;
      for (size_t i = 0; i < g.size(); ++i) {
        if (g[i] != pred[i])
          for (int f : feats[k][i]) {
            w[f * T + g[i]] += 1, u[f * T + g[i]] += c;
            w[f * T + pred[i]] -= 1, u[f * T + pred[i]] -= c;
          }
        if (g[i] != pred[i] || gp != pp) {
          tr[(gp + 1) * T + g[i]] += 1, tu[(gp + 1) * T + g[i]] += c;
          tr[(pp + 1) * T + pred[i]] -= 1, tu[(pp + 1) * T + pred[i]] -= c;
        }
        gp = g[i], pp = pred[i];
      }
      c += 1;
    }
  }
  for (size_t i = 0; i < w.size(); ++i) w[i] -= u[i] / c;
  for (size_t i = 0; i < tr.size(); ++i) tr[i] -= tu[i] / c;
  w_ = std::move(w);
  trans_ = std::move(tr);
}

std::vector<std::string> BioTagger::Tag(const std::vector<std::string>& words) const {
  std::vector<std::string> out;
  if (w_.empty()) return std::vector<std::string>(words.size(), "O");
  for (int t : Viterbi(FeaturesConst(words), w_, trans_)) out.push_back(tags_[t]);
  return out;
}

Cfr BioTagger::Parse(const std::vector<std::string>& words) const {
  const std::vector<std::string> tags = Tag(words);
  struct Span {
    std::string label;
    int begin, end;
  };
  std::vector<Span> spans;
  for (int i = 0; i < static_cast<int>(tags.size()); ++i) {
    const auto [b, label] = SplitTag(tags[i]);
    if (b == 'B' || (b == 'I' && (spans.empty() || spans.back().end != i)))
      spans.push_back({label, i, i + 1});
    else if (b == 'I')
      spans.back().end = i + 1;
  }
  Cfr out;
  std::vector<int> pred_begin;  // first word of each frame's predicate
  for (const auto& s : spans)
    if (s.label.rfind("V:", 0) == 0) {
      out.push_back({s.label.substr(2), {}});
      pred_begin.push_back(s.begin);
    }
  for (const auto& s : spans) {
    if (s.label.rfind("V:", 0) == 0 || out.empty()) continue;
    int f = -1;
    for (int k = 0; k < static_cast<int>(pred_begin.size()); ++k)
      if (pred_begin[k] < s.begin) f = k;
    if (f < 0) f = 0;
    const auto& roles = ThesisRoles(out[f].action);
    if (std::find(roles.begin(), roles.end(), s.label) == roles.end()) continue;
    CfrArgument a;
    a.role = s.label;
    int head = s.end - 1, k = s.begin;
    while (k < s.end && !IsNounTag(lexicon_.Tag(words[k]).pos)) ++k;
    if (k < s.end) {
      while (k + 1 < s.end && IsNounTag(lexicon_.Tag(words[k + 1]).pos)) ++k;
      head = k;
    }
    for (int i = s.begin; i < s.end; ++i) a.text += (a.text.empty() ? "" : " ") + words[i];
    a.head = words[head];
    out[f].args.push_back(std::move(a));
  }
  return out;
}

}  // namespace hribench::speech
