#include "experiments/harness/outputs.h"

#include <fcntl.h>
#include <sys/wait.h>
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
  const bool needs = (quote_empty && s.empty()) || s.find_first_of(",\"\r\n") != std::string::npos ||
                     (!s.empty() && (s.front() == ' ' || s.back() == ' ' || s.front() == '\t' ||
                                     s.back() == '\t'));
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
      case '\\': out += "\\textbackslash{}"; break;
      case '{': out += "\\{"; break;
      case '}': out += "\\}"; break;
      case '$': out += "\\$"; break;
      case '&': out += "\\&"; break;
      case '#': out += "\\#"; break;
      case '_': out += "\\_"; break;
      case '%': out += "\\%"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      case '\r': break;
      case '\n': out += ' '; break;
      default: out += c;
    }
  }
  return out;
}

std::string TableToLatex(const Table& t) {
  std::string spec;
  for (size_t c = 0; c < t.columns.size(); ++c) spec += IsNumericColumn(t, c) ? 'r' : 'l';
  std::string out = "% Generated by hribench from table " + t.name + ". Needs \\usepackage{booktabs}.\n";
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
        if (!closed)
          throw Error(StrCat(source, ":", open_line, ": unterminated quoted field"));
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
      throw Error(StrCat(source, ":", record_lines[r], ": row has ", rec.size(), " fields, header (line ",
                         record_lines[0], ") has ", ncols));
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
  static const std::vector<std::string> styles = {"lines", "points",      "linespoints", "boxes",
                                                  "yerrorbars", "yerrorlines", "steps", "impulses"};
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

// Runs `gnuplot args...` in `dir`; returns its exit status, collecting stderr into *err.
int RunGnuplot(const std::string& dir, const std::vector<std::string>& args, std::string* err) {
  // Everything the child needs is prepared before fork: between fork and exec a multi-threaded
  // parent's child may only call async-signal-safe functions (no malloc, no stdio).
  std::vector<char*> argv;
  static char prog[] = "gnuplot";
  argv.push_back(prog);
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  static const char kChdirFailed[] = "hribench: cannot chdir into the plot folder\n";
  static const char kExecFailed[] = "hribench: cannot run gnuplot (install gnuplot-nox)\n";
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0) throw Error(std::string("gnuplot: pipe failed: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    throw Error(std::string("gnuplot: fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(pipefd[0]);
    ::dup2(pipefd[1], 2);
    const int devnull = ::open("/dev/null", O_RDWR | O_CLOEXEC);
    if (devnull >= 0) {
      ::dup2(devnull, 0);
      ::dup2(devnull, 1);
    }
    if (::chdir(dir.c_str()) != 0) {
      if (::write(2, kChdirFailed, sizeof(kChdirFailed) - 1) < 0) ::_exit(127);
      ::_exit(127);
    }
    ::execvp("gnuplot", argv.data());
    if (::write(2, kExecFailed, sizeof(kExecFailed) - 1) < 0) ::_exit(127);
    ::_exit(127);
  }
  ::close(pipefd[1]);
  char buf[4096];
  ssize_t r;
  while ((r = ::read(pipefd[0], buf, sizeof(buf))) != 0) {
    if (r < 0) {
      if (errno == EINTR) continue;
      break;
    }
    err->append(buf, static_cast<size_t>(r));
  }
  ::close(pipefd[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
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

std::string PlotToGnuplotScript(const Plot& p) {
  std::string g;
  g += "# gnuplot script generated by hribench for plot " + p.name + ".\n";
  g += "# Re-run from this folder with: gnuplot " + p.name + ".gp\n";
  g += "if (!exists('hb_png')) hb_png = " + GpQuote(p.name + ".png") + "\n";
  g += "if (!exists('hb_svg')) hb_svg = " + GpQuote(p.name + ".svg") + "\n";
  g += "hb_data = " + GpQuote(p.name + ".dat") + "\n";
  g += "set title " + GpQuote(p.title) + " noenhanced\n";
  g += "set xlabel " + GpQuote(p.xlabel) + " noenhanced\n";
  g += "set ylabel " + GpQuote(p.ylabel) + " noenhanced\n";
  g += "set grid\nset key outside right top noenhanced\n";
  // Bars start at zero on a linear axis (autoscale would start them at the smallest value).
  size_t nboxes = 0;
  bool nonneg = true;
  for (const auto& s : p.series) {
    nboxes += s.style == "boxes";
    for (double y : s.y) nonneg = nonneg && !(y < 0);
  }
  const bool bars_from_zero = nboxes > 0 && nonneg && !p.logy;
  // Margins inside autoscaled linear axes so points at the extremes are not drawn on the border
  // (on log axes autoscaling already extends to the next decade).
  const std::string ox = p.logx ? "0" : "graph 0.03", oy = p.logy ? "0" : "graph 0.05";
  g += "set offsets " + ox + ", " + ox + ", " + oy + ", " + (bars_from_zero ? "0" : oy) + "\n";
  if (bars_from_zero) g += "set yrange [0:*]\n";
  if (p.logx) g += "set logscale x\n";
  if (p.logy) g += "set logscale y\n";
  if (!p.xtics.empty()) {
    g += "set xtics (";
    for (size_t i = 0; i < p.xtics.size(); ++i)
      g += StrCat(i ? ", " : "", GpQuote(p.xtics[i]), " ", i);
    g += ") rotate by -30 noenhanced\n";
    g += StrCat("set xrange [-0.5:", p.xtics.size() - 0.5, "]\n");
  }
  // Grouped bars: several "boxes" series on a categorical axis share each category's slot.
  const bool grouped = !p.xtics.empty() && nboxes > 1;
  const double width = grouped ? 0.8 / static_cast<double>(nboxes) : 0.8;
  if (nboxes > 0) {
    g += "set style fill solid 0.6 border -1\n";
    g += StrCat("set boxwidth ", Num(width), " absolute\n");
  }
  g += "set bars small\n";
  std::string plot = "plot ";
  size_t box_i = 0;
  for (size_t s = 0; s < p.series.size(); ++s) {
    const PlotSeries& ps = p.series[s];
    std::string xexpr = "1";
    if (ps.style == "boxes" && grouped) {
      const double off = (static_cast<double>(box_i) - (nboxes - 1) / 2.0) * width;
      xexpr = "($1" + std::string(off < 0 ? "" : "+") + Num(off) + ")";
    }
    if (ps.style == "boxes") ++box_i;
    std::string with = ps.style;
    std::string cols = xexpr + ":2";
    if (!ps.y_err.empty()) {
      cols += ":3";
      if (ps.style == "boxes") with = "boxerrorbars";
      else if (ps.style == "lines" || ps.style == "linespoints" || ps.style == "points" ||
               ps.style == "steps" || ps.style == "impulses")
        with = "yerrorlines";
    }
    plot += StrCat(s ? ", \\\n     " : "", "hb_data index ", s, " using ", cols, " with ", with,
                   " title ", GpQuote(ps.label));
  }
  g += "set terminal pngcairo size 1000,640 font 'DejaVu Sans,11' noenhanced\n";
  g += "set output hb_png\n" + plot + "\n";
  g += "set terminal svg size 1000,640 font 'DejaVu Sans,11' noenhanced\n";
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
  std::string err;
  const int rc = RunGnuplot(dir, {"-e", "hb_png=" + GpQuote(png_tmp) + "; hb_svg=" + GpQuote(svg_tmp),
                                  p.name + ".gp"},
                            &err);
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
