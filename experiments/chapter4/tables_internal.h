// Shared by tables.cpp and findings.cpp (chapter4 aggregation).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/harness/experiment.h"

namespace hribench::exp::ch4 {

// One successful job's result.
struct Job {
  std::string seg, lab;
  const nlohmann::json* r;
  const ParamMap* p = nullptr;  // the job's resolved parameters
};

inline double Num(const nlohmann::json& j, const char* k) {
  const nlohmann::json& v = j.at(k);
  return v.is_null() ? std::nan("") : v.get<double>();
}
inline double Ratio(double a, double b) { return b > 0 ? a / b : std::nan(""); }

// The thesis's statements as claims (with the SYNTHETIC / stand-in warning) and the figures
// (Fig. 4.8 / 4.10 style).
void Claims(const std::vector<Job>& jobs, AggregateOutput* out);
void Plots(const std::vector<Job>& jobs, AggregateOutput* out);

}  // namespace hribench::exp::ch4
