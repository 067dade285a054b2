// YAML configuration: loading with source locations, includes, overrides and validation against
// a schema (ParamSpec). YAML is parsed only in experiments/ (STYLE 5).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiments/harness/experiment.h"
#include "experiments/harness/value.h"

namespace hribench::exp {

struct Location {
  std::string file;
  int line = 0;                  // 1-based; 0 = unknown (e.g. command-line override)
  int col = 0;                   // 1-based
  std::string ToString() const;  // "FILE:LINE:COL" or "FILE" or "<command line>"
};

// A YAML node with the location it came from (after includes were merged).
struct ConfigNode {
  enum class Kind { kNull, kScalar, kMap, kList };
  Kind kind = Kind::kNull;
  std::string scalar;
  bool quoted = false;  // scalar was quoted in the YAML ("3" is a string, 3 is a number)
  std::vector<std::pair<std::string, ConfigNode>> map;  // insertion order kept
  std::vector<ConfigNode> list;
  Location loc;      // where the value starts
  Location key_loc;  // where its key starts (map entries)

  const ConfigNode* Find(const std::string& key) const;  // map lookup, nullptr if absent
  ConfigNode* Find(const std::string& key);
};

// Loads a YAML file; YAML syntax errors become ConfigError("FILE:LINE:COL: message").
// A top-level `defaults:` list of file paths (relative to the including file, ".yaml" optional)
// is loaded first and deep-merged below the including file's own keys.
ConfigNode LoadConfigFile(const std::string& path);
ConfigNode ParseConfigString(const std::string& text, const std::string& file_label);

// Converts a node to a value of the spec's type; throws ConfigError at the node's location when
// the type or range is wrong.
Value ConvertValue(const ConfigNode& node, const ParamSpec& spec);

// Nearest string by edit distance ("" if none is close), for "did you mean" hints.
std::string NearestName(const std::string& name, const std::vector<std::string>& candidates);

// Validates every leaf under `node` against `specs` (keys as dotted paths from the root of
// `node`, e.g. "models", "noise.levels"), fills defaults, applies `overrides` ("a.b=3"), and
// returns the flat map. Unknown keys -> ConfigError with location and the nearest valid key.
// For dataset-generator configs and other single-job configs.
// With `missing_required` non-null, required keys the config and overrides lack are listed there
// (and left out of the map) instead of raising: the sweep runner lets a sweep or a command-line
// override supply them and checks afterwards.
ParamMap ResolveFlatConfig(const ConfigNode& node, const std::vector<ParamSpec>& specs,
                           const std::vector<std::string>& overrides,
                           std::vector<std::string>* missing_required = nullptr);

}  // namespace hribench::exp
