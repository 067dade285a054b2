// Parameter values and maps: what a config resolves to and what a job is keyed by.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace hribench::exp {

// A resolved parameter value: integer, real, bool, string or a list of values.
struct Value {
  using List = std::vector<Value>;
  std::variant<std::monostate, int64_t, double, bool, std::string, List> v;

  Value() = default;
  Value(int64_t x) : v(x) {}                    // NOLINT
  Value(int x) : v(static_cast<int64_t>(x)) {}  // NOLINT
  Value(double x) : v(x) {}                     // NOLINT
  Value(bool x) : v(x) {}                       // NOLINT
  Value(std::string x) : v(std::move(x)) {}     // NOLINT
  Value(const char* x) : v(std::string(x)) {}   // NOLINT
  Value(List x) : v(std::move(x)) {}            // NOLINT

  bool is_null() const { return v.index() == 0; }
  bool is_int() const { return std::holds_alternative<int64_t>(v); }
  bool is_real() const { return std::holds_alternative<double>(v); }
  bool is_bool() const { return std::holds_alternative<bool>(v); }
  bool is_string() const { return std::holds_alternative<std::string>(v); }
  bool is_list() const { return std::holds_alternative<List>(v); }
  int64_t as_int() const { return std::get<int64_t>(v); }
  // Integers convert to reals.
  double as_real() const { return is_int() ? static_cast<double>(as_int()) : std::get<double>(v); }
  bool as_bool() const { return std::get<bool>(v); }
  const std::string& as_string() const { return std::get<std::string>(v); }
  const List& as_list() const { return std::get<List>(v); }

  // Canonical text: integers in decimal, reals in the shortest form that round-trips (always with
  // a '.', 'e', "nan" or "inf" so they never read back as integers), bools true/false, strings
  // JSON-quoted, lists as [a,b]. Used for hashing, so it must never change for a given value.
  std::string Canonical() const;
  // Human text (strings unquoted), e.g. for progress lines and table cells.
  std::string ToString() const;
  bool operator==(const Value& o) const { return Canonical() == o.Canonical(); }
  bool operator!=(const Value& o) const { return !(*this == o); }
};

// Flat map from dotted keys ("dataset.root", "params.sbp.scale") to values; sorted by key, so
// iteration order and canonical serialisation do not depend on the order keys had in the YAML.
using ParamMap = std::map<std::string, Value>;

// "key=value\n" per entry, in key order, values in canonical form.
std::string CanonicalSerialise(const ParamMap& params);
// Hex SHA-256 of CanonicalSerialise.
std::string HashParams(const ParamMap& params);

}  // namespace hribench::exp
