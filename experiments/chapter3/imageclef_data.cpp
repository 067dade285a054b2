#include "experiments/chapter3/imageclef_data.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/timer.h"
#include "experiments/chapter3/layout.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"
#include "experiments/harness/outputs.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch3 {

std::vector<int> NonBlankLines(const std::string& text) {
  std::vector<int> out;
  int line = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++line;
    const std::string l = text.substr(pos, end - pos);
    if (l.find_first_not_of(" \t\r\f\v") != std::string::npos) out.push_back(line);
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

RunScore ScoreRun(const std::vector<imageclef::RunEntry>& run, const std::vector<int>& run_lines,
                  const std::vector<imageclef::GroundTruthLine>& truth, imageclef::Edition e,
                  double wrong, const std::string& run_source, const std::string& truth_source) {
  std::map<int, int> truth_by_frame;  // frame number -> category
  for (const auto& g : truth) truth_by_frame[g.number] = g.category;
  std::map<int, int> predicted;  // frame number -> category (-1: not classified)
  for (size_t i = 0; i < run.size(); ++i) {
    const auto& r = run[i];
    if (!truth_by_frame.count(r.frame))
      throw Error(StrCat(run_source, ":", i < run_lines.size() ? run_lines[i] : 0, ": frame ",
                         r.frame, " is not in the ground truth ", truth_source,
                         " (expected one of its ", truth.size(), " frame numbers)"));
    predicted[r.frame] =
        r.label.empty() ? eval::kUnclassified : imageclef::CategoryIndex(e, r.label);
  }
  std::vector<int> p, t;
  for (const auto& [frame, category] : truth_by_frame) {
    const auto it = predicted.find(frame);
    p.push_back(it == predicted.end() ? eval::kUnclassified : it->second);
    t.push_back(category);
  }
  RunScore s;
  s.counts = eval::ComputeImageClefScore(p, t);
  s.frames = t.size();
  s.points = s.counts.correct + wrong * s.counts.wrong;
  return s;
}

namespace {

ParamSpec MakeSpec(const std::string& key, ParamType type, Value def, const std::string& doc) {
  ParamSpec s;
  s.key = key;
  s.type = type;
  s.default_value = std::move(def);
  s.doc = doc;
  return s;
}

// Command-line overrides as `hribench run` reads them: a string is the text as written (not YAML:
// "{seq}/rgb_{n}.jpg" is no mapping), a bare word for a list is a one-element list ("a,b": two).
std::vector<std::string> AsWritten(const std::vector<std::string>& overrides,
                                   const std::vector<ParamSpec>& specs) {
  std::vector<std::string> out;
  for (const std::string& o : overrides) {
    const size_t eq = o.find('=');
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (eq != std::string::npos && s.key == o.substr(0, eq)) spec = &s;
    if (!spec) {
      out.push_back(o);  // unknown keys: ResolveFlatConfig names them
      continue;
    }
    std::string v = o.substr(eq + 1);
    if (spec->type == ParamType::kString || spec->type == ParamType::kEnum) {
      if (!(v.size() >= 2 && (v.front() == '\'' || v.front() == '"') && v.back() == v.front())) {
        std::string q = "'";
        for (char c : v) q += c == '\'' ? std::string("''") : std::string(1, c);
        v = q + "'";
      }
    } else if (spec->type == ParamType::kStringList && (v.empty() || v.front() != '[')) {
      v = "[" + v + "]";
    }
    out.push_back(o.substr(0, eq + 1) + v);
  }
  return out;
}

Value::List Names(std::vector<std::string> names) {
  Value::List l;
  for (auto& n : names) l.push_back(Value(std::move(n)));
  return l;
}

// The keys of `data imageclef-inspect`, with the layout defaults of edition `e`.
std::vector<ParamSpec> InspectSpecs(imageclef::Edition e, imageclef::LayoutPatterns* layout) {
  std::vector<ParamSpec> s = {
      MakeSpec("dataset.root", ParamType::kString, Value(),
               "the copy's folder (or give it as DIR)"),
      MakeSpec("dataset.edition", ParamType::kEnum, Value("2012"),
               "2012 (Table 2.1, nine rooms) or 2013 (Table 2.2, ten rooms)"),
      MakeSpec("dataset.training", ParamType::kStringList,
               Value(e == imageclef::Edition::k2012 ? Names({"training1", "training2", "training3"})
                                                    : Names({"training1", "training2"})),
               "training sequence folders ({seq} in the patterns)"),
      MakeSpec("dataset.tests", ParamType::kStringList,
               Value(e == imageclef::Edition::k2012 ? Names({"test1", "test2"}) : Names({"test"})),
               "test sequence folders"),
      MakeSpec("dataset.check_files", ParamType::kBool, Value(true),
               "every listed image (and cloud) must exist")};
  s[1].choices = {"2012", "2013"};
  s[1].default_value = Value(imageclef::EditionName(e));
  *layout = imageclef::DefaultPatterns(e);
  ParamBinder b;
  BindLayout(b, layout, true);
  for (ParamSpec& p : b.Specs()) s.push_back(std::move(p));
  return s;
}

// The thesis's frame counts: [room][column name], from Table 2.1 or 2.2.
struct ThesisCounts {
  std::string table;
  std::map<std::string, std::map<std::string, int64_t>> by_room;  // room name without spaces
};
ThesisCounts ReadThesisCounts(imageclef::Edition e) {
  ThesisCounts c;
  c.table = e == imageclef::Edition::k2012 ? "table_2_1_imageclef2012_frames"
                                           : "table_2_2_imageclef2013_frames";
  const Table t = ReadCsvTable(ReferenceDir() + "/" + c.table + ".csv");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::string room = t.Format(r, 0);
    room.erase(std::remove(room.begin(), room.end(), ' '), room.end());
    const int k = imageclef::CategoryIndex(e, room);
    if (k < 0) continue;  // "All" or an unknown row
    room = imageclef::Categories(e)[static_cast<size_t>(k)];
    for (size_t col = 1; col < t.columns.size(); ++col)
      if (t.rows[r][col].kind == Cell::Kind::kInt)
        c.by_room[room][t.columns[col].name] = t.rows[r][col].integer;
  }
  return c;
}

int RunInspect(const DataCommandArgs& args) {
  std::vector<std::string> overrides;
  for (const std::string& o : args.overrides)
    overrides.push_back(o.find('=') == std::string::npos ? "dataset.root=" + o : o);
  const ConfigNode node = args.config_path.empty() ? ParseConfigString("{}", "<no config>")
                                                   : LoadConfigFile(args.config_path);
  imageclef::LayoutPatterns layout;
  std::vector<ParamSpec> specs = InspectSpecs(imageclef::Edition::k2012, &layout);
  ParamMap p = ResolveFlatConfig(node, specs, AsWritten(overrides, specs));
  const imageclef::Edition e = imageclef::EditionFromName(p.at("dataset.edition").as_string());
  if (e == imageclef::Edition::k2013) {  // the other keys default to the 2013 sequences, patterns
    specs = InspectSpecs(e, &layout);
    p = ResolveFlatConfig(node, specs, AsWritten(overrides, specs));
  }
  ParamBinder b;
  BindLayout(b, &layout, true);
  b.Apply(p);
  if (const std::string err = layout.Check(); !err.empty()) throw ConfigError("dataset." + err);
  const std::string root = p.at("dataset.root").as_string();
  if (!std::filesystem::is_directory(root))
    throw ConfigError(StrCat("dataset.root: '", root, "' is not a folder (expected a copy of the ",
                             imageclef::EditionName(e), " dataset)"));
  std::vector<std::string> seqs;
  for (const char* key : {"dataset.training", "dataset.tests"})
    for (const Value& v : p.at(key).as_list()) seqs.push_back(v.as_string());
  if (seqs.empty()) throw ConfigError("dataset.training, dataset.tests: no sequence to inspect");
  const bool check = p.at("dataset.check_files").as_bool();

  Timer timer;
  const auto& cats = imageclef::Categories(e);
  std::vector<std::vector<int64_t>> counts(seqs.size(), std::vector<int64_t>(cats.size(), 0));
  for (size_t s = 0; s < seqs.size(); ++s) {
    const imageclef::Sequence seq = imageclef::LoadSequence(root, seqs[s], e, layout, check);
    for (const auto& f : seq.frames) ++counts[s][static_cast<size_t>(f.category)];
    std::printf("%s: %zu frames (%s)%s\n", seqs[s].c_str(), seq.frames.size(),
                seq.list_path.c_str(), check ? ", every listed file found" : "");
  }
  ThesisCounts th;
  std::string thesis_error;
  try {
    th = ReadThesisCounts(e);
  } catch (const Error& ex) {
    thesis_error = ex.what();
  }
  std::printf("\nframes per room: this copy / thesis Table %s\n",
              e == imageclef::Edition::k2012 ? "2.1" : "2.2");
  std::printf("%-16s", "room");
  for (const auto& s : seqs) std::printf(" %17s", s.c_str());
  std::printf("\n");
  size_t compared = 0;
  std::vector<std::string> differ;
  std::vector<int64_t> total(seqs.size(), 0), thesis_total(seqs.size(), 0);
  std::vector<bool> has_thesis(seqs.size(), false);
  for (size_t k = 0; k < cats.size(); ++k) {
    std::printf("%-16s", cats[k].c_str());
    for (size_t s = 0; s < seqs.size(); ++s) {
      total[s] += counts[s][k];
      std::string cell = std::to_string(counts[s][k]);
      const auto room = th.by_room.find(cats[k]);
      if (room != th.by_room.end()) {
        const auto col = room->second.find(seqs[s]);
        if (col != room->second.end()) {
          has_thesis[s] = true;
          thesis_total[s] += col->second;
          cell += " / " + std::to_string(col->second);
          ++compared;
          if (col->second != counts[s][k])
            differ.push_back(
                StrCat(seqs[s], " ", cats[k], ": ", counts[s][k], " (thesis ", col->second, ")"));
        }
      }
      std::printf(" %17s", cell.c_str());
    }
    std::printf("\n");
  }
  std::printf("%-16s", "All");
  for (size_t s = 0; s < seqs.size(); ++s) {
    std::string cell = std::to_string(total[s]);
    if (has_thesis[s]) cell += " / " + std::to_string(thesis_total[s]);
    std::printf(" %17s", cell.c_str());
  }
  std::printf("\n\n");
  if (!thesis_error.empty()) {
    std::printf("thesis table not read (%s): counts not compared\n", thesis_error.c_str());
    return 0;
  }
  std::printf("%zu of %zu counts equal the thesis's Table %s (%.1f s)\n", compared - differ.size(),
              compared, e == imageclef::Edition::k2012 ? "2.1" : "2.2", timer.Seconds());
  if (differ.empty()) return 0;
  for (size_t i = 0; i < differ.size() && i < 20; ++i)
    std::printf("  differs: %s\n", differ[i].c_str());
  if (differ.size() > 20) std::printf("  ... and %zu more\n", differ.size() - 20);
  std::fprintf(
      stderr,
      "WARNING: %zu of %zu frame counts differ from the thesis: not a complete copy of the "
      "real dataset (a subsample, another release, or generated data)\n",
      differ.size(), compared);
  return 1;
}

int RunScoreCommand(const DataCommandArgs& args) {
  std::vector<ParamSpec> specs = {
      MakeSpec("score.run", ParamType::kString, Value(), "the participant's run file (1st DIR)"),
      MakeSpec("score.ground_truth", ParamType::kString, Value(),
               "the ground-truth list (2nd DIR): 'rgb_00001.jpg: Corridor' per line"),
      MakeSpec("score.edition", ParamType::kEnum, Value("2012"), "room names of 2012 or 2013"),
      MakeSpec("score.wrong", ParamType::kReal, Value(-0.5),
               "points per misclassified frame (ImageCLEF 2012: -0.5; thesis 3.1.7 states -1)")};
  specs[2].choices = {"2012", "2013"};
  std::vector<std::string> overrides;
  int positional = 0;
  for (const std::string& o : args.overrides) {
    if (o.find('=') != std::string::npos) {
      overrides.push_back(o.rfind("score.", 0) == 0 ? o : "score." + o);
      continue;
    }
    if (positional >= 2)
      throw ConfigError(StrCat("data imageclef-score: unexpected argument '", o,
                               "': expected RUN_FILE GROUND_TRUTH [edition=2012] [wrong=-0.5]"));
    overrides.push_back((positional++ == 0 ? "score.run=" : "score.ground_truth=") + o);
  }
  const ConfigNode node = args.config_path.empty() ? ParseConfigString("{}", "<no config>")
                                                   : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, specs, AsWritten(overrides, specs));
  const imageclef::Edition e = imageclef::EditionFromName(p.at("score.edition").as_string());
  const std::string run_path = p.at("score.run").as_string();
  const std::string gt_path = p.at("score.ground_truth").as_string();
  const double wrong = p.at("score.wrong").as_real();
  if (!FileExists(gt_path)) throw Error(StrCat(gt_path, ": ground-truth file does not exist"));
  if (!FileExists(run_path)) throw Error(StrCat(run_path, ": run file does not exist"));
  const auto truth = imageclef::ParseGroundTruth(ReadFile(gt_path), gt_path, e);
  if (truth.empty())
    throw Error(StrCat(gt_path, ": no ground-truth line (expected 'rgb_00001.jpg: Corridor')"));
  const std::string run_text = ReadFile(run_path);
  const auto run = imageclef::ParseRunFile(run_text, run_path, e);
  const RunScore s = ScoreRun(run, NonBlankLines(run_text), truth, e, wrong, run_path, gt_path);
  std::printf("%s against %s (%zu frames)\n", run_path.c_str(), gt_path.c_str(), s.frames);
  std::printf("correct %d, wrong %d, not classified %d\n", s.counts.correct, s.counts.wrong,
              s.counts.unclassified);
  std::printf("score %s (+1 correct, %s wrong, 0 not classified)\n",
              Value(s.points).ToString().c_str(), Value(wrong).ToString().c_str());
  return 0;
}

}  // namespace

HRIBENCH_REGISTER(RegisterDataCommand(
    {"imageclef-inspect",
     "frames per sequence and room of a RobotVision@ImageCLEF 2012/2013 copy (DIR, "
     "dataset.layout.*) beside the thesis's Tables 2.1/2.2; exit 1 if any count differs",
     RunInspect}));
HRIBENCH_REGISTER(RegisterDataCommand(
    {"imageclef-score",
     "score a run file against a ground truth (RUN GT): +1 correct, -0.5 wrong, 0 not "
     "classified (ImageCLEF 2012 rules)",
     RunScoreCommand}));

}  // namespace hribench::exp::ch3
