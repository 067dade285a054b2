#include "core/speech/xml.h"

#include <cstring>

#include "core/util/error.h"

namespace hribench::speech {

const std::string* XmlElement::Attr(const std::string& key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}
const XmlElement* XmlElement::Child(const std::string& child) const {
  for (const auto& c : children)
    if (c->name == child) return c.get();
  return nullptr;
}
std::vector<const XmlElement*> XmlElement::Children(const std::string& child) const {
  std::vector<const XmlElement*> out;
  for (const auto& c : children)
    if (c->name == child) out.push_back(c.get());
  return out;
}
const XmlElement* XmlElement::Path(const std::string& path) const {
  const XmlElement* e = this;
  size_t start = 0;
  while (e && start <= path.size()) {
    const size_t slash = path.find('/', start);
    const std::string part = path.substr(start, slash == std::string::npos ? slash : slash - start);
    e = e->Child(part);
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return e;
}

namespace {

constexpr int kMaxDepth =
    256;  // deeper nesting is rejected (a hostile file must not blow the stack)

class Parser {
 public:
  Parser(const std::string& s, const std::string& source) : s_(s), source_(source) {}

  std::unique_ptr<XmlElement> Document() {
    SkipMisc();
    if (!Peek('<')) Fail("expected the root element '<'");
    auto root = Element(0);
    SkipMisc();
    if (pos_ != s_.size()) Fail("unexpected content after the root element");
    return root;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) const {
    int line = 1;
    for (size_t i = 0; i < pos_ && i < s_.size(); ++i) line += s_[i] == '\n';
    throw Error(StrCat(source_, ":", line, ": malformed XML: ", what));
  }
  bool Peek(char c) const { return pos_ < s_.size() && s_[pos_] == c; }
  bool StartsWith(const char* p) const { return s_.compare(pos_, std::strlen(p), p) == 0; }
  int Line() const {
    int line = 1;
    for (size_t i = 0; i < pos_; ++i) line += s_[i] == '\n';
    return line;
  }
  void SkipSpace() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }
  void SkipPast(const char* end, const char* what) {
    const size_t e = s_.find(end, pos_);
    if (e == std::string::npos) Fail(StrCat("unterminated ", what, " (expected '", end, "')"));
    pos_ = e + std::strlen(end);
  }
  // Whitespace, comments, processing instructions and a DOCTYPE outside elements.
  void SkipMisc() {
    for (;;) {
      SkipSpace();
      if (StartsWith("<?"))
        SkipPast("?>", "processing instruction");
      else if (StartsWith("<!--"))
        SkipPast("-->", "comment");
      else if (StartsWith("<!DOCTYPE"))
        SkipPast(">", "DOCTYPE");
      else
        return;
    }
  }
  static bool NameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || (static_cast<unsigned char>(c) >= 0x80);
  }
  std::string Name(const char* what) {
    const size_t b = pos_;
    while (pos_ < s_.size() && NameChar(s_[pos_])) ++pos_;
    if (b == pos_) Fail(StrCat("expected ", what));
    return s_.substr(b, pos_ - b);
  }
  static void AppendUtf8(std::string& out, unsigned long cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  // Character data up to `stop` (not consumed), entities decoded.
  std::string Chars(char stop) {
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != stop) {
      if (stop != '<' && s_[pos_] == '<') Fail("'<' inside an attribute value");
      if (s_[pos_] != '&') {
        out += s_[pos_++];
        continue;
      }
      const size_t semi = s_.find(';', pos_);
      if (semi == std::string::npos || semi - pos_ > 12) Fail("unterminated entity reference");
      const std::string ent = s_.substr(pos_ + 1, semi - pos_ - 1);
      if (ent == "amp")
        out += '&';
      else if (ent == "lt")
        out += '<';
      else if (ent == "gt")
        out += '>';
      else if (ent == "quot")
        out += '"';
      else if (ent == "apos")
        out += '\'';
      else if (ent.size() > 1 && ent[0] == '#') {
        const bool hex = ent[1] == 'x' || ent[1] == 'X';
        const std::string digits = ent.substr(hex ? 2 : 1);
        if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF"
                                                           : "0123456789") != std::string::npos)
          Fail(StrCat("bad character reference '&", ent, ";'"));
        const unsigned long cp = std::stoul(digits, nullptr, hex ? 16 : 10);
        if (cp == 0 || cp > 0x10FFFF)
          Fail(StrCat("character reference out of range '&", ent, ";'"));
        AppendUtf8(out, cp);
      } else {
        Fail(StrCat("unknown entity '&", ent, ";'"));
      }
      pos_ = semi + 1;
    }
    return out;
  }
  std::unique_ptr<XmlElement> Element(int depth) {
    if (depth > kMaxDepth) Fail(StrCat("elements nested deeper than ", kMaxDepth));
    auto e = std::make_unique<XmlElement>();
    e->line = Line();
    ++pos_;  // '<'
    e->name = Name("an element name after '<'");
    for (;;) {
      SkipSpace();
      if (StartsWith("/>")) {
        pos_ += 2;
        return e;
      }
      if (Peek('>')) {
        ++pos_;
        break;
      }
      std::string key = Name(StrCat("an attribute name, '>' or '/>' in <", e->name, ">").c_str());
      SkipSpace();
      if (!Peek('=')) Fail(StrCat("expected '=' after attribute '", key, "'"));
      ++pos_;
      SkipSpace();
      if (!Peek('"') && !Peek('\'')) Fail(StrCat("expected a quoted value for '", key, "'"));
      const char q = s_[pos_++];
      std::string value = Chars(q);
      if (!Peek(q)) Fail(StrCat("unterminated value of attribute '", key, "'"));
      ++pos_;
      if (e->Attr(key)) Fail(StrCat("duplicate attribute '", key, "'"));
      e->attributes.emplace_back(std::move(key), std::move(value));
    }
    for (;;) {
      if (pos_ >= s_.size()) Fail(StrCat("unterminated element <", e->name, ">"));
      if (StartsWith("</")) {
        pos_ += 2;
        const std::string end = Name("an element name after '</'");
        if (end != e->name) Fail(StrCat("</", end, "> closes <", e->name, ">"));
        SkipSpace();
        if (!Peek('>')) Fail(StrCat("expected '>' after </", end));
        ++pos_;
        return e;
      }
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (StartsWith("<![CDATA[")) {
        pos_ += 9;
        const size_t end = s_.find("]]>", pos_);
        if (end == std::string::npos) Fail("unterminated CDATA section");
        e->text += s_.substr(pos_, end - pos_);
        pos_ = end + 3;
      } else if (StartsWith("<?")) {
        SkipPast("?>", "processing instruction");
      } else if (Peek('<')) {
        e->children.push_back(Element(depth + 1));
      } else {
        e->text += Chars('<');
      }
    }
  }

  const std::string& s_;
  const std::string& source_;
  size_t pos_ = 0;
};

}  // namespace

std::unique_ptr<XmlElement> ParseXml(const std::string& text, const std::string& source) {
  return Parser(text, source).Document();
}

}  // namespace hribench::speech
