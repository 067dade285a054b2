// A small XML reader for corpus files (HuRIC .hrc): elements, attributes, character data, the five
// predefined entities and numeric character references, comments, processing instructions and
// CDATA. No DTDs, namespaces are kept as part of names. Enough for well-formed data files;
// malformed input is an error naming the source, the line and what was expected.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hribench::speech {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  // in document order
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string text;  // concatenated character data directly inside this element (entities decoded)
  int line = 0;      // 1-based line of the start tag

  // Value of attribute `key`, or nullptr.
  const std::string* Attr(const std::string& key) const;
  // First child element named `child`, or nullptr.
  const XmlElement* Child(const std::string& child) const;
  // Every child element named `child`, in order.
  std::vector<const XmlElement*> Children(const std::string& child) const;
  // Follows a '/'-separated path of child names ("semantics/frames"); nullptr if any is missing.
  const XmlElement* Path(const std::string& path) const;
};

// Parses a whole document and returns its root element. `source` names the input in errors
// ("third_party/huric/en/S4R/123.hrc:14: expected '>' after attribute list").
// Throws hribench::Error on malformed input.
std::unique_ptr<XmlElement> ParseXml(const std::string& text, const std::string& source);

}  // namespace hribench::speech
