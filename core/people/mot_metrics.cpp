#include "core/people/mot_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/people/hungarian.h"
#include "core/util/error.h"

namespace hribench::people {

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
double Ratio(double a, double b) { return b > 0 ? a / b : kNaN; }
}  // namespace

std::string MotMetricsOptions::Check() const {
  if (!(max_distance > 0)) return "max_distance: expected > 0";
  if (std::isnan(hota_zero_distance)) return "hota_zero_distance: expected a number";
  return "";
}

std::string MotSummary::ToString() const {
  return StrCat("frames=", num_frames, " gt=", num_objects, " hyp=", num_predictions,
                " FP=", num_false_positives, " FN=", num_misses, " IDSW=", num_switches,
                " MOTA=", mota, " MOTP=", motp, " IDF1=", idf1, " HOTA=", hota);
}

MotAccumulator::MotAccumulator(MotMetricsOptions options) : options_(options) {
  HRIBENCH_CHECK_MSG(options_.Check().empty(), options_.Check());
}

bool MotAccumulator::Matchable(double d) const {
  return std::isfinite(d) && d <= options_.max_distance;
}

std::string MotAccumulator::Update(const std::vector<int>& gt_ids, const std::vector<int>& hyp_ids,
                                   const std::vector<std::vector<double>>& dist) {
  if (!gt_ids.empty() && !hyp_ids.empty()) {
    if (dist.size() != gt_ids.size())
      return StrCat("distance matrix has ", dist.size(), " rows, expected ", gt_ids.size());
    for (const auto& r : dist)
      if (r.size() != hyp_ids.size())
        return StrCat("distance matrix row has ", r.size(), " columns, expected ", hyp_ids.size());
  }
  if (std::set<int>(gt_ids.begin(), gt_ids.end()).size() != gt_ids.size())
    return "repeated ground-truth id in a frame";
  if (std::set<int>(hyp_ids.begin(), hyp_ids.end()).size() != hyp_ids.size())
    return "repeated hypothesis id in a frame";
  Frame f{gt_ids, hyp_ids, {}};
  if (!gt_ids.empty() && !hyp_ids.empty()) f.dist = dist;
  frames_.push_back(std::move(f));
  return "";
}

std::map<std::pair<int, int>, long> MotAccumulator::IdentityPairCounts() const {
  std::map<std::pair<int, int>, long> counts;
  for (const Frame& f : frames_)
    for (size_t i = 0; i < f.gt.size(); ++i)
      for (size_t j = 0; j < f.hyp.size(); ++j)
        if (Matchable(f.dist[i][j])) ++counts[{f.gt[i], f.hyp[j]}];
  return counts;
}

MotSummary MotAccumulator::Compute() const {
  MotSummary s;
  s.num_frames = static_cast<int>(frames_.size());
  // --- CLEAR-MOT
  std::map<int, int> last_match;        // gt id -> hyp id it was last matched to (any frame)
  std::map<int, int> prev_frame_match;  // gt id -> hyp id matched in the previous frame
  double dist_sum = 0.0;
  for (const Frame& f : frames_) {
    s.num_objects += static_cast<long>(f.gt.size());
    s.num_predictions += static_cast<long>(f.hyp.size());
    std::vector<int> gt_match(f.gt.size(), -1);
    std::vector<char> hyp_used(f.hyp.size(), 0);
    std::map<int, int> this_frame;
    // 1. Keep the previous frame's correspondences that are still matchable.
    for (size_t i = 0; i < f.gt.size(); ++i) {
      const auto it = prev_frame_match.find(f.gt[i]);
      if (it == prev_frame_match.end()) continue;
      for (size_t j = 0; j < f.hyp.size(); ++j) {
        if (f.hyp[j] == it->second && !hyp_used[j] && Matchable(f.dist[i][j])) {
          gt_match[i] = static_cast<int>(j);
          hyp_used[j] = 1;
          ++s.num_matches;
          dist_sum += f.dist[i][j];
          this_frame[f.gt[i]] = f.hyp[j];
        }
      }
    }
    // 2. Hungarian assignment of the rest.
    std::vector<int> rows, cols;
    for (size_t i = 0; i < f.gt.size(); ++i)
      if (gt_match[i] < 0) rows.push_back(static_cast<int>(i));
    for (size_t j = 0; j < f.hyp.size(); ++j)
      if (!hyp_used[j]) cols.push_back(static_cast<int>(j));
    if (!rows.empty() && !cols.empty()) {
      std::vector<std::vector<double>> c(rows.size(), std::vector<double>(cols.size(), kNaN));
      for (size_t r = 0; r < rows.size(); ++r)
        for (size_t k = 0; k < cols.size(); ++k) {
          const double d = f.dist[rows[r]][cols[k]];
          if (Matchable(d)) c[r][k] = d;
        }
      const std::vector<int> a = SolveAssignment(c);
      for (size_t r = 0; r < rows.size(); ++r) {
        if (a[r] < 0) continue;
        const int i = rows[r], j = cols[a[r]];
        gt_match[i] = j;
        hyp_used[j] = 1;
        dist_sum += f.dist[i][j];
        const auto lm = last_match.find(f.gt[i]);
        if (lm != last_match.end() && lm->second != f.hyp[j])
          ++s.num_switches;
        else
          ++s.num_matches;
        this_frame[f.gt[i]] = f.hyp[j];
      }
    }
    for (size_t i = 0; i < f.gt.size(); ++i)
      if (gt_match[i] < 0) ++s.num_misses;
    for (size_t j = 0; j < f.hyp.size(); ++j)
      if (!hyp_used[j]) ++s.num_false_positives;
    for (const auto& [g, h] : this_frame) last_match[g] = h;
    prev_frame_match = std::move(this_frame);
  }
  s.num_detections = s.num_matches + s.num_switches;
  s.mota = s.num_objects > 0
               ? 1.0 - static_cast<double>(s.num_misses + s.num_false_positives + s.num_switches) /
                           static_cast<double>(s.num_objects)
               : kNaN;
  s.motp = Ratio(dist_sum, static_cast<double>(s.num_detections));
  s.precision =
      Ratio(static_cast<double>(s.num_detections), static_cast<double>(s.num_predictions));
  s.recall = Ratio(static_cast<double>(s.num_detections), static_cast<double>(s.num_objects));

  // --- Identity metrics: dense indices of the trajectories.
  std::map<int, int> gidx, hidx;
  for (const Frame& f : frames_) {
    for (int g : f.gt) gidx.emplace(g, static_cast<int>(gidx.size()));
    for (int h : f.hyp) hidx.emplace(h, static_cast<int>(hidx.size()));
  }
  const int G = static_cast<int>(gidx.size()), H = static_cast<int>(hidx.size());
  if (G > 0 && H > 0) {
    std::vector<std::vector<double>> c(G, std::vector<double>(H, 0.0));
    for (const auto& [pair, n] : IdentityPairCounts())
      c[gidx[pair.first]][hidx[pair.second]] = -static_cast<double>(n);
    const std::vector<int> a = SolveAssignment(c);
    for (int g = 0; g < G; ++g)
      if (a[g] >= 0) s.idtp += static_cast<long>(-c[g][a[g]]);
  }
  s.idfn = s.num_objects - s.idtp;
  s.idfp = s.num_predictions - s.idtp;
  s.idp = Ratio(static_cast<double>(s.idtp), static_cast<double>(s.num_predictions));
  s.idr = Ratio(static_cast<double>(s.idtp), static_cast<double>(s.num_objects));
  s.idf1 = Ratio(2.0 * static_cast<double>(s.idtp),
                 static_cast<double>(s.num_objects + s.num_predictions));

  // --- HOTA (TrackEval's hota.py, on similarities from distances).
  s.hota = s.deta = s.assa = s.loca = kNaN;
  const double d0 = options_.hota_zero_distance;
  if (d0 > 0 && (G > 0 || H > 0)) {
    const auto sim = [&](double d) { return std::isfinite(d) ? std::max(0.0, 1.0 - d / d0) : 0.0; };
    std::vector<double> gt_count(G, 0.0), hyp_count(H, 0.0);
    std::vector<std::vector<double>> potential(G, std::vector<double>(H, 0.0));
    for (const Frame& f : frames_) {
      const size_t ng = f.gt.size(), nh = f.hyp.size();
      for (int g : f.gt) gt_count[gidx[g]] += 1;
      for (int h : f.hyp) hyp_count[hidx[h]] += 1;
      if (ng == 0 || nh == 0) continue;
      std::vector<double> rs(ng, 0.0), cs(nh, 0.0);
      for (size_t i = 0; i < ng; ++i)
        for (size_t j = 0; j < nh; ++j) {
          rs[i] += sim(f.dist[i][j]);
          cs[j] += sim(f.dist[i][j]);
        }
      for (size_t i = 0; i < ng; ++i)
        for (size_t j = 0; j < nh; ++j) {
          const double sv = sim(f.dist[i][j]);
          const double den = rs[i] + cs[j] - sv;
          if (den > 1e-12) potential[gidx[f.gt[i]]][hidx[f.hyp[j]]] += sv / den;
        }
    }
    std::vector<std::vector<double>> global(G, std::vector<double>(H, 0.0));
    for (int g = 0; g < G; ++g)
      for (int h = 0; h < H; ++h)
        global[g][h] = potential[g][h] / (gt_count[g] + hyp_count[h] - potential[g][h]);
    constexpr int kAlphas = 19;
    std::vector<double> tp(kAlphas, 0.0), fn(kAlphas, 0.0), fp(kAlphas, 0.0), loc(kAlphas, 0.0);
    std::vector<std::map<std::pair<int, int>, double>> mc(kAlphas);
    for (const Frame& f : frames_) {
      const size_t ng = f.gt.size(), nh = f.hyp.size();
      std::vector<int> a(ng, -1);
      if (ng > 0 && nh > 0) {
        std::vector<std::vector<double>> c(ng, std::vector<double>(nh));
        for (size_t i = 0; i < ng; ++i)
          for (size_t j = 0; j < nh; ++j)
            c[i][j] = -global[gidx[f.gt[i]]][hidx[f.hyp[j]]] * sim(f.dist[i][j]);
        a = SolveAssignment(c);
      }
      for (int k = 0; k < kAlphas; ++k) {
        const double alpha = 0.05 * (k + 1);
        double n = 0;
        for (size_t i = 0; i < ng; ++i) {
          if (a[i] < 0) continue;
          const double sv = sim(f.dist[i][a[i]]);
          if (sv >= alpha - 1e-9 && sv > 0) {
            n += 1;
            loc[k] += sv;
            mc[k][{gidx[f.gt[i]], hidx[f.hyp[a[i]]]}] += 1;
          }
        }
        tp[k] += n;
        fn[k] += static_cast<double>(ng) - n;
        fp[k] += static_cast<double>(nh) - n;
      }
    }
    double hota = 0, deta = 0, assa = 0, loca = 0;
    for (int k = 0; k < kAlphas; ++k) {
      double ass_sum = 0;
      for (const auto& [pair, n] : mc[k])
        ass_sum += n * n / (gt_count[pair.first] + hyp_count[pair.second] - n);
      const double a_k = ass_sum / std::max(1.0, tp[k]);
      const double d_k = tp[k] / std::max(1.0, tp[k] + fn[k] + fp[k]);
      hota += std::sqrt(d_k * a_k);
      deta += d_k;
      assa += a_k;
      loca += tp[k] > 0 ? loc[k] / tp[k] : 1.0;  // TrackEval: LocA is 1 without matches
    }
    s.hota = hota / kAlphas;
    s.deta = deta / kAlphas;
    s.assa = assa / kAlphas;
    s.loca = loca / kAlphas;
  }
  return s;
}

}  // namespace hribench::people
