// Field access for the harness's own JSON files (Slurm manifest, submissions), with errors that
// name the file (`where`) and the field.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace hribench::exp {

inline const nlohmann::json& Field(const nlohmann::json& j, const std::string& key,
                                   const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw Error(StrCat(where, ": missing field '", key, "'"));
  return j.at(key);
}
inline std::string StrField(const nlohmann::json& j, const std::string& key,
                            const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_string())
    throw Error(StrCat(where, ": field '", key, "': expected a string, got ", v.type_name()));
  return v.get<std::string>();
}
inline uint64_t UIntField(const nlohmann::json& j, const std::string& key,
                          const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_number_integer() || v.get<int64_t>() < 0)
    throw Error(
        StrCat(where, ": field '", key, "': expected a non-negative integer, got ", v.dump()));
  return v.get<uint64_t>();
}
inline std::vector<std::string> StrListField(const nlohmann::json& j, const std::string& key,
                                             const std::string& where) {
  const auto& v = Field(j, key, where);
  if (!v.is_array()) throw Error(StrCat(where, ": field '", key, "': expected a list of strings"));
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string())
      throw Error(StrCat(where, ": field '", key, "[", i, "]': expected a string"));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

}  // namespace hribench::exp
