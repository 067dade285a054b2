#include "experiments/harness/check.h"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/table.h"
#include "experiments/harness/outputs.h"

namespace hribench::exp {

namespace {

namespace fs = std::filesystem;

struct Tol {
  double abs = 0, rel = 0;
};

struct TableTols {
  int line = 0;
  bool has_default = false;
  Tol table_default;
  std::map<std::string, std::pair<Tol, int>> columns;  // column -> (tolerance, line)
};

struct Tolerances {
  Tol global;
  std::map<std::string, TableTols> tables;
};

std::string Where(const std::string& file, const YAML::Mark& m) {
  return m.line >= 0 ? StrCat(file, ":", m.line + 1) : file;
}

// Parses {abs: A, rel: R}; appends errors and returns false on failure.
bool ParseTol(const YAML::Node& n, const std::string& file, const std::string& what, Tol* out,
              std::vector<std::string>* errors) {
  if (!n.IsMap()) {
    errors->push_back(Where(file, n.Mark()) + ": " + what +
                      ": expected a map like {abs: 0.5, rel: 0.01}");
    return false;
  }
  bool ok = true;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    double* dst = key == "abs" ? &out->abs : key == "rel" ? &out->rel : nullptr;
    if (!dst) {
      errors->push_back(Where(file, it->first.Mark()) + ": " + what + ": unknown key '" + key +
                        "' (expected: abs, rel)");
      ok = false;
      continue;
    }
    double v = -1;
    try {
      v = it->second.as<double>();
    } catch (const YAML::Exception&) {
      v = -1;
    }
    if (!(v >= 0) || !std::isfinite(v)) {
      errors->push_back(Where(file, it->second.Mark()) + ": " + what + "." + key +
                        ": expected a non-negative number, got '" +
                        (it->second.IsScalar() ? it->second.Scalar() : std::string("(not a scalar)")) +
                        "'");
      ok = false;
      continue;
    }
    *dst = v;
  }
  return ok;
}

Tolerances ParseTolerances(const std::string& file, std::vector<std::string>* errors) {
  Tolerances t;
  if (!FileExists(file)) return t;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    errors->push_back(Where(file, e.mark) + ": invalid YAML: " + e.msg);
    return t;
  }
  if (root.IsNull()) return t;
  if (!root.IsMap()) {
    errors->push_back(Where(file, root.Mark()) + ": expected a map with keys default, tables");
    return t;
  }
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (key == "default") {
      ParseTol(it->second, file, "default", &t.global, errors);
    } else if (key == "tables") {
      const YAML::Node& tables = it->second;
      if (tables.IsNull()) continue;
      if (!tables.IsMap()) {
        errors->push_back(Where(file, tables.Mark()) + ": tables: expected a map of table names");
        continue;
      }
      for (auto ti = tables.begin(); ti != tables.end(); ++ti) {
        const std::string tname = ti->first.as<std::string>();
        TableTols& tt = t.tables[tname];
        tt.line = ti->first.Mark().line + 1;
        if (ti->second.IsNull()) continue;
        if (!ti->second.IsMap()) {
          errors->push_back(Where(file, ti->second.Mark()) + ": tables." + tname +
                            ": expected a map of column names to {abs, rel}");
          continue;
        }
        for (auto ci = ti->second.begin(); ci != ti->second.end(); ++ci) {
          const std::string cname = ci->first.as<std::string>();
          Tol tol;
          if (!ParseTol(ci->second, file, "tables." + tname + "." + cname, &tol, errors)) continue;
          if (cname == "default") {
            tt.has_default = true;
            tt.table_default = tol;
          } else {
            tt.columns[cname] = {tol, ci->first.Mark().line + 1};
          }
        }
      }
    } else {
      errors->push_back(Where(file, it->first.Mark()) + ": unknown key '" + key +
                        "' (expected: default, tables)");
    }
  }
  return t;
}

std::vector<std::string> CsvStems(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".csv") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Timing tables (Table::timing, flagged in their .json) are measurements, never golden.
bool IsTimingTable(const std::string& tables_dir, const std::string& stem) {
  const std::string j = tables_dir + "/" + stem + ".json";
  if (!FileExists(j)) return false;
  const auto parsed = nlohmann::json::parse(ReadFile(j), nullptr, /*allow_exceptions=*/false);
  return parsed.is_object() && parsed.value("timing", false);
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

bool IsNum(const Cell& c) { return c.kind == Cell::Kind::kInt || c.kind == Cell::Kind::kReal; }
double AsDouble(const Cell& c) {
  return c.kind == Cell::Kind::kInt ? static_cast<double>(c.integer) : c.real;
}

void CompareTable(const std::string& name, const Table& g, const Table& r, const Tolerances& tols,
                  CheckReport* rep) {
  std::vector<int> run_col(g.columns.size(), -1);
  for (size_t c = 0; c < g.columns.size(); ++c) {
    run_col[c] = r.ColumnIndex(g.columns[c].name);
    if (run_col[c] < 0) {
      rep->errors.push_back(name + ": column '" + g.columns[c].name +
                            "' of the golden table is missing from the run");
    }
  }
  for (const auto& rc : r.columns)
    if (g.ColumnIndex(rc.name) < 0) {
      rep->errors.push_back(name + ": run has extra column '" + rc.name +
                            "' not in the golden table (re-bless with `make golden` if intended)");
    }
  if (g.rows.size() != r.rows.size()) {
    rep->errors.push_back(StrCat(name, ": golden has ", g.rows.size(), " rows, run has ",
                                 r.rows.size()));
    return;
  }
  ++rep->tables_compared;
  // Common columns are still compared when a column is missing, so one report shows everything.

  const auto tt = tols.tables.find(name);
  for (size_t c = 0; c < g.columns.size(); ++c) {
    if (run_col[c] < 0) continue;
    const size_t rcol = static_cast<size_t>(run_col[c]);
    Tol tol = tols.global;
    if (tt != tols.tables.end()) {
      if (tt->second.has_default) tol = tt->second.table_default;
      const auto ci = tt->second.columns.find(g.columns[c].name);
      if (ci != tt->second.columns.end()) tol = ci->second.first;
    }
    for (size_t row = 0; row < g.rows.size(); ++row) {
      ++rep->cells_compared;
      const Cell& gc = g.rows[row][c];
      const Cell& rc = r.rows[row][rcol];
      const std::string gs = g.Format(row, c), rs = r.Format(row, rcol);
      const std::string head = StrCat(name, " row ", row + 1, " (key=",
                                      g.columns.empty() ? "" : g.Format(row, 0), ") column ",
                                      g.columns[c].name, ": golden ", gs.empty() ? "(empty)" : gs,
                                      ", run ", rs.empty() ? "(empty)" : rs);
      if (IsNum(gc) && IsNum(rc)) {
        const double gv = AsDouble(gc), rv = AsDouble(rc);
        if (!std::isfinite(gv) || !std::isfinite(rv)) {
          const bool same = (std::isnan(gv) && std::isnan(rv)) || gv == rv;
          if (!same) rep->differences.push_back(head + ", non-finite values differ");
          continue;
        }
        const double diff = std::fabs(gv - rv);
        const double limit = std::max(tol.abs, tol.rel * std::fabs(gv));
        // Slack for the decimal text both sides were parsed from.
        const double slack = 1e-9 * std::max({1.0, std::fabs(gv), std::fabs(rv)});
        if (diff > limit + slack)
          rep->differences.push_back(head + ", |diff| " + Num(diff) + " > tol " + Num(limit));
      } else if (gs != rs || gc.kind != rc.kind) {
        rep->differences.push_back(head + ", text differs");
      }
    }
  }
}

}  // namespace

CheckReport CheckAgainstGolden(const CheckOptions& options) {
  CheckReport rep;
  if (!fs::is_directory(options.golden_dir)) {
    rep.errors.push_back(options.golden_dir + ": golden folder does not exist");
    return rep;
  }
  const std::string tables_dir = options.run_dir + "/tables";
  if (!fs::is_directory(tables_dir))
    rep.errors.push_back(tables_dir + ": run has no tables folder");
  const std::string tol_file = options.golden_dir + "/tolerances.yaml";
  const Tolerances tols = ParseTolerances(tol_file, &rep.errors);
  const std::vector<std::string> golden = CsvStems(options.golden_dir);
  if (golden.empty()) rep.errors.push_back(options.golden_dir + ": no golden <name>.csv tables");
  const std::set<std::string> golden_set(golden.begin(), golden.end());
  for (const auto& [tname, tt] : tols.tables)
    if (!golden_set.count(tname))
      rep.errors.push_back(StrCat(tol_file, ":", tt.line, ": tables: unknown table '", tname,
                                  "' (no ", tname, ".csv in ", options.golden_dir, ")"));

  for (const auto& name : golden) {
    Table g, r;
    try {
      g = ReadCsvTable(options.golden_dir + "/" + name + ".csv");
    } catch (const Error& e) {
      rep.errors.push_back(e.what());
      continue;
    }
    const auto tt = tols.tables.find(name);
    if (tt != tols.tables.end())
      for (const auto& [cname, tl] : tt->second.columns)
        if (g.ColumnIndex(cname) < 0)
          rep.errors.push_back(StrCat(tol_file, ":", tl.second, ": tables.", name,
                                      ": unknown column '", cname, "' (not in the golden table)"));
    const std::string run_csv = tables_dir + "/" + name + ".csv";
    if (!FileExists(run_csv)) {
      rep.errors.push_back(name + ": golden table missing from the run (" + run_csv + ")");
      continue;
    }
    try {
      r = ReadCsvTable(run_csv);
    } catch (const Error& e) {
      rep.errors.push_back(e.what());
      continue;
    }
    CompareTable(name, g, r, tols, &rep);
  }
  // The other direction: a table the run produces that nobody checks is reported too.
  for (const auto& name : CsvStems(tables_dir))
    if (!golden_set.count(name) && !IsTimingTable(tables_dir, name))
      rep.errors.push_back(name + ": run table missing from the golden folder (" +
                           options.golden_dir + "/" + name +
                           ".csv); bless it with hribench "
                           "golden or check the run");
  return rep;
}

void WriteGolden(const std::string& run_dir, const std::string& golden_dir) {
  const std::string tables_dir = run_dir + "/tables";
  std::vector<std::string> stems;
  for (const auto& s : CsvStems(tables_dir))
    if (!IsTimingTable(tables_dir, s)) stems.push_back(s);
  if (stems.empty()) throw Error(tables_dir + ": no <name>.csv tables to bless");
  MakeDirs(golden_dir);
  for (const auto& s : stems)
    WriteFileAtomic(golden_dir + "/" + s + ".csv", ReadFile(tables_dir + "/" + s + ".csv"));
  const std::set<std::string> keep(stems.begin(), stems.end());
  for (const auto& s : CsvStems(golden_dir))
    if (!keep.count(s)) fs::remove(golden_dir + "/" + s + ".csv");
  const std::string tol = golden_dir + "/tolerances.yaml";
  if (!FileExists(tol))
    WriteFileAtomic(tol,
                    "# Tolerances for `hribench check RUN --against <this folder>` (experiments/harness/check.h).\n"
                    "# A numeric cell passes when |golden - run| <= abs OR <= rel * |golden|;\n"
                    "# text cells must match exactly. Per table and column, e.g.:\n"
                    "#   tables:\n"
                    "#     table_3_3_descriptor_cv_accuracy:\n"
                    "#       visual_mean: {abs: 0.5}\n"
                    "#       visual_std: {abs: 1.0, rel: 0.05}\n"
                    "default: {abs: 0, rel: 0}\n"
                    "tables: {}\n");
}

}  // namespace hribench::exp
