#include "experiments/chapter3/select_command.h"

#include <iomanip>
#include <sstream>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/table.h"
#include "experiments/harness/outputs.h"

namespace hribench::exp {
namespace {

double NumberCell(const Table& t, size_t row, int col, const std::string& path) {
  const Cell& c = t.rows[row][col];
  if (c.kind == Cell::Kind::kInt) return static_cast<double>(c.integer);
  if (c.kind == Cell::Kind::kReal) return c.real;
  throw Error(StrCat(path, ":", row + 2, ": column '", t.columns[col].name,
                     "': expected a number, got '", t.Format(row, col), "'"));
}

}  // namespace

std::vector<eval::SelectionCandidate> ReadSelectionCandidates(const Table& t, const std::string& path) {
  std::vector<eval::SelectionCandidate> cands;
  const int desc = t.ColumnIndex("descriptor"), size = t.ColumnIndex("size"),
            acc = t.ColumnIndex("accuracy");
  if (desc >= 0 && size >= 0 && acc >= 0) {
    int group = t.ColumnIndex("group");
    if (group < 0) group = t.ColumnIndex("modality");
    for (size_t r = 0; r < t.rows.size(); ++r)
      cands.push_back({t.Format(r, desc), group >= 0 ? t.Format(r, group) : "",
                       NumberCell(t, r, size, path), NumberCell(t, r, acc, path)});
    return cands;
  }
  const int div = t.ColumnIndex("division"), lev = t.ColumnIndex("level"),
            dict = t.ColumnIndex("dictionary_size"), dsize = t.ColumnIndex("descriptor_size");
  std::vector<std::pair<std::string, int>> groups;
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const std::string& n = t.columns[c].name;
    if (n.size() > 5 && n.compare(n.size() - 5, 5, "_mean") == 0)
      groups.push_back({n.substr(0, n.size() - 5), static_cast<int>(c)});
  }
  if (div < 0 || lev < 0 || dict < 0 || dsize < 0 || groups.empty())
    throw Error(StrCat(path, ": expected columns 'descriptor,size,accuracy' (optional 'group'), or "
                       "the thesis Table 3.3 form 'division,level,dictionary_size,descriptor_size,"
                       "<group>_mean,...'"));
  for (const auto& [g, col] : groups)
    for (size_t r = 0; r < t.rows.size(); ++r) {
      const std::string name = StrCat(g, " |D|=", t.Format(r, dict), " L=", t.Format(r, lev),
                                      " S=", t.Format(r, div));
      cands.push_back({name, g, NumberCell(t, r, dsize, path), NumberCell(t, r, col, path)});
    }
  return cands;
}

int RunSelectCommand(const std::string& table_csv, const std::string& out_csv, std::ostream& out,
                     std::ostream& err) {
  return RunSelectCommand(table_csv, out_csv, eval::SelectionOptions{}, out, err);
}

int RunSelectCommand(const std::string& table_csv, const std::string& out_csv,
                     const eval::SelectionOptions& options, std::ostream& out, std::ostream& err) {
  try {
    if (table_csv.empty()) throw Error("select: --table FILE.csv is required");
    const Table in = ReadCsvTable(table_csv);
    const auto cands = ReadSelectionCandidates(in, table_csv);
    const auto sel = eval::SelectDescriptors(cands, options);
    Table t;
    t.name = "selected_descriptors";
    t.title = "Descriptors kept by the selection rule (thesis Eq. 3.4, Algorithm 1)";
    t.columns = {{"group", "", 0, ""},    {"descriptor", "", 0, ""}, {"size", "", 0, ""},
                 {"accuracy", "", 2, ""}, {"interval", "", 0, ""},   {"weight", "", 4, ""}};
    for (const auto& s : sel) {
      const auto& c = cands[s.index];
      t.AddRow({c.group, c.name, static_cast<int64_t>(c.size), c.accuracy, s.interval, s.weight});
    }
    std::ostringstream os;
    os << "selection: intervals";
    double lo = 0;
    for (double b : options.boundaries) {
      os << " [" << lo << "," << b << ")";
      lo = b;
    }
    os << " [" << lo << ",inf), ratio " << options.ratio << "; " << sel.size() << " of "
       << cands.size() << " descriptors kept\n";
    os << std::left << std::setw(8) << "group" << std::setw(28) << "descriptor" << std::setw(7)
       << "size" << std::setw(10) << "accuracy" << std::setw(10) << "interval" << "weight\n";
    for (size_t r = 0; r < t.rows.size(); ++r)
      os << std::setw(8) << t.Format(r, 0) << std::setw(28) << t.Format(r, 1) << std::setw(7)
         << t.Format(r, 2) << std::setw(10) << t.Format(r, 3) << std::setw(10) << t.Format(r, 4)
         << t.Format(r, 5) << "\n";
    out << os.str();
    if (!out_csv.empty()) WriteFileAtomic(out_csv, TableToCsv(t));
    return 0;
  } catch (const Error& e) {
    err << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hribench::exp
