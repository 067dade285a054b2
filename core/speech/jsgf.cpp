#include "core/speech/jsgf.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "core/util/error.h"

namespace hribench::speech {

namespace {

// JSGF rule names: letters, digits and underscores.
std::string RuleName(const std::string& type) {
  std::string r;
  for (char c : type) r.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return r.empty() ? "slot" : r;
}

// A word JSGF can carry unquoted and pocketsphinx can look up.
bool PlainWord(const std::string& w) {
  if (w.empty()) return false;
  for (char c : w)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '\'' || c == '-' || c == '_' ||
          c == '.'))
      return false;
  return true;
}

// The rule names a template refers to ("bring <Theme> <Goal>" -> Theme, Goal).
std::vector<std::string> SlotRules(const std::string& t) {
  std::vector<std::string> rules;
  for (size_t p = t.find('<'); p != std::string::npos; p = t.find('<', p + 1))
    rules.push_back(t.substr(p + 1, t.find('>', p) - p - 1));
  return rules;
}

std::string JoinWords(const std::vector<std::string>& w) {
  std::string s;
  for (const auto& x : w) s += (s.empty() ? "" : " ") + x;
  return s;
}

}  // namespace

std::string TrainJsgf(const std::vector<HuricCommand>& train,
                      const std::set<std::string>& dictionary, JsgfStats* stats,
                      const std::string& name) {
  JsgfStats st;
  const auto known = [&](const std::string& w) {
    return PlainWord(w) && (dictionary.empty() || dictionary.count(w) > 0);
  };
  std::set<std::string> templates, dropped_templates;
  std::map<std::string, std::set<std::string>> fillers;  // rule -> fillers
  std::set<std::pair<std::string, std::string>> dropped_fillers;
  for (const HuricCommand& c : train) {
    ++st.commands;
    const std::vector<std::string> words = c.Words();
    // Spans (first, last token index, 0-based) with their type; longer first at equal start.
    struct Span {
      int first, last;
      std::string rule;
    };
    std::vector<Span> spans;
    for (const auto& f : c.frames)
      for (const auto& e : f.elements) {
        if (e.tokens.empty()) continue;
        spans.push_back({e.tokens.front() - 1, e.tokens.back() - 1, RuleName(e.type)});
      }
    std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
      if (a.first != b.first) return a.first < b.first;
      if (a.last != b.last) return a.last > b.last;
      return a.rule < b.rule;
    });
    std::vector<Span> kept;
    for (const Span& s : spans)
      if (kept.empty() || s.first > kept.back().last) kept.push_back(s);
    std::vector<std::string> parts;
    bool ok = true;
    size_t k = 0;
    for (int i = 0; i < static_cast<int>(words.size());) {
      if (k < kept.size() && kept[k].first == i) {
        const Span& s = kept[k++];
        std::vector<std::string> fw(words.begin() + s.first, words.begin() + s.last + 1);
        const std::string filler = JoinWords(fw);
        if (std::all_of(fw.begin(), fw.end(), known)) {
          fillers[s.rule].insert(filler);
        } else {
          dropped_fillers.insert({s.rule, filler});
        }
        parts.push_back("<" + s.rule + ">");
        i = s.last + 1;
        continue;
      }
      if (!known(words[i])) ok = false;
      parts.push_back(words[i]);
      ++i;
    }
    const std::string t = JoinWords(parts);
    if (ok && !parts.empty())
      templates.insert(t);
    else
      dropped_templates.insert(t);
  }
  // A template whose slot lost every filler cannot be spoken: drop it.
  for (auto it = templates.begin(); it != templates.end();) {
    bool empty_slot = false;
    for (const auto& rule : SlotRules(*it))
      if (!fillers.count(rule) || fillers.at(rule).empty()) empty_slot = true;
    if (empty_slot) {
      dropped_templates.insert(*it);
      it = templates.erase(it);
    } else {
      ++it;
    }
  }
  if (templates.empty())
    throw Error(StrCat("jsgf: none of the ", st.commands,
                       " training commands gives a template whose words the dictionary holds"));
  std::set<std::string> used;
  for (const auto& t : templates)
    for (const auto& rule : SlotRules(t)) used.insert(rule);
  std::string g = StrCat("#JSGF V1.0;\n\ngrammar ", name, ";\n\npublic <command> =\n");
  bool first = true;
  for (const auto& t : templates) {
    g += StrCat(first ? "    " : "  | ", t, "\n");
    first = false;
  }
  g += "  ;\n";
  for (const auto& rule : used) {
    g += StrCat("\n<", rule, "> =\n");
    bool f1 = true;
    for (const auto& f : fillers.at(rule)) {
      g += StrCat(f1 ? "    " : "  | ", f, "\n");
      f1 = false;
      ++st.fillers;
    }
    g += "  ;\n";
  }
  st.templates = static_cast<int>(templates.size());
  st.dropped_templates = static_cast<int>(dropped_templates.size());
  st.rules = static_cast<int>(used.size());
  st.dropped_fillers = static_cast<int>(dropped_fillers.size());
  if (stats) *stats = st;
  return g;
}

}  // namespace hribench::speech
