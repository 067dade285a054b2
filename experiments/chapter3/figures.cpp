#include "experiments/chapter3/figures.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/outputs.h"

namespace hribench::exp {

namespace {

const Table* Find(const AggregateOutput& out, const std::string& name) {
  for (const auto& t : out.tables)
    if (t.name == name) return &t;
  return nullptr;
}

double Num(const Cell& c) {
  return c.kind == Cell::Kind::kReal  ? c.real
         : c.kind == Cell::Kind::kInt ? static_cast<double>(c.integer)
                                      : std::atof(c.text.c_str());
}

std::string Text(const Table& t, size_t r, int c) { return c < 0 ? "" : t.Format(r, c); }

// Order of a parameter's values on the axis: numbers ascending, divisions none, X, Y, XY.
bool ValueLess(const std::string& a, const std::string& b) {
  static const std::vector<std::string> kDiv = {"none", "X", "Y", "XY"};
  const auto ia = std::find(kDiv.begin(), kDiv.end(), a),
             ib = std::find(kDiv.begin(), kDiv.end(), b);
  if (ia != kDiv.end() || ib != kDiv.end()) return ia < ib;
  return std::atof(a.c_str()) < std::atof(b.c_str());
}

void Figure37(AggregateOutput* out) {
  const Table* t = Find(*out, "figure_3_7_dlc_by_parameter");
  if (!t || t->rows.empty()) return;
  const int cs = t->ColumnIndex("sources"), cp = t->ColumnIndex("parameter"),
            cv = t->ColumnIndex("value"), ca = t->ColumnIndex("mean_accuracy");
  if (cs < 0 || cp < 0 || cv < 0 || ca < 0) return;
  // Categories "|D|=20", ..., "L=0", ..., "S=Y", ... in the thesis's order of parameters.
  const std::vector<std::pair<std::string, std::string>> params = {
      {"dictionary_size", "|D|"}, {"level", "L"}, {"division", "S"}};
  std::vector<std::string> cats;
  std::map<std::string, std::map<std::string, double>> acc;  // sources -> category -> accuracy
  for (const auto& [param, short_name] : params) {
    std::vector<std::string> values;
    for (size_t r = 0; r < t->rows.size(); ++r)
      if (Text(*t, r, cp) == param &&
          std::find(values.begin(), values.end(), Text(*t, r, cv)) == values.end())
        values.push_back(Text(*t, r, cv));
    std::sort(values.begin(), values.end(), ValueLess);
    for (const auto& v : values) cats.push_back(short_name + "=" + v);
    for (size_t r = 0; r < t->rows.size(); ++r)
      if (Text(*t, r, cp) == param)
        acc[Text(*t, r, cs)][short_name + "=" + Text(*t, r, cv)] = Num(t->rows[r][ca]);
  }
  Plot p;
  p.name = "figure_3_7_dlc_by_parameter";
  p.title = t->title;
  p.xlabel = "parents' dictionary size |D|, pyramid level L and division S";
  p.ylabel = "mean DLC accuracy (%)";
  p.xtics = cats;
  p.ymin = 0;
  p.ymax = 100;
  p.key = "below";
  for (const auto& [src, label] : std::vector<std::pair<std::string, std::string>>{
           {"same_source", "same source (visual+visual, depth+depth)"},
           {"depth_visual", "depth+visual"}}) {
    if (!acc.count(src)) continue;
    PlotSeries s;
    s.label = label;
    s.color_key = src == "same_source" ? "visual" : "visual+depth";
    s.style = "boxes";
    for (size_t i = 0; i < cats.size(); ++i)
      if (acc[src].count(cats[i])) {
        s.x.push_back(static_cast<double>(i));
        s.y.push_back(acc[src][cats[i]]);
      }
    p.series.push_back(s);
  }
  if (!p.series.empty()) out->plots.push_back(p);

  // Claims of 3.1.6 on Fig. 3.7 (same-source combinations, as the thesis discusses them first).
  auto mean_at = [&](const std::string& src, const std::string& cat) {
    return acc.count(src) && acc[src].count(cat) ? acc[src][cat] : -1.0;
  };
  {
    Claim c;
    c.section = "3.1.6, Fig. 3.7";
    c.claim =
        "Horizontal divisions (Y) clearly outperform vertical ones (X), and even grid divisions "
        "(XY)";
    c.thesis = "figure only (no number given)";
    c.link = "figure_3_7_dlc_by_parameter";
    const double y = mean_at("same_source", "S=Y"), x = mean_at("same_source", "S=X"),
                 xy = mean_at("same_source", "S=XY");
    if (y < 0 || (x < 0 && xy < 0)) {
      c.why = "the selected descriptors have no Y division, or no X or XY one to compare with";
    } else {
      c.ours = "mean DLC accuracy of same-source combinations by parent division: Y " +
               FormatReal(y, 2) + "%" + (x >= 0 ? ", X " + FormatReal(x, 2) + "%" : "") +
               (xy >= 0 ? ", XY " + FormatReal(xy, 2) + "%" : "");
      c.verdict = (x < 0 || y > x) && (xy < 0 || y > xy) ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why = std::string("Y above every other division present") +
              (x < 0 ? " (no X-divided descriptor was selected, so only XY is compared)" : "");
    }
    out->claims.push_back(c);
  }
  {
    Claim c;
    c.section = "3.1.6, Fig. 3.7";
    c.claim = "Results are better for higher dictionary sizes and pyramid levels";
    c.thesis = "figure only (no number given)";
    c.link = "figure_3_7_dlc_by_parameter";
    std::vector<std::string> d, l;
    for (const auto& cat : cats) {
      if (cat.rfind("|D|=", 0) == 0 && mean_at("same_source", cat) >= 0) d.push_back(cat);
      if (cat.rfind("L=", 0) == 0 && mean_at("same_source", cat) >= 0) l.push_back(cat);
    }
    if (d.size() < 2 || l.size() < 2) {
      c.why = "fewer than two dictionary sizes or pyramid levels among the selected descriptors";
    } else {
      const double d0 = mean_at("same_source", d.front()), d1 = mean_at("same_source", d.back()),
                   l0 = mean_at("same_source", l.front()), l1 = mean_at("same_source", l.back());
      c.ours = "same source: " + d.front() + " " + FormatReal(d0, 2) + "% vs " + d.back() + " " +
               FormatReal(d1, 2) + "%; " + l.front() + " " + FormatReal(l0, 2) + "% vs " +
               l.back() + " " + FormatReal(l1, 2) + "%";
      c.verdict = d1 > d0 && l1 > l0 ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why = "the largest |D| and the highest L above the smallest";
    }
    out->claims.push_back(c);
  }
}

void DlcClaim(AggregateOutput* out) {
  Claim c;
  c.section = "3.1.6, Tables 3.5-3.6";
  c.claim =
      "DLC descriptor combination is almost always beneficial: 107 descriptor combinations (out "
      "of 110 possible) outperform their parents";
  c.thesis = "107 of 110 (97.3%)";
  c.link = "table_3_5_same_source_combinations";
  int64_t beats = 0, total = 0;
  for (const char* name :
       {"table_3_5_same_source_combinations", "table_3_6_different_source_combinations"}) {
    const Table* t = Find(*out, name);
    if (!t) continue;
    for (size_t col = 0; col < t->columns.size(); ++col) {
      const std::string& n = t->columns[col].name;
      if (n.size() < 15 || n.compare(n.size() - 15, 15, "_dlc_beats_both") != 0) continue;
      for (const auto& row : t->rows) {
        if (row[col].empty()) continue;
        beats += Num(row[col]) > 0.5;
        ++total;
      }
    }
  }
  if (total == 0) {
    c.why = "this run has no DLC combination";
  } else {
    const double frac = static_cast<double>(beats) / static_cast<double>(total);
    c.ours = StrCat(beats, " of ", total, " (", FormatReal(100.0 * frac, 1),
                    "%) (combination, test sequence) cases");
    c.verdict = frac >= 0.9 ? Verdict::kHolds : Verdict::kDoesNotHold;
    c.why = "almost always = at least 90% of the cases";
  }
  out->claims.push_back(c);
}

void Figure38(AggregateOutput* out, const std::string& reference_dir) {
  const Table* t = Find(*out, "figure_3_8_imageclef_scores");
  if (!t || t->rows.empty()) return;
  const int ck = t->ColumnIndex("kind"), cd = t->ColumnIndex("descriptor"),
            cz = t->ColumnIndex("size"), cs = t->ColumnIndex("score");
  if (ck < 0 || cd < 0 || cz < 0 || cs < 0) return;
  auto group = [](const std::string& kind) {
    if (kind.find("depth_visual") != std::string::npos) return std::string("visual+depth");
    if (kind.find("visual") != std::string::npos) return std::string("visual");
    return std::string("depth");
  };
  auto pretty = [](const std::string& kind) {
    if (kind.rfind("single_", 0) == 0) return kind.substr(7);
    if (kind.rfind("dlc_", 0) == 0) {
      std::string k = kind.substr(4);
      std::replace(k.begin(), k.end(), '_', '+');
      return "DLC " + k;
    }
    return kind;
  };
  Plot ps;
  ps.name = "figure_3_8_imageclef_scores";
  ps.title = t->title;
  ps.xlabel = "best descriptor per kind (|x| = descriptor size)";
  ps.ylabel = "ImageCLEF score";
  ps.group_bars = false;
  ps.key = "below";
  Plot pz;
  pz.name = "figure_3_8_descriptor_sizes";
  pz.title =
      "Descriptor size: ours (best per kind) and the ImageCLEF 2012 top 4 (thesis 3.1.7; their "
      "scores are not in the text)";
  pz.xlabel = "";
  pz.ylabel = "descriptor size |x|";
  pz.logy = true;
  pz.group_bars = false;
  pz.key = "below";
  std::map<std::string, PlotSeries> by_group, size_group;
  std::vector<std::string> order;
  for (size_t r = 0; r < t->rows.size(); ++r) {
    const std::string kind = Text(*t, r, ck), g = group(kind);
    const double x = static_cast<double>(r);
    // Single descriptors are named with their modality already ("visual |D|=100 L=1 S=XY").
    const std::string name =
        kind.rfind("single_", 0) == 0 ? Text(*t, r, cd) : "DLC " + Text(*t, r, cd);
    ps.xtics.push_back(name + " (|x|=" + Text(*t, r, cz) + ")");
    pz.xtics.push_back(name);
    if (!by_group.count(g)) order.push_back(g);
    for (auto* m : {&by_group, &size_group}) {
      PlotSeries& s = (*m)[g];
      s.label = "ours: " + g;
      s.color_key = g;
      s.style = "boxes";
      s.x.push_back(x);
    }
    by_group[g].y.push_back(Num(t->rows[r][cs]));
    size_group[g].y.push_back(Num(t->rows[r][cz]));
  }
  for (const auto& g : order) {
    ps.series.push_back(by_group[g]);
    pz.series.push_back(size_group[g]);
  }
  const std::string ref = reference_dir + "/figure_3_8_imageclef2012_top4.csv";
  if (FileExists(ref)) {
    const Table top = ReadCsvTable(ref);
    const int rr = top.ColumnIndex("rank"), rg = top.ColumnIndex("group"),
              rz = top.ColumnIndex("descriptor_size");
    PlotSeries s;
    s.label = "thesis: ImageCLEF 2012 top 4";
    s.color_key = "ImageCLEF 2012";
    s.style = "boxes";
    for (size_t r = 0; r < top.rows.size() && rr >= 0 && rg >= 0 && rz >= 0; ++r) {
      s.x.push_back(static_cast<double>(pz.xtics.size()));
      s.y.push_back(Num(top.rows[r][rz]));
      pz.xtics.push_back("#" + top.Format(r, rr) + " " + top.Format(r, rg));
    }
    if (!s.x.empty()) pz.series.push_back(s);
  }
  out->plots.push_back(ps);
  out->plots.push_back(pz);

  Claim c;
  c.section = "3.1.7, Fig. 3.8";
  c.claim =
      "The techniques here proposed would have ranked third in the competition using descriptors "
      "in the size range [110-800]";
  c.thesis = "3rd of the ImageCLEF 2012 ranking";
  std::string ours;
  for (size_t r = 0; r < t->rows.size(); ++r)
    ours += (ours.empty() ? "" : ", ") + pretty(Text(*t, r, ck)) + " " + Text(*t, r, cs);
  c.ours = "scores: " + ours;
  c.why =
      "not checked: the competitors' scores are not in the thesis text, and our test sequence is "
      "generated (not ImageCLEF 2012's test1)";
  c.link = "figure_3_8_imageclef_scores";
  out->claims.push_back(c);
}

}  // namespace

void AddChapter3Figures(AggregateOutput* out, const std::string& reference_dir) {
  DlcClaim(out);
  Figure37(out);
  Figure38(out, reference_dir);
}

}  // namespace hribench::exp
