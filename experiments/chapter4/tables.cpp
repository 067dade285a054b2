// Tables of the chapter4 experiment; Aggregate adds the claims and plots (findings.cpp).
#include "experiments/chapter4/tables.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/semantic/classes.h"
#include "core/util/error.h"
#include "experiments/chapter4/tables_internal.h"

namespace hribench::exp::ch4 {
namespace {

namespace sem = hribench::semantic;
using json = nlohmann::json;

constexpr const char* kStandIns =
    "SYNTHETIC home (hribench's generator, not the thesis's recorded environment). 'detector' is a "
    "STAND-IN for YOLO (ground-truth boxes with seeded misses, jitter and false positives, "
    "labelled "
    "by the same labeller); 'oracle' is an UPPER BOUND (ground-truth class with seeded confusion), "
    "never the system's result; 'bow_svm' (dense SIFT + pyramid + exp-chi2 SVM trained on other "
    "synthetic homes) replaces the unavailable GoogLeNet.";

struct ThesisRow {
  const char* method;
  double seg, pred, total, sub;
};
// Table 4.2 (YOLO's segmentation and prediction are one step: segmentation blank).
const ThesisRow* Thesis(const std::string& segmenter) {
  static const ThesisRow rows[] = {{"Sliding window", 0.015, 0.341, 0.374, 49.00},
                                   {"YOLO", std::nan(""), 0.138, 0.138, 5.80},
                                   {"RGS", 5.791, 0.106, 5.908, 14.66},
                                   {"CPC", 0.499, 0.267, 0.781, 38.79}};
  if (segmenter == "sliding_window") return &rows[0];
  if (segmenter == "detector") return &rows[1];
  if (segmenter == "region_growing") return &rows[2];
  if (segmenter == "cpc") return &rows[3];
  return nullptr;
}

void SegmentationTables(const std::vector<Job>& jobs, AggregateOutput* out) {
  Table sub;
  sub.name = "table_4_2_subimages";
  sub.title = "Sub-images per frame by segmenter beside Table 4.2's (SYNTHETIC home)";
  sub.notes = StrCat(kStandIns, " Target: within 30% of the thesis's count.");
  sub.thesis_reference = "table_4_2_segmentation_times";
  sub.columns = {{"segmenter", "Segmenter", 0, ""},
                 {"labeller", "Labeller", 0, ""},
                 {"frames", "Frames", 0, ""},
                 {"subimages_per_frame", "# Sub-images", 2, ""},
                 {"thesis_subimages", "# Sub-images (thesis)", 2, ""},
                 {"relative_diff", "Difference", 1, "%"},
                 {"within_30", "Within 30%", 0, ""}};
  Table tim;
  tim.name = "table_4_2_segmentation_times";
  tim.timing = true;
  tim.title =
      "Table 4.2: segmentation and prediction time per frame (s), measured on this machine "
      "(SYNTHETIC home), beside the thesis's";
  tim.notes =
      StrCat(kStandIns,
             " prediction = our labeller's time. cnn_thesis_s = the thesis's per-sub-image "
             "CNN time (its prediction / sub-images) x our sub-images: THE THESIS'S NUMBER, "
             "not measured here. The detector stand-in's 'segmentation' reads ground-truth "
             "masks: its time says nothing about YOLO. seg_ratio: segmentation time / the "
             "sliding window's in this run (thesis: RGS 386x, CPC 33x).");
  tim.thesis_reference = "table_4_2_segmentation_times";
  tim.columns = {{"segmenter", "Segmenter", 0, ""},
                 {"labeller", "Labeller", 0, ""},
                 {"segmentation_s", "Segmentation", 4, "s"},
                 {"prediction_s", "Prediction (ours)", 4, "s"},
                 {"total_s", "Total", 4, "s"},
                 {"per_subimage_ms", "Per sub-image", 3, "ms"},
                 {"cnn_thesis_s", "CNN prediction (thesis rate)", 3, "s"},
                 {"render_s", "Render (not in total)", 4, "s"},
                 {"seg_ratio", "Seg. / sliding window", 1, "x"},
                 {"thesis_segmentation_s", "Segmentation (thesis)", 3, "s"},
                 {"thesis_prediction_s", "Prediction (thesis)", 3, "s"},
                 {"thesis_seg_ratio", "Seg. ratio (thesis)", 1, "x"}};
  std::map<std::string, double> sw_seg;
  for (const Job& j : jobs)
    if (j.seg == "sliding_window") sw_seg[j.lab] = Num(j.r->at("timing"), "segment_s");
  for (const Job& j : jobs) {
    const ThesisRow* th = Thesis(j.seg);
    const json& t = j.r->at("timing");
    const double spf = Num(*j.r, "subimages_per_frame");
    const double diff = 100.0 * (spf - th->sub) / th->sub;
    sub.AddRow({Cell(j.seg), Cell(j.lab), Cell(j.r->at("frames").get<int64_t>()), Cell(spf),
                Cell(th->sub), Cell(diff), Cell(std::fabs(diff) <= 30 ? "yes" : "no")});
    const double seg = Num(t, "segment_s"), pred = Num(t, "predict_s");
    const double sw = sw_seg.count(j.lab) ? sw_seg[j.lab] : std::nan("");
    tim.AddRow({Cell(j.seg), Cell(j.lab), Cell(seg), Cell(pred), Cell(seg + pred),
                Cell(Num(t, "predict_per_subimage_ms")), Cell(th->pred / th->sub * spf),
                Cell(Num(t, "render_s")), Cell(Ratio(seg, sw)), Cell(th->seg), Cell(th->pred),
                Cell(Ratio(th->seg, 0.015))});
  }
  out->tables.push_back(sub);
  out->tables.push_back(tim);
}

void MapTables(const std::vector<Job>& jobs, AggregateOutput* out) {
  Table q;
  q.name = "table_4_map_quality";
  q.title =
      "Semantic map quality per class: voxel precision, recall, IoU against the ground truth "
      "(SYNTHETIC home)";
  q.notes =
      StrCat(kStandIns,
             " Ground truth: per bin, the class with most surface samples (free bins have "
             "none). Recall counts unobserved bins as misses. phase tour: after the 531-frame "
             "tour; revisit: after a second tour of the home with objects moved/removed, "
             "against the changed home.");
  q.columns = {{"segmenter", "Segmenter", 0, ""}, {"labeller", "Labeller", 0, ""},
               {"rule", "Update", 0, ""},         {"phase", "Phase", 0, ""},
               {"class", "Class", 0, ""},         {"gt_voxels", "GT voxels", 0, ""},
               {"predicted", "Predicted", 0, ""}, {"precision", "Precision", 4, ""},
               {"recall", "Recall", 4, ""},       {"iou", "IoU", 4, ""}};
  Table s;
  s.name = "table_4_map_summary";
  s.title = "Semantic map summary per segmenter, labeller and update rule (SYNTHETIC home)";
  s.notes = StrCat(kStandIns,
                   " mean_iou over the 7 object classes of Table 4.1 (not 'other'); "
                   "false_object_voxels: an object class where the truth is free or "
                   "other.");
  s.columns = {{"segmenter", "Segmenter", 0, ""},
               {"labeller", "Labeller", 0, ""},
               {"rule", "Update", 0, ""},
               {"phase", "Phase", 0, ""},
               {"observed", "Observed bins", 0, ""},
               {"mean_iou", "Mean IoU (objects)", 4, ""},
               {"small_recall", "Recall mug+bottle", 4, ""},
               {"false_object_voxels", "False object voxels", 0, ""}};
  Table c;
  c.name = "table_4_confusion";
  c.title =
      "Voxel confusion (rows: truth, columns: map label), Eq. 4.3 map after the tour "
      "(SYNTHETIC home)";
  c.notes = StrCat(kStandIns, " 'free': bins without surface; 'unobserved': never updated.");
  c.columns = {{"segmenter", "Segmenter", 0, ""},
               {"labeller", "Labeller", 0, ""},
               {"truth", "Truth", 0, ""}};
  for (int k = 0; k < sem::kNumClasses; ++k) c.columns.push_back({sem::ClassName(k), "", 0, ""});
  c.columns.push_back({"unobserved", "", 0, ""});
  for (const Job& j : jobs) {
    for (const json& m : j.r->at("maps")) {
      const std::string rule = m.at("rule"), phase = m.at("phase");
      double iou_sum = 0, small_tp = 0, small_gt = 0;
      for (int k = 0; k < sem::kNumClasses; ++k) {
        const double tp = m.at("tp")[k].get<double>(), fp = m.at("fp")[k].get<double>(),
                     fn = m.at("fn")[k].get<double>();
        const double prec = Ratio(tp, tp + fp), rec = Ratio(tp, tp + fn),
                     iou = Ratio(tp, tp + fp + fn);
        q.AddRow({Cell(j.seg), Cell(j.lab), Cell(rule), Cell(phase), Cell(sem::ClassName(k)),
                  Cell(m.at("gt")[k].get<int64_t>()), Cell(m.at("predicted")[k].get<int64_t>()),
                  Cell(prec), Cell(rec), Cell(iou)});
        if (k != static_cast<int>(sem::SemanticClass::kOther)) iou_sum += std::isnan(iou) ? 0 : iou;
        if (k == 0 || k == 1) small_tp += tp, small_gt += m.at("gt")[k].get<double>();
      }
      s.AddRow({Cell(j.seg), Cell(j.lab), Cell(rule), Cell(phase),
                Cell(m.at("observed").get<int64_t>()), Cell(iou_sum / (sem::kNumClasses - 1)),
                Cell(Ratio(small_tp, small_gt)), Cell(m.at("false_object_voxels").get<int64_t>())});
      if (rule != "thesis" || phase != "tour") continue;
      const json& conf = m.at("confusion");
      for (int g = 0; g <= sem::kNumClasses; ++g) {
        std::vector<Cell> row = {Cell(j.seg), Cell(j.lab),
                                 Cell(g < sem::kNumClasses ? sem::ClassName(g) : "free")};
        for (int p = 0; p <= sem::kNumClasses; ++p) row.push_back(Cell(conf[g][p].get<int64_t>()));
        c.AddRow(row);
      }
    }
  }
  out->tables.push_back(q);
  out->tables.push_back(s);
  out->tables.push_back(c);
}

void LocalisationTables(const std::vector<Job>& jobs, AggregateOutput* out) {
  Table l;
  l.name = "table_4_localisation";
  l.title =
      "Lifelong localisation (Eqs. 4.4-4.8) per tracked class: top-1 position error and rank "
      "of the true places (SYNTHETIC home)";
  l.notes = StrCat(kStandIns,
                   " top1_error: most probable entry to the nearest present instance "
                   "(m; empty list: blank). mean_rank over the instances with an entry "
                   "within params.search.found_radius; later_higher/lower: instance "
                   "pairs whose later-visited room's entry is more/less probable.");
  l.columns = {{"segmenter", "Segmenter", 0, ""},
               {"labeller", "Labeller", 0, ""},
               {"phase", "Phase", 0, ""},
               {"class", "Class", 0, ""},
               {"instances", "Instances", 0, ""},
               {"entries", "Entries", 0, ""},
               {"top1_error_m", "Top-1 error", 3, "m"},
               {"mean_rank", "Mean rank", 2, ""},
               {"not_in_list", "Not in list", 0, ""},
               {"later_higher", "Later higher", 0, ""},
               {"later_lower", "Later lower", 0, ""}};
  Table a;
  a.name = "table_4_active_search";
  a.title =
      "Active search (4.3.3): places visited until the object is found, seeded trials "
      "(SYNTHETIC home)";
  a.notes = StrCat(kStandIns,
                   " Trials after the tour: the target object stays (static), is moved "
                   "to another surface or removed; the robot visits the list's places "
                   "by probability, a miss zeroes the place (Eq. 4.8). Found = a present "
                   "object of the class within found_radius of a visited place (checked "
                   "on the ground truth); not found = the list is exhausted and the "
                   "robot would fall back to a passive search.");
  a.columns = {{"segmenter", "Segmenter", 0, ""},
               {"labeller", "Labeller", 0, ""},
               {"kind", "Trial", 0, ""},
               {"trials", "Trials", 0, ""},
               {"found", "Found", 4, ""},
               {"mean_visits", "Places visited", 2, ""},
               {"mean_visits_found", "Visited when found", 2, ""},
               {"mean_list", "List size", 2, ""}};
  Table mem;
  mem.name = "table_4_memory";
  mem.title = "Memory of the full per-class grid vs the lifelong lists (bytes)";
  mem.notes = StrCat(kStandIns,
                     " map_bytes and lifelong_bytes are measured on the containers "
                     "(capacity); map_bytes_1000 is COMPUTED for the thesis's 1000 "
                     "ImageNet labels on the same grid.");
  mem.columns = {{"segmenter", "Segmenter", 0, ""},
                 {"labeller", "Labeller", 0, ""},
                 {"bins", "Bins", 0, ""},
                 {"map_bytes", "Map (8 classes)", 0, "B"},
                 {"map_bytes_1000", "Map (1000 labels, computed)", 0, "B"},
                 {"lifelong_bytes", "Lifelong lists", 0, "B"},
                 {"ratio", "Map / lists", 0, "x"}};
  const char* kinds[] = {"static", "moved", "removed"};
  for (const Job& j : jobs) {
    for (const json& e : j.r->at("lists")) {
      const double err = Num(e, "top1_error");
      l.AddRow({Cell(j.seg), Cell(j.lab), Cell(e.at("phase").get<std::string>()),
                Cell(sem::ClassName(e.at("cls").get<int>())),
                Cell(e.at("instances").get<int64_t>()), Cell(e.at("entries").get<int64_t>()),
                err < 0 ? Cell::Empty() : Cell(err),
                Num(e, "mean_rank") > 0 ? Cell(Num(e, "mean_rank")) : Cell::Empty(),
                Cell(e.at("not_in_list").get<int64_t>()), Cell(e.at("later_higher").get<int64_t>()),
                Cell(e.at("later_lower").get<int64_t>())});
    }
    for (int k = 0; k < 3; ++k) {
      int n = 0, found = 0;
      double visits = 0, visits_found = 0, list = 0;
      for (const json& t : j.r->at("trials")) {
        if (t[0].get<int>() != k) continue;
        ++n;
        found += t[2].get<bool>();
        visits += t[3].get<double>();
        if (t[2].get<bool>()) visits_found += t[3].get<double>();
        list += t[4].get<double>();
      }
      if (n == 0) continue;
      a.AddRow({Cell(j.seg), Cell(j.lab), Cell(kinds[k]), Cell(n),
                Cell(static_cast<double>(found) / n), Cell(visits / n),
                found ? Cell(visits_found / found) : Cell::Empty(), Cell(list / n)});
    }
    const json& m = j.r->at("memory");
    const double mb = m.at("map_bytes").get<double>(), lb = m.at("lifelong_bytes").get<double>();
    mem.AddRow({Cell(j.seg), Cell(j.lab), Cell(m.at("bins").get<int64_t>()),
                Cell(m.at("map_bytes").get<int64_t>()),
                Cell(m.at("map_bytes_1000_labels").get<int64_t>()),
                Cell(m.at("lifelong_bytes").get<int64_t>()), Cell(Ratio(mb, lb))});
  }
  out->tables.push_back(l);
  out->tables.push_back(a);
  out->tables.push_back(mem);
}

void UpdateTimeTable(const std::vector<Job>& jobs, AggregateOutput* out) {
  Table t;
  t.name = "table_4_update_times";
  t.timing = true;
  t.title =
      "Map and lifelong update time per frame (ms), measured on this machine, as ratios to "
      "Eq. 4.3's (SYNTHETIC home)";
  t.notes = kStandIns;
  t.columns = {{"segmenter", "Segmenter", 0, ""},
               {"labeller", "Labeller", 0, ""},
               {"thesis_ms", "Eq. 4.3", 4, "ms"},
               {"log_odds_ms", "Log-odds", 4, "ms"},
               {"counting_ms", "Counting", 4, "ms"},
               {"log_odds_ratio", "Log-odds / Eq. 4.3", 2, "x"},
               {"counting_ratio", "Counting / Eq. 4.3", 2, "x"},
               {"lifelong_ms", "Lifelong", 4, "ms"},
               {"lifelong_ratio", "Lifelong / Eq. 4.3", 4, "x"}};
  for (const Job& j : jobs) {
    const json& m = j.r->at("timing");
    const double th = Num(m, "map_ms_per_frame_thesis"), lo = Num(m, "map_ms_per_frame_log_odds"),
                 co = Num(m, "map_ms_per_frame_counting"), ll = Num(m, "lifelong_ms_per_frame");
    t.AddRow({Cell(j.seg), Cell(j.lab), Cell(th), Cell(lo), Cell(co), Cell(Ratio(lo, th)),
              Cell(Ratio(co, th)), Cell(ll), Cell(Ratio(ll, th))});
  }
  out->tables.push_back(t);
}

}  // namespace

AggregateOutput Aggregate(const std::vector<JobOutcome>& outcomes) {
  AggregateOutput out;
  std::vector<Job> jobs;
  int failed = 0;
  for (const auto& o : outcomes) {
    if (!o.ok) {
      ++failed;
      continue;
    }
    jobs.push_back({o.result.at("segmenter"), o.result.at("labeller"), &o.result, &o.params});
  }
  SegmentationTables(jobs, &out);
  MapTables(jobs, &out);
  LocalisationTables(jobs, &out);
  UpdateTimeTable(jobs, &out);
  Claims(jobs, &out);
  Plots(jobs, &out);
  if (failed) out.findings.push_back(StrCat(failed, " job(s) failed; see the run log."));
  return out;
}

}  // namespace hribench::exp::ch4
