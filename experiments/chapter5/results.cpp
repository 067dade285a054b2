#include "experiments/chapter5/results.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/util/error.h"
#include "experiments/chapter5/options.h"

namespace hribench::exp::ch5 {

using json = nlohmann::json;

Ch5Jobs CollectJobs(const std::vector<JobOutcome>& jobs) {
  Ch5Jobs out;
  auto& det = out.det;
  auto& desc = out.desc;
  auto& datasets = out.datasets;
  size_t& failed = out.failed;
  // Dataset names used by more than one root get the root's folder in their label.
  auto root_of = [](const JobOutcome& j) {
    const auto it = j.params.find("dataset.root");
    return it == j.params.end() || !it->second.is_string() ? std::string() : it->second.as_string();
  };
  std::map<std::string, std::set<std::string>> roots;  // name -> roots
  for (const auto& j : jobs)
    if (j.ok && j.result.contains("dataset"))
      roots[j.result["dataset"].get<std::string>()].insert(root_of(j));
  std::vector<const json*> records(jobs.size(), nullptr);
  for (size_t i = 0; i < jobs.size(); ++i) {
    const JobOutcome& j = jobs[i];
    if (!j.ok) continue;
    records[i] = &j.result;
    if (!j.result.contains("dataset")) continue;
    const std::string name = j.result["dataset"].get<std::string>();
    if (roots[name].size() < 2) continue;
    std::string root = root_of(j);
    while (root.size() > 1 && root.back() == '/') root.pop_back();
    out.relabelled.push_back(j.result);
    out.relabelled.back()["dataset"] =
        StrCat(name, " [", std::filesystem::path(root).filename().string(), "]");
    records[i] = &out.relabelled.back();
  }
  std::set<std::string> seen;  // (dataset, actual noise, scale, method): first job wins
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!jobs[i].ok) {
      ++failed;
      continue;
    }
    const json& r = *records[i];
    const std::string key = StrCat(r["dataset"].get<std::string>(), "|", J(r, "noise_mr"), "|",
                                   J(r, "scale"), "|", r["method"].get<std::string>());
    if (!seen.insert(key).second) continue;
    (r.value("kind", "") == "detector" ? det : desc).push_back(&r);
  }
  for (const auto* r : det)
    if (std::find(datasets.begin(), datasets.end(), (*r)["dataset"]) == datasets.end())
      datasets.push_back((*r)["dataset"]);
  for (const auto* r : desc)
    if (std::find(datasets.begin(), datasets.end(), (*r)["dataset"]) == datasets.end())
      datasets.push_back((*r)["dataset"]);

  // Where each dataset came from (our generator or real scans), from the first job's parameters
  // and the dataset's files; a job whose parameters no longer bind (an older run) is unknown.
  for (size_t i = 0; i < jobs.size(); ++i) {
    const JobOutcome& j = jobs[i];
    if (!j.ok || !j.result.contains("dataset")) continue;
    const std::string d = (*records[i])["dataset"].get<std::string>();
    if (out.origin.count(d)) continue;
    try {
      out.origin[d] = DataOriginOf(Chapter5FromParams(j.params));
    } catch (const Error& e) {
      out.origin[d] = {DataOrigin::Kind::kUnknown, StrCat("origin unknown: ", e.what())};
    }
  }
  return out;
}

std::vector<std::pair<std::string, DataOrigin>> Ch5Jobs::Origins(
    const std::vector<const json*>& rs) const {
  std::vector<std::pair<std::string, DataOrigin>> v;
  for (const auto* r : rs) {
    const std::string d = (*r)["dataset"].get<std::string>();
    const auto it = origin.find(d);
    v.push_back({d, it == origin.end() ? DataOrigin{} : it->second});
  }
  return v;
}

std::string SanitySummary::Gate(const std::vector<const json*>& rs, std::string* caveat) const {
  const auto& sanity_by_dataset = by_dataset;
  std::set<std::string> ds_names;
  for (const auto* r : rs) ds_names.insert((*r)["dataset"].get<std::string>());
  std::string gate, flagged;
  for (const auto& d : ds_names) {
    const auto it = sanity_by_dataset.find(d);
    if (it == sanity_by_dataset.end() || it->second.first == 0) continue;
    const double frac =
        static_cast<double>(it->second.first) / static_cast<double>(it->second.second);
    const std::string what =
        StrCat(d, ": ", it->second.first, " of ", it->second.second, " instances flagged");
    if (frac >= kSanityGate)
      gate += (gate.empty() ? "" : "; ") + what;
    else
      flagged += (flagged.empty() ? "" : ", ") + what;
  }
  if (caveat && !flagged.empty()) *caveat += "; caveat: data sanity, " + flagged;
  return gate.empty() ? gate : "not checked: data sanity failed (" + gate + ")";
}

DescriptorSizes MeasureDescriptorSizes(const Ch5Jobs& jobs) {
  DescriptorSizes s;
  for (const auto* r : jobs.desc) {
    const std::string m = (*r)["method"];
    s.sizes[MethodLabel(m)] = {(*r)["length"].get<int64_t>(), (*r)["bytes"].get<int64_t>()};
    s.types[MethodLabel(m)] = (*r)["type"];
  }
  return s;
}

Plot MakePlot(std::string name, std::string title, std::string xlabel, std::string ylabel) {
  Plot p;
  p.name = std::move(name);
  p.title = std::move(title);
  p.xlabel = std::move(xlabel);
  p.ylabel = std::move(ylabel);
  return p;
}

std::string Slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? std::tolower(c) : '_';
  return o;
}
double J(const json& j, const char* k) {
  if (!j.contains(k) || j[k].is_null()) return std::nan("");
  return j[k].get<double>();
}
std::string MethodLabel(const std::string& m) {
  static const std::map<std::string, std::string> names = {
      {"det_sbp", "SBP"},    {"det_sbp_frame", "SBP (RF)"},
      {"det_iss", "ISS"},    {"det_harris", "Harris3D"},
      {"desc_sbp", "SBP"},   {"desc_shot", "SHOT"},
      {"desc_fpfh", "FPFH"}, {"desc_si", "SI"}};
  auto it = names.find(m);
  return it == names.end() ? m : it->second;
}
FigNums FiguresFor(const std::string& dataset) {
  const std::string s = Slug(dataset);
  if (s.find("random") != std::string::npos) return {"5_7", "5_8", "5_12", "5_13"};
  if (s.find("retrieval") != std::string::npos) return {"5_9", "5_11", "5_14", "5_16"};
  return {"5_10", "5_11", "5_15", "5_16"};
}

}  // namespace hribench::exp::ch5
