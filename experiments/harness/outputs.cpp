#include "experiments/harness/outputs.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/plot_style.h"
#include "experiments/harness/process.h"

namespace hribench::exp {

namespace {

bool IsNumericKind(const Cell& c) {
  return c.kind == Cell::Kind::kInt || c.kind == Cell::Kind::kReal;
}

// A column is numeric (right-aligned) when it has at least one number and no text.
bool IsNumericColumn(const Table& t, size_t col) {
  bool any = false;
  for (const auto& row : t.rows) {
    if (row[col].kind == Cell::Kind::kText) return false;
    any = any || IsNumericKind(row[col]);
  }
  return any;
}

std::string ColumnLabel(const Column& c) {
  std::string s = c.label.empty() ? c.name : c.label;
  if (!c.unit.empty()) s += " (" + c.unit + ")";
  return s;
}

void CheckTableName(const Table& t) {
  if (t.name.empty() || t.name.find('/') != std::string::npos)
    throw Error("table '" + t.name + "' (title '" + t.title +
                "'): name must be a non-empty file stem without '/'");
}

std::string CsvField(const std::string& s, bool quote_empty) {
  const bool needs =
      (quote_empty && s.empty()) || s.find_first_of(",\"\r\n") != std::string::npos ||
      (!s.empty() &&
       (s.front() == ' ' || s.back() == ' ' || s.front() == '\t' || s.back() == '\t'));
  if (!needs) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string MdEscape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '|' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\r') {
      if (i + 1 < s.size() && s[i + 1] == '\n') ++i;
      out += "<br>";
    } else if (c == '\n') {
      out += "<br>";
    } else {
      out += c;
    }
  }
  return out;
}

// Number of digits after the decimal point a real cell needs to reproduce `text` with %.*f.
// Returns -1 when `text` is not a number in our strict grammar; sets is_int for plain integers.
int ParseNumber(const std::string& text, bool* is_int, double* value, int64_t* integer) {
  *is_int = false;
  if (text == "nan" || text == "inf" || text == "-inf") {
    *value = text == "nan" ? std::numeric_limits<double>::quiet_NaN()
                           : (text == "inf" ? 1.0 : -1.0) * std::numeric_limits<double>::infinity();
    return 0;
  }
  size_t i = 0;
  const size_t n = text.size();
  if (i < n && text[i] == '-') ++i;
  const size_t int_start = i;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
  const size_t int_digits = i - int_start;
  if (int_digits == 0) return -1;
  if (int_digits > 1 && text[int_start] == '0') return -1;  // "007" is an identifier, not a number
  int decimals = 0;
  if (i < n && text[i] == '.') {
    ++i;
    const size_t frac_start = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    decimals = static_cast<int>(i - frac_start);
    if (decimals == 0) return -1;
  }
  bool plain = i == int_start + int_digits;
  long exponent = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    const size_t exp_start = i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    const size_t digits_start = i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i == digits_start) return -1;
    exponent = std::strtol(text.c_str() + exp_start, nullptr, 10);
    plain = false;
  }
  if (i != n) return -1;
  if (plain) {
    errno = 0;
    const long long v = std::strtoll(text.c_str(), nullptr, 10);
    if (errno == ERANGE) return -1;
    *is_int = true;
    *integer = static_cast<int64_t>(v);
    return 0;
  }
  *value = std::strtod(text.c_str(), nullptr);
  return static_cast<int>(std::clamp<long>(decimals - exponent, 0, 17));
}

}  // namespace

std::string TableToCsv(const Table& t) {
  const bool one_col = t.columns.size() == 1;
  std::string out;
  for (size_t c = 0; c < t.columns.size(); ++c)
    out += (c ? "," : "") + CsvField(t.columns[c].name, one_col);
  out += "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (size_t c = 0; c < t.columns.size(); ++c)
      out += (c ? "," : "") + CsvField(t.Format(r, c), one_col);
    out += "\n";
  }
  return out;
}

std::string MarkdownPipeTable(const Table& t) {
  std::string out = "|";
  for (const auto& c : t.columns) out += " " + MdEscape(ColumnLabel(c)) + " |";
  out += "\n|";
  for (size_t c = 0; c < t.columns.size(); ++c) out += IsNumericColumn(t, c) ? " ---: |" : " --- |";
  out += "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += "|";
    for (size_t c = 0; c < t.columns.size(); ++c) out += " " + MdEscape(t.Format(r, c)) + " |";
    out += "\n";
  }
  return out;
}

std::string TableToMarkdown(const Table& t) {
  std::string out = "### " + MdEscape(t.title.empty() ? t.name : t.title) + "\n\n";
  out += MarkdownPipeTable(t);
  if (!t.notes.empty()) out += "\n" + t.notes + "\n";
  return out;
}

std::string LatexEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '\\':
        out += "\\textbackslash{}";
        break;
      case '{':
        out += "\\{";
        break;
      case '}':
        out += "\\}";
        break;
      case '$':
        out += "\\$";
        break;
      case '&':
        out += "\\&";
        break;
      case '#':
        out += "\\#";
        break;
      case '_':
        out += "\\_";
        break;
      case '%':
        out += "\\%";
        break;
      case '^':
        out += "\\textasciicircum{}";
        break;
      case '~':
        out += "\\textasciitilde{}";
        break;
      case '\r':
        break;
      case '\n':
        out += ' ';
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string TableToLatex(const Table& t) {
  std::string spec;
  for (size_t c = 0; c < t.columns.size(); ++c) spec += IsNumericColumn(t, c) ? 'r' : 'l';
  std::string out =
      "% Generated by hribench from table " + t.name + ". Needs \\usepackage{booktabs}.\n";
  out += "\\begin{table}[htbp]\n\\centering\n";
  out += "\\caption{" + LatexEscape(t.title.empty() ? t.name : t.title) + "}\n";
  out += "\\label{tab:" + t.name + "}\n";
  out += "\\begin{tabular}{" + spec + "}\n\\toprule\n";
  for (size_t c = 0; c < t.columns.size(); ++c)
    out += (c ? " & " : "") + LatexEscape(ColumnLabel(t.columns[c]));
  out += " \\\\\n\\midrule\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    for (size_t c = 0; c < t.columns.size(); ++c)
      out += (c ? " & " : "") + LatexEscape(t.Format(r, c));
    out += " \\\\\n";
  }
  out += "\\bottomrule\n\\end{tabular}\n";
  if (!t.notes.empty()) out += "\\par\\smallskip{\\footnotesize " + LatexEscape(t.notes) + "}\n";
  out += "\\end{table}\n";
  return out;
}

std::string TableToJson(const Table& t) {
  nlohmann::ordered_json j;
  j["name"] = t.name;
  j["title"] = t.title;
  j["notes"] = t.notes;
  j["thesis_reference"] = t.thesis_reference;
  if (t.timing) j["timing"] = true;
  j["columns"] = nlohmann::ordered_json::array();
  for (const auto& c : t.columns) {
    nlohmann::ordered_json col;
    col["name"] = c.name;
    col["label"] = c.label;
    col["unit"] = c.unit;
    col["precision"] = c.precision;
    j["columns"].push_back(col);
  }
  j["rows"] = nlohmann::ordered_json::array();
  for (size_t r = 0; r < t.rows.size(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (size_t c = 0; c < t.columns.size(); ++c) row.push_back(t.Format(r, c));
    j["rows"].push_back(row);
  }
  // Invalid UTF-8 in a cell is replaced rather than thrown: a table must never fail to write.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

void WriteTable(const Table& t, const std::string& dir) {
  CheckTableName(t);
  for (const auto& row : t.rows)
    if (row.size() != t.columns.size())
      throw Error(StrCat("table ", t.name, ": a row has ", row.size(), " cells for ",
                         t.columns.size(), " columns"));
  const std::string stem = dir + "/" + t.name;
  WriteFileAtomic(stem + ".csv", TableToCsv(t));
  WriteFileAtomic(stem + ".md", TableToMarkdown(t));
  WriteFileAtomic(stem + ".tex", TableToLatex(t));
  WriteFileAtomic(stem + ".json", TableToJson(t));
}

Table ParseCsvTable(const std::string& text, const std::string& source, const std::string& name) {
  std::vector<std::vector<std::string>> records;
  std::vector<int> record_lines;
  size_t i = 0;
  const size_t n = text.size();
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
  int line = 1;
  while (i < n) {
    std::vector<std::string> fields;
    const int record_line = line;
    std::string field;
    bool record_done = false;
    while (!record_done) {
      field.clear();
      if (i < n && text[i] == '"') {
        const int open_line = line;
        ++i;
        bool closed = false;
        while (i < n) {
          if (text[i] == '"') {
            if (i + 1 < n && text[i + 1] == '"') {
              field += '"';
              i += 2;
              continue;
            }
            ++i;
            closed = true;
            break;
          }
          if (text[i] == '\n') ++line;
          field += text[i++];
        }
        if (!closed) throw Error(StrCat(source, ":", open_line, ": unterminated quoted field"));
        if (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r')
          throw Error(StrCat(source, ":", line, ": unexpected character '", text[i],
                             "' after closing quote (expected ',' or end of line)"));
      } else {
        while (i < n && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          if (text[i] == '"')
            throw Error(StrCat(source, ":", line,
                               ": stray '\"' inside an unquoted field (quote the whole field)"));
          field += text[i++];
        }
      }
      fields.push_back(field);
      if (i >= n) {
        record_done = true;
      } else if (text[i] == ',') {
        ++i;
      } else {  // end of line
        if (text[i] == '\r') ++i;
        if (i < n && text[i] == '\n') ++i;
        ++line;
        record_done = true;
      }
    }
    records.push_back(std::move(fields));
    record_lines.push_back(record_line);
  }
  if (records.empty()) throw Error(source + ":1: empty CSV file (expected a header line)");

  Table t;
  t.name = name;
  for (const auto& h : records[0]) {
    Column c;
    c.name = h;
    t.columns.push_back(c);
  }
  const size_t ncols = t.columns.size();
  std::vector<int> precision(ncols, -1);
  for (size_t r = 1; r < records.size(); ++r) {
    auto& rec = records[r];
    if (rec.size() != ncols)
      throw Error(StrCat(source, ":", record_lines[r], ": row has ", rec.size(),
                         " fields, header (line ", record_lines[0], ") has ", ncols));
    std::vector<Cell> row(ncols);
    for (size_t c = 0; c < ncols; ++c) {
      const std::string& s = rec[c];
      if (s.empty()) continue;
      bool is_int = false;
      double v = 0;
      int64_t iv = 0;
      const int dec = ParseNumber(s, &is_int, &v, &iv);
      if (dec < 0) {
        row[c] = Cell(s);
      } else if (is_int) {
        row[c] = Cell(iv);
      } else {
        row[c] = Cell(v);
        precision[c] = std::max(precision[c], dec);
      }
    }
    t.rows.push_back(std::move(row));
  }
  for (size_t c = 0; c < ncols; ++c) t.columns[c].precision = precision[c] < 0 ? 4 : precision[c];
  return t;
}

Table ReadCsvTable(const std::string& path) {
  return ParseCsvTable(ReadFile(path), path, std::filesystem::path(path).stem().string());
}

// ---- Plots ----------------------------------------------------------------------------------

namespace {

const std::vector<std::string>& ValidStyles() {
  static const std::vector<std::string> styles = {
      "lines", "points", "linespoints", "boxes", "yerrorbars", "yerrorlines", "steps", "impulses"};
  return styles;
}

std::string Num(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// gnuplot single-quoted string: no escapes except '' for a quote.
std::string GpQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += '\'';
    if (c == '\n' || c == '\r') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out + "'";
}

// gnuplot double-quoted string with the text wrapped at spaces into lines of about `width`
// characters (joined with \n, which only double quotes interpret).
std::string GpWrapped(const std::string& s, size_t width) {
  std::string out = "\"", line;
  auto flush = [&](bool last) {
    for (char c : line) {
      if (c == '"' || c == '\\') out += '\\';
      out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    if (!last) out += "\\n";
    line.clear();
  };
  size_t start = 0;
  while (start <= s.size()) {
    size_t end = s.find(' ', start);
    if (end == std::string::npos) end = s.size();
    const std::string word = s.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) flush(false);
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  flush(true);
  return out + "\"";
}

void ValidatePlot(const Plot& p) {
  if (p.name.empty() || p.name.find('/') != std::string::npos)
    throw Error("plot '" + p.name + "' (title '" + p.title +
                "'): name must be a non-empty file stem without '/'");
  size_t points = 0;
  for (size_t s = 0; s < p.series.size(); ++s) {
    const PlotSeries& ps = p.series[s];
    const std::string where = StrCat("plot ", p.name, ": series ", s, " ('", ps.label, "')");
    if (ps.x.size() != ps.y.size())
      throw Error(StrCat(where, ": x has ", ps.x.size(), " values, y has ", ps.y.size()));
    if (!ps.y_err.empty() && ps.y_err.size() != ps.y.size())
      throw Error(StrCat(where, ": y_err has ", ps.y_err.size(), " values, y has ", ps.y.size(),
                         " (expected the same or none)"));
    const auto& st = ValidStyles();
    if (std::find(st.begin(), st.end(), ps.style) == st.end()) {
      std::string valid;
      for (const auto& v : st) valid += (valid.empty() ? "" : ", ") + v;
      throw Error(where + ": unknown style '" + ps.style + "' (valid: " + valid + ")");
    }
    if ((ps.style == "yerrorbars" || ps.style == "yerrorlines") && ps.y_err.empty())
      throw Error(where + ": style '" + ps.style + "' needs y_err");
    points += ps.x.size();
  }
  if (points == 0) throw Error("plot " + p.name + ": no data points (every series is empty)");
}

}  // namespace

std::string PlotToData(const Plot& p) {
  std::string out = "# hribench plot " + p.name + ": one block per series (gnuplot `index i`)\n";
  for (size_t s = 0; s < p.series.size(); ++s) {
    const PlotSeries& ps = p.series[s];
    if (s) out += "\n\n";
    out += StrCat("# series ", s, ": ", ps.label, "\n");
    out += ps.y_err.empty() ? "# x y\n" : "# x y y_err\n";
    if (ps.x.empty()) out += "NaN NaN" + std::string(ps.y_err.empty() ? "" : " NaN") + "\n";
    for (size_t i = 0; i < ps.x.size(); ++i) {
      out += Num(ps.x[i]) + " " + Num(ps.y[i]);
      if (!ps.y_err.empty()) out += " " + Num(ps.y_err[i]);
      out += "\n";
    }
  }
  return out;
}

namespace {

// "[a:b]" with '*' for an open (NaN) side.
std::string Range(double lo, double hi) {
  return "[" + (std::isnan(lo) ? std::string("*") : Num(lo)) + ":" +
         (std::isnan(hi) ? std::string("*") : Num(hi)) + "]";
}

// The `with` clause and colour / dash / point options of series s.
std::string SeriesWith(const PlotSeries& ps, const std::string& with) {
  const std::string colour = MethodColor(ps.color_key.empty() ? ps.label : ps.color_key);
  std::string o = " with " + with + " lc rgb " + GpQuote(colour);
  const bool boxes = with == "boxes" || with == "boxerrorbars";
  const bool has_points =
      with == "points" || with == "linespoints" || with == "yerrorlines" || with == "yerrorbars";
  const bool has_lines = !boxes && with != "points" && with != "yerrorbars";
  if (has_lines) o += StrCat(" lw ", Num(ps.line_width), " dt ", SecondaryDashType(ps.dash));
  if (has_points) o += StrCat(" pt ", SecondaryPointType(ps.dash), " ps 1.1");
  return o;
}

// Style of a series after error bars are taken into account.
std::string EffectiveWith(const PlotSeries& ps) {
  std::string with = ps.style;
  if (!ps.y_err.empty()) {
    if (ps.style == "boxes")
      with = "boxerrorbars";
    else if (ps.style == "lines" || ps.style == "linespoints" || ps.style == "points" ||
             ps.style == "steps" || ps.style == "impulses")
      with = "yerrorlines";
  }
  return with;
}

// Axis settings shared by the single- and multi-panel layouts; sets *width (bar width) and
// *nboxes.
std::string AxisSettings(const Plot& p, size_t* nboxes, double* width) {
  std::string g;
  *nboxes = 0;
  bool nonneg = true;
  for (const auto& s : p.series) {
    *nboxes += s.style == "boxes";
    for (double y : s.y) nonneg = nonneg && !(y < 0);
  }
  // Bars start at zero on a linear axis (autoscale would start them at the smallest value).
  const bool bars_from_zero = *nboxes > 0 && nonneg && !p.logy && std::isnan(p.ymin);
  const bool fixed_x = !std::isnan(p.xmin) || !std::isnan(p.xmax);
  const bool fixed_y = !std::isnan(p.ymin) || !std::isnan(p.ymax);
  // Margins inside autoscaled linear axes so points at the extremes are not drawn on the border
  // (on log axes autoscaling already extends to the next decade; fixed ranges get none).
  const std::string ox = p.logx || fixed_x ? "0" : "graph 0.03";
  const std::string oy = p.logy || fixed_y ? "0" : "graph 0.05";
  g += "set offsets " + ox + ", " + ox + ", " + oy + ", " + (bars_from_zero ? "0" : oy) + "\n";
  if (bars_from_zero) g += "set yrange [0:*]\n";
  if (fixed_x && p.xtics.empty()) g += "set xrange " + Range(p.xmin, p.xmax) + "\n";
  if (fixed_y) g += "set yrange " + Range(p.ymin, p.ymax) + "\n";
  if (p.logx) g += "set logscale x\n";
  if (p.logy) g += "set logscale y\n";
  if (!p.xtics.empty()) {
    // Labels stay horizontal (rotated ones run off the image's edge); long ones are wrapped onto
    // several lines, each about as wide as a category's slot.
    size_t total = 0;
    for (const auto& t : p.xtics) total += t.size() + 1;
    const size_t width = total <= 80 ? 1000 : std::max<size_t>(10, 90 / p.xtics.size());
    g += "set xtics (";
    for (size_t i = 0; i < p.xtics.size(); ++i)
      g += StrCat(i ? ", " : "", GpWrapped(p.xtics[i], width), " ", i);
    g += ") noenhanced\n";
    // gnuplot leaves room for one line of tic labels: make room for the wrapped ones, the x label
    // and a legend below.
    size_t lines = 1;
    for (const auto& t : p.xtics) {
      const std::string w = GpWrapped(t, width);
      size_t n = 1;
      for (size_t k = 0; k + 1 < w.size(); ++k) n += w[k] == '\\' && w[k + 1] == 'n';
      lines = std::max(lines, n);
    }
    if (lines > 1) {
      size_t key_rows = 0;
      if (p.key == "below") {
        size_t n = 0;
        for (const auto& ps : p.series) n += ps.in_key;
        key_rows = (n + 1) / 2;  // gnuplot often lays a legend below out in two columns
      }
      g += StrCat("set xlabel offset 0,", -static_cast<double>(lines - 1), "\n");
      g += StrCat("set bmargin ", lines + (p.xlabel.empty() ? 0 : 2) + key_rows + 1, "\n");
    }
    g += StrCat("set xrange [-0.5:", p.xtics.size() - 0.5, "]\n");
  }
  const bool grouped = !p.xtics.empty() && *nboxes > 1 && p.group_bars;
  *width = grouped ? 0.8 / static_cast<double>(*nboxes) : 0.8;
  if (*nboxes > 0) {
    g += "set style fill solid 0.75 border -1\n";
    g += StrCat("set boxwidth ", Num(*width), " absolute\n");
  }
  g += "set bars small\nset grid xtics ytics lt 1 lc rgb '#d8d8d8' lw 1\n";
  return g;
}

// "hb_data index s using ... with ..." for the series in `idx` (grouped bars share a slot).
std::string PlotCommand(const Plot& p, const std::vector<size_t>& idx, bool titles, size_t nboxes,
                        double width) {
  const bool grouped = !p.xtics.empty() && nboxes > 1 && p.group_bars;
  std::string plot = "plot ";
  size_t box_i = 0;
  for (size_t s = 0; s < p.series.size(); ++s) {
    const PlotSeries& ps = p.series[s];
    const bool mine = std::find(idx.begin(), idx.end(), s) != idx.end();
    if (ps.style == "boxes" && grouped && !mine) ++box_i;  // slot stays reserved
    if (!mine) continue;
    std::string xexpr = "1";
    if (ps.style == "boxes" && grouped) {
      const double off = (static_cast<double>(box_i) - (nboxes - 1) / 2.0) * width;
      xexpr = "($1" + std::string(off < 0 ? "" : "+") + Num(off) + ")";
    }
    if (ps.style == "boxes") ++box_i;
    std::string cols = xexpr + ":2";
    if (!ps.y_err.empty()) cols += ":3";
    plot += StrCat(plot.size() > 5 ? ", \\\n     " : "", "hb_data index ", s, " using ", cols,
                   SeriesWith(ps, EffectiveWith(ps)),
                   titles && ps.in_key ? " title " + GpQuote(ps.label) : std::string(" notitle"));
  }
  return plot + "\n";
}

std::string MultiPanelScript(const Plot& p) {
  std::vector<std::string> panels;
  for (const auto& s : p.series)
    if (std::find(panels.begin(), panels.end(), s.panel) == panels.end()) panels.push_back(s.panel);
  const int n = static_cast<int>(panels.size());
  int cols = p.panel_columns > 0 ? p.panel_columns
                                 : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  cols = std::max(1, std::min(cols, n));
  const int rows = (n + cols - 1) / cols;
  // Legend entries: each (label, colour, dash) once, in first-appearance order.
  std::vector<size_t> key;
  for (size_t s = 0; s < p.series.size(); ++s) {
    if (!p.series[s].in_key) continue;
    bool dup = false;
    for (size_t k : key) dup = dup || p.series[k].label == p.series[s].label;
    if (!dup) key.push_back(s);
  }
  const int panel_w = 420, panel_h = 320, title_px = 44;
  const int width = std::max(640, cols * panel_w + 40);
  const int per_row = std::max(1, width / 190);
  const int key_rows = key.empty() ? 0 : (static_cast<int>(key.size()) + per_row - 1) / per_row;
  const int key_px = key.empty() ? 0 : 24 * key_rows + 24;
  const int height = rows * panel_h + title_px + key_px;
  const double th = static_cast<double>(title_px) / height,
               kh = static_cast<double>(key_px) / height;
  const double pw = 1.0 / cols, ph = (1.0 - th - kh) / rows;
  size_t nboxes = 0;
  double bw = 0.8;
  const std::string axes = AxisSettings(p, &nboxes, &bw);

  std::string body = "reset\n";
  body += "set multiplot title " + GpQuote(p.title) + " font ',13' noenhanced\n";
  body += "unset key\nset lmargin 9\nset rmargin 2\nset tmargin 2.2\nset bmargin 3.6\n";
  body += axes;
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    std::vector<size_t> idx;
    for (size_t s = 0; s < p.series.size(); ++s)
      if (p.series[s].panel == panels[i]) idx.push_back(s);
    body += StrCat("# panel ", i, ": ", panels[i], "\n");
    body += "set origin " + Num(c * pw) + ", " + Num(1.0 - th - (r + 1) * ph) + "\n";
    body += "set size " + Num(pw) + ", " + Num(ph) + "\n";
    body += "set title " + GpQuote(panels[i]) + " noenhanced\n";
    const bool bottom = i + cols >= n;  // no panel below it
    body += "set xlabel " + GpQuote(bottom ? p.xlabel : "") + " noenhanced\n";
    body += "set ylabel " + GpQuote(c == 0 ? p.ylabel : "") + " noenhanced\n";
    body += PlotCommand(p, idx, false, nboxes, bw);
  }
  if (!key.empty()) {
    body += "# shared legend below the panels\n";
    body += "set origin 0, 0\nset size 1, " + Num(kh) + "\n";
    body += "unset title\nunset xlabel\nunset ylabel\nunset border\nunset tics\nunset grid\n";
    body += "unset logscale\nset xrange [0:1]\nset yrange [0:1]\n";
    body += "set lmargin 0\nset rmargin 0\nset tmargin 0\nset bmargin 0\n";
    body += StrCat("set key center center horizontal maxcols ", per_row,
                   " samplen 3 width 2 reverse Left noenhanced\n");
    // A curve outside the range first: gnuplot 5.4 asserts on a plot made of keyentry only.
    body += "plot 2 notitle";
    for (size_t k = 0; k < key.size(); ++k) {
      const PlotSeries& ps = p.series[key[k]];
      std::string with = EffectiveWith(ps);
      if (with == "boxerrorbars") with = "boxes";
      if (with == "yerrorlines") with = "linespoints";
      if (with == "yerrorbars") with = "points";
      body += StrCat(", \\\n     keyentry", SeriesWith(ps, with), " title ", GpQuote(ps.label));
    }
    body += "\n";
  }
  body += "unset multiplot\n";
  std::string g;
  g += StrCat("set terminal pngcairo size ", width, ",", height,
              " font 'DejaVu Sans,11' noenhanced\n");
  g += "set output hb_png\n" + body;
  g += StrCat("set terminal svg size ", width, ",", height, " font 'DejaVu Sans,11' noenhanced\n");
  g += "set output hb_svg\n" + body + "set output\n";
  return g;
}

}  // namespace

std::string PlotToGnuplotScript(const Plot& p) {
  std::string g;
  g += "# gnuplot script generated by hribench for plot " + p.name + ".\n";
  g += "# Re-run from this folder with: gnuplot " + p.name + ".gp\n";
  g += "if (!exists('hb_png')) hb_png = " + GpQuote(p.name + ".png") + "\n";
  g += "if (!exists('hb_svg')) hb_svg = " + GpQuote(p.name + ".svg") + "\n";
  g += "hb_data = " + GpQuote(p.name + ".dat") + "\n";
  bool multi = false;
  for (const auto& s : p.series) multi = multi || !s.panel.empty();
  if (multi) return g + MultiPanelScript(p);
  g += "set title " + GpQuote(p.title) + " noenhanced\n";
  g += "set xlabel " + GpQuote(p.xlabel) + " noenhanced\n";
  g += "set ylabel " + GpQuote(p.ylabel) + " noenhanced\n";
  if (p.key == "below")
    g += "set key below horizontal maxcols 4 noenhanced\n";
  else if (p.key == "inside")
    g += "set key inside left top opaque box noenhanced\n";
  else
    g += "set key outside right top vertical noenhanced\n";
  size_t nboxes = 0;
  double width = 0.8;
  g += AxisSettings(p, &nboxes, &width);
  std::vector<size_t> all(p.series.size());
  for (size_t s = 0; s < all.size(); ++s) all[s] = s;
  const std::string plot = PlotCommand(p, all, true, nboxes, width);
  g += StrCat("set terminal pngcairo size ", p.width, ",", p.height,
              " font 'DejaVu Sans,11' noenhanced\n");
  g += "set output hb_png\n" + plot;
  g += StrCat("set terminal svg size ", p.width, ",", p.height,
              " font 'DejaVu Sans,11' noenhanced\n");
  g += "set output hb_svg\nreplot\nset output\n";
  return g;
}

void WritePlot(const Plot& p, const std::string& dir) {
  ValidatePlot(p);
  const std::string stem = dir + "/" + p.name;
  WriteFileAtomic(stem + ".dat", PlotToData(p));
  WriteFileAtomic(stem + ".gp", PlotToGnuplotScript(p));
  const std::string suffix = StrCat(".tmp.", ::getpid());
  const std::string png_tmp = "." + p.name + ".png" + suffix;
  const std::string svg_tmp = "." + p.name + ".svg" + suffix;
  ProcessOptions run_in;
  run_in.cwd = dir;
  run_in.capture_stdout = false;
  const ProcessResult gp =
      RunProcess({"gnuplot", "-e", "hb_png=" + GpQuote(png_tmp) + "; hb_svg=" + GpQuote(svg_tmp),
                  p.name + ".gp"},
                 run_in);
  const int rc = gp.code;
  const std::string err =
      rc == 127 ? gp.err + "hribench: cannot run gnuplot (install gnuplot-nox)\n" : gp.err;
  auto cleanup = [&] {
    std::remove((dir + "/" + png_tmp).c_str());
    std::remove((dir + "/" + svg_tmp).c_str());
  };
  if (rc != 0) {
    cleanup();
    throw Error(StrCat(stem, ".gp: gnuplot failed (exit ", rc, "):\n", err));
  }
  // gnuplot writes in place; copying through WriteFileAtomic makes the final files appear whole.
  try {
    const std::string png = ReadFile(dir + "/" + png_tmp);
    const std::string svg = ReadFile(dir + "/" + svg_tmp);
    if (png.empty() || svg.empty())
      throw Error(stem + ".gp: gnuplot produced an empty image:\n" + err);
    WriteFileAtomic(stem + ".png", png);
    WriteFileAtomic(stem + ".svg", svg);
  } catch (...) {
    cleanup();
    throw;
  }
  cleanup();
}

}  // namespace hribench::exp
