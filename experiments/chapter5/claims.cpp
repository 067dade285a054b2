#include "experiments/chapter5/claims.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace hribench::exp::ch5 {
namespace {

using json = nlohmann::json;
using Records = std::vector<const json*>;

// Mean of `key` over the records of `method` (NaN when none has a finite value).
double MeanOf(const Records& rs, const std::string& method, const char* key) {
  double s = 0;
  int n = 0;
  for (const auto* r : rs)
    if ((*r)["method"] == method && std::isfinite(J(*r, key))) {
      s += J(*r, key);
      ++n;
    }
  return n ? s / n : std::nan("");
}

// The records of one dataset (label), optionally at one scale.
Records Of(const Records& rs, const std::string& dataset, double scale = std::nan("")) {
  Records out;
  for (const auto* r : rs)
    if ((*r)["dataset"] == dataset && (!std::isfinite(scale) || J(*r, "scale") == scale))
      out.push_back(r);
  return out;
}

// The claims table under construction: the data sanity gate, the data's origin in every claim
// measured on data (issue 12: a verdict on our generator's data must not read as one about the
// thesis's datasets), and the verdict.
class ClaimWriter {
 public:
  ClaimWriter(const Ch5Jobs& jobs, const SanitySummary& sanity, AggregateOutput* out)
      : jobs_(jobs), sanity_(sanity), out_(out) {}

  // A claim measured on `rs`: `c.ours` is prefixed with where the data came from; "not checked"
  // with the gate as the reason when the data failed the sanity gate.
  void Measured(Claim c, bool holds, const Records& rs, bool gated = true) {
    std::string caveat;
    const std::string gate = gated ? sanity_.Gate(rs, &caveat) : "";
    Scope(&c, rs);
    Decide(std::move(c), holds, gate, caveat);
  }
  // A claim about the code, not the data (the stored size of a type).
  void Structural(Claim c, bool holds) { Decide(std::move(c), holds, "", ""); }
  // Not checked (the sweep lacks the jobs it needs); numbers shown anyway say where they are from.
  void NotChecked(Claim c, const std::string& why, const Records* rs = nullptr) {
    if (rs && !c.ours.empty()) c.ours = DataScope(jobs_.Origins(*rs)) + ": " + c.ours;
    c.verdict = Verdict::kNotChecked;
    c.why = why;
    out_->claims.push_back(std::move(c));
  }
  void Finding(std::string s) { out_->findings.push_back(std::move(s)); }

 private:
  void Scope(Claim* c, const Records& rs) const {
    const auto origins = jobs_.Origins(rs);
    c->ours = DataScope(origins) + ": " + c->ours;
    bool synthetic = false;
    for (const auto& o : origins) synthetic |= o.second.kind == DataOrigin::Kind::kSynthetic;
    if (synthetic)
      c->why +=
          "; on SYNTHETIC data, so a verdict about hribench's generated data, not about "
          "the thesis's datasets";
  }
  void Decide(Claim c, bool holds, const std::string& gate, const std::string& caveat) {
    if (!gate.empty()) {
      c.verdict = Verdict::kNotChecked;
      c.why = gate + (c.why.empty() ? "" : "; test: " + c.why);
    } else {
      c.verdict = holds ? Verdict::kHolds : Verdict::kDoesNotHold;
    }
    c.why += caveat;
    out_->claims.push_back(std::move(c));
  }

  const Ch5Jobs& jobs_;
  const SanitySummary& sanity_;
  AggregateOutput* out_;
};

// 5.1.4.1, Figs. 5.7-5.10: SBP's r_rel similar to ISS's and Harris3D's (over the whole sweep).
void ClaimSimilarRepeatability(const Ch5Jobs& jobs, ClaimWriter* w) {
  const Records& det = jobs.det;
  const double rr_sbp = MeanOf(det, "det_sbp", "rrel"), rr_iss = MeanOf(det, "det_iss", "rrel"),
               rr_har = MeanOf(det, "det_harris", "rrel");
  Claim c;
  c.section = "5.1.4.1, Figs. 5.7-5.10";
  c.claim = "SBP has similar relative repeatability to ISS and Harris 3D";
  c.thesis = "figures only (no number given)";
  c.link = "table_5_repeatability";
  if (!(std::isfinite(rr_sbp) && std::isfinite(rr_iss) && std::isfinite(rr_har)))
    return w->NotChecked(c, "the sweep has no SBP, ISS and Harris3D detector jobs");
  const double lo = std::min(rr_iss, rr_har) - 0.1, hi = std::max(rr_iss, rr_har) + 0.1;
  c.ours = StrCat("mean r_rel SBP ", FormatReal(rr_sbp, 3), ", ISS ", FormatReal(rr_iss, 3),
                  ", Harris3D ", FormatReal(rr_har, 3));
  c.why = StrCat("similar = within 0.1 of the ISS-Harris3D range",
                 rr_sbp > hi ? " (SBP is better)" : "");
  w->Measured(c, rr_sbp >= lo, det);
  w->Finding(StrCat("Mean r_abs (keypoints repeatable per pair): SBP ",
                    FormatReal(MeanOf(det, "det_sbp", "rabs"), 1), ", ISS ",
                    FormatReal(MeanOf(det, "det_iss", "rabs"), 1), ", Harris3D ",
                    FormatReal(MeanOf(det, "det_harris", "rabs"), 1), "."));
}

// 5.1.4.1, Fig. 5.7: on Random Views SBP is better than ISS and Harris3D (r_rel) without selecting
// too many points; Fig. 5.9: on Retrieval its repeatability is lower than theirs.
constexpr double kTooManyKeypoints = 1.5;  // SBP's scene keypoints <= 1.5 x the larger of theirs
void ClaimRepeatabilityByDataset(const Ch5Jobs& jobs, ClaimWriter* w) {
  {
    Claim c;
    c.section = "5.1.4.1, Fig. 5.7";
    c.claim =
        "On Random Views the SBP keypoint detector is better than ISS and Harris 3D: a slightly "
        "better r_rel without selecting too many points";
    c.thesis = "figure only (no number given)";
    c.link = "figure_5_7_rrel_random_views";
    const Records rv = Of(jobs.det, "Random Views");
    const double sbp = MeanOf(rv, "det_sbp", "rrel"), iss = MeanOf(rv, "det_iss", "rrel"),
                 har = MeanOf(rv, "det_harris", "rrel");
    const double k_sbp = MeanOf(rv, "det_sbp", "scene_keypoints_mean"),
                 k_iss = MeanOf(rv, "det_iss", "scene_keypoints_mean"),
                 k_har = MeanOf(rv, "det_harris", "scene_keypoints_mean");
    if (!(std::isfinite(sbp) && std::isfinite(iss) && std::isfinite(har))) {
      w->NotChecked(c, "the sweep has no SBP, ISS and Harris3D detector jobs on Random Views");
    } else {
      const double k_max = std::max(k_iss, k_har);
      c.ours = StrCat("mean r_rel on Random Views: SBP ", FormatReal(sbp, 3), ", ISS ",
                      FormatReal(iss, 3), ", Harris3D ", FormatReal(har, 3),
                      "; mean scene keypoints SBP ", FormatReal(k_sbp, 1), ", ISS ",
                      FormatReal(k_iss, 1), ", Harris3D ", FormatReal(k_har, 1));
      c.why = StrCat(
          "holds iff SBP's mean r_rel is above both and its mean scene keypoints are "
          "at most ",
          FormatReal(kTooManyKeypoints, 1), "x the larger of ISS's and Harris3D's");
      w->Measured(c, sbp > std::max(iss, har) && k_sbp <= kTooManyKeypoints * k_max, rv);
    }
  }
  Claim c;
  c.section = "5.1.4.1, Fig. 5.9";
  c.claim = "On Retrieval the repeatability of the SBP detector is lower than the state of the art";
  c.thesis = "figure only (no number given)";
  c.link = "figure_5_9_rrel_retrieval";
  const Records rt = Of(jobs.det, "Retrieval");
  const double sbp = MeanOf(rt, "det_sbp", "rrel"), iss = MeanOf(rt, "det_iss", "rrel"),
               har = MeanOf(rt, "det_harris", "rrel");
  if (!(std::isfinite(sbp) && std::isfinite(iss) && std::isfinite(har)))
    return w->NotChecked(c, "the sweep has no SBP, ISS and Harris3D detector jobs on Retrieval");
  c.ours = StrCat("mean r_rel on Retrieval: SBP ", FormatReal(sbp, 3), ", ISS ", FormatReal(iss, 3),
                  ", Harris3D ", FormatReal(har, 3));
  c.why = "holds iff SBP's mean r_rel is below both ISS's and Harris3D's";
  w->Measured(c, sbp < std::min(iss, har), rt);
}

// 5.1.4.1, Figs. 5.8, 5.11: SBP's detection time per point below the real-valued detectors'.
void ClaimDetectionTime(const Ch5Jobs& jobs, ClaimWriter* w) {
  const Records& det = jobs.det;
  const double tp_sbp = MeanOf(det, "det_sbp", "time_per_point_us"),
               tp_iss = MeanOf(det, "det_iss", "time_per_point_us"),
               tp_har = MeanOf(det, "det_harris", "time_per_point_us");
  Claim c;
  c.section = "5.1.4.1, Figs. 5.8, 5.11";
  c.claim =
      "The SBP keypoint detector offers a uniform detection time which is always lower than for "
      "the real-value detectors";
  c.thesis = "figures only (no number given)";
  c.link = "table_5_repeatability";
  if (!(std::isfinite(tp_sbp) && (std::isfinite(tp_iss) || std::isfinite(tp_har))))
    return w->NotChecked(c, "the sweep has no SBP and real-valued detector jobs");
  c.ours = StrCat("mean time per input point: SBP ", FormatReal(tp_sbp, 3), " us, ISS ",
                  FormatReal(tp_iss, 3), " us, Harris3D ", FormatReal(tp_har, 3), " us");
  c.why = "means over the sweep; measured on this machine";
  w->Measured(c, !(tp_iss <= tp_sbp) && !(tp_har <= tp_sbp), det, /*gated=*/false);
}

// 5.1.4.2, Fig. 5.12: SI best, SBP above FPFH and SHOT (on Random Views when it was run).
void ClaimPrecisionRecall(const Ch5Jobs& jobs, ClaimWriter* w) {
  // The thesis states its precision-recall claims for Random Views (5.1.4.2, Fig. 5.12): check
  // them there when that dataset was run, else over every dataset (and say which).
  Records desc_pr = Of(jobs.desc, "Random Views");
  const std::string pr_scope = desc_pr.empty() ? "over all datasets" : "on Random Views";
  const std::string pr_link =
      desc_pr.empty() ? "table_5_matching_auc" : "figure_5_12_precision_recall_random_views";
  if (desc_pr.empty()) desc_pr = jobs.desc;
  std::map<std::string, double> mean_auc;
  for (const char* m : {"desc_sbp", "desc_shot", "desc_fpfh", "desc_si"}) {
    const double a = MeanOf(desc_pr, m, "auc");
    if (std::isfinite(a)) mean_auc[MethodLabel(m)] = a;
  }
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
  if (mean_auc.size() < 2) {
    w->NotChecked(si, "the sweep has fewer than two descriptors");
    return w->NotChecked(sbp, "the sweep has fewer than two descriptors");
  }
  std::string best_d, list;
  double best_a = -1;
  for (const auto& [d, a] : mean_auc) {
    list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(a, 3));
    if (a > best_a) best_a = a, best_d = d;
  }
  si.ours = sbp.ours = "mean AUC " + pr_scope + ": " + list;
  si.why = "best mean area under the precision-recall curve" +
           (best_d == "SI" ? std::string() : " (best: " + best_d + ")");
  w->Measured(si, best_d == "SI", desc_pr);
  if (!(mean_auc.count("SBP") && mean_auc.count("SHOT") && mean_auc.count("FPFH")))
    return w->NotChecked(sbp, "the sweep lacks SBP, SHOT or FPFH descriptor jobs", &desc_pr);
  sbp.why = "SBP's mean AUC above both";
  w->Measured(sbp, mean_auc["SBP"] > mean_auc["SHOT"] && mean_auc["SBP"] > mean_auc["FPFH"],
              desc_pr);
}

// 5.1.4.2, Fig. 5.14: on Retrieval the real-valued descriptors outperform SBP at the lowest scale,
// and at the highest SBP improves considerably and beats them.
constexpr double kConsiderably = 1.5;  // SBP's AUC at the highest scale >= 1.5 x at the lowest
void ClaimRetrievalScales(const Ch5Jobs& jobs, ClaimWriter* w) {
  const Records rt = Of(jobs.desc, "Retrieval");
  std::vector<double> scales;
  for (const auto* r : rt) scales.push_back(J(*r, "scale"));
  std::sort(scales.begin(), scales.end());
  scales.erase(std::unique(scales.begin(), scales.end()), scales.end());
  Claim lo, hi;
  lo.section = hi.section = "5.1.4.2, Fig. 5.14";
  lo.claim = "On Retrieval, for lower scales state-of-the-art descriptors outperform SBP";
  hi.claim =
      "On Retrieval, at high scales SBP improves considerably and even obtains better results "
      "than the real-value descriptors";
  lo.thesis = hi.thesis = "figure only (no number given)";
  lo.link = hi.link = "figure_5_14_precision_recall_retrieval";
  if (scales.size() < 2) {
    w->NotChecked(lo, "the sweep has fewer than two scales of descriptor jobs on Retrieval");
    return w->NotChecked(hi, "the sweep has fewer than two scales of descriptor jobs on Retrieval");
  }
  // Mean AUC over noise levels of SBP and of the best real-valued descriptor at a scale.
  struct AtScale {
    double sbp, best_real;
    std::string best_name, list;
  };
  auto at = [&](double s) {
    const Records rs = Of(rt, "Retrieval", s);
    AtScale a{MeanOf(rs, "desc_sbp", "auc"), std::nan(""), "", ""};
    for (const char* m : {"desc_sbp", "desc_shot", "desc_fpfh", "desc_si"}) {
      const double x = MeanOf(rs, m, "auc");
      if (!std::isfinite(x)) continue;
      a.list += StrCat(a.list.empty() ? "" : ", ", MethodLabel(m), " ", FormatReal(x, 3));
      if (std::string(m) != "desc_sbp" && !(x <= a.best_real)) a.best_real = x, a.best_name = m;
    }
    return a;
  };
  const AtScale a = at(scales.front()), b = at(scales.back());
  if (!(std::isfinite(a.sbp) && std::isfinite(a.best_real) && std::isfinite(b.sbp) &&
        std::isfinite(b.best_real))) {
    w->NotChecked(lo, "the sweep lacks SBP or a real-valued descriptor on Retrieval");
    return w->NotChecked(hi, "the sweep lacks SBP or a real-valued descriptor on Retrieval");
  }
  lo.ours = StrCat("mean AUC at scale ", FormatReal(scales.front(), 1), " mr: ", a.list);
  lo.why = StrCat("holds iff, at the lowest scale of the sweep (", FormatReal(scales.front(), 1),
                  " mr), SBP's mean AUC over noise levels is below the best real-valued one's");
  w->Measured(lo, a.sbp < a.best_real, Of(rt, "Retrieval", scales.front()));
  hi.ours = StrCat("mean AUC at scale ", FormatReal(scales.back(), 1), " mr: ", b.list, "; SBP at ",
                   FormatReal(scales.front(), 1), " mr: ", FormatReal(a.sbp, 3));
  hi.why = StrCat("holds iff, at the highest scale of the sweep (", FormatReal(scales.back(), 1),
                  " mr), SBP's mean AUC is above every real-valued descriptor's and at least ",
                  FormatReal(kConsiderably, 1), "x its own at the lowest scale");
  w->Measured(hi, b.sbp > b.best_real && b.sbp >= kConsiderably * a.sbp, rt);
}

// 5.1.4.2, Figs. 5.13, 5.16: SBP's time per correspondence below every real-valued descriptor's.
void ClaimDescriptorTime(const Ch5Jobs& jobs, ClaimWriter* w) {
  std::map<std::string, double> mean_time;
  for (const char* m : {"desc_sbp", "desc_shot", "desc_fpfh", "desc_si"}) {
    const double t = MeanOf(jobs.desc, m, "time_per_correspondence_ms");
    if (std::isfinite(t)) mean_time[MethodLabel(m)] = t;
  }
  Claim c;
  c.section = "5.1.4.2, Figs. 5.13, 5.16";
  c.claim =
      "The stable generation and matching computational time of the SBP descriptor clearly "
      "improves real-value descriptors";
  c.thesis = "figures only (no number given)";
  c.link = "table_5_matching_auc";
  if (!(mean_time.count("SBP") && mean_time.size() >= 2))
    return w->NotChecked(c, "the sweep lacks SBP or a real-valued descriptor");
  bool faster = true;
  std::string list;
  for (const auto& [d, t] : mean_time) {
    if (d != "SBP" && t <= mean_time["SBP"]) faster = false;
    list += StrCat(list.empty() ? "" : ", ", d, " ", FormatReal(t, 4), " ms");
  }
  c.ours = "mean time per correspondence: " + list;
  c.why = "SBP below every other descriptor; measured on this machine";
  w->Measured(c, faster, jobs.desc, /*gated=*/false);
}

// 5.1.4.2, Table 5.2: the stored sizes (a property of the types, not of the data).
void ClaimDescriptorSize(const DescriptorSizes& ds, ClaimWriter* w) {
  auto sizes = ds.sizes;
  Claim c;
  c.section = "5.1.4.2, Table 5.2";
  c.claim = "The SBP descriptor is 16 times smaller than FPFH";
  c.thesis = "SBP 8 bytes, FPFH 132 bytes (16.5x)";
  c.link = "table_5_2_descriptor_sizes";
  if (!(sizes.count("SBP") && sizes.count("FPFH") && sizes["SBP"].second > 0))
    return w->NotChecked(c, "the sweep lacks the SBP or FPFH descriptor");
  const double ratio =
      static_cast<double>(sizes["FPFH"].second) / static_cast<double>(sizes["SBP"].second);
  c.ours = StrCat("SBP ", sizes["SBP"].second, " bytes, FPFH ", sizes["FPFH"].second, " bytes (",
                  FormatReal(ratio, 1), "x)");
  c.why = "ratio of the stored sizes >= 16";
  w->Structural(c, ratio >= 16.0);
}

}  // namespace

void AddChapter5Claims(const Ch5Jobs& jobs, const SanitySummary& sanity,
                       const DescriptorSizes& sizes, AggregateOutput* out) {
  ClaimWriter w(jobs, sanity, out);
  ClaimSimilarRepeatability(jobs, &w);
  ClaimRepeatabilityByDataset(jobs, &w);
  ClaimDetectionTime(jobs, &w);
  ClaimPrecisionRecall(jobs, &w);
  ClaimRetrievalScales(jobs, &w);
  ClaimDescriptorTime(jobs, &w);
  ClaimDescriptorSize(sizes, &w);
}

}  // namespace hribench::exp::ch5
