// Chapter 7's tables (aggregate.h).
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "core/synth/inlida.h"
#include "core/util/error.h"
#include "experiments/chapter7/aggregate.h"
#include "experiments/chapter7/options.h"

namespace hribench::exp::ch7 {

using json = nlohmann::json;

double Num(const json& j, const char* k) {
  const json& v = j.at(k);
  return v.is_null() ? std::nan("") : v.get<double>();
}

Table InlidaStatisticsTable(const BySequence& by_seq) {
  const auto thesis = synth::InlidaTable71();
  Table t71;
  t71.name = "table_7_1_inlida_statistics";
  t71.title = "Table 7.1: InLiDa statistics, SIMULATED sequences beside the thesis's real ones";
  t71.notes = StrCat(kSimulated,
                     " avg_people: people present per frame in the ground truth (robot "
                     "excluded); visible: of those, with at least one return. Thesis columns from "
                     "Table 7.1.");
  t71.thesis_reference = "table_7_1_inlida_statistics";
  t71.columns = {{"sequence", "Sequence", 0, ""},
                 {"images", "# Images", 0, ""},
                 {"images_thesis", "# Images (thesis)", 0, ""},
                 {"people", "# People", 0, ""},
                 {"people_thesis", "# People (thesis)", 0, ""},
                 {"robot", "Robot", 0, ""},
                 {"elapsed_s", "Elapsed", 2, "s"},
                 {"elapsed_thesis_s", "Elapsed (thesis)", 2, "s"},
                 {"avg_people", "Avg. people per frame", 3, ""},
                 {"avg_people_thesis", "Avg. people (thesis)", 2, ""},
                 {"avg_visible", "Avg. visible per frame", 3, ""},
                 {"location", "Location", 0, ""}};
  for (const auto& [id, r] : by_seq) {
    const auto& th = thesis.at(static_cast<size_t>(id - 1));
    t71.AddRow({Cell(id), Cell(r.at("frames").get<int64_t>()), Cell(th.frames),
                Cell(r.at("people").get<int64_t>()), Cell(th.people),
                Cell(r.at("robot").get<bool>() ? "yes" : "no"), Cell(Num(r, "elapsed_s")),
                Cell(th.elapsed_s), Cell(Num(r, "avg_people_per_frame")),
                Cell(th.avg_people_per_frame), Cell(Num(r, "avg_people_visible")),
                Cell(r.at("location").get<std::string>())});
  }
  return t71;
}

void TrackingTables(const std::vector<JobOutcome>& jobs, Grid* grid, int* failed, Table* acc_out) {
  Table acc;
  acc.name = "table_7_tracking_accuracy";
  acc.title = "People tracking accuracy per sequence and method (SIMULATED VLP-16 sequences)";
  acc.notes = StrCat(kSimulated,
                     " MOTA/MOTP (CLEAR-MOT, MOTP in metres, lower is better), IDF1, HOTA "
                     "(similarity 1 - d / hota_zero_distance); matches within "
                     "params.eval.max_distance on the ground plane. The thesis reports no "
                     "tracking metrics for InLiDa.");
  acc.columns = {{"sequence", "Seq.", 0, ""},
                 {"paths", "Paths", 0, ""},
                 {"tracker", "Tracker", 0, ""},
                 {"clustering", "Clustering", 0, ""},
                 {"mota", "MOTA", 4, ""},
                 {"motp_m", "MOTP", 4, "m"},
                 {"idf1", "IDF1", 4, ""},
                 {"hota", "HOTA", 4, ""},
                 {"deta", "DetA", 4, ""},
                 {"assa", "AssA", 4, ""},
                 {"det_precision", "Det. precision", 4, ""},
                 {"det_recall", "Det. recall", 4, ""},
                 {"fp", "FP", 0, ""},
                 {"fn", "FN", 0, ""},
                 {"idsw", "IDSW", 0, ""},
                 {"gt", "GT", 0, ""},
                 {"corrupt_frames", "Corrupt frames", 0, ""},
                 {"status", "Status", 0, ""}};
  for (const auto& j : jobs) {
    const Chapter7Options o = BoundChapter7Options(j.params);
    const int seq = o.sequence;
    const std::string& tr = o.tracker;
    const std::string& cl = o.clustering;
    if (!j.ok) {
      ++*failed;
      std::vector<Cell> row = {Cell(seq), Cell(""), Cell(tr), Cell(cl)};
      while (row.size() + 1 < acc.columns.size()) row.push_back(Cell::Empty());
      row.push_back(Cell("failed"));
      acc.AddRow(row);
      continue;
    }
    const json& r = j.result;
    (*grid)[{seq, cl}][tr] = r;
    acc.AddRow({Cell(seq), Cell(r.at("paths").get<std::string>()), Cell(tr), Cell(cl),
                Cell(Num(r, "mota")), Cell(Num(r, "motp")), Cell(Num(r, "idf1")),
                Cell(Num(r, "hota")), Cell(Num(r, "deta")), Cell(Num(r, "assa")),
                Cell(Num(r, "det_precision")), Cell(Num(r, "det_recall")),
                Cell(r.at("fp").get<int64_t>()), Cell(r.at("fn").get<int64_t>()),
                Cell(r.at("idsw").get<int64_t>()), Cell(r.at("gt").get<int64_t>()),
                Cell(r.at("corrupt_frames").get<int64_t>()), Cell("ok")});
  }
  *acc_out = acc;
}

bool IsGroupSequence(const json& r) {
  return Num(r, "avg_people_per_frame") >= kGroupPeoplePerFrame;
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double PipelineMs(const json& tm) {
  return Num(tm, "background") + Num(tm, "outliers") + Num(tm, "clustering") + Num(tm, "tracking");
}

Table TimingTable(const std::vector<JobOutcome>& jobs, const Grid& grid) {
  Table tim;
  tim.name = "table_7_timing";
  tim.timing = true;
  tim.title =
      "Per-frame time of the pipeline stages (ms) and its ratio to the 100 ms VLP-16 period "
      "(SIMULATED sequences; measured on this machine)";
  tim.notes =
      "read: PCD read + transform (not part of the pipeline); pipeline = background + "
      "outliers + clustering + tracking; realtime_factor = 100 ms / pipeline; period_share = "
      "pipeline / 100 ms; tracking_vs_nn = this row's tracking time / the nearest-neighbour "
      "tracker's on the same sequence and clustering (Kalman rows). mean rows: means over the "
      "sequences (their tracking_vs_nn: the median of the sequences' ratios, robust to a tracking "
      "time inflated by preemption on a loaded machine).";
  tim.columns = {{"sequence", "Seq.", 0, ""},
                 {"tracker", "Tracker", 0, ""},
                 {"clustering", "Clustering", 0, ""},
                 {"read_ms", "Read", 3, "ms"},
                 {"background_ms", "Background", 3, "ms"},
                 {"outliers_ms", "Outliers", 3, "ms"},
                 {"clustering_ms", "Clustering", 3, "ms"},
                 {"tracking_ms", "Tracking", 4, "ms"},
                 {"pipeline_ms", "Pipeline", 3, "ms"},
                 {"realtime_factor", "x real time", 1, ""},
                 {"period_share", "Pipeline / period", 4, ""},
                 {"tracking_vs_nn", "Tracking / NN tracking", 2, "x"}};
  // Per (tracker, clustering): sums over the sequences of the stage times, for the mean rows.
  std::map<std::pair<std::string, std::string>, std::vector<double>> sums;
  std::map<std::pair<std::string, std::string>, int> counts;
  std::map<std::pair<std::string, std::string>, std::vector<double>> ratios;
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : std::nan(""); };
  const auto row = [&](Cell seq, const std::string& tr, const std::string& cl,
                       const std::vector<double>& ms, double vs_nn) {
    const double pipe = ms[1] + ms[2] + ms[3] + ms[4];
    tim.AddRow({seq, Cell(tr), Cell(cl), Cell(ms[0]), Cell(ms[1]), Cell(ms[2]), Cell(ms[3]),
                Cell(ms[4]), Cell(pipe), Cell(ratio(100.0, pipe)), Cell(pipe / 100.0),
                std::isnan(vs_nn) ? Cell::Empty() : Cell(vs_nn)});
  };
  for (const auto& j : jobs) {
    if (!j.ok) continue;
    const Chapter7Options o = BoundChapter7Options(j.params);
    const json& tm = j.result.at("timing_ms");
    const std::vector<double> ms = {Num(tm, "read"), Num(tm, "background"), Num(tm, "outliers"),
                                    Num(tm, "clustering"), Num(tm, "tracking")};
    double vs_nn = std::nan("");
    const auto it = grid.find({o.sequence, o.clustering});
    if (o.tracker != "nn" && it != grid.end() && it->second.count("nn"))
      vs_nn = ratio(ms[4], Num(it->second.at("nn").at("timing_ms"), "tracking"));
    row(Cell(o.sequence), o.tracker, o.clustering, ms, vs_nn);
    if (!std::isnan(vs_nn)) ratios[{o.tracker, o.clustering}].push_back(vs_nn);
    auto& sum = sums[{o.tracker, o.clustering}];
    sum.resize(ms.size(), 0.0);
    for (size_t k = 0; k < ms.size(); ++k) sum[k] += ms[k];
    ++counts[{o.tracker, o.clustering}];
  }
  for (const std::string tr : {"nn", "kalman"})
    for (const std::string cl : {"ground2d", "3d"}) {
      const auto it = sums.find({tr, cl});
      if (it == sums.end()) continue;
      std::vector<double> mean = it->second;
      for (double& v : mean) v /= counts.at({tr, cl});
      const auto r = ratios.find({tr, cl});
      row(Cell("mean"), tr, cl, mean, r == ratios.end() ? std::nan("") : Median(r->second));
    }
  return tim;
}

Table GroupIdf1Table(const Grid& grid) {
  Table t;
  t.name = "table_7_idf1_group_sequences";
  t.title =
      "IDF1 of the thesis's nearest-neighbour tracker and the Kalman baseline on the group "
      "sequences (SIMULATED VLP-16 sequences)";
  t.notes = StrCat(
      kSimulated, " Group sequences: those whose ground truth has at least ",
      FormatReal(kGroupPeoplePerFrame, 1),
      " people per frame on average (Table 7.1's column, measured on the data; in the thesis's "
      "Table 7.1 sequences 4, 5 and 6, where \"groups of people are present in the environment "
      "most of the time\"). multi_person_frames: share of the frames with at least two people "
      "present. idf1_diff = nearest neighbour - Kalman. mean rows: over the group sequences.");
  t.columns = {{"sequence", "Seq.", 0, ""},
               {"paths", "Paths", 0, ""},
               {"clustering", "Clustering", 0, ""},
               {"avg_people", "Avg. people per frame", 3, ""},
               {"multi_person_frames", "Frames with >= 2 people", 3, ""},
               {"idf1_nn", "IDF1 NN", 4, ""},
               {"idf1_kalman", "IDF1 Kalman", 4, ""},
               {"idf1_diff", "IDF1 NN - Kalman", 4, ""},
               {"idsw_nn", "IDSW NN", 1, ""},
               {"idsw_kalman", "IDSW Kalman", 1, ""},
               {"mota_nn", "MOTA NN", 4, ""},
               {"mota_kalman", "MOTA Kalman", 4, ""}};
  std::map<std::string, std::vector<double>> sums;  // clustering -> summed numeric columns
  std::map<std::string, int> counts;
  for (const std::string cl : {"ground2d", "3d"})
    for (const auto& [key, v] : grid) {
      if (key.second != cl || !v.count("nn") || !v.count("kalman")) continue;
      const json &nn = v.at("nn"), &kf = v.at("kalman");
      if (!IsGroupSequence(nn)) continue;
      const std::vector<double> x = {
          Num(nn, "avg_people_per_frame"),
          nn.contains("multi_person_frames") ? Num(nn, "multi_person_frames") : std::nan(""),
          Num(nn, "idf1"),
          Num(kf, "idf1"),
          Num(nn, "idf1") - Num(kf, "idf1"),
          Num(nn, "idsw"),
          Num(kf, "idsw"),
          Num(nn, "mota"),
          Num(kf, "mota")};
      t.AddRow({Cell(key.first), Cell(nn.at("paths").get<std::string>()), Cell(cl), Cell(x[0]),
                std::isnan(x[1]) ? Cell::Empty() : Cell(x[1]), Cell(x[2]), Cell(x[3]), Cell(x[4]),
                Cell(nn.at("idsw").get<int64_t>()), Cell(kf.at("idsw").get<int64_t>()), Cell(x[7]),
                Cell(x[8])});
      auto& sum = sums[cl];
      sum.resize(x.size(), 0.0);
      for (size_t k = 0; k < x.size(); ++k) sum[k] += x[k];
      ++counts[cl];
    }
  for (const std::string cl : {"ground2d", "3d"}) {
    if (!counts.count(cl)) continue;
    std::vector<double> m = sums.at(cl);
    for (double& v : m) v /= counts.at(cl);
    t.AddRow({Cell("mean"), Cell(""), Cell(cl), Cell(m[0]),
              std::isnan(m[1]) ? Cell::Empty() : Cell(m[1]), Cell(m[2]), Cell(m[3]), Cell(m[4]),
              Cell(m[5]), Cell(m[6]), Cell(m[7]), Cell(m[8])});
  }
  return t;
}

}  // namespace hribench::exp::ch7
