#include "experiments/chapter8/tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "core/util/error.h"
#include "experiments/chapter8/stages.h"

namespace hribench::exp::ch8 {
namespace {

using json = nlohmann::json;

double J(const json& j, const char* k, double def = std::nan("")) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : def;
}

Table RegistrationTable() {
  Table acc;
  acc.name = "table_8_registration";
  acc.title = "Object registration: success rate and median errors per method and refinement";
  acc.notes =
      "Success: rotation error < params.eval.rot_deg (default 5 deg) and translation error "
      "of the model centroid < params.eval.trans_mr (default 10 mr). Accepted: the "
      "thesis's rule (8.2.2.2), mean residual of the view's points under "
      "params.accept.max_residual_mr. Medians over the instances with a pose "
      "(failed ones count as failures in the rates). Failures lists why poses are missing.";
  acc.columns = {{"dataset", "dataset", 0, ""},
                 {"noise_mr", "noise", 2, "mr"},
                 {"method", "method", 0, ""},
                 {"refine", "refinement", 0, ""},
                 {"instances", "instances", 0, ""},
                 {"success_rate", "success", 1, "%"},
                 {"accepted_rate", "accepted", 1, "%"},
                 {"accepted_correct", "accepted and correct", 1, "%"},
                 {"median_rot_deg", "median rotation error", 3, "deg"},
                 {"median_trans_mr", "median translation error", 3, "mr"},
                 {"median_residual_mr", "median residual", 3, "mr"},
                 {"median_inliers", "median inliers", 1, ""},
                 {"failures", "no pose", 0, ""}};
  return acc;
}

Table TimingTable() {
  Table tim;
  tim.name = "table_8_3_timings";
  tim.title = "Time per stage (median per instance, this machine), thesis 8.3 beside";
  tim.timing = true;
  tim.thesis_reference = "table_8_3_registration_times";
  tim.notes =
      "view: building the view cloud (oracle crop; the thesis's segmentation took ~0.89 "
      "s). keypoints + descriptors + matching of the view: the thesis's 'extraction of "
      "descriptors and matching' (~0.14 s). Model descriptors are precomputed, as in "
      "the thesis. A stage read from the cache reports the time of its computation.";
  tim.columns = {
      {"dataset", "dataset", 0, ""},           {"method", "method", 0, ""},
      {"refine", "refinement", 0, ""},         {"view_s", "view (crop)", 4, "s"},
      {"keypoints_s", "keypoints", 4, "s"},    {"descriptors_s", "descriptors", 4, "s"},
      {"matching_s", "matching", 4, "s"},      {"extract_match_s", "descr. + matching", 4, "s"},
      {"ransac_s", "pose estimation", 4, "s"}, {"refine_s", "refinement", 4, "s"}};
  return tim;
}

Table FailuresTable() {
  Table fails;
  fails.name = "table_8_failures";
  fails.title = "Instances without a pose, and why";
  fails.columns = {{"dataset", "dataset", 0, ""}, {"noise_mr", "noise", 2, "mr"},
                   {"method", "method", 0, ""},   {"refine", "refinement", 0, ""},
                   {"scene", "scene", 0, ""},     {"model", "model", 0, ""},
                   {"reason", "reason", 0, ""}};
  return fails;
}

// Cumulative rotation-error curve of one job (fraction of its n instances below x degrees), into
// the plot of its dataset.
void AddRotationCdf(const json& r, const std::vector<double>& rot, size_t n,
                    std::map<std::string, Plot>* plots) {
  Plot& p = (*plots)[r["dataset"].get<std::string>()];
  if (p.name.empty()) {
    std::string slug;
    for (char c : r["dataset"].get<std::string>())
      slug +=
          std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_';
    p.name = "figure_8_rotation_error_cdf_" + slug;
    p.title = "Fraction of instances registered within a rotation error, " +
              r["dataset"].get<std::string>();
    p.xlabel = "rotation error (deg)";
    p.ylabel = "fraction of instances";
  }
  PlotSeries s;
  s.label = r["method"].get<std::string>() + " + " + r["refine"].get<std::string>();
  s.style = "lines";
  for (double x : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0, 20.0, 45.0, 90.0, 180.0}) {
    size_t k = 0;
    for (double e : rot) k += e <= x;
    s.x.push_back(x);
    s.y.push_back(n ? static_cast<double>(k) / static_cast<double>(n) : 0.0);
  }
  p.series.push_back(s);
}

Table SegmentedTimingTable() {
  Table t;
  t.name = "table_8_3_segmented_timings";
  t.title =
      "Segmented views: segmentation vs descriptors + matching (median per instance), thesis "
      "8.3 beside";
  t.timing = true;
  t.notes =
      "params.view = segmented: the tabletop segmentation of 8.2.2.2 (plane RANSAC, crop, "
      "Euclidean clusters, nearest cluster) on the whole scene, every instance of the job "
      "(failures included). descr. + matching: keypoints + descriptors + matching of the "
      "chosen cluster. The thesis's 0.89 s and 0.14 s were measured on its robot's Kinect "
      "views; ours on this machine and SYNTHETIC tabletop scenes. A stage read from the cache "
      "reports the time of its computation.";
  t.columns = {{"dataset", "dataset", 0, ""},
               {"method", "method", 0, ""},
               {"refine", "refinement", 0, ""},
               {"segmentations", "segmentations", 0, ""},
               {"segment_s", "segmentation", 4, "s"},
               {"thesis_segment_s", "thesis segmentation", 2, "s"},
               {"extract_match_s", "descr. + matching", 4, "s"},
               {"thesis_extract_match_s", "thesis descr. + matching", 2, "s"},
               {"ratio", "segmentation / (descr. + matching)", 2, "x"}};
  return t;
}

// The dataset's label in the tables: its name, and the view when not the oracle one.
std::string DatasetLabel(const json& r) {
  std::string d = r["dataset"].get<std::string>();
  if (r.contains("view")) d += " [" + r["view"].get<std::string>() + " view]";
  return d;
}

// One job's rows of the tables and its CDF series.
void AddJob(const json& r, Table* acc, Table* fails, Table* tim, Table* seg,
            std::map<std::string, Plot>* plots) {
  const std::string dataset = DatasetLabel(r);
  std::vector<double> seg_s;
  std::vector<double> rot, tr, res, inl;
  std::map<std::string, std::vector<double>> t;
  size_t n = 0, succ = 0, accd = 0, accc = 0, nopose = 0;
  for (const json& row : r["instances"]) {
    ++n;
    if (row.contains("segment_s")) seg_s.push_back(J(row, "segment_s"));
    if (row.contains("timing"))
      for (auto it = row["timing"].begin(); it != row["timing"].end(); ++it)
        t[it.key()].push_back(it.value().get<double>());
    if (row["status"] != "ok") {
      ++nopose;
      if (fails->rows.size() < 200)
        fails->AddRow({dataset, J(r, "noise_mr"), r["method"].get<std::string>(),
                       r["refine"].get<std::string>(), row["scene"].get<std::string>(),
                       row["model"].get<std::string>(), row["status"].get<std::string>()});
      continue;
    }
    rot.push_back(J(row, "rot_err_deg"));
    tr.push_back(J(row, "trans_err_mr"));
    res.push_back(J(row, "residual_mr"));
    inl.push_back(J(row, "inliers"));
    succ += row["success"].get<bool>();
    accd += row["accepted"].get<bool>();
    accc += row["accepted"].get<bool>() && row["success"].get<bool>();
  }
  const double pct = n ? 100.0 / static_cast<double>(n) : std::nan("");
  acc->AddRow({dataset, J(r, "noise_mr"), r["method"].get<std::string>(),
               r["refine"].get<std::string>(), n, succ * pct, accd * pct, accc * pct, Median(rot),
               Median(tr), Median(res), Median(inl), nopose});
  std::vector<double> em;
  for (size_t k = 0; k < t["keypoints_s"].size(); ++k)
    em.push_back(t["keypoints_s"][k] + t["descriptors_s"][k] + t["matching_s"][k]);
  tim->AddRow({dataset, r["method"].get<std::string>(), r["refine"].get<std::string>(),
               Median(t["view_s"]), Median(t["keypoints_s"]), Median(t["descriptors_s"]),
               Median(t["matching_s"]), Median(em), Median(t["ransac_s"]), Median(t["refine_s"])});
  if (!seg_s.empty()) {
    const double s = Median(seg_s), e = Median(em);
    seg->AddRow({dataset, r["method"].get<std::string>(), r["refine"].get<std::string>(),
                 seg_s.size(), s, 0.89, e, 0.14, e > 0 ? s / e : std::nan("")});
  }
  AddRotationCdf(r, rot, n, plots);
}

// Finding: SBP vs the best FPFH pipeline per dataset (issue 15's accuracy target).
std::vector<std::string> SbpVsFpfhFindings(const Table& acc) {
  std::vector<std::string> findings;
  std::map<std::string, std::map<std::string, double>> best;
  for (const auto& row : acc.rows) {
    const std::string d = row[0].text, m = row[2].text;
    best[d][m] = std::max(best[d].count(m) ? best[d][m] : 0.0, row[5].real);
  }
  for (const auto& [d, m] : best) {
    std::string line = StrCat("**", d, "**: best success rate per method (any refinement):");
    for (const auto& [k, v] : m) line += StrCat(" ", k, " ", FormatReal(v, 1), "%;");
    if (m.count("sbp_ransac") && (m.count("fpfh_ransac") || m.count("fpfh_prerejective"))) {
      const double f = std::max(m.count("fpfh_ransac") ? m.at("fpfh_ransac") : 0.0,
                                m.count("fpfh_prerejective") ? m.at("fpfh_prerejective") : 0.0);
      const double gap = f - m.at("sbp_ransac");
      line += gap <= 10.0
                  ? StrCat(" SBP is within 10 points of FPFH (gap ", FormatReal(gap, 1), ").")
                  : StrCat(" SBP trails FPFH by ", FormatReal(gap, 1),
                           " points (issue 15's target: within 10).");
    }
    findings.push_back(line);
  }
  return findings;
}

// Claim of 8.3: SBP descriptors + matching of a segmented view take around 0.14 s.
Claim ExtractMatchClaim(const Table& tim, bool segmented_views) {
  Claim c;
  c.section = "8.3";
  c.claim = "Both the extraction of descriptors and matching takes around 0.14 s";
  c.thesis = "0.14 s (SBP, one object view, thesis's robot)";
  c.link = "table_8_3_timings";
  double worst = -1;
  std::string list;
  for (const auto& row : tim.rows) {
    if (row[1].text != "sbp_ransac" || row[7].kind != Cell::Kind::kReal) continue;
    worst = std::max(worst, row[7].real);
    list += StrCat(list.empty() ? "" : ", ", row[0].text, " ", row[2].text, " ",
                   FormatReal(row[7].real, 4), " s");
  }
  if (worst >= 0) {
    c.ours = "median descr. + matching per instance: " + list;
    c.verdict = worst <= 0.14 ? Verdict::kHolds : Verdict::kDoesNotHold;
    c.why = "every SBP configuration at most 0.14 s; measured on this machine, oracle crop views";
    if (segmented_views)
      c.why =
          "every SBP configuration at most 0.14 s; measured on this machine, oracle and "
          "segmented views";
  } else {
    c.why = "the sweep has no sbp_ransac job";
  }
  return c;
}

// Claim of 8.3's ordering: the segmentation (0.89 s) takes longer than SBP description and
// matching (0.14 s).
Claim SegmentationDominatesClaim(const Table& seg) {
  Claim c;
  c.section = "8.3";
  c.claim =
      "Segmentation takes ~0.89 s, longer than the extraction of descriptors and matching "
      "(~0.14 s)";
  c.thesis = "0.89 s vs 0.14 s (6.4x)";
  c.link = "table_8_3_segmented_timings";
  std::string list;
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& row : seg.rows) {
    if (row[1].text != "sbp_ransac" || row[8].kind != Cell::Kind::kReal) continue;
    lo = std::min(lo, row[8].real);
    list += StrCat(list.empty() ? "" : "; ", row[0].text, " ", row[2].text, ": ",
                   FormatReal(row[4].real, 4), " s vs ", FormatReal(row[6].real, 4), " s (",
                   FormatReal(row[8].real, 2), "x)");
  }
  if (list.empty()) {
    c.why = "the sweep has no segmented sbp_ransac job with a registered instance";
    return c;
  }
  c.ours = "median segmentation vs SBP descr. + matching: " + list;
  c.verdict = lo > 1.0 ? Verdict::kHolds : Verdict::kDoesNotHold;
  c.why = lo > 1.0 ? "segmentation is the slower stage in every segmented SBP job (this machine, "
                     "SYNTHETIC tabletop scenes)"
                   : "in some segmented SBP job descr. + matching takes at least as long as the "
                     "segmentation (this machine, SYNTHETIC tabletop scenes)";
  return c;
}

}  // namespace

AggregateOutput AggregateChapter8(const std::vector<JobOutcome>& jobs) {
  AggregateOutput out;
  Table acc = RegistrationTable();
  Table tim = TimingTable();
  Table fails = FailuresTable();
  Table seg = SegmentedTimingTable();
  std::map<std::string, Plot> plots;
  for (const auto& j : jobs)
    if (j.ok) AddJob(j.result, &acc, &fails, &tim, &seg, &plots);
  out.tables = {acc, fails, tim};
  if (!seg.rows.empty()) out.tables.push_back(seg);
  for (auto& kv : plots) out.plots.push_back(kv.second);
  out.findings = SbpVsFpfhFindings(acc);
  out.claims.push_back(ExtractMatchClaim(tim, !seg.rows.empty()));
  if (!seg.rows.empty()) out.claims.push_back(SegmentationDominatesClaim(seg));
  return out;
}

}  // namespace hribench::exp::ch8
