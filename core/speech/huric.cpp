#include "core/speech/huric.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>

#include "core/speech/xml.h"
#include "core/util/error.h"
#include "core/util/fs.h"

namespace hribench::speech {
namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

const std::string& RequireAttr(const XmlElement& e, const char* key, const std::string& source) {
  const std::string* v = e.Attr(key);
  if (!v)
    throw Error(StrCat(source, ":", e.line, ": <", e.name, "> has no '", key,
                       "' attribute (expected one)"));
  return *v;
}

int IntAttr(const XmlElement& e, const char* key, const std::string& source) {
  const std::string& v = RequireAttr(e, key, source);
  size_t used = 0;
  int out = 0;
  try {
    out = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty())
    throw Error(
        StrCat(source, ":", e.line, ": <", e.name, "> ", key, "=\"", v, "\": expected an integer"));
  return out;
}

std::vector<int> TokenIds(const XmlElement& parent, const std::string& source, int n_tokens) {
  std::vector<int> ids;
  for (const XmlElement* t : parent.Children("token")) {
    const int id = IntAttr(*t, "id", source);
    if (id < 1 || id > n_tokens)
      throw Error(StrCat(source, ":", t->line, ": <token id=\"", id,
                         "\">: expected a token id in 1..", n_tokens));
    ids.push_back(id);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace

std::string HuricCommand::Word(int id) const {
  HRIBENCH_CHECK_MSG(id >= 1 && id <= static_cast<int>(tokens.size()), "token ", id, " in ", file);
  return Lower(tokens[id - 1].surface);
}

std::vector<std::string> HuricCommand::Words() const {
  std::vector<std::string> w;
  for (const auto& t : tokens) w.push_back(Lower(t.surface));
  return w;
}

HuricCommand ParseHuric(const std::string& xml, const std::string& source,
                        const std::string& subset) {
  const auto root = ParseXml(xml, source);
  if (root->name != "huricExample")
    throw Error(StrCat(source, ":", root->line, ": root element <", root->name,
                       ">: expected <huricExample>"));
  HuricCommand c;
  c.file = source;
  c.subset = subset;
  c.id = RequireAttr(*root, "id", source);
  const XmlElement* cmd = root->Path("commands/command");
  if (!cmd) throw Error(StrCat(source, ": expected <commands><command> in <huricExample>"));
  const XmlElement* sentence = cmd->Child("sentence");
  if (!sentence) throw Error(StrCat(source, ":", cmd->line, ": <command> has no <sentence>"));
  c.sentence = sentence->text;
  const XmlElement* tokens = cmd->Child("tokens");
  if (!tokens) throw Error(StrCat(source, ":", cmd->line, ": <command> has no <tokens>"));
  for (const XmlElement* t : tokens->Children("token")) {
    HuricToken tok;
    tok.id = IntAttr(*t, "id", source);
    if (tok.id != static_cast<int>(c.tokens.size()) + 1)
      throw Error(StrCat(source, ":", t->line, ": <token id=\"", tok.id, "\">: expected id ",
                         c.tokens.size() + 1, " (ids consecutive from 1)"));
    tok.surface = RequireAttr(*t, "surface", source);
    tok.lemma = RequireAttr(*t, "lemma", source);
    tok.pos = RequireAttr(*t, "pos", source);
    c.tokens.push_back(std::move(tok));
  }
  if (c.tokens.empty()) throw Error(StrCat(source, ":", tokens->line, ": <tokens> is empty"));
  const int n = static_cast<int>(c.tokens.size());
  if (const XmlElement* frames = cmd->Path("semantics/frames")) {
    for (const XmlElement* f : frames->Children("frame")) {
      HuricFrame fr;
      fr.name = RequireAttr(*f, "name", source);
      if (const XmlElement* lu = f->Child("lexicalUnit"))
        fr.lexical_unit = TokenIds(*lu, source, n);
      if (fr.lexical_unit.empty())
        throw Error(StrCat(source, ":", f->line, ": <frame name=\"", fr.name,
                           "\">: expected a <lexicalUnit> with at least one <token>"));
      if (const XmlElement* fes = f->Child("frameElements")) {
        for (const XmlElement* e : fes->Children("frameElement")) {
          HuricFrameElement fe;
          fe.type = RequireAttr(*e, "type", source);
          fe.semantic_head = e->Attr("semanticHead") ? IntAttr(*e, "semanticHead", source) : 0;
          fe.tokens = TokenIds(*e, source, n);
          if (fe.tokens.empty())
            throw Error(StrCat(source, ":", e->line, ": <frameElement type=\"", fe.type,
                               "\">: expected at least one <token>"));
          // 17 of HuRIC 2.1's 1,330 elements have a head of 0, past the sentence or outside
          // the span: those fall back to the span's last token (counted, not fatal).
          if (!std::binary_search(fe.tokens.begin(), fe.tokens.end(), fe.semantic_head)) {
            fe.semantic_head = 0;
            ++c.repaired_heads;
          }
          fr.elements.push_back(std::move(fe));
        }
      }
      c.frames.push_back(std::move(fr));
    }
  }
  return c;
}

HuricCommand ReadHuricFile(const std::string& path, const std::string& subset) {
  return ParseHuric(ReadFile(path), path, subset);
}

std::vector<HuricCommand> ReadHuricSubset(const std::string& root, const std::string& subset) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(root) / subset;
  if (!fs::is_directory(dir))
    throw Error(StrCat(dir.string(), ": HuRIC subset '", subset,
                       "' not found (expected a folder of .hrc files)"));
  std::vector<std::pair<std::pair<long, std::string>, std::string>> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".hrc") continue;
    const std::string stem = e.path().stem().string();
    long num = -1;
    if (!stem.empty() && std::all_of(stem.begin(), stem.end(), ::isdigit)) num = std::stol(stem);
    files.push_back({{num, stem}, e.path().string()});
  }
  if (files.empty()) throw Error(StrCat(dir.string(), ": no .hrc files in HuRIC subset folder"));
  std::sort(files.begin(), files.end());
  std::vector<HuricCommand> out;
  for (const auto& [key, path] : files) out.push_back(ReadHuricFile(path, subset));
  return out;
}

const std::vector<std::string>& ThesisActions() {
  static const std::vector<std::string> a = {"MOTION", "SEARCHING", "TAKING", "PLACING",
                                             "BRINGING"};
  return a;
}

const std::vector<std::string>& ThesisRoles(const std::string& action) {
  static const std::map<std::string, std::vector<std::string>> roles = {
      {"MOTION", {"goal", "path"}},
      {"SEARCHING", {"theme", "ground"}},
      {"TAKING", {"theme", "source"}},
      {"PLACING", {"theme", "goal"}},
      {"BRINGING", {"theme", "goal", "source", "beneficiary"}}};
  static const std::vector<std::string> none;
  auto it = roles.find(action);
  return it == roles.end() ? none : it->second;
}

std::string ThesisAction(const std::string& f) {
  if (f == "Motion") return "MOTION";
  if (f == "Locating") return "SEARCHING";
  if (f == "Taking") return "TAKING";
  if (f == "Placing") return "PLACING";
  if (f == "Bringing") return "BRINGING";
  return "";
}

std::string ThesisRole(const std::string& f, const std::string& e) {
  const std::string a = ThesisAction(f);
  if (a.empty()) return "";
  if (a == "SEARCHING") {
    if (e == "Sought_entity") return "theme";
    if (e == "Ground") return "ground";
    return "";
  }
  const std::string r = Lower(e);
  for (const auto& role : ThesisRoles(a))
    if (role == r) return r;
  return "";
}

Cfr GoldCfr(const HuricCommand& c) {
  std::vector<std::pair<int, CommandFrame>> frames;
  for (const auto& f : c.frames) {
    CommandFrame cf;
    cf.action = ThesisAction(f.name);
    if (cf.action.empty()) continue;
    std::vector<std::pair<int, CfrArgument>> args;
    for (const auto& e : f.elements) {
      CfrArgument a;
      a.role = ThesisRole(f.name, e.type);
      if (a.role.empty()) continue;
      for (size_t i = 0; i < e.tokens.size(); ++i) a.text += (i ? " " : "") + c.Word(e.tokens[i]);
      a.head = c.Word(e.semantic_head > 0 ? e.semantic_head : e.tokens.back());
      args.push_back({e.tokens.front(), std::move(a)});
    }
    std::stable_sort(args.begin(), args.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& [pos, a] : args) cf.args.push_back(std::move(a));
    frames.push_back({f.lexical_unit.front(), std::move(cf)});
  }
  std::stable_sort(frames.begin(), frames.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  Cfr out;
  for (auto& [pos, f] : frames) out.push_back(std::move(f));
  return out;
}

const std::vector<ThesisCorpus>& ThesisCorpora() {
  static const std::vector<ThesisCorpus> c = {
      {"RC", "Robocup"}, {"GG", "Simpleset"}, {"S4R", "S4R"}};
  return c;
}

const ThesisCorpus& FindThesisCorpus(const std::string& name) {
  for (const auto& c : ThesisCorpora())
    if (c.name == name) return c;
  throw Error("corpus '" + name + "': expected one of RC, GG, S4R");
}

const std::vector<std::string>& HuricSubsets() {
  static const std::vector<std::string> s = {"Robocup", "S4R",      "Simpleset", "Rockin1",
                                             "Rockin2", "Release1", "Release2"};
  return s;
}

CorpusStats ComputeCorpusStats(const std::vector<HuricCommand>& commands) {
  CorpusStats s;
  std::set<std::string> sentences, words;
  for (const auto& c : commands) {
    ++s.commands;
    s.repaired_heads += c.repaired_heads;
    const Cfr gold = GoldCfr(c);
    if (gold.empty()) continue;
    ++s.used;
    std::string joined;
    for (const auto& w : c.Words()) {
      joined += w + " ";
      words.insert(w);
    }
    sentences.insert(joined);
    s.frames += static_cast<int>(gold.size());
    for (const auto& f : gold) s.arguments += static_cast<int>(f.args.size());
  }
  s.distinct_transcriptions = static_cast<int>(sentences.size());
  s.vocabulary = static_cast<int>(words.size());
  return s;
}

}  // namespace hribench::speech
