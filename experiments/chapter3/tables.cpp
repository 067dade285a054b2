#include "experiments/chapter3/tables.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "core/util/error.h"
#include "experiments/chapter3/select_command.h"
#include "experiments/harness/home.h"
#include "experiments/harness/outputs.h"

namespace hribench::exp::ch3 {
namespace {

Column Col(const std::string& n, int prec = 2, const std::string& unit = "") {
  return Column{n, "", prec, unit};
}
const std::string& Thesis() {
  static const std::string ref = ReferenceDir() + "/";
  return ref;
}
const char* const kKinds[3] = {"visual_visual", "depth_depth", "depth_visual"};

// The selected descriptors by id ("D1", "V2", ...), in id order.
using ById = std::map<std::string, const DescriptorResult*>;
ById SelectedById(const Chapter3Result& r) {
  ById by_id;
  for (const auto& s : r.selected) by_id[s.id] = &r.descriptors[s.descriptor];
  return by_id;
}

Table Table33(const Chapter3Result& r) {
  Table t;
  t.name = "table_3_3_descriptor_cv_accuracy";
  t.title = "Table 3.3: 10-fold block cross-validation accuracy (%) of the 42 descriptors";
  t.thesis_reference = "table_3_3_descriptor_cv_accuracy";
  t.columns = {Col("division", 0),        Col("level", 0),    Col("dictionary_size", 0),
               Col("descriptor_size", 0), Col("visual_mean"), Col("visual_std"),
               Col("depth_mean"),         Col("depth_std")};
  auto find = [&](const std::string& mod, int dsz, int lev,
                  const std::string& div) -> const DescriptorResult* {
    for (const auto& d : r.descriptors)
      if (d.modality == mod && d.dictionary_size == dsz && d.level == lev && d.division == div)
        return &d;
    return nullptr;
  };
  for (const std::string div : {"X", "Y", "none", "XY"})
    for (int lev : {0, 1, 2})
      for (const auto& d : r.descriptors) {
        if (d.modality != "visual" || d.division != div || d.level != lev) continue;
        const DescriptorResult* dd = find("depth", d.dictionary_size, lev, div);
        t.AddRow({div, lev, d.dictionary_size, d.size, d.cv_mean, d.cv_std,
                  dd ? Cell(dd->cv_mean) : Cell::Empty(), dd ? Cell(dd->cv_std) : Cell::Empty()});
      }
  return t;
}

Table Table34(const Chapter3Result& r) {
  Table t;
  t.name = "table_3_4_selected_descriptors";
  t.title =
      "Table 3.4: descriptors kept by the selection rule (Eq. 3.4, Algorithm 1, prose reading)";
  t.thesis_reference = "table_3_4_selected_descriptors";
  t.columns = {Col("id", 0),       Col("modality", 0),      Col("dictionary_size", 0),
               Col("level", 0),    Col("division", 0),      Col("descriptor_size", 0),
               Col("interval", 0), Col("cv_accuracy_mean"), Col("cv_accuracy_std"),
               Col("weight", 4)};
  for (const auto& s : r.selected) {
    const DescriptorResult& d = r.descriptors[s.descriptor];
    t.AddRow({s.id, d.modality, d.dictionary_size, d.level, d.division, d.size, s.interval,
              d.cv_mean, d.cv_std, s.weight});
  }
  return t;
}

// How often a combination beats both its parents (the thesis's claim under Tables 3.5, 3.6).
struct BeatCounts {
  int beats[2][2] = {{0, 0}, {0, 0}};  // [clc/dlc][same/different sources]
  int any[2] = {0, 0};                 // [clc/dlc]
  int total = 0;                       // (combination, test sequence) cases
};

// Table 3.5 (same = true: same-source pairs) or 3.6 (depth + visual pairs).
Table CombinationTable(const Chapter3Result& r, bool same, BeatCounts* n) {
  Table t;
  t.name = same ? "table_3_5_same_source_combinations" : "table_3_6_different_source_combinations";
  t.thesis_reference = t.name;
  t.title = same ? "Table 3.5: same-source combinations, accuracy (%) on the test sequences"
                 : "Table 3.6: depth + visual combinations, accuracy (%) on the test sequences";
  t.columns = {Col("parent_a", 0), Col("parent_b", 0), Col("size_a", 0), Col("size_b", 0)};
  for (const auto& name : r.tests)
    for (const std::string c : {"a", "b", "clc", "dlc"}) t.columns.push_back(Col(name + "_" + c));
  for (const auto& name : r.tests) {
    t.columns.push_back(Col(name + "_clc_beats_both", 0));
    t.columns.push_back(Col(name + "_dlc_beats_both", 0));
  }
  for (const auto& c : r.combinations) {
    if ((c.kind != "depth_visual") != same) continue;
    std::vector<Cell> row = {c.a, c.b, c.size_a, c.size_b};
    std::vector<Cell> marks;
    for (const CombinationTest& e : c.test) {
      for (double v : {e.a, e.b, e.clc, e.dlc}) row.push_back(v);
      const double best = std::max(e.a, e.b);
      const bool bc = e.clc > best, bd = e.dlc > best;
      marks.push_back(bc ? 1 : 0);
      marks.push_back(bd ? 1 : 0);
      n->beats[0][same ? 0 : 1] += bc;
      n->beats[1][same ? 0 : 1] += bd;
      n->any[0] += bc;
      n->any[1] += bd;
      ++n->total;
    }
    row.insert(row.end(), marks.begin(), marks.end());
    t.AddRow(row);
  }
  return t;
}

std::string BeatsFinding(const BeatCounts& n) {
  return StrCat("DLC beats both parents in ", n.any[1], " of ", n.total,
                " (combination, test sequence) cases (thesis: 107 of 110); CLC in ", n.any[0],
                " of ", n.total, ". Same source: DLC ", n.beats[1][0], ", CLC ", n.beats[0][0],
                "; different sources: DLC ", n.beats[1][1], ", CLC ", n.beats[0][1], ".");
}

Table Table37And38(const Chapter3Result& r, const ById& by_id) {
  Table t;
  t.name = "table_3_7_3_8_best_results";
  t.thesis_reference = "table_3_7_3_8_best_results";
  t.title =
      "Tables 3.7 and 3.8: best single descriptors and best combinations per kind and test "
      "sequence";
  t.columns = {Col("kind", 0),     Col("test", 0),     Col("combination", 0),
               Col("parent_a", 0), Col("parent_b", 0), Col("accuracy")};
  for (const std::string mod : {"visual", "depth"})
    for (size_t ti = 0; ti < r.tests.size(); ++ti) {
      std::string best_id;
      double best = -1;
      for (const auto& [id, d] : by_id)
        if (d->modality == mod && d->test[ti].accuracy > best)
          best = d->test[ti].accuracy, best_id = id;
      if (!best_id.empty()) t.AddRow({"single_" + mod, r.tests[ti], "none", best_id, "", best});
    }
  for (const std::string kind : kKinds)
    for (size_t ti = 0; ti < r.tests.size(); ++ti)
      for (const bool dlc : {false, true}) {
        auto acc = [&](const CombinationResult& c) {
          return dlc ? c.test[ti].dlc : c.test[ti].clc;
        };
        const CombinationResult* best = nullptr;
        for (const auto& c : r.combinations)
          if (c.kind == kind && (!best || acc(c) > acc(*best))) best = &c;
        if (best) t.AddRow({kind, r.tests[ti], dlc ? "DLC" : "CLC", best->a, best->b, acc(*best)});
      }
  return t;
}

// PCA (Figs. 3.5, 3.6) as a table.
Table PcaTable(const Chapter3Result& r) {
  Table t;
  t.name = "figure_3_5_pca_accuracy";
  t.title = "PCA of the 42 concatenated descriptors: CV and test accuracy (%) by output dimension";
  t.columns = {Col("k", 0), Col("cv_mean"), Col("cv_std")};
  for (const auto& n : r.tests) t.columns.push_back(Col(n));
  for (const auto& p : r.pca) {
    std::vector<Cell> row = {p.k, p.cv_mean, p.cv_std};
    for (double a : p.test) row.push_back(a);
    t.AddRow(row);
  }
  return t;
}

// Fig. 3.8 data: ImageCLEF score on the first test sequence, best per kind.
Table Figure38Table(const Chapter3Result& r) {
  Table t;
  t.name = "figure_3_8_imageclef_scores";
  t.title = StrCat("ImageCLEF score on ", r.tests.empty() ? "" : r.tests[0],
                   " (+1 correct, -1 wrong, 0 unclassified): best per kind");
  t.columns = {Col("kind", 0),  Col("descriptor", 0),        Col("size", 0),
               Col("score", 0), Col("score_thresholded", 0), Col("unclassified", 0)};
  if (!r.tests.empty()) {
    for (const std::string mod : {"visual", "depth"}) {
      const DescriptorResult* best = nullptr;
      for (const auto& d : r.descriptors)
        if (d.modality == mod &&
            (!best || d.test[0].imageclef.score > best->test[0].imageclef.score))
          best = &d;
      if (best) {
        const ImageClefScores& sc = best->test[0].imageclef;
        t.AddRow({"single_" + mod, best->name, best->size, sc.score, sc.score_thresholded,
                  sc.unclassified});
      }
    }
    for (const std::string kind : kKinds) {
      const CombinationResult* best = nullptr;
      for (const auto& c : r.combinations)
        if (c.kind == kind &&
            (!best || c.test[0].dlc_imageclef.score > best->test[0].dlc_imageclef.score))
          best = &c;
      if (best) {
        const ImageClefScores& sc = best->test[0].dlc_imageclef;
        t.AddRow({"dlc_" + kind, best->a + "+" + best->b, best->size_a + best->size_b, sc.score,
                  sc.score_thresholded, sc.unclassified});
      }
    }
  }
  t.notes =
      "Thesis 3.1.7 compares the DLC descriptors with the top 4 submissions of task 1 of the Robot "
      "Vision "
      "challenge at ImageCLEF 2012 (test1, no temporal continuity): it would have ranked third "
      "with "
      "descriptors of size 110-800. The text names the four (CIII UTN FRC, 163,840-dimensional "
      "descriptors; "
      "NUDT, 3,584; UAIC 2012, 100 plus an ASIFT matching step; USUroom409, 1,800) but states none "
      "of their "
      "scores, which are only drawn in Fig. 3.8; the reference table beside this one "
      "(figure_3_8_imageclef2012_top4) lists what the text states, without scores. Our scores are "
      "on the synthetic test1, not the challenge's, so they are "
      "not comparable in absolute terms either.";
  t.thesis_reference = "figure_3_8_imageclef2012_top4";
  return t;
}

// The thesis's Tables 3.1 (seconds by phase and parameter) and 3.2 (seconds per frame by
// processors), as read from results/reference/thesis/.
struct ThesisTimes {
  std::map<std::pair<std::string, std::string>, double> phases;
  std::map<int, double> frames;
};
ThesisTimes ReadThesisTimes(std::vector<std::string>* findings) {
  ThesisTimes th;
  try {
    const Table a = ReadCsvTable(Thesis() + "table_3_1_phase_times.csv");
    for (size_t i = 0; i < a.rows.size(); ++i)
      th.phases[{a.Format(i, a.ColumnIndex("phase")), a.Format(i, a.ColumnIndex("parameter"))}] =
          a.rows[i][a.ColumnIndex("seconds")].real;
    const Table b = ReadCsvTable(Thesis() + "table_3_2_frame_times.csv");
    for (size_t i = 0; i < b.rows.size(); ++i)
      th.frames[static_cast<int>(b.rows[i][b.ColumnIndex("processors")].integer)] =
          b.rows[i][b.ColumnIndex("seconds_per_frame")].real;
  } catch (const Error& e) {
    findings->push_back(StrCat("Tables 3.1/3.2: thesis reference not read: ", e.what()));
  }
  return th;
}

std::string MachineText(const FrameTimings& ft) {
  return StrCat(ft.machine, "; 1-minute load average ", FormatReal(ft.load_before, 2), " before, ",
                FormatReal(ft.load_after, 2), " after");
}

// Table 3.1: per-frame phase times measured by the job.
Table Table31(const Chapter3Result& r, const ThesisTimes& th) {
  const FrameTimings& ft = r.frame_timings;
  Table t;
  t.timing = true;
  t.name = "table_3_1_phase_times";
  t.title =
      StrCat("Table 3.1: per-frame phase times (ms), one thread, measured on ", MachineText(ft));
  t.thesis_reference = "table_3_1_phase_times";
  t.notes = StrCat(
      "Ours: median over ", static_cast<int>(ft.frames), " ", r.tests.empty() ? "training" : "test",
      " frames of this data set, wall and thread-CPU milliseconds (CPU is the robust "
      "figure on a shared "
      "machine); the thesis's seconds converted to ms. "
      "Thesis: a 2.66 GHz dual-core with 4 GB (3.1.3), OISVM. Histogram rows: our "
      "PyramidHistogram fills all "
      "cells in one pass, divided here by the cells (1, 2, 4, 16 sub-images; |D| = "
      "largest). PCA rows: "
      "Pca::Transform of one frame's concatenated descriptors to k. Classification rows: "
      "exp-chi2 kernel "
      "against the union of support vectors plus the margins, divided by the classes; "
      "support vectors "
      "depend on the data and C (libsvm C-SVC, not OISVM).");
  t.columns = {Col("phase", 0),        Col("parameter", 0),   Col("thesis_ms", 1),
               Col("ours_wall_ms", 4), Col("ours_cpu_ms", 4), Col("thesis_over_ours_cpu", 1)};
  for (const auto& p : ft.phases) {
    const auto it = th.phases.find({p.phase, p.parameter});
    const bool known = it != th.phases.end();
    t.AddRow({p.phase, p.parameter, known ? Cell(1e3 * it->second) : Cell::Empty(), 1e3 * p.wall_s,
              1e3 * p.cpu_s, !known || p.cpu_s <= 0 ? Cell::Empty() : Cell(it->second / p.cpu_s)});
  }
  return t;
}

// Table 3.2, composed from the phases as the thesis does (2 SIFT, 2 word maps, 8 histograms of
// 4-strip sub-images, 9 one-class classifications, spread over 1, 2, 4 processors) and measured.
Table Table32(const Chapter3Result& r, const ThesisTimes& th) {
  const FrameTimings& ft = r.frame_timings;
  Table t;
  t.timing = true;
  t.name = "table_3_2_frame_times";
  t.title = StrCat(
      "Table 3.2: generate + classify one frame, DLC visual |D|=100 L=2 Y + depth |D|=100 L=2 Y "
      "(|x| = 800), ms per frame, measured on ",
      MachineText(ft));
  t.thesis_reference = "table_3_2_frame_times";
  t.columns = {Col("processors", 0), Col("thesis_ms", 1), Col("ours_composed_cpu_ms", 2),
               Col("ours_measured_wall_ms", 2)};
  // CPU seconds of a phase; the first in (phase, parameter) order when `param` is empty.
  std::map<std::pair<std::string, std::string>, double> ours_cpu;
  for (const auto& p : ft.phases) ours_cpu[{p.phase, p.parameter}] = p.cpu_s;
  auto phase_cpu = [&](const std::string& ph, const std::string& param) {
    for (const auto& [k, v] : ours_cpu)
      if (k.first == ph && (param.empty() || k.second == param)) return v;
    return -1.0;
  };
  // The histogram row of 4-cell strips ("image_AxB_or_CxD_or_ExF").
  std::string w4;
  for (const auto& [k, v] : ours_cpu)
    if (k.first == "compute_histogram" && k.second.find("_or_") != std::string::npos &&
        k.second.find("_or_", k.second.find("_or_") + 4) != std::string::npos) {
      w4 = k.second;
      break;
    }
  const double c_sift = phase_cpu("compute_local_features", ""),
               c_words = phase_cpu("map_to_visual_words", "D=100"),
               c_hist = w4.empty() ? -1 : phase_cpu("compute_histogram", w4),
               c_cls = phase_cpu("classify_single_class", "x=800");
  const int ncls = static_cast<int>(r.categories.size());
  std::map<int, double> measured;
  if (ft.dlc_frame)
    for (const auto& [threads, wall] : ft.dlc_frame->per_threads) measured[threads] = wall;
  for (int procs : {1, 2, 4}) {
    // Processor p runs one of the p parallel lanes: SIFT + words of one image when p > 1.
    const int images = procs == 1 ? 2 : 1;
    const int hists = 8 / procs, cls = (ncls + procs - 1) / procs;
    const bool have = c_sift >= 0 && c_words >= 0 && c_hist >= 0 && c_cls >= 0;
    const auto thesis = th.frames.find(procs);
    const auto me = measured.find(procs);
    t.AddRow({procs, thesis == th.frames.end() ? Cell::Empty() : Cell(1e3 * thesis->second),
              have ? Cell(1e3 * (images * (c_sift + c_words) + hists * c_hist + cls * c_cls))
                   : Cell::Empty(),
              me == measured.end() ? Cell::Empty() : Cell(1e3 * me->second)});
  }
  t.notes = StrCat(
      "Composed: our Table 3.1 CPU times summed on the thesis's schedule (per lane: SIFT and "
      "word map of ",
      "one image when more than one processor, 8/p histograms, ceil(", ncls,
      "/p) one-class classifications). ", "Measured: the whole pipeline on ",
      static_cast<int>(ft.frames), " frames (median wall time), the two image ",
      "branches and the kernel rows in parallel at 2 threads; no 4-thread measurement (the "
      "figure would ",
      "need 4 free cores). ",
      ft.dlc_frame
          ? StrCat("The DLC model was trained here on the training sequences: ",
                   static_cast<int>(ft.dlc_frame->support_vectors), " support vectors (union).")
          : std::string(
                "The |D|=100 L=2 Y descriptors are not in this configuration: not measured."));
  return t;
}

std::string DlcFrameFinding(const Chapter3Result& r) {
  const FrameTimings& ft = r.frame_timings;
  std::map<int, double> measured;
  if (ft.dlc_frame)
    for (const auto& [threads, wall] : ft.dlc_frame->per_threads) measured[threads] = wall;
  if (!measured.count(1)) return "";
  return StrCat("Per-frame generate + classify of the |x| = 800 DLC descriptor: ",
                FormatReal(measured[1] * 1e3, 1), " ms wall on 1 thread",
                measured.count(2) ? StrCat(", ", FormatReal(measured[2] * 1e3, 1), " ms on 2")
                                  : std::string(),
                " (thesis Table 3.2: 475 ms on one core, 252 ms on two); measured on ",
                MachineText(ft), ".");
}

// Fig. 3.3: class distribution per fold.
Plot Figure33(const Chapter3Result& r) {
  Plot f;
  f.name = "figure_3_3_fold_class_distribution";
  f.title = "Training frames per category in each cross-validation fold";
  f.xlabel = "fold";
  f.ylabel = "frames";
  f.ymin = 0;  // counts: the autoscale margin drew the axis down to -5
  const auto& counts = r.fold_class_counts;
  for (size_t c = 0; c < r.categories.size(); ++c) {
    PlotSeries s;
    s.label = r.categories[c];
    for (size_t k = 0; k < counts.size(); ++k)
      s.x.push_back(static_cast<double>(k + 1)), s.y.push_back(counts[k][c]);
    f.series.push_back(s);
  }
  return f;
}

// Fig. 3.4: CV accuracy vs size, selected descriptors as separate series.
Plot Figure34(const Chapter3Result& r) {
  Plot f;
  f.name = "figure_3_4_accuracy_vs_size";
  f.title = "CV accuracy vs descriptor size (selected descriptors as separate series)";
  f.xlabel = "descriptor size |x|";
  f.ylabel = "accuracy (%)";
  f.logx = true;
  std::set<size_t> sel;
  for (const auto& s : r.selected) sel.insert(s.descriptor);
  for (const std::string mod : {"visual", "depth"})
    for (bool chosen : {false, true}) {
      PlotSeries s;
      s.label = mod + (chosen ? " selected" : "");
      s.style = "points";
      s.dash = chosen ? 2 : 0;  // same colour per source; selected ones as triangles
      for (size_t i = 0; i < r.descriptors.size(); ++i) {
        const DescriptorResult& d = r.descriptors[i];
        if (d.modality == mod && sel.count(i) == (chosen ? 1u : 0u))
          s.x.push_back(d.size), s.y.push_back(d.cv_mean);
      }
      f.series.push_back(s);
    }
  return f;
}

// Fig. 3.6: best accuracy per size (single or DLC/CLC) on test sequence ti, PCA beside.
Plot Figure36(const Chapter3Result& r, size_t ti) {
  const std::string& n = r.tests[ti];
  Plot f;
  f.name = "figure_3_6_best_per_size_" + n;
  f.title = "Best accuracy per descriptor size on " + n + " (single or combination) and PCA";
  f.xlabel = "descriptor size |x|";
  f.ylabel = "accuracy (%)";
  f.logx = true;
  std::map<int, double> best;
  for (const auto& d : r.descriptors) best[d.size] = std::max(best[d.size], d.test[ti].accuracy);
  for (const auto& c : r.combinations) {
    const int sz = c.size_a + c.size_b;
    best[sz] = std::max({best[sz], c.test[ti].dlc, c.test[ti].clc});
  }
  PlotSeries s{"descriptors and combinations", {}, {}, {}, "linespoints"};
  for (const auto& [sz, a] : best) s.x.push_back(sz), s.y.push_back(a);
  PlotSeries p{"PCA", {}, {}, {}, "linespoints"};
  for (const auto& q : r.pca) p.x.push_back(q.k), p.y.push_back(q.test[ti]);
  f.series = {s, p};
  return f;
}

// Fig. 3.5: PCA CV vs single-descriptor CV.
Plot Figure35(const Chapter3Result& r) {
  Plot f;
  f.name = "figure_3_5_pca_vs_cv";
  f.title = "10-fold CV accuracy: PCA of the 42 descriptors vs single descriptors";
  f.xlabel = "descriptor size |x|";
  f.ylabel = "accuracy (%)";
  f.logx = true;
  PlotSeries pcv{"PCA", {}, {}, {}, "yerrorbars"};
  for (const auto& q : r.pca)
    pcv.x.push_back(q.k), pcv.y.push_back(q.cv_mean), pcv.y_err.push_back(q.cv_std);
  PlotSeries scv{"single descriptors", {}, {}, {}, "points"};
  for (const auto& d : r.descriptors) scv.x.push_back(d.size), scv.y.push_back(d.cv_mean);
  f.series = {pcv, scv};
  return f;
}

// Fig. 3.7: DLC accuracy on the first test sequence by the parents' |D|, L and S (each parent
// contributes its value), split by same-source and depth+visual combinations.
Table Figure37Table(const Chapter3Result& r, const ById& by_id) {
  Table t;
  t.name = "figure_3_7_dlc_by_parameter";
  t.title =
      StrCat("Mean DLC accuracy (%) on ", r.tests[0], " by the parents' |D|, L and S (Fig. 3.7)");
  t.columns = {Col("sources", 0), Col("parameter", 0), Col("value", 0), Col("mean_accuracy"),
               Col("count", 0)};
  std::map<std::tuple<std::string, std::string, std::string>, std::pair<double, int>> acc;
  for (const auto& c : r.combinations) {
    const std::string src = c.kind == "depth_visual" ? "depth_visual" : "same_source";
    for (const std::string* parent : {&c.a, &c.b}) {
      const DescriptorResult& d = *by_id.at(*parent);
      const double a = c.test[0].dlc;
      for (const auto& [param, value] : std::vector<std::pair<std::string, std::string>>{
               {"dictionary_size", std::to_string(d.dictionary_size)},
               {"level", std::to_string(d.level)},
               {"division", d.division}}) {
        auto& e = acc[{src, param, value}];
        e.first += a;
        e.second += 1;
      }
    }
  }
  for (const auto& [k, v] : acc)
    t.AddRow({std::get<0>(k), std::get<1>(k), std::get<2>(k), v.first / v.second, v.second});
  return t;
}

// The selection rule on the thesis's own Table 3.3, compared with its Table 3.4.
std::string SelectionOnThesisFinding(const eval::SelectionOptions& so) {
  try {
    const Table t33ref = ReadCsvTable(Thesis() + "table_3_3_descriptor_cv_accuracy.csv");
    const Table t34ref = ReadCsvTable(Thesis() + "table_3_4_selected_descriptors.csv");
    const auto cands =
        ReadSelectionCandidates(t33ref, Thesis() + "table_3_3_descriptor_cv_accuracy.csv");
    std::set<std::string> ours, theirs;
    for (const auto& s : eval::SelectDescriptors(cands, so)) ours.insert(cands[s.index].name);
    for (size_t i = 0; i < t34ref.rows.size(); ++i) {
      const std::string div = t34ref.Format(i, t34ref.ColumnIndex("division"));
      theirs.insert(StrCat(t34ref.Format(i, t34ref.ColumnIndex("modality")),
                           " |D|=", t34ref.Format(i, t34ref.ColumnIndex("dictionary_size")),
                           " L=", t34ref.Format(i, t34ref.ColumnIndex("level")), " S=", div));
    }
    std::string extra, missing;
    for (const auto& n : ours)
      if (!theirs.count(n)) extra += (extra.empty() ? "" : "; ") + n;
    for (const auto& n : theirs)
      if (!ours.count(n)) missing += (missing.empty() ? "" : "; ") + n;
    return StrCat("Selection rule on the thesis's own Table 3.3: ", ours.size(),
                  " descriptors kept vs the ", theirs.size(), " of its Table 3.4. ",
                  extra.empty() ? "" : "Kept by the rule but not in Table 3.4: " + extra + ". ",
                  missing.empty() ? "Every Table 3.4 descriptor is kept by the rule."
                                  : "In Table 3.4 but not kept: " + missing + ".");
  } catch (const Error& e) {
    return StrCat("Selection rule on the thesis Table 3.3 not checked: ", e.what());
  }
}

// Continual learning (issue 19; only with params.classifier = oisvm_online): accuracies after
// each training sequence, and the seconds it took (a timing table: not compared with goldens).
void ContinualTables(const Chapter3Result& r, AggregateOutput* out) {
  if (!r.continual) return;
  const ContinualResult& c = *r.continual;
  Table ta, tt;
  ta.name = "table_continuous_learning";
  ta.title = StrCat(
      "Continuous learning (not a thesis table): test accuracy (%) of the online OISVM of ",
      c.descriptor,
      " after each training sequence (as learnt, after Refit) and of the batch OISVM retrained "
      "on the sequences so far");
  tt.name = "table_continuous_learning_times";
  tt.title =
      "Continuous learning: seconds to update the online OISVM with a sequence, to refit it, and "
      "to retrain the batch OISVM on the sequences so far (this machine)";
  tt.timing = true;
  ta.columns = {Col("after", 0), Col("frames", 0), Col("basis", 0), Col("batch_basis", 0)};
  for (const auto& t : r.tests)
    for (const char* k : {"online", "refit", "batch"}) ta.columns.push_back(Col(StrCat(t, "_", k)));
  tt.columns = {Col("after", 0), Col("frames", 0), Col("update_s", 3, "s"), Col("refit_s", 3, "s"),
                Col("batch_retrain_s", 3, "s")};
  for (const ContinualStep& st : c.steps) {
    std::vector<Cell> row = {st.after, st.frames, st.basis,
                             st.batch_basis >= 0 ? Cell(st.batch_basis) : Cell::Empty()};
    for (size_t t = 0; t < r.tests.size(); ++t)
      for (double v : {st.online.at(t), st.refit.at(t), st.batch.at(t)}) row.push_back(v);
    ta.AddRow(row);
    tt.AddRow({st.after, st.frames, st.update_s, st.refit_s, st.batch_retrain_s});
  }
  out->tables.push_back(ta);
  out->tables.push_back(tt);
  const ContinualStep& last = c.steps.back();
  std::string acc;
  for (size_t t = 0; t < r.tests.size(); ++t)
    acc += StrCat(t ? ", " : "", r.tests[t], " ", FormatReal(c.steps.front().refit.at(t), 1),
                  "% -> ", FormatReal(last.refit.at(t), 1), "%");
  out->findings.push_back(StrCat("Continuous learning (", c.descriptor, "): after ", c.steps.size(),
                                 " training sequences the online OISVM has a "
                                 "basis of ",
                                 last.basis, " of ", last.frames, " frames; ", acc,
                                 " (refitted)."));
}

}  // namespace

AggregateOutput BuildChapter3Output(const Chapter3Result& r,
                                    const eval::SelectionOptions& selection) {
  AggregateOutput out;
  const ById by_id = SelectedById(r);
  out.tables.push_back(Table33(r));
  out.tables.push_back(Table34(r));
  BeatCounts beats;
  out.tables.push_back(CombinationTable(r, true, &beats));
  out.tables.push_back(CombinationTable(r, false, &beats));
  out.findings.push_back(BeatsFinding(beats));
  out.tables.push_back(Table37And38(r, by_id));
  out.tables.push_back(PcaTable(r));
  out.tables.push_back(Figure38Table(r));
  if (r.frame_timings.measured) {
    const ThesisTimes th = ReadThesisTimes(&out.findings);
    out.tables.push_back(Table31(r, th));
    out.tables.push_back(Table32(r, th));
    const std::string f = DlcFrameFinding(r);
    if (!f.empty()) out.findings.push_back(f);
  }
  out.plots.push_back(Figure33(r));
  out.plots.push_back(Figure34(r));
  for (size_t ti = 0; ti < r.tests.size(); ++ti) out.plots.push_back(Figure36(r, ti));
  out.plots.push_back(Figure35(r));
  if (!r.tests.empty()) out.tables.push_back(Figure37Table(r, by_id));
  ContinualTables(r, &out);
  out.findings.push_back(SelectionOnThesisFinding(selection));
  out.findings.push_back(StrCat("Selection kept ", r.selected.size(), " of ", r.descriptors.size(),
                                " descriptors (thesis: 11 of 42: 4 visual, 7 depth)."));
  if (!r.classifier.empty()) {
    std::string why;
    if (r.classifier.rfind("libsvm", 0) == 0)
      why =
          " libsvm, not the OISVM, is the default because at eta = 0.1 (params.oisvm.eta's "
          "default) the OISVM is not sparse here and is less accurate. Default profile (713 "
          "training frames): the "
          "online OISVM's basis for the best descriptor holds 668 of the 713 frames, its best CV "
          "accuracy is 73.8% (libsvm 75.5%), its mean over the 42 descriptors 63.2% (64.4%), its "
          "best DLC on test1 89.8% (90.2%); a sparser basis costs accuracy: eta 0.3 keeps 387 "
          "frames at 70.9% best CV, eta 0.5 95 at 60.3%, eta 0.7 18 at 45.5%. Those figures were "
          "measured on 2026-12-24 (hribench run configs/chapter3.yaml "
          "params.classifier=oisvm_online params.oisvm.eta=0.1,0.3,0.5,0.7,0.9, and the libsvm "
          "default) and are not recomputed by this run (docs/chapter3.md, eta sweep).";
    out.findings.push_back(StrCat("Classifier: ", r.classifier,
                                  "; the thesis used OISVMs (3.1). In Tables 3.1 and 3.2 the "
                                  "\"support vectors\" are the OISVM's basis when it is used.",
                                  why));
  }
  out.findings.push_back(StrCat(static_cast<int>(r.train_frames), " training frames, ",
                                static_cast<int>(r.test_frames), " test frames; job time ",
                                r.timing_s.total, " s."));
  return out;
}

Table SweepTable(const std::vector<SweepJob>& jobs) {
  Table t;
  t.name = "table_3_sweep";
  t.title = "Sweep: every job's headline numbers (not a thesis table)";
  t.notes =
      "One row per finished job, in the order of the sweep. best_cv: the best single "
      "descriptor by 10-fold CV mean; mean_cv: the mean over all descriptors; best_<test>: the "
      "best single descriptor's and the best DLC's accuracy on that test sequence (each the "
      "maximum over descriptors or pairs); basis: the online OISVM's basis after the last "
      "training sequence for the best descriptor (continual table; oisvm_online only) of "
      "training_frames. The jobs' seconds are in their findings (timings are not in tables that "
      "must be byte-identical run to run).";
  t.columns = {Col("swept", 0), Col("classifier", 0), Col("best_descriptor", 0), Col("best_cv"),
               Col("mean_cv")};
  const std::vector<std::string> tests =
      jobs.empty() ? std::vector<std::string>{} : jobs.front().result.tests;
  for (const auto& name : tests) {
    t.columns.push_back(Col("best_single_" + name));
    t.columns.push_back(Col("best_dlc_" + name));
  }
  for (const char* c : {"selected", "basis", "training_frames"}) t.columns.push_back(Col(c, 0));
  for (const SweepJob& j : jobs) {
    const Chapter3Result& r = j.result;
    std::vector<Cell> row = {j.swept, r.classifier};
    const DescriptorResult* best = nullptr;
    double sum = 0;
    for (const auto& d : r.descriptors) {
      sum += d.cv_mean;
      if (!best || d.cv_mean > best->cv_mean) best = &d;
    }
    row.push_back(best ? Cell(best->name) : Cell::Empty());
    row.push_back(best ? Cell(best->cv_mean) : Cell::Empty());
    row.push_back(r.descriptors.empty() ? Cell::Empty()
                                        : Cell(sum / static_cast<double>(r.descriptors.size())));
    for (size_t ti = 0; ti < tests.size(); ++ti) {
      double single = -1, dlc = -1;
      if (r.tests.size() == tests.size() && r.tests[ti] == tests[ti]) {
        for (const auto& d : r.descriptors)
          if (ti < d.test.size()) single = std::max(single, d.test[ti].accuracy);
        for (const auto& c : r.combinations)
          if (ti < c.test.size()) dlc = std::max(dlc, c.test[ti].dlc);
      }
      row.push_back(single < 0 ? Cell::Empty() : Cell(single));
      row.push_back(dlc < 0 ? Cell::Empty() : Cell(dlc));
    }
    row.push_back(r.selected.size());
    row.push_back(r.continual && !r.continual->steps.empty() ? Cell(r.continual->steps.back().basis)
                                                             : Cell::Empty());
    row.push_back(r.train_frames);
    t.AddRow(row);
  }
  return t;
}

}  // namespace hribench::exp::ch3
