#include "core/speech/cfr.h"

#include <cctype>

#include "core/util/error.h"

namespace hribench::speech {

std::string FormatCfr(const Cfr& cfr) {
  std::string out;
  for (size_t i = 0; i < cfr.size(); ++i) {
    if (i) out += " # ";
    out += cfr[i].action + "(";
    for (size_t j = 0; j < cfr[i].args.size(); ++j) {
      if (j) out += ", ";
      out += cfr[i].args[j].role + ":\"" + cfr[i].args[j].text + "\"";
    }
    out += ")";
  }
  return out;
}

namespace {
class CfrReader {
 public:
  CfrReader(const std::string& s, const std::string& source) : s_(s), source_(source) {}
  Cfr Read() {
    Cfr out;
    Space();
    if (pos_ == s_.size()) return out;
    for (;;) {
      out.push_back(Frame());
      Space();
      if (pos_ == s_.size()) return out;
      Expect('#', "'#' between frames or the end");
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    throw Error(StrCat(source_, ": CFR '", s_, "' at character ", pos_ + 1, ": expected ", what));
  }
  void Space() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void Expect(char c, const char* what) {
    Space();
    if (pos_ >= s_.size() || s_[pos_] != c) Fail(what);
    ++pos_;
  }
  std::string Word(const char* what) {
    Space();
    const size_t b = pos_;
    while (pos_ < s_.size() &&
           (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_'))
      ++pos_;
    if (b == pos_) Fail(what);
    return s_.substr(b, pos_ - b);
  }
  CommandFrame Frame() {
    CommandFrame f;
    f.action = Word("an action name");
    Expect('(', "'(' after the action");
    Space();
    if (pos_ < s_.size() && s_[pos_] == ')') {
      ++pos_;
      return f;
    }
    for (;;) {
      CfrArgument a;
      a.role = Word("an argument role");
      Expect(':', "':' after the role");
      Expect('"', "a quoted argument text");
      const size_t end = s_.find('"', pos_);
      if (end == std::string::npos) Fail("the closing '\"' of the argument");
      a.text = s_.substr(pos_, end - pos_);
      pos_ = end + 1;
      if (pos_ < s_.size() && s_[pos_] == '@') {
        ++pos_;
        a.head = Word("a head word after '@'");
      } else {
        const size_t sp = a.text.find_last_of(' ');
        a.head = sp == std::string::npos ? a.text : a.text.substr(sp + 1);
      }
      f.args.push_back(std::move(a));
      Space();
      if (pos_ < s_.size() && s_[pos_] == ')') {
        ++pos_;
        return f;
      }
      Expect(',', "',' or ')' after an argument");
    }
  }
  const std::string& s_;
  const std::string& source_;
  size_t pos_ = 0;
};
}  // namespace

Cfr ParseCfr(const std::string& text, const std::string& source) {
  return CfrReader(text, source).Read();
}

}  // namespace hribench::speech
