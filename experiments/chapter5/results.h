// Chapter 5's job records as aggregation reads them: the finished jobs split into detector and
// descriptor records (one per dataset, noise level, scale and method: the first job wins), the
// datasets in first-seen order with their origin, and the helpers every table, figure and claim
// of the chapter uses (labels, slugs, figure numbers).
#pragma once

#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/chapter5/dataset.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch5 {

struct Ch5Jobs {
  std::vector<const nlohmann::json*> det, desc;  // the jobs' JSON records
  // Copies of the records whose dataset label was made unique (below); det/desc point into it.
  std::deque<nlohmann::json> relabelled;
  std::vector<std::string> datasets;         // labels, detector jobs' first
  std::map<std::string, DataOrigin> origin;  // by dataset label
  size_t failed = 0;
  // The origin of every dataset of `rs`, for DataScope (first-seen order).
  std::vector<std::pair<std::string, DataOrigin>> Origins(
      const std::vector<const nlohmann::json*>& rs) const;
};
// The records of `jobs` (which must outlive the result). Two dataset roots whose datasets share
// a name (e.g. a sweep over folders of one layout config) would be one label, and the first job
// of each (label, noise, scale, method) would hide the others': their labels become
// "NAME [folder]" (the root's last path component) instead.
Ch5Jobs CollectJobs(const std::vector<JobOutcome>& jobs);

// Data sanity per dataset (flagged, instances) and the warnings the report shows after the claims.
// Claims measured on a dataset where at least kSanityGate of the instances are flagged are "not
// checked" (their numbers would be a verdict about broken data); below that they carry a caveat.
constexpr double kSanityGate = 0.2;
struct SanitySummary {
  std::map<std::string, std::pair<size_t, size_t>> by_dataset;
  std::vector<std::string> warnings;
  // "not checked: data sanity failed (...)" when a dataset of `rs` failed the gate, else "";
  // appends "; caveat: data sanity, ..." to *caveat for datasets flagged below the gate.
  std::string Gate(const std::vector<const nlohmann::json*>& rs, std::string* caveat) const;
};

// The stored descriptor types: label -> (length, bytes) and label -> "binary" / "real".
struct DescriptorSizes {
  std::map<std::string, std::pair<int64_t, int64_t>> sizes;
  std::map<std::string, std::string> types;
};
DescriptorSizes MeasureDescriptorSizes(const Ch5Jobs& jobs);

Plot MakePlot(std::string name, std::string title, std::string xlabel, std::string ylabel);
std::string Slug(const std::string& s);
// Number `k` of a record, NaN when absent or null.
double J(const nlohmann::json& j, const char* k);
// "SBP", "SBP (RF)", "ISS", "Harris3D", "SHOT", "FPFH", "SI" for the methods.
std::string MethodLabel(const std::string& m);
// Figure numbers of the thesis by dataset: repeatability, detector time, PR, descriptor time.
struct FigNums {
  const char *rep, *det_time, *pr, *desc_time;
};
FigNums FiguresFor(const std::string& dataset);

}  // namespace hribench::exp::ch5
