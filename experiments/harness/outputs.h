// Output layer of the runner: writes Tables (core/util/table.h) as CSV, Markdown, LaTeX and JSON,
// reads CSV tables back (ours and the thesis's reference tables in results/reference/thesis/), and
// draws Plots (experiments/experiment.h) with gnuplot as PNG and SVG.
//
// Determinism: every number goes through Table::Format (fixed per-column precision), files are
// produced by pure string functions and written with hribench::WriteFileAtomic, so the same values
// give byte-identical files and a crash never leaves a half-written one.
#pragma once

#include <string>

#include "core/util/table.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {

// ---- Tables ---------------------------------------------------------------------------------

// Writes dir/<t.name>.csv, .md, .tex and .json (the four strings below). Creates `dir`.
// Throws hribench::Error when t.name is empty or contains '/', or when a file cannot be written.
void WriteTable(const Table& t, const std::string& dir);

// CSV as in RFC 4180, except that lines end in "\n" (like the thesis reference files): header =
// column names, one line per row. A field is quoted ("...", inner quotes doubled) when it contains
// ',', '"', CR or LF, or has leading/trailing blanks; in a one-column table an empty field is
// written as "" so that the row does not read back as a blank line.
std::string TableToCsv(const Table& t);

// GitHub pipe table: "### title" heading line (name if no title), blank line, header of labels ("label (unit)", label
// defaulting to the name), alignment row (numeric columns right-aligned), rows, then the notes as
// a paragraph. '|' and '\' in cells are backslash-escaped, newlines become <br>.
std::string TableToMarkdown(const Table& t);
// Only the pipe table (header, alignment row, rows) of TableToMarkdown; reports embed it.
std::string MarkdownPipeTable(const Table& t);

// LaTeX table float with booktabs rules (\toprule, \midrule, \bottomrule), \caption{title},
// \label{tab:<name>}, text columns 'l' and numeric columns 'r'; notes as a \par below the tabular.
// All LaTeX special characters (\ { } $ & # ^ _ % ~) in any text are escaped.
std::string TableToLatex(const Table& t);
// Escapes LaTeX special characters; newlines become spaces.
std::string LatexEscape(const std::string& s);

// {"name","title","notes","thesis_reference","columns":[{"name","label","unit","precision"}],
//  "rows":[["cell text", ...], ...]} with keys in this order, two-space indent, trailing newline.
// Cells are the Table::Format text (numbers as strings) so the JSON is byte-stable.
std::string TableToJson(const Table& t);

// Reads a CSV table (ours or a thesis reference CSV). The table's name is the file stem; column
// labels and units are empty. A cell that parses completely as a decimal number becomes kInt
// ("-12"; no leading zeros, no '+', fits int64) or kReal ("3.50", "1e-3", "nan", "inf", "-inf"),
// anything else kText; an empty field is kEmpty. A column's precision is the largest number of
// digits after the point among its real cells (4 if it has none), so Format gives back the text.
// Accepts LF or CRLF line ends and a UTF-8 BOM. Throws hribench::Error "PATH:LINE: ..." for an
// unreadable file, an empty file, an unterminated quoted field, a stray quote, or a row whose field
// count differs from the header's.
Table ReadCsvTable(const std::string& path);
// Same on CSV text; `source` names it in error messages.
Table ParseCsvTable(const std::string& text, const std::string& source, const std::string& name);

// ---- Plots ----------------------------------------------------------------------------------

// Writes dir/<p.name>.dat (one data block per series: "x y" or "x y yerr", blocks separated by two
// blank lines so gnuplot's `index i` selects series i), dir/<p.name>.gp (a gnuplot script that a
// researcher can re-run with `cd dir && gnuplot <name>.gp`; it writes <name>.png with pngcairo and
// <name>.svg), then runs gnuplot as a subprocess in `dir` to render the PNG and SVG. gnuplot is
// given temporary output names and the images are then moved into place atomically.
//  - xtics non-empty: categorical axis, label i at x = i (series x values are used as given).
//  - logx/logy: logarithmic axes (gnuplot ignores non-positive values).
//  - y_err non-empty (same size as y): error bars; style "yerrorbars" draws bars only,
//    "lines"/"linespoints"/"points" become yerrorlines, "boxes" becomes boxerrorbars.
//  - Valid styles: lines, points, linespoints, boxes, yerrorbars, yerrorlines, steps, impulses.
//  - Several "boxes" series on a categorical axis are drawn as grouped bars.
// Output is deterministic: the SVG gnuplot 5.4 writes carries no date, the PNG no timestamp.
// Throws hribench::Error naming the plot for bad input (empty name, no points, x/y/y_err sizes
// differ, unknown style) and with gnuplot's stderr when gnuplot fails or cannot be started.
void WritePlot(const Plot& p, const std::string& dir);

// The two files' contents (used by WritePlot; exposed for tests).
std::string PlotToData(const Plot& p);
std::string PlotToGnuplotScript(const Plot& p);

}  // namespace hribench::exp
