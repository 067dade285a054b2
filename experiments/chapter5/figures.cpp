#include "experiments/chapter5/figures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/util/error.h"

namespace hribench::exp::ch5 {

using json = nlohmann::json;

void AddFigure56(const std::vector<RuleScores>& scores, AggregateOutput* out) {
  Plot fig6;
  fig6.name = "figure_5_6_normalised_repeatability";
  fig6.title = "Normalised r_abs vs r_rel per selection rule (highlight: best rscore)";
  fig6.xlabel = "n(r_abs)";
  fig6.ylabel = "n(r_rel)";
  fig6.xmin = fig6.ymin = 0;
  fig6.xmax = fig6.ymax = 1;
  for (const RuleScores& s : scores) {
    const std::string& dname = s.dataset;
    PlotSeries pts{dname, {}, {}, {}, "points"};
    for (size_t i = 0; i < s.rules.size(); ++i)
      if (std::isfinite(s.n_abs[i]) && std::isfinite(s.n_rel[i])) {
        pts.x.push_back(s.n_abs[i]);
        pts.y.push_back(s.n_rel[i]);
      }
    if (!pts.x.empty()) fig6.series.push_back(pts);
    if (s.best >= 0) {
      const int bi = s.best;
      PlotSeries b{
          dname + " best (" + s.rules[bi] + ")", {s.n_abs[bi]}, {s.n_rel[bi]}, {}, "points"};
      b.color_key = dname;  // the dataset's colour, another marker
      b.dash = 1;
      fig6.series.push_back(b);
    }
  }
  if (!fig6.series.empty()) out->plots.push_back(fig6);
}

void AddFigures53And55(const Ch5Jobs& jobs, AggregateOutput* out) {
  const auto& det = jobs.det;
  Plot fig5 = MakePlot("figure_5_5_relative_repeatability_b_vs_a",
                       "Relative repeatability of SBP without RF (b) against SBP with RF (a)",
                       "scale (mr)", "r_rel (b vs a)");
  fig5.ymin = 0;
  fig5.ymax = 1;
  Plot fig3 = MakePlot("figure_5_3_detector_time_vs_cloud_size",
                       "SBP keypoint detection with RF at every point: time vs cloud size",
                       "points", "time (s)");
  for (const auto& dname : jobs.datasets) {
    std::map<double, std::pair<double, int>> by_scale;
    PlotSeries t3{dname, {}, {}, {}, "points"};
    for (const auto* r : det) {
      if ((*r)["dataset"] != dname || (*r)["method"] != "det_sbp_frame") continue;
      if (std::isfinite(J(*r, "agreement_b_vs_a"))) {
        by_scale[J(*r, "scale")].first += J(*r, "agreement_b_vs_a");
        by_scale[J(*r, "scale")].second++;
      }
      for (const auto& ct : (*r)["cloud_times"]) {
        t3.x.push_back(ct[0].get<double>());
        t3.y.push_back(ct[1].get<double>());
      }
    }
    PlotSeries s5{dname, {}, {}, {}, "linespoints"};
    for (const auto& [sc, v] : by_scale) {
      s5.x.push_back(sc);
      s5.y.push_back(v.first / v.second);
    }
    if (!s5.x.empty()) fig5.series.push_back(s5);
    if (!t3.x.empty()) fig3.series.push_back(t3);
  }
  if (!fig5.series.empty()) out->plots.push_back(fig5);
  if (!fig3.series.empty()) out->plots.push_back(fig3);
}

void AddRepeatabilityFigures(const Ch5Jobs& jobs, AggregateOutput* out) {
  const auto& det = jobs.det;
  for (const auto& dname : jobs.datasets) {
    const FigNums f = FiguresFor(dname);
    Plot pa = MakePlot(StrCat("figure_", f.rep, "_rabs_", Slug(dname)),
                       dname + ": absolute repeatability", "scale (mr)", "r_abs");
    Plot pr = MakePlot(StrCat("figure_", f.rep, "_rrel_", Slug(dname)),
                       dname + ": relative repeatability", "scale (mr)", "r_rel");
    Plot pt =
        MakePlot(StrCat("figure_", f.det_time, "_detector_time_", Slug(dname)),
                 dname + ": detection time per input point", "scale (mr)", "time per point (us)");
    pt.logy = true;
    pa.ymin = 0;
    pr.ymin = 0;
    pr.ymax = 1;
    std::map<std::string, PlotSeries> sa, sr, st;
    std::vector<double> noises;  // the secondary variable: one line type per noise level
    for (const auto* r : det)
      if ((*r)["dataset"] == dname) noises.push_back(J(*r, "noise_mr"));
    std::sort(noises.begin(), noises.end());
    noises.erase(std::unique(noises.begin(), noises.end()), noises.end());
    for (const auto* r : det) {
      if ((*r)["dataset"] != dname) continue;
      const std::string m = (*r)["method"];
      if (m == "det_sbp_frame") continue;
      const std::string label = StrCat(MethodLabel(m), " noise ", J(*r, "noise_mr"));
      for (auto* s : {&sa[label], &sr[label], &st[label]}) {
        s->label = label;
        s->color_key = MethodLabel(m);
        s->dash = static_cast<int>(
            std::lower_bound(noises.begin(), noises.end(), J(*r, "noise_mr")) - noises.begin());
      }
      sa[label].x.push_back(J(*r, "scale"));
      sa[label].y.push_back(J(*r, "rabs"));
      if (std::isfinite(J(*r, "rrel"))) {
        sr[label].x.push_back(J(*r, "scale"));
        sr[label].y.push_back(J(*r, "rrel"));
      }
      st[label].x.push_back(J(*r, "scale"));
      st[label].y.push_back(std::max(1e-3, J(*r, "time_per_point_us")));
    }
    for (auto& [l, s] : sa) pa.series.push_back(s);
    for (auto& [l, s] : sr)
      if (!s.x.empty()) pr.series.push_back(s);
    for (auto& [l, s] : st) pt.series.push_back(s);
    if (!pa.series.empty()) out->plots.push_back(pa);
    if (!pr.series.empty()) out->plots.push_back(pr);
    if (!pt.series.empty()) out->plots.push_back(pt);
  }
}

void AddMatchingFigures(const Ch5Jobs& jobs, AggregateOutput* out) {
  const auto& desc = jobs.desc;
  for (const auto& dname : jobs.datasets) {
    const FigNums f = FiguresFor(dname);
    // One panel per (noise, scale) like the thesis's Figs. 5.12/5.14/5.15: rows = noise levels,
    // columns = scales, one colour per descriptor, both axes [0, 1].
    Plot pp = MakePlot(StrCat("figure_", f.pr, "_precision_recall_", Slug(dname)),
                       dname + ": matching recall vs 1 - precision, per noise level and scale",
                       "1 - precision", "recall");
    pp.xmin = pp.ymin = 0;
    pp.xmax = pp.ymax = 1;
    Plot ptc = MakePlot(StrCat("figure_", f.desc_time, "_time_per_correspondence_", Slug(dname)),
                        dname + ": description + matching time per correspondence", "scale (mr)",
                        "time (ms)");
    ptc.logy = true;
    std::map<std::string, PlotSeries> stc;
    std::vector<double> noises, scales;
    for (const auto* r : desc)
      if ((*r)["dataset"] == dname) {
        noises.push_back(J(*r, "noise_mr"));
        scales.push_back(J(*r, "scale"));
      }
    for (auto* v : {&noises, &scales}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    auto index_of = [](const std::vector<double>& v, double x) {
      return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
    };
    pp.panel_columns = static_cast<int>(scales.size());
    std::vector<std::pair<std::tuple<int, int, int>, PlotSeries>> panels;
    for (const auto* r : desc) {
      if ((*r)["dataset"] != dname) continue;
      const std::string m = (*r)["method"];
      PlotSeries s{MethodLabel(m), {}, {}, {}, "lines"};
      s.panel = StrCat("noise ", FormatReal(J(*r, "noise_mr"), 2), " mr, scale ",
                       FormatReal(J(*r, "scale"), 1), " mr");
      const auto& prec = (*r)["precision"];
      const auto& rec = (*r)["recall"];
      for (size_t i = 0; i < prec.size(); ++i) {
        if (prec[i].is_null()) continue;
        s.x.push_back(1.0 - prec[i].get<double>());
        s.y.push_back(rec[i].get<double>());
      }
      static const std::vector<std::string> kOrder = {"desc_sbp", "desc_shot", "desc_fpfh",
                                                      "desc_si"};
      const int mi = static_cast<int>(std::find(kOrder.begin(), kOrder.end(), m) - kOrder.begin());
      if (!s.x.empty())
        panels.push_back(
            {{index_of(noises, J(*r, "noise_mr")), index_of(scales, J(*r, "scale")), mi},
             std::move(s)});
      const std::string label = StrCat(MethodLabel(m), " noise ", J(*r, "noise_mr"));
      stc[label].label = label;
      stc[label].color_key = MethodLabel(m);
      stc[label].dash = index_of(noises, J(*r, "noise_mr"));
      stc[label].x.push_back(J(*r, "scale"));
      stc[label].y.push_back(std::max(1e-6, J(*r, "time_per_correspondence_ms")));
    }
    std::stable_sort(panels.begin(), panels.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& ps : panels) pp.series.push_back(std::move(ps.second));
    for (auto& [l, s] : stc) ptc.series.push_back(s);
    if (!pp.series.empty()) out->plots.push_back(pp);
    if (!ptc.series.empty()) out->plots.push_back(ptc);
  }
}

}  // namespace hribench::exp::ch5
