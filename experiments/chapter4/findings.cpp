// The thesis's statements of Chapter 4 as claims (issue 14: the thesis's words, its number, ours,
// a verdict and the table it comes from), and the figures.
//
// Verdicts are computed on the system's labeller (bow_svm); the oracle's (an UPPER BOUND) is added
// to the reasons. A run with only oracle jobs gets its verdicts from the oracle, and says so in
// "ours". A claim whose jobs are missing from the run (not in the sweep, or failed) is "not
// checked" with the reason.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>

#include "core/semantic/classes.h"
#include "core/util/error.h"
#include "experiments/chapter4/tables_internal.h"

namespace hribench::exp::ch4 {
namespace {

namespace sem = hribench::semantic;
using json = nlohmann::json;

constexpr int kMug = static_cast<int>(sem::SemanticClass::kCoffeeMug);
constexpr int kBottle = static_cast<int>(sem::SemanticClass::kWaterBottle);
constexpr int kTable = static_cast<int>(sem::SemanticClass::kTable);
constexpr int kCouch = static_cast<int>(sem::SemanticClass::kCouch);
constexpr int kLaptop = static_cast<int>(sem::SemanticClass::kLaptop);
constexpr int kOtherClass = static_cast<int>(sem::SemanticClass::kOther);

const json* MapOf(const Job& j, const char* rule, const char* phase) {
  for (const json& m : j.r->at("maps"))
    if (m.at("rule") == rule && m.at("phase") == phase) return &m;
  return nullptr;
}
const json* TourMap(const Job& j) { return MapOf(j, "thesis", "tour"); }

// Voxel recall over `classes`; NaN without ground-truth voxels of them.
double Recall(const json& m, std::initializer_list<int> classes) {
  double tp = 0, gt = 0;
  for (int c : classes) tp += m.at("tp")[c].get<double>(), gt += m.at("gt")[c].get<double>();
  return Ratio(tp, gt);
}

bool Is3d(const std::string& s) { return s == "region_growing" || s == "cpc"; }
std::string Short(const std::string& seg) {
  if (seg == "sliding_window") return "sliding window";
  if (seg == "region_growing") return "RGS";
  if (seg == "cpc") return "CPC";
  if (seg == "detector") return "detector stand-in";
  return seg;
}
const Job* Find(const std::vector<const Job*>& js, const std::string& seg) {
  for (const Job* j : js)
    if (j->seg == seg) return j;
  return nullptr;
}

// One claim's verdict on one labeller's jobs: the numbers and the test applied (or why not).
struct Outcome {
  Verdict verdict = Verdict::kNotChecked;
  std::string ours, why;
};
Outcome NotChecked(std::string why, std::string ours = "") {
  return {Verdict::kNotChecked, std::move(ours), std::move(why)};
}
Verdict Holds(bool h) { return h ? Verdict::kHolds : Verdict::kDoesNotHold; }
using Rule = std::function<Outcome(const std::vector<const Job*>&)>;

// "3D methods are able to detect smaller objects" (small) / "2D segmentation methods are better to
// identify larger objects" (!small): mean voxel recall of the 3D vs the 2D segmenters.
Outcome RecallBy(const std::vector<const Job*>& js, bool small) {
  double s[2] = {0, 0};
  int n[2] = {0, 0};
  std::string list[2];
  for (const Job* j : js) {
    const json* m = TourMap(*j);
    if (!m) continue;
    const double r = small ? Recall(*m, {kMug, kBottle}) : Recall(*m, {kTable, kCouch});
    if (std::isnan(r)) return NotChecked("the ground truth has no voxel of these classes");
    const int d = Is3d(j->seg) ? 1 : 0;
    list[d] += StrCat(list[d].empty() ? "" : ", ", Short(j->seg), " ", FormatReal(r, 3));
    s[d] += r, ++n[d];
  }
  const auto mean = [&](int d) { return n[d] ? FormatReal(s[d] / n[d], 3) + " " : ""; };
  const std::string ours = StrCat(small ? "mug+bottle" : "table+couch", " voxel recall: 3D ",
                                  mean(1), "(", list[1], "), 2D ", mean(0), "(", list[0], ")");
  if (n[0] == 0 || n[1] == 0)
    return NotChecked("needs a 3D (region_growing, cpc) and a 2D segmenter in the run", ours);
  const double m3 = s[1] / n[1], m2 = s[0] / n[0];
  return {Holds(small ? m3 > m2 : m2 > m3), ours,
          small ? "3D mean > 2D mean" : "2D mean > 3D mean"};
}

Outcome FalsePositives(const std::vector<const Job*>& js) {
  const Job* det = Find(js, "detector");
  int64_t min_other = -1;
  std::string list;
  for (const Job* j : js) {
    const json* m = TourMap(*j);
    if (!m) continue;
    const int64_t f = m->at("false_object_voxels").get<int64_t>();
    list += StrCat(list.empty() ? "" : ", ", Short(j->seg), " ", f);
    if (j != det && (min_other < 0 || f < min_other)) min_other = f;
  }
  const std::string ours = "false object voxels: " + list;
  if (!det || !TourMap(*det) || min_other < 0)
    return NotChecked("needs the detector and another segmenter in the run", ours);
  return {Holds(TourMap(*det)->at("false_object_voxels").get<int64_t>() < min_other), ours,
          "detector's lowest (false boxes seeded: STAND-IN)"};
}

Outcome TableAsLaptop(const std::vector<const Job*>& js) {
  std::string list;
  int checked = 0, laptop_first = 0;
  for (const Job* j : js) {
    const json* m = TourMap(*j);
    if (!m || !Is3d(j->seg)) continue;
    if (m->at("gt")[kTable].get<int64_t>() == 0)
      return NotChecked("the ground truth has no table voxel");
    const json& row = m->at("confusion")[kTable];
    int worst = -1;
    int64_t worst_n = 0, total = 0;
    for (int p = 0; p < sem::kNumClasses; ++p) {
      if (p == kTable || p == kOtherClass) continue;
      const int64_t c = row[p].get<int64_t>();
      total += c;
      if (c > worst_n) worst_n = c, worst = p;
    }
    ++checked;
    laptop_first += worst == kLaptop;
    list += StrCat(
        list.empty() ? "" : ", ", Short(j->seg), " ", row[kLaptop].get<int64_t>(), "/", total,
        worst >= 0 && worst != kLaptop ? StrCat(" (most: ", sem::ClassName(worst), ")") : "");
  }
  if (checked == 0) return NotChecked("needs a 3D segmenter (region_growing, cpc) in the run");
  return {Holds(laptop_first == checked),
          "table voxels labelled laptop / any other object: " + list,
          "laptop the commonest wrong label, each 3D segmenter"};
}

// Table 4.2's sub-images per frame (issue 18's target: within 30%).
Outcome Subimages(const std::vector<const Job*>& js) {
  static const std::pair<const char*, double> kThesis[] = {
      {"sliding_window", 49.00}, {"detector", 5.80}, {"region_growing", 14.66}, {"cpc", 38.79}};
  std::string list, within, missing;
  int present = 0, ok = 0;
  for (const auto& [seg, th] : kThesis) {
    const Job* j = Find(js, seg);
    if (!j) {
      missing += StrCat(missing.empty() ? "" : ", ", seg);
      continue;
    }
    const double spf = Num(*j->r, "subimages_per_frame");
    const double diff = 100.0 * (spf - th) / th;
    ++present;
    if (std::fabs(diff) <= 30.0) ++ok, within += StrCat(within.empty() ? "" : ", ", Short(seg));
    list += StrCat(list.empty() ? "" : ", ", Short(seg), " ", FormatReal(spf, 2), " (",
                   diff >= 0 ? "+" : "", FormatReal(diff, 0), "%)");
  }
  if (present == 0) return NotChecked("no job in the run");
  return {Holds(ok == present), list,
          StrCat("each within 30% (issue 18); ", ok, " of ", present,
                 within.empty() ? "" : ": " + within,
                 missing.empty() ? "" : StrCat("; not in the run: ", missing))};
}

Outcome PredictionVsSubimages(const std::vector<const Job*>& js) {
  if (js.empty() || js.front()->lab == "oracle")
    return NotChecked("the oracle's prediction is a ground-truth lookup; needs bow_svm jobs");
  std::string list;
  int pairs = 0, concordant = 0;
  for (size_t a = 0; a < js.size(); ++a) {
    const double sa = Num(*js[a]->r, "subimages_per_frame"),
                 pa = Num(js[a]->r->at("timing"), "predict_s");
    list += StrCat(list.empty() ? "" : ", ", Short(js[a]->seg), " ", FormatReal(sa, 1), " / ",
                   FormatReal(pa, 3));
    for (size_t b = a + 1; b < js.size(); ++b) {
      const double sb = Num(*js[b]->r, "subimages_per_frame"),
                   pb = Num(js[b]->r->at("timing"), "predict_s");
      if (sa == sb) continue;
      ++pairs;
      concordant += (sa < sb) == (pa < pb);
    }
  }
  const std::string ours = "sub-images / prediction s per frame: " + list;
  if (pairs == 0) return NotChecked("needs two segmenters with different sub-image counts", ours);
  return {Holds(concordant == pairs), ours,
          StrCat("same order in every pair (", concordant, " of ", pairs, "); TIMING, not golden")};
}

Outcome SegmentationTimes(const std::vector<const Job*>& js) {
  const Job* sw = Find(js, "sliding_window");
  const Job* rg = Find(js, "region_growing");
  const Job* cpc = Find(js, "cpc");
  if (!sw || !rg || !cpc)
    return NotChecked("needs the sliding window, region growing and CPC in the run");
  const double s = Num(sw->r->at("timing"), "segment_s"), r = Num(rg->r->at("timing"), "segment_s"),
               c = Num(cpc->r->at("timing"), "segment_s");
  return {Holds(r > c && c > s),
          StrCat("RGS ", FormatReal(r, 3), " s (", FormatReal(Ratio(r, s), 0), "x), CPC ",
                 FormatReal(c, 3), " s (", FormatReal(Ratio(c, s), 0), "x), sliding window ",
                 FormatReal(s, 4), " s"),
          "RGS > CPC > SW (ratios not compared: our SW step is geometry only); TIMING"};
}

Outcome Memory(const std::vector<const Job*>& js) {
  if (js.empty()) return NotChecked("no job");
  const json& m = js.front()->r->at("memory");
  int64_t lo = -1, hi = 0;
  for (const Job* j : js) {
    const int64_t b = j->r->at("memory").at("lifelong_bytes").get<int64_t>();
    lo = lo < 0 ? b : std::min(lo, b);
    hi = std::max(hi, b);
  }
  const int64_t map = m.at("map_bytes").get<int64_t>();
  return {Holds(map > 100 * hi),
          StrCat("8-class grid ", FormatReal(map / 1e6, 2), " MB (1000 labels: ",
                 FormatReal(m.at("map_bytes_1000_labels").get<double>() / 1e6, 0),
                 " MB, computed); lists ", lo, lo == hi ? "" : StrCat("-", hi), " B"),
          "the lists < 1/100 of the grid (measured)"};
}

// Mugs and bottles with no list entry within found_radius after the tour.
std::pair<int, int> SmallMissing(const Job& j) {
  int missing = 0, instances = 0;
  for (const json& e : j.r->at("lists")) {
    const int c = e.at("cls").get<int>();
    if (e.at("phase") != "tour" || (c != kMug && c != kBottle)) continue;
    missing += e.at("not_in_list").get<int>();
    instances += e.at("instances").get<int>();
  }
  return {missing, instances};
}

Outcome SmallInLists(const std::vector<const Job*>& js) {
  const Job* sw = Find(js, "sliding_window");
  const Job* det = Find(js, "detector");
  if (!sw || !det) return NotChecked("needs the sliding window and the detector in the run");
  const auto [ms, n] = SmallMissing(*sw);
  const auto md = SmallMissing(*det).first;
  if (n == 0) return NotChecked("the home has no mug or bottle");
  return {Holds(ms > 0 && md < ms),
          StrCat("mugs+bottles not in the lists: sliding window ", ms, " of ", n,
                 ", detector stand-in ", md, " of ", n),
          "SW misses some, detector fewer"};
}

Outcome LaterRooms(const std::vector<const Job*>& js) {
  std::string list;
  int testable = 0, held = 0, present = 0;
  for (const char* seg : {"sliding_window", "detector"}) {
    const Job* j = Find(js, seg);
    if (!j) continue;
    ++present;
    int hi = 0, lo = 0;
    for (const json& e : j->r->at("lists")) {
      if (e.at("phase") != "tour") continue;
      hi += e.at("later_higher").get<int>();
      lo += e.at("later_lower").get<int>();
    }
    list += StrCat(list.empty() ? "" : ", ", Short(seg), " ", hi, "/", lo);
    if (hi + lo > 0) ++testable, held += hi > lo;
  }
  const std::string ours =
      "instance pairs in rooms of different last visits, later room more / less probable: " + list;
  if (present < 2) return NotChecked("needs the sliding window and the detector in the run", ours);
  if (testable > held) return {Verdict::kDoesNotHold, ours, "more than less, for both methods"};
  if (testable < 2) return NotChecked("no such pair in both methods' lists", ours);
  return {Verdict::kHolds, ours, "more than less, for both methods (as the thesis)"};
}

}  // namespace

void Claims(const std::vector<Job>& jobs, AggregateOutput* out) {
  out->warnings.push_back(
      "**All Chapter 4 results are on a SYNTHETIC home** (hribench's generator, not the thesis's "
      "recorded environment). The 'detector' is a STAND-IN for YOLO cut from ground-truth masks "
      "(seeded misses, jitter, false boxes); 'oracle' is an UPPER BOUND (ground-truth class with "
      "seeded confusion), never the system's result; the system's labeller is bow_svm (dense "
      "SIFT + pyramid + exp-chi2 SVM trained on other synthetic homes), standing in for "
      "GoogLeNet. Claims use the Eq. 4.3 map and the lists after the first tour; their verdicts "
      "are bow_svm's, the oracle's are given beside them.");
  std::vector<const Job*> bow, oracle;
  for (const Job& j : jobs) (j.lab == "oracle" ? oracle : bow).push_back(&j);
  const bool only_oracle = bow.empty();
  const std::vector<const Job*>& sys = only_oracle ? oracle : bow;
  // The run's scale and short-term window, for the reasons.
  std::string scale = "SYNTHETIC home", window;
  if (!jobs.empty()) {
    scale += StrCat(", ", jobs.front().r->at("frames").get<int64_t>(), " frames");
    const ParamMap* p = jobs.front().p;
    if (p && p->count("params.lifelong.tau") && p->count("params.lifelong.k") &&
        (p->at("params.lifelong.tau").as_real() != 2.0 || p->at("params.lifelong.k").as_int() != 3))
      window = StrCat("; tau ", FormatReal(p->at("params.lifelong.tau").as_real(), 0), " s, k ",
                      p->at("params.lifelong.k").as_int(), " (thesis 2 s, 3)");
  }
  // per_labeller: the claim depends on the labeller (verdict on bow_svm, the oracle's beside it).
  const auto add = [&](const std::string& section, const std::string& claim,
                       const std::string& thesis, const std::string& link,
                       const std::string& caveat, const Rule& rule, bool per_labeller) {
    Claim c;
    c.section = section;
    c.claim = claim;
    c.thesis = thesis;
    c.link = link;
    const Outcome o = rule(sys);
    c.verdict = o.verdict;
    c.ours = (only_oracle && per_labeller ? "ORACLE labeller (UPPER BOUND) only: " : "") + o.ours;
    c.why = StrCat(o.why, "; ", scale, caveat);
    if (per_labeller && !only_oracle && !oracle.empty())
      c.why += StrCat("; oracle (UPPER BOUND): ", VerdictName(rule(oracle).verdict));
    out->claims.push_back(std::move(c));
  };
  add(
      "4.2.1, Fig. 4.8", "3D methods are able to detect smaller objects (like coffee mugs)",
      "Fig. 4.8, no number", "table_4_map_summary", "",
      [](const auto& js) { return RecallBy(js, true); }, true);
  add(
      "4.2.1, Fig. 4.8",
      "2D segmentation methods are better to identify larger objects (like the table ...)",
      "Fig. 4.8, no number", "table_4_map_quality", "",
      [](const auto& js) { return RecallBy(js, false); }, true);
  add("4.2.1", "YOLO produces fewer false positives than the other methods", "no number",
      "table_4_map_summary", "", FalsePositives, true);
  add("4.2.1", "While classifying a cluster imaging a table, the assigned label is \"laptop\"",
      "no number (3D methods)", "table_4_confusion", "", TableAsLaptop, true);
  add("4.2.1, Table 4.2", "# Subimages per frame", "SW 49.00, YOLO 5.80, RGS 14.66, CPC 38.79",
      "table_4_2_subimages", "; detector: STAND-IN", Subimages, false);
  add("4.2.1, Table 4.2",
      "The methods that produce fewer clusters require less classification time",
      "same order (Table 4.2)", "table_4_2_segmentation_times", "", PredictionVsSubimages, false);
  add("4.2.1, Table 4.2",
      "The segmentation itself might be too expensive ... This is the case of RGS",
      "RGS 386x, CPC 33x the sliding window", "table_4_2_segmentation_times", "", SegmentationTimes,
      false);
  add("4.3", "[3D semantic maps] might present memory problems",
      "none; lists of object positions instead", "table_4_memory", "", Memory, true);
  add("4.3.4, Fig. 4.10",
      "Sliding window fails to identify some of the smaller objects ..., while YOLO is most "
      "robust",
      "Fig. 4.10, no number", "table_4_localisation", window, SmallInLists, true);
  add("4.3.4, Fig. 4.10", "The objects in the later rooms should have a higher probability",
      "Fig. 4.10, no number", "table_4_localisation", window, LaterRooms, true);
}

namespace {

// Panel order of Figs. 4.8 and 4.10: the thesis's (sliding window, YOLO, RGS, CPC).
int ThesisOrder(const std::string& seg) {
  if (seg == "sliding_window") return 0;
  if (seg == "detector") return 1;
  if (seg == "region_growing") return 2;
  return 3;
}

}  // namespace

// One figure per labeller and thesis figure, one panel per segmenter in the thesis's order (Fig.
// 4.8: sliding window, YOLO, RGS, CPC from top to bottom; Fig. 4.10: the ground truth on top), on
// the same axes in every panel (the home's extent), one colour per class.
void Plots(const std::vector<Job>& jobs, AggregateOutput* out) {
  std::vector<const Job*> sorted;
  for (const Job& j : jobs) sorted.push_back(&j);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Job* a, const Job* b) {
    return ThesisOrder(a->seg) < ThesisOrder(b->seg);
  });
  // The home's extent: every map point and object of the run, to half metres.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  const auto extend = [&](double x, double y) {
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const Job* j : sorted) {
    for (const json& e : j->r->at("topdown")) extend(e[0].get<double>(), e[1].get<double>());
    for (const json& t : j->r->at("truth_objects")) extend(t[1].get<double>(), t[2].get<double>());
  }
  std::set<std::string> labellers;
  for (const Job* j : sorted) labellers.insert(j->lab);
  for (const std::string& lab : labellers) {
    const std::string tag = StrCat(lab, lab == "oracle" ? " (UPPER BOUND)" : "", ", SYNTHETIC");
    Plot map, pos;
    map.name = StrCat("figure_4_8_topdown_", lab);
    map.title = StrCat("Fig. 4.8: class map (Eq. 4.3), ", tag);
    pos.name = StrCat("figure_4_10_positions_", lab);
    pos.title = StrCat("Fig. 4.10: lists (circles), truth (squares), ", tag);
    for (Plot* p : {&map, &pos}) {
      p->xlabel = "x (m)";
      p->ylabel = "y (m)";
      p->panel_columns = 1;
      if (x0 <= x1)
        p->xmin = std::floor(2 * x0) / 2, p->xmax = std::ceil(2 * x1) / 2,
        p->ymin = std::floor(2 * y0) / 2, p->ymax = std::ceil(2 * y1) / 2;
    }
    bool truth_panel = false;
    for (const Job* j : sorted) {
      if (j->lab != lab) continue;
      const std::string panel = Short(j->seg);
      // Fig. 4.8: the highest labelled object bin per column, by class; the objects' centroids.
      std::map<int, PlotSeries> by_class;
      for (const json& e : j->r->at("topdown")) {
        PlotSeries& ps = by_class[e[2].get<int>()];
        ps.x.push_back(e[0].get<double>());
        ps.y.push_back(e[1].get<double>());
      }
      for (auto& [c, ps] : by_class) {
        ps.label = sem::ClassName(c);
        ps.style = "points";
        ps.panel = panel;
        map.series.push_back(std::move(ps));
      }
      PlotSeries centres;
      centres.label = "object centroid (truth)";
      centres.color_key = "thesis";  // black
      centres.style = "points";
      centres.dash = 2;  // triangles
      centres.panel = panel;
      for (const json& t : j->r->at("truth_objects"))
        centres.x.push_back(t[1].get<double>()), centres.y.push_back(t[2].get<double>());
      if (!centres.x.empty()) map.series.push_back(std::move(centres));
      // Fig. 4.10: the tracked classes' list entries, and their true positions.
      std::set<int> tracked;
      std::vector<PlotSeries> lists;
      for (const json& e : j->r->at("lists")) {
        if (e.at("phase") != "tour") continue;
        const int c = e.at("cls").get<int>();
        tracked.insert(c);
        PlotSeries ps;
        ps.label = StrCat(sem::ClassName(c), " (list)");
        ps.color_key = sem::ClassName(c);
        ps.style = "points";
        ps.panel = panel;
        for (const json& p4 : e.at("positions"))
          ps.x.push_back(p4[0].get<double>()), ps.y.push_back(p4[1].get<double>());
        if (!ps.x.empty()) lists.push_back(std::move(ps));
      }
      std::vector<PlotSeries> truth;
      for (int c : tracked) {
        PlotSeries ps;
        ps.label = StrCat(sem::ClassName(c), " (truth)");
        ps.color_key = sem::ClassName(c);
        ps.style = "points";
        ps.dash = 1;  // squares
        for (const json& t : j->r->at("truth_objects"))
          if (t[0].get<int>() == c)
            ps.x.push_back(t[1].get<double>()), ps.y.push_back(t[2].get<double>());
        if (!ps.x.empty()) truth.push_back(std::move(ps));
      }
      if (!truth_panel) {  // the thesis's top panel: the ground truth alone
        for (PlotSeries ps : truth) {
          ps.panel = "ground truth";
          pos.series.push_back(std::move(ps));
        }
        truth_panel = true;
      }
      for (PlotSeries& ps : lists) pos.series.push_back(std::move(ps));
      for (PlotSeries& ps : truth) {
        ps.panel = panel;
        pos.series.push_back(std::move(ps));
      }
    }
    if (!map.series.empty()) out->plots.push_back(std::move(map));
    if (!pos.series.empty()) out->plots.push_back(std::move(pos));
  }
}

}  // namespace hribench::exp::ch4
