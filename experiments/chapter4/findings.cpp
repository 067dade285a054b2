// The thesis's statements of Chapter 4 checked on our runs (held / not held), and the figures.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/semantic/classes.h"
#include "core/util/error.h"
#include "experiments/chapter4/tables_internal.h"

namespace hribench::exp::ch4 {
namespace {

namespace sem = hribench::semantic;
using json = nlohmann::json;

const json* MapOf(const Job& j, const char* rule, const char* phase) {
  for (const json& m : j.r->at("maps"))
    if (m.at("rule") == rule && m.at("phase") == phase) return &m;
  return nullptr;
}

double Recall(const json& m, std::initializer_list<int> classes) {
  double tp = 0, gt = 0;
  for (int c : classes) tp += m.at("tp")[c].get<double>(), gt += m.at("gt")[c].get<double>();
  return Ratio(tp, gt);
}

bool Is3d(const std::string& s) { return s == "region_growing" || s == "cpc"; }
const char* Held(bool h) { return h ? "**held**" : "**not held**"; }

}  // namespace

void Findings(const std::vector<Job>& jobs, AggregateOutput* out) {
  out->findings.push_back(
      "**All Chapter 4 results are on a SYNTHETIC home**; the detector is a STAND-IN for YOLO and "
      "the oracle an UPPER BOUND (rows labelled 'oracle' are never the system's numbers). "
      "Statements below use the Eq. 4.3 map after the first tour.");
  std::set<std::string> labellers;
  for (const Job& j : jobs) labellers.insert(j.lab);
  const int mug = 0, bottle = 1, table = static_cast<int>(sem::SemanticClass::kTable),
            couch = static_cast<int>(sem::SemanticClass::kCouch),
            laptop = static_cast<int>(sem::SemanticClass::kLaptop);
  for (const std::string& lab : labellers) {
    std::vector<const Job*> js;
    for (const Job& j : jobs)
      if (j.lab == lab && MapOf(j, "thesis", "tour")) js.push_back(&j);
    if (js.size() < 2) continue;
    const std::string tag = StrCat(" [labeller ", lab, lab == "oracle" ? ", UPPER BOUND" : "", "]");
    // 1. 3D segmenters find more of the small objects; 2D ones the larger.
    double s3 = 0, s2 = 0, l3 = 0, l2 = 0;
    int n3 = 0, n2 = 0;
    std::string detail;
    for (const Job* j : js) {
      const json& m = *MapOf(*j, "thesis", "tour");
      const double small = Recall(m, {mug, bottle}), large = Recall(m, {table, couch});
      detail += StrCat(" ", j->seg, " ", FormatReal(small, 3), "/", FormatReal(large, 3), ";");
      if (Is3d(j->seg))
        s3 += small, l3 += large, ++n3;
      else
        s2 += small, l2 += large, ++n2;
    }
    if (n3 && n2) {
      out->findings.push_back(StrCat(
          "\"3D methods detect smaller objects (coffee mugs), 2D methods larger ones (table, "
          "couch)\"",
          tag, ": voxel recall small (mug+bottle) / large (table+couch):", detail, " mean 3D ",
          FormatReal(s3 / n3, 3), "/", FormatReal(l3 / n3, 3), " vs 2D ", FormatReal(s2 / n2, 3),
          "/", FormatReal(l2 / n2, 3), ". Small objects: ", Held(s3 / n3 > s2 / n2),
          "; larger objects: ", Held(l2 / n2 > l3 / n3), "."));
    }
    // 2. The detector gives the fewest false voxels.
    const Job* det = nullptr;
    std::string fv;
    int64_t min_other = -1;
    for (const Job* j : js) {
      const int64_t f = MapOf(*j, "thesis", "tour")->at("false_object_voxels").get<int64_t>();
      fv += StrCat(" ", j->seg, " ", f, ";");
      if (j->seg == "detector")
        det = j;
      else if (min_other < 0 || f < min_other)
        min_other = f;
    }
    if (det && min_other >= 0) {
      const int64_t f = MapOf(*det, "thesis", "tour")->at("false_object_voxels").get<int64_t>();
      out->findings.push_back(
          StrCat("\"YOLO produces fewer false positives than the other "
                 "methods\" (detector stand-in)",
                 tag, ": false object voxels", fv, " ", Held(f < min_other), "."));
    }
    // 3. Tables labelled as laptops by the 3D methods.
    for (const Job* j : js) {
      if (!Is3d(j->seg)) continue;
      const json& conf = MapOf(*j, "thesis", "tour")->at("confusion");
      int worst = -1;
      int64_t worst_n = 0, total = 0;
      for (int p = 0; p < sem::kNumClasses; ++p) {
        if (p == table || p == static_cast<int>(sem::SemanticClass::kOther)) continue;
        const int64_t n = conf[table][p].get<int64_t>();
        total += n;
        if (n > worst_n) worst_n = n, worst = p;
      }
      out->findings.push_back(
          StrCat("\"A cluster imaging a table is labelled laptop\" (", j->seg, ")", tag,
                 ": table voxels "
                 "labelled laptop ",
                 conf[table][laptop].get<int64_t>(), " of ", total,
                 " labelled as another object class (most frequent: ",
                 worst < 0 ? "none" : sem::ClassName(worst), "); ", Held(worst == laptop), "."));
    }
    // 4. Later-visited rooms get higher probability; 5. small objects in the lists.
    for (const Job* j : js) {
      int hi = 0, lo = 0, small_missing = 0, small_inst = 0;
      for (const json& e : j->r->at("lists")) {
        if (e.at("phase") != "tour") continue;
        hi += e.at("later_higher").get<int>();
        lo += e.at("later_lower").get<int>();
        const int c = e.at("cls").get<int>();
        if (c == mug || c == bottle)
          small_missing += e.at("not_in_list").get<int>(),
              small_inst += e.at("instances").get<int>();
      }
      out->findings.push_back(StrCat(
          "\"Objects in the later rooms have a higher probability\" (", j->seg, ")", tag,
          ": instance pairs in rooms with different last visits, later room more probable in ", hi,
          ", less in ", lo, "; ",
          hi + lo == 0 ? "**not testable** (no such pair in the lists)" : Held(hi > lo),
          ". Small objects (mugs, bottles) missing from the lists: ", small_missing, " of ",
          small_inst, "."));
    }
  }
  // Sub-images, times and memory.
  std::string sub, times, mem;
  std::map<std::string, double> seg_s;
  for (const Job& j : jobs) {
    if (j.lab != jobs.front().lab) continue;
    sub += StrCat(" ", j.seg, " ", FormatReal(Num(*j.r, "subimages_per_frame"), 2), ";");
    seg_s[j.seg] = Num(j.r->at("timing"), "segment_s");
    const json& m = j.r->at("memory");
    if (mem.empty())
      mem = StrCat(
          "Memory: the full per-class grid (", m.at("bins").get<int64_t>(),
          " bins, 8 classes) holds ", m.at("map_bytes").get<int64_t>(), " B measured (",
          m.at("map_bytes_1000_labels").get<int64_t>(), " B computed for 1000 labels) vs ",
          m.at("lifelong_bytes").get<int64_t>(), " B of lifelong lists (", j.seg,
          ", measured): the thesis's memory argument (4.3) ",
          Held(m.at("map_bytes").get<double>() > 100 * m.at("lifelong_bytes").get<double>()),
          " by a factor ",
          FormatReal(Ratio(m.at("map_bytes").get<double>(), m.at("lifelong_bytes").get<double>()),
                     0),
          ".");
  }
  out->findings.push_back(
      StrCat("Sub-images per frame (thesis: 49 / 5.80 / 14.66 / 38.79 for "
             "sliding window / YOLO / RGS / CPC):",
             sub));
  if (seg_s.count("sliding_window") && seg_s["sliding_window"] > 0) {
    for (const char* s : {"region_growing", "cpc", "detector"})
      if (seg_s.count(s))
        times += StrCat(" ", s, " ", FormatReal(seg_s[s] / seg_s["sliding_window"], 1), "x;");
    out->findings.push_back(
        StrCat("Segmentation time / sliding window's, measured on this machine "
               "(thesis: RGS 386x, CPC 33x; timing, not golden):",
               times));
  }
  if (!mem.empty()) out->findings.push_back(mem);
}

void Plots(const std::vector<Job>& jobs, AggregateOutput* out) {
  for (const Job& j : jobs) {
    Plot p;
    p.name = StrCat("figure_4_8_topdown_", j.seg, "_", j.lab);
    p.title = StrCat("Top-down class map (Eq. 4.3), ", j.seg, ", ", j.lab,
                     j.lab == "oracle" ? " (UPPER BOUND)" : "", ", SYNTHETIC home");
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    std::map<int, PlotSeries> series;
    for (const json& e : j.r->at("topdown")) {
      PlotSeries& s = series[e[2].get<int>()];
      s.label = sem::ClassName(e[2].get<int>());
      s.style = "points";
      s.x.push_back(e[0].get<double>());
      s.y.push_back(e[1].get<double>());
    }
    for (auto& [c, s] : series) p.series.push_back(std::move(s));
    if (!p.series.empty()) out->plots.push_back(std::move(p));
    Plot q;
    q.name = StrCat("figure_4_10_positions_", j.seg, "_", j.lab);
    q.title = StrCat("Lifelong lists after the tour vs ground truth, ", j.seg, ", ", j.lab,
                     j.lab == "oracle" ? " (UPPER BOUND)" : "", ", SYNTHETIC home");
    q.xlabel = "x (m)";
    q.ylabel = "y (m)";
    std::set<int> tracked;
    for (const json& e : j.r->at("lists")) {
      if (e.at("phase") != "tour") continue;
      const int c = e.at("cls").get<int>();
      tracked.insert(c);
      PlotSeries s;
      s.label = StrCat(sem::ClassName(c), " (list)");
      s.style = "points";
      for (const json& p4 : e.at("positions"))
        s.x.push_back(p4[0].get<double>()), s.y.push_back(p4[1].get<double>());
      if (!s.x.empty()) q.series.push_back(std::move(s));
    }
    for (int c : tracked) {
      PlotSeries s;
      s.label = StrCat(sem::ClassName(c), " (truth)");
      s.style = "points";
      for (const json& t : j.r->at("truth_objects"))
        if (t[0].get<int>() == c)
          s.x.push_back(t[1].get<double>()), s.y.push_back(t[2].get<double>());
      q.series.push_back(std::move(s));
    }
    out->plots.push_back(std::move(q));
  }
}

}  // namespace hribench::exp::ch4
