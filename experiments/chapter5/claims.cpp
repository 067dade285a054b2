#include "experiments/chapter5/claims.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace hribench::exp::ch5 {

using json = nlohmann::json;

void AddChapter5Claims(const Ch5Jobs& jobs, const SanitySummary& sanity, const DescriptorSizes& ds,
                       AggregateOutput* out_ptr) {
  AggregateOutput& out = *out_ptr;
  const auto& det = jobs.det;
  const auto& desc = jobs.desc;
  auto sizes = ds.sizes;
  auto sanity_gate = [&](const std::vector<const json*>& rs, std::string* caveat) {
    return sanity.Gate(rs, caveat);
  };
  // Claims: the thesis's quantitative statements of 5.1.4 checked on our data.
  auto mean_of = [](const std::vector<const json*>& rs, const std::string& method,
                    const char* key) {
    double s = 0;
    int n = 0;
    for (const auto* r : rs)
      if ((*r)["method"] == method && std::isfinite(J(*r, key))) {
        s += J(*r, key);
        ++n;
      }
    return n ? s / n : std::nan("");
  };
  // A claim whose data failed the sanity gate is "not checked" with the gate as the reason.
  auto add_claim = [&](Claim c, bool holds, const std::string& gate, const std::string& caveat) {
    if (!gate.empty()) {
      c.verdict = Verdict::kNotChecked;
      c.why = gate + (c.why.empty() ? "" : "; test: " + c.why);
    } else {
      c.verdict = holds ? Verdict::kHolds : Verdict::kDoesNotHold;
    }
    c.why += caveat;
    out.claims.push_back(std::move(c));
  };
  auto not_checked = [&](Claim c, const std::string& why) {
    c.verdict = Verdict::kNotChecked;
    c.why = why;
    out.claims.push_back(std::move(c));
  };
  const double rr_sbp = mean_of(det, "det_sbp", "rrel"), rr_iss = mean_of(det, "det_iss", "rrel"),
               rr_har = mean_of(det, "det_harris", "rrel");
  std::string det_caveat;
  const std::string det_gate = sanity_gate(det, &det_caveat);
  {
    Claim c;
    c.section = "5.1.4.1, Figs. 5.7-5.10";
    c.claim = "SBP has similar relative repeatability to ISS and Harris 3D";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_repeatability";
    if (std::isfinite(rr_sbp) && std::isfinite(rr_iss) && std::isfinite(rr_har)) {
      const double lo = std::min(rr_iss, rr_har) - 0.1, hi = std::max(rr_iss, rr_har) + 0.1;
      c.ours = StrCat("mean r_rel SBP ", FormatReal(rr_sbp, 3), ", ISS ", FormatReal(rr_iss, 3),
                      ", Harris3D ", FormatReal(rr_har, 3));
      c.why = StrCat("similar = within 0.1 of the ISS-Harris3D range",
                     rr_sbp > hi ? " (SBP is better)" : "");
      add_claim(c, rr_sbp >= lo, det_gate, det_caveat);
      const double ra_sbp = mean_of(det, "det_sbp", "rabs"),
                   ra_iss = mean_of(det, "det_iss", "rabs"),
                   ra_har = mean_of(det, "det_harris", "rabs");
      out.findings.push_back(StrCat("Mean r_abs (keypoints repeatable per pair): SBP ",
                                    FormatReal(ra_sbp, 1), ", ISS ", FormatReal(ra_iss, 1),
                                    ", Harris3D ", FormatReal(ra_har, 1), "."));
    } else {
      not_checked(c, "the sweep has no SBP, ISS and Harris3D detector jobs");
    }
  }
  const double tp_sbp = mean_of(det, "det_sbp", "time_per_point_us"),
               tp_iss = mean_of(det, "det_iss", "time_per_point_us"),
               tp_har = mean_of(det, "det_harris", "time_per_point_us");
  {
    Claim c;
    c.section = "5.1.4.1, Figs. 5.8, 5.11";
    c.claim =
        "The SBP keypoint detector offers a uniform detection time which is always lower than for "
        "the real-value detectors";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_repeatability";
    if (std::isfinite(tp_sbp) && (std::isfinite(tp_iss) || std::isfinite(tp_har))) {
      c.ours = StrCat("mean time per input point: SBP ", FormatReal(tp_sbp, 3), " us, ISS ",
                      FormatReal(tp_iss, 3), " us, Harris3D ", FormatReal(tp_har, 3), " us");
      c.why = "means over the sweep; measured on this machine";
      add_claim(c, !(tp_iss <= tp_sbp) && !(tp_har <= tp_sbp), "", "");
    } else {
      not_checked(c, "the sweep has no SBP and real-valued detector jobs");
    }
  }
  std::map<std::string, double> mean_auc, mean_time;
  // The thesis states its precision-recall claims for Random Views (5.1.4.2, Fig. 5.12): check
  // them there when that dataset was run, else over every dataset (and say which).
  std::vector<const json*> desc_pr;
  for (const auto* r : desc)
    if ((*r)["dataset"] == "Random Views") desc_pr.push_back(r);
  const std::string pr_scope = desc_pr.empty() ? "over all datasets" : "on Random Views";
  const std::string pr_link =
      desc_pr.empty() ? "table_5_matching_auc" : "figure_5_12_precision_recall_random_views";
  if (desc_pr.empty()) desc_pr = desc;
  for (const char* m : {"desc_sbp", "desc_shot", "desc_fpfh", "desc_si"}) {
    const double a = mean_of(desc_pr, m, "auc");
    if (std::isfinite(a)) mean_auc[MethodLabel(m)] = a;
    const double t = mean_of(desc, m, "time_per_correspondence_ms");
    if (std::isfinite(t)) mean_time[MethodLabel(m)] = t;
  }
  std::string pr_caveat;
  const std::string pr_gate = sanity_gate(desc_pr, &pr_caveat);
  {
    Claim si;
    si.section = "5.1.4.2, Fig. 5.12";
    si.claim = "The best results are obtained with SI";
    si.thesis = "figure only: SI best precision-recall on Random Views";
    si.link = pr_link;
    Claim sbp;
    sbp.section = "5.1.4.2, Fig. 5.12";
    sbp.claim = "SBP outperforms FPFH and SHOT, which usually have a low recall";
    sbp.thesis = "figure only: SBP above FPFH and SHOT";
    sbp.link = pr_link;
    if (mean_auc.size() >= 2) {
      std::string best_d, list;
      double best_a = -1;
      for (const auto& [d, a] : mean_auc) {
        list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(a, 3));
        if (a > best_a) best_a = a, best_d = d;
      }
      si.ours = sbp.ours = "mean AUC " + pr_scope + ": " + list;
      si.why = "best mean area under the precision-recall curve" +
               (best_d == "SI" ? std::string() : " (best: " + best_d + ")");
      add_claim(si, best_d == "SI", pr_gate, pr_caveat);
      if (mean_auc.count("SBP") && mean_auc.count("SHOT") && mean_auc.count("FPFH")) {
        sbp.why = "SBP's mean AUC above both";
        add_claim(sbp, mean_auc["SBP"] > mean_auc["SHOT"] && mean_auc["SBP"] > mean_auc["FPFH"],
                  pr_gate, pr_caveat);
      } else {
        not_checked(sbp, "the sweep lacks SBP, SHOT or FPFH descriptor jobs");
      }
    } else {
      not_checked(si, "the sweep has fewer than two descriptors");
      not_checked(sbp, "the sweep has fewer than two descriptors");
    }
  }
  {
    Claim c;
    c.section = "5.1.4.2, Figs. 5.13, 5.16";
    c.claim =
        "The stable generation and matching computational time of the SBP descriptor clearly "
        "improves real-value descriptors";
    c.thesis = "figures only (no number given)";
    c.link = "table_5_matching_auc";
    if (mean_time.count("SBP") && mean_time.size() >= 2) {
      bool faster = true;
      std::string list;
      for (const auto& [d, t] : mean_time) {
        if (d != "SBP" && t <= mean_time["SBP"]) faster = false;
        list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(t, 4), " ms");
      }
      c.ours = "mean time per correspondence: " + list;
      c.why = "SBP below every other descriptor; measured on this machine";
      add_claim(c, faster, "", "");
    } else {
      not_checked(c, "the sweep lacks SBP or a real-valued descriptor");
    }
  }
  {
    Claim c;
    c.section = "5.1.4.2, Table 5.2";
    c.claim = "The SBP descriptor is 16 times smaller than FPFH";
    c.thesis = "SBP 8 bytes, FPFH 132 bytes (16.5x)";
    c.link = "table_5_2_descriptor_sizes";
    if (sizes.count("SBP") && sizes.count("FPFH") && sizes["SBP"].second > 0) {
      const double ratio =
          static_cast<double>(sizes["FPFH"].second) / static_cast<double>(sizes["SBP"].second);
      c.ours = StrCat("SBP ", sizes["SBP"].second, " bytes, FPFH ", sizes["FPFH"].second,
                      " bytes (", FormatReal(ratio, 1), "x)");
      c.why = "ratio of the stored sizes >= 16";
      add_claim(c, ratio >= 16.0, "", "");
    } else {
      not_checked(c, "the sweep lacks the SBP or FPFH descriptor");
    }
  }
}

}  // namespace hribench::exp::ch5
