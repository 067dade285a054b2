#include "experiments/chapter6/figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

#include "core/util/error.h"
#include "core/util/table.h"

namespace hribench::exp::ch6 {
namespace {

// One decoded (recogniser, voice, condition, corpus): its WER and the URSUS-style parser's AgC.
struct AsrPoint {
  std::string asr, voice, condition, corpus;
  double wer = 0, agc = 0;
  int64_t errors = 0, ref_words = 0;
};

// The URSUS-style parser's ASR jobs (one per recogniser x voice x condition x corpus; the first
// when a sweep repeats one).
std::vector<AsrPoint> AsrPoints(const Ch6Jobs& g) {
  std::vector<AsrPoint> pts;
  std::map<std::tuple<std::string, std::string, std::string, std::string>, bool> seen;
  for (const auto& [o, j] : g.all) {
    if (o.asr == "gold" || o.nlu != "ursus") continue;
    const std::string corpus = j->at("corpus").get<std::string>();
    if (seen[{o.asr, o.voice, o.condition, corpus}]) continue;
    seen[{o.asr, o.voice, o.condition, corpus}] = true;
    pts.push_back({o.asr, o.voice, o.condition, corpus, j->at("wer").get<double>(),
                   j->at("agc_exact").get<double>(), j->at("wer_errors").get<int64_t>(),
                   j->at("wer_ref_words").get<int64_t>()});
  }
  return pts;
}

// SNR in dB of a condition ("snr10" -> 10), +inf for "clean" and anything else.
double Snr(const std::string& condition) {
  if (condition.rfind("snr", 0) == 0 && condition.size() > 3) {
    try {
      return std::stod(condition.substr(3));
    } catch (const std::exception&) {
    }
  }
  return std::numeric_limits<double>::infinity();
}

// WER pooled over the corpora (errors / reference words) vs condition, noisiest first.
void AddWerVsSnr(const std::vector<AsrPoint>& pts, AggregateOutput* out) {
  std::vector<std::string> conditions;
  for (const auto& p : pts)
    if (std::find(conditions.begin(), conditions.end(), p.condition) == conditions.end())
      conditions.push_back(p.condition);
  std::stable_sort(conditions.begin(), conditions.end(),
                   [](const std::string& a, const std::string& b) { return Snr(a) < Snr(b); });
  // (voice, asr) -> condition -> (errors, words), in first-appearance order.
  std::vector<std::pair<std::string, std::string>> keys;
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::pair<int64_t, int64_t>>>
      sums;
  for (const auto& p : pts) {
    const auto k = std::make_pair(p.voice, p.asr);
    if (!sums.count(k)) keys.push_back(k);
    auto& s = sums[k][p.condition];
    s.first += p.errors;
    s.second += p.ref_words;
  }
  Plot plot;
  plot.name = "figure_6_wer_vs_snr";
  plot.title = "WER vs noise, one panel per voice";
  plot.xlabel = "condition (additive noise, SNR)";
  plot.ylabel = "WER (%), pooled over the corpora";
  plot.xtics = conditions;
  plot.ymin = 0;
  for (const auto& k : keys) {
    PlotSeries s(AsrLabel(k.second), {}, {});
    s.color_key = k.second;
    s.panel = k.first;
    for (size_t c = 0; c < conditions.size(); ++c) {
      auto it = sums[k].find(conditions[c]);
      if (it == sums[k].end() || it->second.second == 0) continue;
      s.x.push_back(static_cast<double>(c));
      s.y.push_back(100.0 * static_cast<double>(it->second.first) /
                    static_cast<double>(it->second.second));
    }
    plot.series.push_back(std::move(s));
  }
  out->plots.push_back(std::move(plot));
}

void AddAgcVsWer(const std::vector<AsrPoint>& pts, AggregateOutput* out) {
  Plot plot;
  plot.name = "figure_6_agc_vs_wer";
  plot.title =
      "AgC of the URSUS-style parser vs WER: one point per recogniser x voice x condition x corpus";
  plot.xlabel = "WER (%)";
  plot.ylabel = "AgC F (%)";
  plot.xmin = 0;
  plot.ymin = 0;
  plot.ymax = 100;
  std::map<std::string, size_t> series;
  for (const auto& p : pts) {
    if (!series.count(p.asr)) {
      series[p.asr] = plot.series.size();
      PlotSeries s(AsrLabel(p.asr), {}, {}, {}, "points");
      s.color_key = p.asr;
      plot.series.push_back(std::move(s));
    }
    PlotSeries& s = plot.series[series[p.asr]];
    s.x.push_back(p.wer);
    s.y.push_back(p.agc);
  }
  out->plots.push_back(std::move(plot));
}

Claim WerAgcClaim(const std::vector<AsrPoint>& pts) {
  Claim c;
  c.section = "6.3.2, Tables 6.2-6.3";
  c.claim =
      "Unexpectedly, the NLU results obtained when using the transcriptions obtained by the IBM "
      "ASR system outperform the ones obtained with the Bing ASR system [whose WER is lower]";
  c.thesis =
      "IBM WER 53.0/17.5/20.6 vs Bing 26.7/10.7/11.0 (RC/GG/S4R), yet URSUS AgC 34.7/38.3/"
      "59.1 vs 22.8/25.5/53.0";
  c.link = "figure_6_agc_vs_wer";
  std::vector<double> wer, agc;
  for (const auto& p : pts) wer.push_back(p.wer), agc.push_back(p.agc);
  // Pairs of recognisers on the same audio (corpus, voice, condition), as the thesis compares
  // its recognisers on the same recordings: discordant = the higher WER has the higher AgC.
  int pairs = 0, discordant = 0;
  std::string example;
  for (size_t a = 0; a < pts.size(); ++a)
    for (size_t b = a + 1; b < pts.size(); ++b) {
      const AsrPoint &p = pts[a], &q = pts[b];
      if (p.corpus != q.corpus || p.voice != q.voice || p.condition != q.condition) continue;
      if (p.wer == q.wer) continue;
      ++pairs;
      const AsrPoint& worse = p.wer > q.wer ? p : q;
      const AsrPoint& better = p.wer > q.wer ? q : p;
      if (worse.agc > better.agc) {
        ++discordant;
        if (example.empty())
          example = StrCat("; e.g. ", worse.corpus, " ", worse.voice, " ", worse.condition, ": ",
                           worse.asr, " WER ", FormatReal(worse.wer, 1), "% AgC ",
                           FormatReal(worse.agc, 1), "% vs ", better.asr, " WER ",
                           FormatReal(better.wer, 1), "% AgC ", FormatReal(better.agc, 1), "%");
      }
    }
  if (pts.size() < 3 || pairs == 0) {
    c.ours = StrCat(pts.size(), " ASR points, ", pairs, " pairs of recognisers on the same audio");
    c.why = "not checked: the run needs at least two recognisers on the same audio";
    return c;
  }
  const double rho = Spearman(wer, agc);
  c.ours = StrCat("Spearman rho(WER, AgC) = ", FormatReal(rho, 3), " over ", pts.size(),
                  " points; a higher WER gave a higher AgC in ", discordant, " of ", pairs,
                  " pairs of recognisers on the same audio", example);
  c.verdict = discordant > 0 ? Verdict::kHolds : Verdict::kDoesNotHold;
  c.why =
      "holds when a lower WER did not always give a higher AgC: at least one pair of our "
      "recognisers on the same audio (corpus, voice, condition) where the one with the higher WER "
      "has the higher AgC; rho over all points says how far WER predicts understanding overall. "
      "Stand-ins: pocketsphinx systems on synthetic voices, not IBM and Bing";
  return c;
}

}  // namespace

double Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  HRIBENCH_CHECK(x.size() == y.size());
  const size_t n = x.size();
  if (n < 2) return 0.0;
  auto ranks = [n](const std::vector<double>& v) {
    std::vector<size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(n);
    for (size_t i = 0; i < n;) {
      size_t j = i;
      while (j + 1 < n && v[idx[j + 1]] == v[idx[i]]) ++j;
      for (size_t k = i; k <= j; ++k) r[idx[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
      i = j + 1;
    }
    return r;
  };
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mean = 0.5 * static_cast<double>(n + 1);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

void AddAsrFigures(const Ch6Jobs& g, AggregateOutput* out) {
  const std::vector<AsrPoint> pts = AsrPoints(g);
  if (pts.empty()) return;
  AddWerVsSnr(pts, out);
  AddAgcVsWer(pts, out);
  out->claims.push_back(WerAgcClaim(pts));
}

}  // namespace hribench::exp::ch6
