#include "experiments/chapter5/tables.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/eval/repeatability.h"
#include "core/util/error.h"

namespace hribench::exp::ch5 {

using json = nlohmann::json;

SanitySummary AddDataSanityTables(const Ch5Jobs& jobs, AggregateOutput* out_ptr) {
  const auto& det = jobs.det;
  const auto& desc = jobs.desc;
  AggregateOutput& out = *out_ptr;
  SanitySummary summary;
  auto& sanity_by_dataset = summary.by_dataset;
  auto& sanity_warnings = summary.warnings;
  Table sum;
  sum.name = "table_5_data_sanity";
  sum.title =
      "Data sanity per dataset and noise level: does each scene agree with its models "
      "placed by the ground truth?";
  sum.notes =
      "Per (scene, model instance), before any detector or descriptor runs: median "
      "distance of the scene points in the placed model's box to the nearest model "
      "point (mr), over the points with a model point within 3 mr (the overlapping "
      "part), overlap (model points with a scene point within 3 mr) and normal "
      "agreement (scene vs rotated model normal, dot > 0, at correspondences within "
      "1 mr; the normals the descriptors use). Flagged: median > 1 mr or agreement < "
      "80%. normals: the rule that oriented them (faces; towards a PCD VIEWPOINT, the "
      "Stanford scanner, dataset.layout.viewpoint, or the origin).";
  sum.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"instances", "instances", 0, ""},
                 {"flagged", "flagged", 0, ""},
                 {"median_distance_mr", "median distance (median)", 3, "mr"},
                 {"max_median_distance_mr", "median distance (max)", 3, "mr"},
                 {"overlap", "overlap (median)", 3, ""},
                 {"normal_agreement", "normal agreement (median)", 3, ""},
                 {"min_normal_agreement", "normal agreement (min)", 3, ""},
                 {"normals", "normals", 0, ""},
                 {"resolution", "mr convention", 0, ""}};
  Table bad;
  bad.name = "table_5_data_sanity_flagged";
  bad.title = "Data sanity: flagged instances (first 40 per dataset)";
  bad.notes = "Instances that failed the data sanity check, with the reason.";
  bad.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scene", "scene", 0, ""},
                 {"model", "model", 0, ""},
                 {"median_distance_mr", "median distance", 3, "mr"},
                 {"overlap", "overlap", 3, ""},
                 {"normal_agreement", "normal agreement", 3, ""},
                 {"reason", "reason", 0, ""}};
  std::set<std::string> done;
  auto median = [](std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::map<std::string, size_t> bad_rows;
  for (const auto* list : {&det, &desc})
    for (const json* r : *list) {
      if (!r->contains("sanity")) continue;
      const std::string d = (*r)["dataset"].get<std::string>();
      const std::string key = StrCat(d, "|", J(*r, "noise_mr"));
      if (!done.insert(key).second) continue;
      std::vector<double> med, ov, agr;
      size_t flagged = 0;
      for (const json& row : (*r)["sanity"]) {
        med.push_back(J(row, "median_distance_mr"));
        ov.push_back(J(row, "overlap"));
        if (row["correspondences"].get<int64_t>() > 0) agr.push_back(J(row, "normal_agreement"));
        if (!row["flagged"].get<bool>()) continue;
        ++flagged;
        if (bad_rows[d]++ < 40)
          bad.AddRow({d, J(*r, "noise_mr"), row["scene"].get<std::string>(),
                      row["model"].get<std::string>(), J(row, "median_distance_mr"),
                      J(row, "overlap"), J(row, "normal_agreement"),
                      row["reason"].get<std::string>()});
      }
      const size_t n = (*r)["sanity"].size();
      sum.AddRow({d, J(*r, "noise_mr"), static_cast<int64_t>(n), static_cast<int64_t>(flagged),
                  median(med),
                  med.empty() ? std::nan("") : *std::max_element(med.begin(), med.end()),
                  median(ov), median(agr),
                  agr.empty() ? std::nan("") : *std::min_element(agr.begin(), agr.end()),
                  r->value("normal_orientation", ""), r->value("resolution_used", "")});
      auto& acc = sanity_by_dataset[d];
      acc.first += flagged;
      acc.second += n;
    }
  if (!sum.rows.empty()) out.tables.push_back(sum);
  if (!bad.rows.empty()) out.tables.push_back(bad);
  for (const auto& [d, acc] : sanity_by_dataset) {
    if (acc.first == 0) continue;
    sanity_warnings.push_back(StrCat(
        "**WARNING: data sanity failed on ", d, "**: ", acc.first, " of ", acc.second,
        " (scene, model) instances disagree with their ground truth (median distance > 1 mr or "
        "normal agreement < 80%; table_5_data_sanity_flagged). ",
        static_cast<double>(acc.first) >= kSanityGate * static_cast<double>(acc.second)
            ? "Claims measured on this dataset are not checked."
            : "Claims measured on it carry this caveat."));
  }
  return summary;
}

void AddRepeatabilityTable(const Ch5Jobs& jobs, AggregateOutput* out) {
  const auto& det = jobs.det;
  Table rep;
  rep.name = "table_5_repeatability";
  rep.title = "Keypoint repeatability (Eq. 5.7-5.8) by dataset, noise, scale and detector";
  rep.notes =
      "rabs = mean repeatable keypoints per model-scene pair; rrel = mean over pairs with "
      "visible keypoints; visibility and eps radii in mr as recorded; SBP = variant (b) "
      "with the rule shown.";
  rep.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "detector", 0, ""},
                 {"rule", "rule", 0, ""},
                 {"pairs", "pairs", 0, ""},
                 {"scene_keypoints", "scene keypoints", 1, ""},
                 {"rabs", "r_abs", 2, ""},
                 {"rrel", "r_rel", 4, ""}};
  for (const auto* r : det) {
    const std::string m = (*r)["method"];
    rep.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel(m), m.rfind("det_sbp", 0) == 0 ? (*r)["rule"].get<std::string>() : "",
                (*r)["pairs"].get<int64_t>(), J(*r, "scene_keypoints_mean"), J(*r, "rabs"),
                J(*r, "rrel")});
  }
  if (!rep.rows.empty()) out->tables.push_back(rep);
}

std::vector<RuleScores> ScoreSelectionRules(const Ch5Jobs& jobs) {
  std::vector<RuleScores> out;
  for (const auto& dname : jobs.datasets) {
    std::map<std::string, std::pair<double, double>> sum;  // rule -> (rabs, rrel)
    std::map<std::string, std::pair<int, int>> cnt;
    RuleScores s;
    s.dataset = dname;
    std::vector<std::string>& order = s.rules;
    for (const auto* r : jobs.det) {
      if ((*r)["dataset"] != dname || (*r)["method"] != "det_sbp") continue;
      for (const auto& x : (*r)["rules"]) {
        const std::string rule = x["rule"];
        if (!sum.count(rule)) order.push_back(rule);
        sum[rule].first += J(x, "rabs");
        cnt[rule].first++;
        if (std::isfinite(J(x, "rrel"))) {
          sum[rule].second += J(x, "rrel");
          cnt[rule].second++;
        }
      }
    }
    if (order.empty()) continue;
    for (const auto& rule : order) {
      s.rabs.push_back(sum[rule].first / cnt[rule].first);
      s.rrel.push_back(cnt[rule].second ? sum[rule].second / cnt[rule].second : std::nan(""));
    }
    s.n_abs = eval::MinMaxNormalise(s.rabs);
    s.n_rel = eval::MinMaxNormalise(s.rrel);
    double bs = -1;
    for (size_t i = 0; i < order.size(); ++i) {
      s.rscore.push_back(eval::RepeatabilityScore(s.n_abs[i], s.n_rel[i]));
      if (std::isfinite(s.rscore[i]) && s.rscore[i] > bs) {
        bs = s.rscore[i];
        s.best = static_cast<int>(i);
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

void AddTable51(const std::vector<RuleScores>& scores, AggregateOutput* out) {
  Table all;
  all.name = "table_5_1_all_configurations";
  all.title = "SBP selection rules: mean r_abs, r_rel, normalised values and rscore (Eq. 5.9)";
  all.notes =
      "Normalisation (min-max) over all rules of a dataset; values averaged over the "
      "dataset's noise levels and scales.";
  all.columns = {{"dataset", "dataset", 0, ""}, {"configuration", "rule", 0, ""},
                 {"rabs", "r_abs", 2, ""},      {"rrel", "r_rel", 4, ""},
                 {"n_abs", "n(r_abs)", 4, ""},  {"n_rel", "n(r_rel)", 4, ""},
                 {"rscore", "rscore", 6, ""}};
  Table best;
  best.name = "table_5_1_best_selection";
  best.thesis_reference = "table_5_1_best_selection";
  best.title = "Best selection method and its score by dataset (Table 5.1)";
  best.notes =
      "Best rule by rscore (Eq. 5.9) among the rules of params.sbp.rules, SBP detector "
      "variant (b).";
  best.columns = {{"dataset", "Dataset", 0, ""},
                  {"best_configuration", "Best configuration", 0, ""},
                  {"rscore", "rscore", 6, ""}};
  for (const RuleScores& s : scores) {
    for (size_t i = 0; i < s.rules.size(); ++i)
      all.AddRow(
          {s.dataset, s.rules[i], s.rabs[i], s.rrel[i], s.n_abs[i], s.n_rel[i], s.rscore[i]});
    if (s.best >= 0) best.AddRow({s.dataset, s.rules[s.best], s.rscore[s.best]});
  }
  if (!all.rows.empty()) out->tables.push_back(all);
  if (!best.rows.empty()) out->tables.push_back(best);
}

void AddMatchingAucTable(const Ch5Jobs& jobs, AggregateOutput* out) {
  Table auc;
  auc.name = "table_5_matching_auc";
  auc.title = "Descriptor matching: area under the precision-recall curve";
  auc.notes =
      "AUC = integral of precision d(recall) over the ratio threshold (Eq. 5.10-5.12); "
      "invalid = scene keypoints whose descriptor was NaN or degenerate (counted as "
      "correspondences, never matched).";
  auc.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "descriptor", 0, ""},
                 {"correspondences", "correspondences", 0, ""},
                 {"invalid", "invalid", 0, ""},
                 {"auc", "AUC", 4, ""}};
  for (const auto* r : jobs.desc) {
    const std::string m = (*r)["method"];
    auc.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel(m), (*r)["correspondences"].get<int64_t>(),
                (*r)["invalid"].get<int64_t>(), J(*r, "auc")});
  }
  if (!auc.rows.empty()) out->tables.push_back(auc);
}

void AddSeparationTable(const Ch5Jobs& jobs, AggregateOutput* out) {
  const auto& desc = jobs.desc;
  // Why matching is hard on views: how much closer a scene descriptor is to its ground-truth
  // model point's descriptor than to another model point's (mean distances; ratio 1 = no better).
  Table sep;
  sep.name = "table_5_descriptor_separation";
  sep.title = "Descriptor separation: distance to the ground-truth model point vs another one";
  sep.notes =
      "Mean over the sampled scene points of the descriptor distance (Hamming bits for "
      "SBP, L2 for the others) to the descriptor of the ground-truth model point and to "
      "that of a random other reference point of the same instance; ratio = gt / other. "
      "Full-model descriptors see surface that a 2.5D view does not, so on views the "
      "ratio approaches 1 and every descriptor's AUC falls.";
  sep.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"scale", "scale", 1, "mr"},
                 {"method", "descriptor", 0, ""},
                 {"queries", "queries", 0, ""},
                 {"distance_to_gt", "d(gt)", 4, ""},
                 {"distance_to_other", "d(other)", 4, ""},
                 {"ratio", "ratio", 3, ""}};
  std::map<std::string, std::pair<double, int>> sep_by_dataset;  // dataset -> (sum ratio, n)
  for (const auto* r : desc) {
    if (!r->contains("separation_queries") || (*r)["separation_queries"].get<int64_t>() == 0)
      continue;
    const double ratio = J(*r, "distance_to_gt") / std::max(1e-12, J(*r, "distance_to_other"));
    sep.AddRow({(*r)["dataset"].get<std::string>(), J(*r, "noise_mr"), J(*r, "scale"),
                MethodLabel((*r)["method"]), (*r)["separation_queries"].get<int64_t>(),
                J(*r, "distance_to_gt"), J(*r, "distance_to_other"), ratio});
    auto& acc = sep_by_dataset[(*r)["dataset"].get<std::string>()];
    acc.first += ratio;
    acc.second++;
  }
  if (!sep.rows.empty()) {
    out->tables.push_back(sep);
    std::string line =
        "Descriptor separation (mean d(gt)/d(other) over descriptors, scales and "
        "noise levels; 1 = the ground truth is no closer than any model point):";
    for (const auto& [d, acc] : sep_by_dataset)
      line += StrCat(" ", d, " ", FormatReal(acc.first / acc.second, 3), ";");
    out->findings.push_back(line);
  }
}

void AddTable52(const DescriptorSizes& ds, AggregateOutput* out) {
  const auto& sizes = ds.sizes;
  const auto& types = ds.types;
  if (!sizes.empty()) {
    Table t52;
    t52.name = "table_5_2_descriptor_sizes";
    t52.thesis_reference = "table_5_2_descriptor_sizes";
    t52.title = "Length and size in bytes of the descriptors (Table 5.2)";
    t52.notes =
        "Measured from the stored types: SBP one uint64_t word (64 bins), the others "
        "float arrays.";
    t52.columns = {{"descriptor", "descriptor", 0, ""},
                   {"type", "type", 0, ""},
                   {"length", "length", 0, ""},
                   {"bytes", "bytes", 0, ""}};
    for (const char* d : {"SBP", "FPFH", "SHOT", "SI"})
      if (sizes.count(d))
        t52.AddRow({std::string(d), types.at(d), sizes.at(d).first, sizes.at(d).second});
    out->tables.push_back(t52);
  }
}

}  // namespace hribench::exp::ch5
