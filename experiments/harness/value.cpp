#include "experiments/harness/value.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/util/hash.h"

namespace hribench::exp {

static std::string RealCanonical(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), d);  // shortest round-trip form
  std::string s(buf, res.ptr);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string Value::Canonical() const {
  switch (v.index()) {
    case 0:
      return "null";
    case 1:
      return std::to_string(std::get<int64_t>(v));
    case 2:
      return RealCanonical(std::get<double>(v));
    case 3:
      return std::get<bool>(v) ? "true" : "false";
    case 4:
      return nlohmann::json(std::get<std::string>(v)).dump();
    default: {
      std::string s = "[";
      const auto& l = std::get<List>(v);
      for (size_t i = 0; i < l.size(); ++i) s += (i ? "," : "") + l[i].Canonical();
      return s + "]";
    }
  }
}

std::string Value::ToString() const {
  if (is_string()) return as_string();
  if (is_real()) {
    std::string s = RealCanonical(as_real());
    if (s.size() > 2 && s.compare(s.size() - 2, 2, ".0") == 0) s.resize(s.size() - 2);
    return s;
  }
  if (is_list()) {
    std::string s;
    for (size_t i = 0; i < as_list().size(); ++i) s += (i ? "," : "") + as_list()[i].ToString();
    return s;
  }
  return Canonical();
}

std::string CanonicalSerialise(const ParamMap& params) {
  std::string s;
  for (const auto& [k, v] : params) s += k + "=" + v.Canonical() + "\n";
  return s;
}

std::string HashParams(const ParamMap& params) { return Sha256Hex(CanonicalSerialise(params)); }

}  // namespace hribench::exp
