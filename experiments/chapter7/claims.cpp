// Chapter 7's claims and findings (aggregate.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/synth/inlida.h"
#include "core/util/error.h"
#include "experiments/chapter7/aggregate.h"
#include "experiments/chapter7/options.h"

namespace hribench::exp::ch7 {
namespace {

using json = nlohmann::json;

// Table 7.1 targets: frame and people counts, people per frame within 0.05.
void Table71Finding(const BySequence& by_seq, AggregateOutput* out) {
  const auto thesis = synth::InlidaTable71();
  int frames_ok = 0, people_ok = 0, n = 0;
  double worst = 0;
  for (const auto& [id, r] : by_seq) {
    const auto& th = thesis.at(static_cast<size_t>(id - 1));
    ++n;
    frames_ok += r.at("frames").get<int>() == th.frames;
    people_ok += r.at("people").get<int>() == th.people;
    worst = std::max(worst, std::abs(Num(r, "avg_people_per_frame") - th.avg_people_per_frame));
  }
  if (n > 0)
    out->findings.push_back(StrCat(
        "Table 7.1: ", frames_ok, " of ", n, " sequences have the thesis's frame count",
        frames_ok < n ? " (a profile that caps the frames, e.g. small, keeps the rate instead)"
                      : "",
        ", ", people_ok, " of ", n, " its people count; largest |avg people per frame - thesis| = ",
        FormatReal(worst, 3), " (target <= 0.05)."));
}

// Kendall tau between the sequence order and decreasing `metric` (1 = strictly harder with each
// sequence), over the sequences of one tracker and clustering.
double DifficultyTau(const Grid& grid, const std::string& tr, const std::string& cl,
                     const char* metric, size_t* n) {
  std::vector<std::pair<int, double>> m;
  for (const auto& [key, v] : grid)
    if (key.second == cl && v.count(tr)) m.push_back({key.first, Num(v.at(tr), metric)});
  *n = m.size();
  int concordant = 0, discordant = 0;
  for (size_t a = 0; a < m.size(); ++a)
    for (size_t b = a + 1; b < m.size(); ++b) {
      if (m[a].second > m[b].second) ++concordant;  // earlier sequence easier
      if (m[a].second < m[b].second) ++discordant;
    }
  return static_cast<double>(concordant - discordant) / std::max(1, concordant + discordant);
}

// 7.2.1.1: "recorded in ascending order of difficulty", per tracker and clustering.
void DifficultyClaims(const Grid& grid, AggregateOutput* out) {
  for (const std::string cl : {"ground2d", "3d"}) {
    for (const std::string tr : {"nn", "kalman"}) {
      size_t n = 0;
      const double tau = DifficultyTau(grid, tr, cl, "mota", &n);
      const double tau_hota = DifficultyTau(grid, tr, cl, "hota", &n);
      if (n < 3) continue;
      Claim c;
      c.section = StrCat("7.2.1.1 (", tr, " tracker, ", cl, " clustering)");
      c.claim = "The six sequences of the dataset were recorded in ascending order of difficulty";
      c.thesis = "sequence order 1-6 = difficulty order";
      c.ours = StrCat("Kendall tau (sequence order vs decreasing MOTA) = ", FormatReal(tau, 3),
                      "; vs decreasing HOTA = ", FormatReal(tau_hota, 3));
      c.verdict = tau > 0.5 && tau_hota > 0.5 ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why =
          "tau > 0.5 for both MOTA and HOTA (1 = strictly harder with each sequence); on "
          "SIMULATED sequences, so it checks the simulator as much as the trackers (see "
          "Warnings)";
      c.link = "table_7_tracking_accuracy";
      out->claims.push_back(c);
    }
  }
}

// 7.2.1 step 2: the ground-plane projection against the 3D ablation.
void ProjectionClaim(const Grid& grid, AggregateOutput* out) {
  double m2 = 0, m3 = 0;
  int n = 0;
  for (const auto& [key, v] : grid) {
    if (key.second != "ground2d" || !v.count("nn")) continue;
    const auto it = grid.find({key.first, "3d"});
    if (it == grid.end() || !it->second.count("nn")) continue;
    m2 += Num(v.at("nn"), "mota");
    m3 += Num(it->second.at("nn"), "mota");
    ++n;
  }
  if (n == 0) return;
  Claim c;
  c.section = "7.2.1";
  c.claim =
      "This projection helps to avoid the detection of different clusters based on the "
      "separation of the beams of the lidar";
  c.thesis = "no number given";
  c.ours = StrCat("mean MOTA of the nearest-neighbour tracker over ", n,
                  " sequences: ground-plane clustering ", FormatReal(m2 / n, 3), ", 3D clustering ",
                  FormatReal(m3 / n, 3));
  c.verdict = m2 > m3 ? Verdict::kHolds : Verdict::kDoesNotHold;
  c.why = "ground-plane MOTA above 3D; on the SIMULATED sequences";
  c.link = "table_7_tracking_accuracy";
  out->claims.push_back(c);
}

// 7.2.1 step 3: at the sensor's rate the nearest-neighbour tracker needs no motion model. Checked
// with IDF1 against the constant-velocity Kalman baseline (which predicts each person's pose from
// their speed and direction) on the group sequences (IsGroupSequence), ground-plane clustering.
void GroupTrackingClaim(const Grid& grid, AggregateOutput* out) {
  constexpr double kTolerance = 0.02;  // IDF1
  double nn = 0, kf = 0;
  std::string seqs, per;
  int n = 0;
  for (const auto& [key, v] : grid) {
    if (key.second != "ground2d" || !v.count("nn") || !v.count("kalman")) continue;
    if (!IsGroupSequence(v.at("nn"))) continue;
    const double a = Num(v.at("nn"), "idf1"), b = Num(v.at("kalman"), "idf1");
    nn += a;
    kf += b;
    seqs += StrCat(n ? ", " : "", key.first);
    per += StrCat(n ? "; " : "", key.first, ": ", FormatReal(a, 3), " vs ", FormatReal(b, 3));
    ++n;
  }
  Claim c;
  c.section = "7.2.1 (step 3, tracking)";
  c.claim =
      "This simple tracking algorithm is effective only as long as we can process a reasonable "
      "amount of frames per second, otherwise, we might need to compute the speed and movement "
      "direction for the persons, and compare their detected pose against their predicted pose";
  c.thesis = "nearest-neighbour association suffices at the VLP-16's ~10 Hz (no number given)";
  c.link = "table_7_idf1_group_sequences";
  if (n == 0) {
    c.ours = "no group sequence with both trackers in this run";
    c.verdict = Verdict::kNotChecked;
    c.why = StrCat("group sequence: at least ", FormatReal(kGroupPeoplePerFrame, 1),
                   " people per frame on average in the ground truth");
    out->claims.push_back(c);
    return;
  }
  nn /= n;
  kf /= n;
  c.ours = StrCat("mean IDF1 on the group sequences ", seqs,
                  " (ground-plane clustering): nearest neighbour ", FormatReal(nn, 3),
                  ", Kalman baseline ", FormatReal(kf, 3), " (", per, ")");
  c.verdict = nn >= kf - kTolerance ? Verdict::kHolds : Verdict::kDoesNotHold;
  c.why =
      StrCat("holds when the nearest-neighbour tracker's mean IDF1 is at most ",
             FormatReal(kTolerance, 2), " below the Kalman baseline's; group sequences = at least ",
             FormatReal(kGroupPeoplePerFrame, 1),
             " people per frame on average in the ground truth (several people at a time: the "
             "thesis's sequences 4-6 in Table 7.1); SIMULATED sequences at Table 7.1's ~9.5 Hz");
  out->claims.push_back(c);
}

// Timing targets (measured, so like the timing table not byte-identical): the whole pipeline
// within 10 ms per frame (>= 10x real time at 10 Hz), and Kalman vs nearest-neighbour cost (the
// median over sequences and clusterings of the per-sequence ratio: robust to preemption).
void TimingFinding(const Grid& grid, AggregateOutput* out) {
  double worst = 0, best = std::numeric_limits<double>::infinity();
  std::vector<double> ratios, nn_us, kf_us;
  for (const auto& [key, v] : grid) {
    for (const auto& [tr, r] : v) {
      const double ms = PipelineMs(r.at("timing_ms"));
      worst = std::max(worst, ms);
      best = std::min(best, ms);
      (tr == "nn" ? nn_us : kf_us).push_back(Num(r.at("timing_ms"), "tracking") * 1000);
    }
    if (v.count("nn") && v.count("kalman")) {
      const double nn = Num(v.at("nn").at("timing_ms"), "tracking");
      if (nn > 0) ratios.push_back(Num(v.at("kalman").at("timing_ms"), "tracking") / nn);
    }
  }
  if (grid.empty()) return;
  out->findings.push_back(StrCat(
      "Timing (this machine, one core per job; wall time, so a loaded machine inflates it): "
      "pipeline ",
      FormatReal(best, 2), " to ", FormatReal(worst, 2), " ms per frame, the slowest job ",
      FormatReal(worst > 0 ? 100.0 / worst : 0.0, 1),
      "x real time at 10 Hz (target <= 10 ms, >= 10x)",
      ratios.empty() ? std::string()
                     : StrCat("; Kalman tracking costs ", FormatReal(Median(ratios), 1),
                              "x the nearest-neighbour tracker's (median over ", ratios.size(),
                              " sequence x clustering pairs; median ", FormatReal(Median(kf_us), 2),
                              " vs ", FormatReal(Median(nn_us), 2), " us per frame)"),
      "."));
}

}  // namespace

void AddClaimsAndFindings(const BySequence& by_seq, const Grid& grid, int failed,
                          AggregateOutput* out) {
  out->warnings.push_back(StrCat("**All Chapter 7 results are on SIMULATED data.** ", kSimulated));
  Table71Finding(by_seq, out);
  DifficultyClaims(grid, out);
  ProjectionClaim(grid, out);
  GroupTrackingClaim(grid, out);
  TimingFinding(grid, out);
  if (failed) out->findings.push_back(StrCat(failed, " job(s) failed; see the run log."));
}

}  // namespace hribench::exp::ch7
