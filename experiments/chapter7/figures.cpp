// Chapter 7's figures (aggregate.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/util/error.h"
#include "experiments/chapter7/aggregate.h"

namespace hribench::exp::ch7 {
namespace {

using json = nlohmann::json;

// Distinct colours for the clusters of a frame: names of the harness palette (plot_style.h)
// whose colours differ (Chapter 4's class colours, then Chapter 5's descriptors and datasets).
const char* ClusterColorKey(int k) {
  static const char* kKeys[] = {"water_bottle", "coffee_mug",     "laptop", "couch",
                                "chair",        "espresso_maker", "table",  "sbp",
                                "kinect",       "fpfh",           "si",     "iss"};
  return kKeys[k % (sizeof(kKeys) / sizeof(kKeys[0]))];
}

// The sequence of the Fig. 7.2-like figure: the one with the most people per frame among those
// whose nearest-neighbour jobs carry figure frames (the lowest id on ties).
int FigureSequence(const Grid& grid) {
  int best = -1;
  double best_people = -1;
  for (const auto& [key, v] : grid) {
    if (!v.count("nn") || !v.at("nn").contains("figure_frames")) continue;
    const double p = Num(v.at("nn"), "avg_people_per_frame");
    if (p > best_people) best = key.first, best_people = p;
  }
  return best;
}

// The series of one panel: one frame under one clustering.
void AddFramePanel(const json& fr, const std::string& panel, Plot* p, double* lo_x, double* hi_x,
                   double* lo_y, double* hi_y) {
  const json& clusters = fr.at("clusters");
  std::map<int, PlotSeries> by_cluster;  // -1 = outliers
  PlotSeries rejected("rejected cluster (robot, too small or large)", {}, {}, {}, "points");
  rejected.color_key = "icp";
  for (const auto& pt : fr.at("points")) {
    const int c = pt.at(2).get<int>();
    const double x = pt.at(0).get<double>(), y = pt.at(1).get<double>();
    if (c >= 0 && clusters.at(c).at(0).get<std::string>() != "detection") {
      rejected.x.push_back(x);
      rejected.y.push_back(y);
      continue;
    }
    PlotSeries& s = by_cluster[c];
    s.x.push_back(x);
    s.y.push_back(y);
    if (c >= 0) {  // the plot's extent: the people's clusters
      *lo_x = std::min(*lo_x, x), *hi_x = std::max(*hi_x, x);
      *lo_y = std::min(*lo_y, y), *hi_y = std::max(*hi_y, y);
    }
  }
  for (auto& [c, s] : by_cluster) {
    s.style = "points";
    s.panel = panel;
    if (c < 0) {
      s.label = "outlier (dropped)";
      s.color_key = "other";
    } else {
      s.label = StrCat("cluster ", c);
      s.color_key = ClusterColorKey(clusters.at(c).at(1).get<int>());
      s.in_key = false;  // one colour per cluster: no legend entry each
    }
    p->series.push_back(std::move(s));
  }
  rejected.panel = panel;
  if (!rejected.x.empty()) p->series.push_back(std::move(rejected));
  PlotSeries gt("ground-truth person", {}, {}, {}, "points"), robot = gt;
  robot.label = "ground-truth robot";
  gt.color_key = "gold", robot.color_key = "harris3d";
  gt.dash = robot.dash = 4;  // diamonds
  for (const auto& g : fr.at("gt")) {
    PlotSeries& s = g.at(0).get<int>() == 0 ? robot : gt;
    s.x.push_back(g.at(1).get<double>());
    s.y.push_back(g.at(2).get<double>());
    *lo_x = std::min(*lo_x, s.x.back()), *hi_x = std::max(*hi_x, s.x.back());
    *lo_y = std::min(*lo_y, s.y.back()), *hi_y = std::max(*hi_y, s.y.back());
  }
  PlotSeries det("detection (cluster centroid)", {}, {}, {}, "points");
  det.color_key = "shot";
  det.dash = 2;  // triangles
  for (const auto& d : fr.at("detections")) {
    det.x.push_back(d.at(0).get<double>());
    det.y.push_back(d.at(1).get<double>());
  }
  for (PlotSeries* s : {&gt, &robot, &det}) {
    s->panel = panel;
    if (!s->x.empty()) p->series.push_back(std::move(*s));
  }
}

// Like Fig. 7.2: three frames of one sequence (rows: ground-plane and 3D clustering) with the
// returns left after background removal, each detection's cluster in its own colour, the rejected
// clusters and outliers, the ground truth and the detections.
void AddPipelineFigure(const Grid& grid, AggregateOutput* out) {
  const int seq = FigureSequence(grid);
  if (seq < 0) return;
  Plot p;
  p.name = StrCat("figure_7_2_pipeline_sequence_", seq);
  p.title = StrCat("Pipeline of 7.2.1 on three frames of simulated sequence ", seq,
                   ": returns left after background removal, clusters, ground truth, detections");
  p.xlabel = "x (m)";
  p.ylabel = "y (m)";
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x, lo_y = lo_x, hi_y = -lo_x;
  for (const std::string cl : {"ground2d", "3d"}) {
    const auto it = grid.find({seq, cl});
    if (it == grid.end() || !it->second.count("nn")) continue;
    const json& r = it->second.at("nn");
    if (!r.contains("figure_frames")) continue;
    for (const auto& fr : r.at("figure_frames")) {
      const std::string panel =
          StrCat("frame ", fr.at("frame").get<int>(), ", ",
                 cl == "3d" ? "3D clustering (ablation)" : "ground-plane clustering");
      if (fr.contains("error")) continue;  // unreadable frame: no panel
      AddFramePanel(fr, panel, &p, &lo_x, &hi_x, &lo_y, &hi_y);
    }
  }
  if (p.series.empty() || !std::isfinite(lo_x)) return;
  p.panel_columns = 3;
  p.xmin = std::floor(lo_x - 1.0), p.xmax = std::ceil(hi_x + 1.0);  // same axes in every panel
  p.ymin = std::floor(lo_y - 1.0), p.ymax = std::ceil(hi_y + 1.0);
  out->plots.push_back(std::move(p));
}

// The tracks of the first ground2d Kalman job (like Fig. 7.5).
void AddTracksFigure(const Grid& grid, AggregateOutput* out) {
  for (const auto& [key, v] : grid) {
    if (key.second != "ground2d" || !v.count("kalman")) continue;
    Plot p;
    p.name = StrCat("figure_7_5_tracks_sequence_", key.first);
    p.title = StrCat("Bird's-eye view of the Kalman tracks, simulated sequence ", key.first,
                     " (first 400 frames)");
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    std::map<int, PlotSeries> series;
    for (const auto& e : v.at("kalman").at("bev")) {
      PlotSeries& s = series[e.at(1).get<int>()];
      s.label = StrCat("track ", e.at(1).get<int>());
      s.style = "points";
      s.x.push_back(e.at(2).get<double>());
      s.y.push_back(e.at(3).get<double>());
    }
    for (auto& [id, s] : series) p.series.push_back(std::move(s));
    out->plots.push_back(std::move(p));
    break;
  }
}

}  // namespace

void AddFigures(const Grid& grid, AggregateOutput* out) {
  AddPipelineFigure(grid, out);
  AddTracksFigure(grid, out);
}

}  // namespace hribench::exp::ch7
