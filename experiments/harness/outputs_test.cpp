#include "experiments/harness/outputs.h"

#include <unistd.h>

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/plot_style.h"
#include "experiments/harness/report.h"

using namespace hribench;
using namespace hribench::exp;
namespace fs = std::filesystem;

namespace {

std::string TempDir(const std::string& tag) {
  const std::string d = (fs::temp_directory_path() /
                         ("hribench_outputs_test_" + tag + "_" + std::to_string(::getpid())))
                            .string();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

Table SampleTable() {
  Table t;
  t.name = "table_x_sample";
  t.title = "Accuracy & size of 100% _special_ {things} #1";
  t.notes = "Computed on the small profile; a|b.";
  t.thesis_reference = "table_3_9_local_features_knn";
  t.columns = {{"feature", "Feature", 4, ""},
               {"accuracy", "Accuracy", 2, "%"},
               {"count", "", 4, ""},
               {"ratio", "Ratio", 3, ""}};
  t.AddRow({"plain", 51.234, 3, 0.5});
  t.AddRow({"comma, inside", 7.0, -4, -0.0});
  t.AddRow({"quote \"q\" here", 1e-9, int64_t{123456789012}, std::nan("")});
  t.AddRow({"multi\nline", Cell::Empty(), 0, std::numeric_limits<double>::infinity()});
  t.AddRow({"pipe | back\\slash $x^2$ ~ _", 99.995, 1, 2.0});
  t.AddRow({" lead space", 1.0, 2, 3.0});
  return t;
}

}  // namespace

TEST_CASE("CSV round trip keeps commas, quotes, newlines and numbers") {
  const Table t = SampleTable();
  const std::string csv = TableToCsv(t);
  CHECK(csv.find("\"comma, inside\"") != std::string::npos);
  CHECK(csv.find("\"quote \"\"q\"\" here\"") != std::string::npos);
  CHECK(csv.find("\"multi\nline\"") != std::string::npos);
  CHECK(csv.substr(0, csv.find('\n')) == "feature,accuracy,count,ratio");
  const Table back = ParseCsvTable(csv, "mem.csv", t.name);
  REQUIRE(back.columns.size() == t.columns.size());
  REQUIRE(back.rows.size() == t.rows.size());
  for (size_t r = 0; r < t.rows.size(); ++r)
    for (size_t c = 0; c < t.columns.size(); ++c) CHECK(back.Format(r, c) == t.Format(r, c));
  CHECK(back.rows[0][0].kind == Cell::Kind::kText);
  CHECK(back.rows[0][1].kind == Cell::Kind::kReal);
  CHECK(back.rows[0][1].real == Approx(51.23));
  CHECK(back.rows[1][2].kind == Cell::Kind::kInt);
  CHECK(back.rows[1][2].integer == -4);
  CHECK(back.rows[2][2].integer == 123456789012);
  CHECK(std::isnan(back.rows[2][3].real));
  CHECK(back.rows[3][1].empty());
  CHECK(back.columns[1].precision == 2);
  CHECK(back.columns[3].precision == 3);
  // Writing what we read gives the same bytes.
  CHECK(TableToCsv(back) == csv);
}

TEST_CASE("CSV reader: identifiers stay text, CRLF and BOM accepted, one-column empties") {
  const Table t =
      ParseCsvTable("\xEF\xBB\xBFid,code,v,e\r\nV1,007,2.50,1e-3\r\nX,+5,1,2E+1\r\n", "m.csv", "m");
  REQUIRE(t.rows.size() == 2);
  CHECK(t.columns[0].name == "id");
  CHECK(t.rows[0][1].kind == Cell::Kind::kText);
  CHECK(t.rows[1][1].kind == Cell::Kind::kText);
  CHECK(t.rows[0][2].kind == Cell::Kind::kReal);
  CHECK(t.rows[1][2].kind == Cell::Kind::kInt);
  CHECK(t.Format(0, 2) == "2.50");
  CHECK(t.rows[0][3].kind == Cell::Kind::kReal);
  CHECK(t.Format(0, 3) == "0.001");
  CHECK(t.Format(1, 3) == "20.000");

  Table one;
  one.name = "one";
  one.columns = {{"x", "", 2, ""}};
  one.AddRow({Cell::Empty()});
  one.AddRow({1.5});
  const Table back = ParseCsvTable(TableToCsv(one), "one.csv", "one");
  REQUIRE(back.rows.size() == 2);
  CHECK(back.rows[0][0].empty());
}

TEST_CASE("Malformed CSV throws naming file and line") {
  try {
    ParseCsvTable("a,b\n1,2\n3,\"open\n4,5\n", "bad.csv", "bad");
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("bad.csv:3") != std::string::npos);
    CHECK(std::string(e.what()).find("unterminated") != std::string::npos);
  }
  try {
    ParseCsvTable("a,b\n1,2\n3,4,5\n", "rag.csv", "rag");
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("rag.csv:3") != std::string::npos);
    CHECK(std::string(e.what()).find("3 fields") != std::string::npos);
  }
  CHECK_THROWS_AS(ParseCsvTable("a,b\n1,x\"y\n", "s.csv", "s"), Error);
  CHECK_THROWS_AS(ParseCsvTable("", "e.csv", "e"), Error);
  CHECK_THROWS_AS(ReadCsvTable("/nonexistent/dir/t.csv"), Error);
}

TEST_CASE("Every thesis reference CSV reads and writes back byte for byte") {
  const fs::path dir = fs::path(HRIBENCH_SOURCE_DIR) / "results/reference/thesis";
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".csv") continue;
    ++files;
    INFO(e.path().string());
    const Table t = ReadCsvTable(e.path().string());
    CHECK(t.name == e.path().stem().string());
    CHECK(!t.columns.empty());
    CHECK(!t.rows.empty());
    CHECK(TableToCsv(t) == ReadFile(e.path().string()));
  }
  CHECK(files >= 18);
  const Table t = ReadCsvTable((dir / "table_3_3_descriptor_cv_accuracy.csv").string());
  CHECK(t.rows[0][0].kind == Cell::Kind::kText);
  CHECK(t.rows[0][1].kind == Cell::Kind::kInt);
  CHECK(t.rows[0][4].kind == Cell::Kind::kReal);
  CHECK(t.rows[0][4].real == Approx(51.84));
}

TEST_CASE("Markdown and LaTeX escape special characters") {
  const Table t = SampleTable();
  const std::string md = TableToMarkdown(t);
  CHECK(md.find("pipe \\| back\\\\slash") != std::string::npos);
  CHECK(md.find("multi<br>line") != std::string::npos);
  CHECK(md.find("| Accuracy (%) |") != std::string::npos);
  CHECK(md.find("| count |") != std::string::npos);  // empty label -> name
  CHECK(md.find("| --- | ---: | ---: | ---: |") != std::string::npos);
  CHECK(md.find("Computed on the small profile") != std::string::npos);
  CHECK(md.rfind("### Accuracy & size", 0) == 0);

  const std::string tex = TableToLatex(t);
  CHECK(tex.find("\\toprule") != std::string::npos);
  CHECK(tex.find("\\midrule") != std::string::npos);
  CHECK(tex.find("\\bottomrule") != std::string::npos);
  CHECK(tex.find("\\caption{Accuracy \\& size of 100\\% \\_special\\_ \\{things\\} \\#1}") !=
        std::string::npos);
  CHECK(tex.find("back\\textbackslash{}slash \\$x\\textasciicircum{}2\\$ \\textasciitilde{} \\_") !=
        std::string::npos);
  CHECK(tex.find("\\begin{tabular}{lrrr}") != std::string::npos);
  CHECK(tex.find("Accuracy (\\%)") != std::string::npos);
  CHECK(tex.find("multi line") != std::string::npos);
}

TEST_CASE("JSON carries metadata and formatted cells") {
  const auto j = nlohmann::json::parse(TableToJson(SampleTable()));
  CHECK(j["name"] == "table_x_sample");
  CHECK(j["thesis_reference"] == "table_3_9_local_features_knn");
  CHECK(j["columns"][1]["unit"] == "%");
  CHECK(j["columns"][1]["precision"] == 2);
  CHECK(j["rows"][0][1] == "51.23");
  CHECK(j["rows"][1][3] == "0.000");  // no negative zero
  CHECK(j["rows"][2][3] == "nan");
  CHECK(j["rows"][3][3] == "inf");
}

TEST_CASE("WriteTable writes four files, byte-identical on a second write") {
  const std::string d1 = TempDir("t1"), d2 = TempDir("t2");
  const Table t = SampleTable();
  WriteTable(t, d1);
  WriteTable(t, d2);
  for (const char* ext : {".csv", ".md", ".tex", ".json"}) {
    INFO(ext);
    const std::string a = ReadFile(d1 + "/" + t.name + ext);
    CHECK(!a.empty());
    CHECK(a == ReadFile(d2 + "/" + t.name + ext));
  }
  WriteTable(t, d1);  // overwrite in place
  CHECK(ReadFile(d1 + "/" + t.name + ".csv") == ReadFile(d2 + "/" + t.name + ".csv"));
  Table bad = t;
  bad.name = "";
  CHECK_THROWS_AS(WriteTable(bad, d1), Error);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

namespace {
Plot SamplePlot() {
  Plot p;
  p.name = "figure_test";
  p.title = "Repeatability of 'SBP' vs ISS_3D";
  p.xlabel = "scale (mesh resolutions)";
  p.ylabel = "repeatability";
  p.series.push_back({"SBP", {1, 2, 4, 8}, {0.9, 0.8, 0.6, 0.3}, {}, "linespoints"});
  p.series.push_back(
      {"ISS", {1, 2, 4, 8}, {0.7, 0.6, 0.5, 0.4}, {0.05, 0.04, 0.03, 0.02}, "lines"});
  p.logx = true;
  return p;
}
}  // namespace

TEST_CASE("WritePlot renders PNG and SVG deterministically") {
  const std::string d1 = TempDir("p1"), d2 = TempDir("p2");
  Plot p = SamplePlot();
  WritePlot(p, d1);
  WritePlot(p, d2);
  const std::string png = ReadFile(d1 + "/figure_test.png");
  REQUIRE(png.size() > 1000);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const std::string svg = ReadFile(d1 + "/figure_test.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(svg.find("</svg>") != std::string::npos);
  CHECK(png == ReadFile(d2 + "/figure_test.png"));
  CHECK(svg == ReadFile(d2 + "/figure_test.svg"));
  const std::string gp = ReadFile(d1 + "/figure_test.gp");
  CHECK(gp.find("set logscale x") != std::string::npos);
  CHECK(gp.find("yerrorlines") != std::string::npos);
  CHECK(ReadFile(d1 + "/figure_test.dat").find("# series 1: ISS") != std::string::npos);
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(d1)) {
    (void)e;
    ++files;
  }
  CHECK(files == 4);

  // Categorical grouped bars with error bars.
  Plot bars;
  bars.name = "bars";
  bars.title = "Accuracy per descriptor";
  bars.xtics = {"NARF", "PFH", "FPFH"};
  bars.series.push_back({"kNN", {0, 1, 2}, {32.3, 33.0, 36.3}, {2.3, 1.8, 1.6}, "boxes"});
  bars.series.push_back({"SVM", {0, 1, 2}, {40, 41, 45}, {}, "boxes"});
  bars.logy = true;
  WritePlot(bars, d1);
  const std::string bgp = ReadFile(d1 + "/bars.gp");
  CHECK(bgp.find("set xtics (\"NARF\" 0, \"PFH\" 1, \"FPFH\" 2)") != std::string::npos);
  CHECK(bgp.find("boxerrorbars") != std::string::npos);
  CHECK(ReadFile(d1 + "/bars.png").compare(0, 4, "\x89PNG") == 0);
  fs::remove_all(d1);
  fs::remove_all(d2);
}

TEST_CASE("One colour per method in every figure, one line type per secondary variable") {
  // The same method gets the same colour whatever the label adds, and different methods differ.
  CHECK(MethodColor("SBP") == MethodColor("SBP noise 0.1"));
  CHECK(MethodColor("SBP") == MethodColor("sbp"));
  CHECK(MethodColor("SI") == MethodColor("SI s10 n0.3"));
  CHECK(MethodColor("SI") != MethodColor("SHOT"));
  CHECK(MethodColor("SBP") != MethodColor("SBP (RF)"));
  const std::vector<std::string> methods = {"SBP", "SHOT", "FPFH", "SI", "ISS", "Harris3D"};
  for (size_t a = 0; a < methods.size(); ++a)
    for (size_t b = a + 1; b < methods.size(); ++b)
      CHECK(MethodColor(methods[a]) != MethodColor(methods[b]));
  // The rooms of each ImageCLEF edition (one line each in Fig. 3.3) are pairwise distinct.
  for (const std::vector<std::string>& rooms :
       {std::vector<std::string>{"Corridor", "ElevatorArea", "PrinterRoom", "LoungeArea",
                                 "ProfessorOffice", "StudentOffice", "VisioConference",
                                 "TechnicalRoom", "Toilet"},
        std::vector<std::string>{"Corridor", "Hall", "ProfessorOffice", "StudentOffice",
                                 "TechnicalRoom", "Toilet", "Secretary", "VisioConference",
                                 "Warehouse", "ElevatorArea"}})
    for (size_t a = 0; a < rooms.size(); ++a)
      for (size_t b = a + 1; b < rooms.size(); ++b) {
        INFO(rooms[a] << " vs " << rooms[b]);
        CHECK(MethodColor(rooms[a]) != MethodColor(rooms[b]));
      }
  CHECK(MethodColor("some new method") == MethodColor("some new method"));  // stable fallback
  CHECK(SecondaryDashType(0) == 1);
  CHECK(SecondaryDashType(1) != SecondaryDashType(0));

  Plot p = SamplePlot();
  p.series[0].color_key = "SBP";
  p.series[0].dash = 1;
  p.ymin = 0;
  p.ymax = 1;
  const std::string gp = PlotToGnuplotScript(p);
  CHECK(gp.find("lc rgb '" + MethodColor("SBP") + "'") != std::string::npos);
  CHECK(gp.find(StrCat("dt ", SecondaryDashType(1))) != std::string::npos);
  CHECK(gp.find("set yrange [0:1]") != std::string::npos);
  CHECK(gp.find("set key outside") != std::string::npos);  // legends never cover data
}

TEST_CASE("Small multiples: one panel per value, one shared legend, fixed axes") {
  const std::string d = TempDir("pm");
  Plot p;
  p.name = "figure_pr";
  p.title = "precision-recall";
  p.xlabel = "1 - precision";
  p.ylabel = "recall";
  p.xmin = p.ymin = 0;
  p.xmax = p.ymax = 1;
  p.panel_columns = 2;
  for (const char* panel : {"noise 0.1, scale 10", "noise 0.1, scale 20", "noise 0.3, scale 10"})
    for (const char* m : {"SBP", "SI"}) {
      PlotSeries s{m, {0, 0.5, 1}, {0, 0.4, 0.9}, {}, "lines"};
      s.panel = panel;
      p.series.push_back(s);
    }
  WritePlot(p, d);
  const std::string gp = ReadFile(d + "/figure_pr.gp");
  CHECK(gp.find("set multiplot") != std::string::npos);
  CHECK(gp.find("set title 'noise 0.3, scale 10'") != std::string::npos);
  CHECK(gp.find("set xrange [0:1]") != std::string::npos);
  // Each method once in the shared legend (per image: PNG and SVG).
  size_t keys = 0;
  for (size_t pos = 0; (pos = gp.find("keyentry", pos)) != std::string::npos; ++pos) ++keys;
  CHECK(keys == 4);
  CHECK(ReadFile(d + "/figure_pr.png").compare(0, 4, "\x89PNG") == 0);
  CHECK(ReadFile(d + "/figure_pr.svg").find("</svg>") != std::string::npos);
  fs::remove_all(d);
}

TEST_CASE("WritePlot rejects bad input and reports gnuplot errors") {
  const std::string d = TempDir("p3");
  Plot p = SamplePlot();
  p.series[0].style = "sparkles";
  try {
    WritePlot(p, d);
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("sparkles") != std::string::npos);
    CHECK(std::string(e.what()).find("linespoints") != std::string::npos);
  }
  p = SamplePlot();
  p.series[1].y_err.pop_back();
  CHECK_THROWS_AS(WritePlot(p, d), Error);
  p = SamplePlot();
  p.series.clear();
  CHECK_THROWS_AS(WritePlot(p, d), Error);
  // All values non-positive on a log axis: gnuplot itself fails, and its message is in the error.
  p = SamplePlot();
  p.logy = true;
  p.series.resize(1);
  p.series[0].y = {0, -1, -2, 0};
  try {
    WritePlot(p, d);
    FAIL("expected a gnuplot error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("gnuplot failed") != std::string::npos);
  }
  fs::remove_all(d);
}

TEST_CASE("Report shows our tables beside the thesis's") {
  const std::string d = TempDir("r");
  ReportInput in;
  in.title = "Chapter 3 <local features> & kNN";
  in.experiment = "chapter3_local";
  in.description = "3D local features with kNN";
  in.config_text = "experiment: chapter3_local\nparams:\n  k: 5\n";
  Table ours = SampleTable();
  in.tables.push_back(ours);
  Table orphan = SampleTable();
  orphan.name = "table_orphan";
  orphan.thesis_reference = "table_does_not_exist";
  in.tables.push_back(orphan);
  Table plain = SampleTable();
  plain.name = "table_plain";
  plain.thesis_reference = "";
  in.tables.push_back(plain);
  Plot p = SamplePlot();
  in.plots.push_back(p);
  in.findings = {"SBP is **faster** than <FPFH>."};
  in.reference_dir = std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis";
  in.provenance = {{"git_commit", "abc123"},
                   {"dirty", true},
                   {"machine", "box"},
                   {"cores", 2},
                   {"wall_time_s", 12.5}};
  in.failed_jobs = {"deadbeef: boom <x> (logs/deadbeef.log)"};
  WriteReport(in, d);
  const std::string md = ReadFile(d + "/report.md");
  const std::string html = ReadFile(d + "/report.html");
  for (const std::string* s : {&md, &html}) {
    CHECK(s->find("Thesis (reference)") != std::string::npos);
    CHECK(s->find("hribench (this run)") != std::string::npos);
    CHECK(s->find("FPFH") != std::string::npos);   // a row of the thesis table
    CHECK(s->find("36.27") != std::string::npos);  // a number of the thesis table
    CHECK(s->find("51.23") != std::string::npos);  // a number of ours
    CHECK(s->find("table_does_not_exist") != std::string::npos);
    CHECK(s->find("abc123") != std::string::npos);
    CHECK(s->find("deadbeef") != std::string::npos);
    CHECK(s->find("plots/figure_test.png") != std::string::npos);
    CHECK(s->find("k: 5") != std::string::npos);
  }
  CHECK(html.find("<FPFH>") == std::string::npos);
  CHECK(html.find("&lt;FPFH&gt;") != std::string::npos);
  CHECK(html.find("Chapter 3 &lt;local features&gt; &amp; kNN") != std::string::npos);
  CHECK(html.find("<style>") != std::string::npos);
  CHECK(html.find("http") == std::string::npos);  // no external assets
  WriteReport(in, d);
  CHECK(ReadFile(d + "/report.html") == html);
  fs::remove_all(d);
}

TEST_CASE("Report starts with the claims, then warnings and failed jobs; provenance last") {
  const std::string d = TempDir("rc");
  ReportInput in;
  in.title = "Chapter 5";
  in.experiment = "chapter5";
  in.tables.push_back(SampleTable());
  in.plots.push_back(SamplePlot());
  Claim c;
  c.section = "5.1.4.2, Fig. 5.12";
  c.claim = "The best results are obtained with SI";
  c.thesis = "figure only";
  c.ours = "mean AUC SI 0.4 <best>";
  c.verdict = Verdict::kDoesNotHold;
  c.why = "best: SBP";
  c.link = "figure_test";
  in.claims = {c};
  c.claim = "SBP is 16 times smaller";
  c.verdict = Verdict::kNotChecked;
  in.claims.push_back(c);
  in.warnings = {"**WARNING: data sanity failed on Retrieval**"};
  in.failed_jobs = {"abc: boom"};
  in.provenance = {{"git_commit", "abc123"}};
  in.config_text = "experiment: chapter5\n";
  WriteReport(in, d);
  const std::string html = ReadFile(d + "/report.html");
  const size_t claims = html.find("The best results are obtained with SI");
  CHECK(claims != std::string::npos);
  CHECK(html.find("mean AUC SI 0.4 &lt;best&gt;") != std::string::npos);
  CHECK(html.find("does not hold") != std::string::npos);
  CHECK(html.find("href=\"#figure_test\">figure_test</a>") != std::string::npos);
  CHECK(html.find("<figure id=\"figure_test\">") != std::string::npos);
  CHECK(html.find("0 hold, 1 do not hold, 1 not checked (of 2 claims).") != std::string::npos);
  CHECK(claims < html.find("WARNING: data sanity failed"));
  CHECK(html.find("WARNING: data sanity failed") < html.find("abc: boom"));
  CHECK(html.find("abc: boom") < html.find("id=\"figures\""));
  CHECK(html.find("id=\"tables\"") < html.find("id=\"provenance\""));
  CHECK(html.find("id=\"provenance\"") < html.find("id=\"config\""));
  const auto j = nlohmann::json::parse(ReadFile(d + "/claims.json"));
  REQUIRE(j["claims"].size() == 2);
  CHECK(j["claims"][0]["verdict"] == "does not hold");
  CHECK(j["claims"][1]["verdict"] == "not checked");
  CHECK(j["failed_jobs"] == 1);
  const std::string md = ReadFile(d + "/report.md");
  CHECK(md.find("## Thesis claims checked by this run") < md.find("## Figures"));
  CHECK(md.find("**does not hold**") != std::string::npos);
  fs::remove_all(d);
}
