// "chapter6": speech understanding for robot commands (thesis Chapter 6, RoCKIn@Home FBM3).
// One job = one corpus (RC, GG, S4R; Table 6.1) x one transcription source (gold; ASR systems
// later) x one NLU system (our URSUS-style rule parser, or the verb-lexicon floor). The parser's
// lexicons are estimated leave-one-subset-out: on every HuRIC subset of params.train_subsets
// except the one standing in for the tested corpus. Aggregation builds Tables 6.1 and 6.3 beside
// the thesis's, a detailed NLU table (P/R/F, exact-span and head-only AgC) and the parser's
// time per utterance (a timing table).
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "core/speech/huric.h"
#include "core/speech/nlu_score.h"
#include "core/speech/parser.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/timer.h"
#include "experiments/experiment.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using namespace hribench::speech;

const std::vector<std::string> kNlu = {"ursus", "floor"};
const std::vector<std::string> kAsr = {"gold"};

std::string NluLabel(const std::string& nlu) {
  return nlu == "ursus" ? "URSUS-style rules (ours)" : "verb-lexicon floor (ours)";
}
std::string AsrLabel(const std::string& asr) { return asr == "gold" ? "Gold" : asr; }

// dataset.root as given, else relative to the source tree (so a run from any folder finds the
// vendored corpus).
std::string FindRoot(const std::string& root) {
  if (fs::path(root).is_absolute() || fs::is_directory(root)) return root;
  const std::string alt = (fs::path(HRIBENCH_SOURCE_DIR) / root).string();
  return fs::is_directory(alt) ? alt : root;
}

class Chapter6Experiment : public Experiment {
 public:
  std::string name() const override { return "chapter6"; }
  std::string description() const override {
    return "Speech understanding (Chapter 6): HuRIC commands -> command frames, AcC/AgC "
           "(Tables 6.1, 6.3)";
  }
  std::vector<ParamSpec> params() const override {
    using L = std::vector<Value>;
    L subsets;
    for (const auto& s : HuricSubsets()) subsets.push_back(Value(s));
    return {
        {"dataset.root",
         ParamType::kString,
         Value("third_party/huric/en"),
         {},
         {},
         {},
         "HuRIC 2.1 English folder (one sub-folder of .hrc files per subset)"},
        {"dataset.corpus",
         ParamType::kEnum,
         Value("RC"),
         {},
         {},
         {"RC", "GG", "S4R"},
         "thesis corpus tested: RC <- Robocup, GG <- Simpleset, S4R <- S4R (Table 6.1)"},
        {"dataset.max_utterances",
         ParamType::kInt,
         Value(0),
         0,
         1e9,
         {},
         "test on the first N used commands of the corpus (0: all)"},
        {"params.train_subsets",
         ParamType::kStringList,
         Value(subsets),
         {},
         {},
         HuricSubsets(),
         "subsets the parser's lexicons are estimated on; the tested corpus's subset is always "
         "left out (leave-one-subset-out)"},
        {"params.asr",
         ParamType::kEnum,
         Value("gold"),
         {},
         {},
         kAsr,
         "transcription source: gold = the corpus's transcriptions (Table 6.3, row Gold)"},
        {"params.nlu",
         ParamType::kEnum,
         Value("ursus"),
         {},
         {},
         kNlu,
         "ursus: our URSUS-style rule parser (6.2.2); floor: every lexicon verb -> its frame"},
        {"params.ursus.attach_threshold",
         ParamType::kReal,
         Value(0.5),
         0.0,
         1.0,
         {},
         "P(attach) above which a chunk extends the previous argument"},
        {"params.ursus.smoothing",
         ParamType::kReal,
         Value(0.5),
         1e-6,
         100.0,
         {},
         "Laplace pseudo-count of the parser's distributions"},
        {"params.ursus.disambiguate",
         ParamType::kBool,
         Value(true),
         {},
         {},
         {},
         "choose the action of an ambiguous verb from its arguments (rule 4)"},
        {"params.ursus.thesis_seed_verbs",
         ParamType::kBool,
         Value(true),
         {},
         {},
         {},
         "add the verbs of the thesis's 6.1 examples to the verb lexicon"},
        {"params.code_version",
         ParamType::kInt,
         Value(1),
         1,
         1000000,
         {},
         "part of every job's hash: bumped when the reader, parser or scoring change their "
         "output, so cached job results are recomputed"},
        {"params.timing_repeats",
         ParamType::kInt,
         Value(20),
         1,
         100000,
         {},
         "parses of the test set timed for the per-utterance time (timing table only)"},
    };
  }

  nlohmann::json RunJob(JobContext& ctx) const override {
    const std::string root = FindRoot(ctx.Str("dataset.root"));
    if (!fs::is_directory(root))
      throw Error(StrCat("dataset.root: '", ctx.Str("dataset.root"),
                         "' is not a folder (expected HuRIC 2.1's English folder, with one "
                         "sub-folder of .hrc files per subset: Robocup/, S4R/, Simpleset/, ...)"));
    const ThesisCorpus& corpus = FindThesisCorpus(ctx.Str("dataset.corpus"));
    const std::string nlu = ctx.Str("params.nlu");
    const std::string asr = ctx.Str("params.asr");
    std::vector<HuricCommand> train;
    std::vector<std::string> trained_on;
    for (const auto& s : ctx.StrList("params.train_subsets")) {
      if (s == corpus.subset) continue;
      trained_on.push_back(s);
      for (auto& c : ReadHuricSubset(root, s)) train.push_back(std::move(c));
    }
    const std::vector<HuricCommand> all = ReadHuricSubset(root, corpus.subset);
    const CorpusStats stats = ComputeCorpusStats(all);
    std::vector<const HuricCommand*> test;
    const auto max_utt = static_cast<size_t>(ctx.Int("dataset.max_utterances"));
    for (const auto& c : all)
      if (!GoldCfr(c).empty() && (max_utt == 0 || test.size() < max_utt)) test.push_back(&c);
    ctx.Log(StrCat(corpus.name, " <- ", corpus.subset, ": ", stats.commands, " commands, ",
                   stats.used, " used, testing ", test.size(), "; training on ", train.size(),
                   " commands of ", trained_on.size(), " subsets"));

    UrsusOptions uo;
    uo.attach_threshold = ctx.Real("params.ursus.attach_threshold");
    uo.smoothing = ctx.Real("params.ursus.smoothing");
    uo.disambiguate = ctx.Bool("params.ursus.disambiguate");
    uo.thesis_seed_verbs = ctx.Bool("params.ursus.thesis_seed_verbs");
    if (const std::string err = uo.Check(); !err.empty()) throw ConfigError("params.ursus." + err);
    UrsusParser ursus(uo);
    VerbFloor floor;
    Timer train_timer;
    if (nlu == "ursus")
      ursus.Train(train);
    else
      floor.Train(train);
    const double train_ms = train_timer.Millis();
    auto parse = [&](const std::vector<std::string>& words) {
      return nlu == "ursus" ? ursus.Parse(words) : floor.Parse(words);
    };

    NluScorer exact(ArgMatch::kExact), head(ArgMatch::kHead);
    std::string listing = "id\tsentence\tgold\tsystem\n";
    for (const HuricCommand* c : test) {
      const std::vector<std::string> words = c->Words();  // asr == gold
      const Cfr gold = GoldCfr(*c), sys = parse(words);
      exact.Add(gold, sys);
      head.Add(gold, sys);
      listing += c->id + "\t" + c->sentence + "\t" + FormatCfr(gold) + "\t" + FormatCfr(sys) + "\n";
    }
    WriteFileAtomic(
        (fs::path(ctx.run_dir()) / StrCat("cfr-", corpus.name, "-", asr, "-", nlu, ".tsv"))
            .string(),
        listing);
    // Time per utterance: the whole test set parsed timing_repeats times.
    const int64_t repeats = ctx.Int("params.timing_repeats");
    Timer t;
    size_t sink = 0;
    for (int64_t r = 0; r < repeats; ++r)
      for (const HuricCommand* c : test) sink += parse(c->Words()).size();
    const double ms_per_utt =
        test.empty() ? 0.0 : t.Millis() / static_cast<double>(repeats * test.size());
    HRIBENCH_CHECK(sink < (size_t{1} << 62));

    const NluScores& e = exact.scores();
    const NluScores& h = head.scores();
    ctx.Log(StrCat("exact: ", e.Summary()));
    ctx.Log(StrCat("head: ", h.Summary()));
    nlohmann::json classes = nlohmann::json::array();
    for (const auto& [k, prf] : e.arg_classes)
      classes.push_back({{"action", k.first},
                         {"role", k.second},
                         {"tp", prf.tp},
                         {"sys", prf.sys},
                         {"gold", prf.gold},
                         {"tp_head", h.arg_classes.at(k).tp}});
    return {{"corpus", corpus.name},
            {"subset", corpus.subset},
            {"trained_on", trained_on},
            {"training_commands", train.size()},
            {"stats",
             {{"commands", stats.commands},
              {"used", stats.used},
              {"distinct", stats.distinct_transcriptions},
              {"frames", stats.frames},
              {"arguments", stats.arguments},
              {"vocabulary", stats.vocabulary},
              {"repaired_heads", stats.repaired_heads}}},
            {"utterances", test.size()},
            {"frames_gold", e.action.gold},
            {"frames_sys", e.action.sys},
            {"frames_tp", e.action.tp},
            {"acc_p", e.action.Precision()},
            {"acc_r", e.action.Recall()},
            {"acc_f", e.AcC()},
            {"agc_exact", e.AgC()},
            {"agc_head", h.AgC()},
            {"args_p", e.args_micro.Precision()},
            {"args_r", e.args_micro.Recall()},
            {"args_f", e.args_micro.F1()},
            {"args_head_f", h.args_micro.F1()},
            {"arg_classes", classes},
            {"ms_per_utterance", ms_per_utt},
            {"train_ms", train_ms}};
  }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    const std::vector<std::string> corpora = {"RC", "GG", "S4R"};
    // Table 6.1 from the first finished job of each corpus.
    std::map<std::string, nlohmann::json> stats;
    for (const auto& j : jobs)
      if (j.ok && !stats.count(j.result.at("corpus").get<std::string>()))
        stats[j.result.at("corpus").get<std::string>()] = j.result.at("stats");
    Table t61;
    t61.name = "table_6_1_huric_statistics";
    t61.thesis_reference = "table_6_1_huric_statistics";
    t61.title =
        "Table 6.1: statistics of the HuRIC 2.1 subsets standing in for the thesis's HuRIC v1.2 "
        "corpora (RC <- Robocup, GG <- Simpleset, S4R <- S4R)";
    t61.notes =
        "HuRIC 2.1 has transcriptions, not audio: 'commands' are .hrc files (the thesis counts "
        "audio files, several per transcription). 'Used' = commands with at least one FBM3 frame "
        "(Motion, Locating -> SEARCHING, Taking, Placing, Bringing), as the thesis kept the "
        "audio 'limited to the possible actions/frames'. Different transcriptions of the used "
        "commands are the comparable row (thesis: 108, 34, 85). 'repaired heads' counts frame "
        "elements whose semanticHead was missing or outside the span (defects of the corpus; "
        "the span's last token is used).";
    t61.columns = {{"statistic", "statistic", 0, ""},
                   {"rc", "RC", 0, ""},
                   {"gg", "GG", 0, ""},
                   {"s4r", "S4R", 0, ""}};
    const std::vector<std::pair<std::string, std::string>> rows = {
        {"commands", "commands (.hrc files)"},           {"used", "commands used (an FBM3 frame)"},
        {"distinct", "different transcriptions (used)"}, {"frames", "FBM3 frames (used)"},
        {"arguments", "FBM3 arguments (used)"},          {"vocabulary", "vocabulary (used)"},
        {"repaired_heads", "repaired semantic heads"}};
    for (const auto& [key, label] : rows) {
      std::vector<Cell> r = {Cell(label)};
      for (const auto& c : corpora)
        r.push_back(stats.count(c) ? Cell(stats[c].at(key).get<int64_t>()) : Cell::Empty());
      t61.AddRow(std::move(r));
    }
    out.tables.push_back(std::move(t61));

    // Table 6.3 in the thesis's layout: one row per (ASR, NLU), AcC and AgC F per corpus.
    std::map<std::pair<std::string, std::string>, std::map<std::string, const nlohmann::json*>>
        by_system;
    std::vector<std::pair<std::string, std::string>> order;
    for (const auto& j : jobs) {
      if (!j.ok) continue;
      const std::pair<std::string, std::string> key = {j.params.at("params.asr").as_string(),
                                                       j.params.at("params.nlu").as_string()};
      if (!by_system.count(key)) order.push_back(key);
      by_system[key][j.result.at("corpus").get<std::string>()] = &j.result;
    }
    Table t63;
    t63.name = "table_6_3_nlu_acc_agc";
    t63.thesis_reference = "table_6_3_nlu_acc_agc";
    t63.title =
        "Table 6.3: AcC and AgC F-measures (%) on HuRIC 2.1 (our parsers; the thesis's URSUS "
        "used SENNA, LU4R is not reproduced)";
    t63.notes =
        "AcC = F1 of action classification, AgC = mean over argument classes (action, role) of "
        "the per-class F1 with exact-span matching (thesis 6.3.2). Lexicons estimated "
        "leave-one-subset-out (the tested corpus's subset never in training). The head-only "
        "variant and P/R are in table_6_3_nlu_details.";
    t63.columns = {{"asr", "ASR", 0, ""},          {"nlu", "NLU system", 0, ""},
                   {"rc_acc", "RC AcC", 1, "%"},   {"rc_agc", "RC AgC", 1, "%"},
                   {"gg_acc", "GG AcC", 1, "%"},   {"gg_agc", "GG AgC", 1, "%"},
                   {"s4r_acc", "S4R AcC", 1, "%"}, {"s4r_agc", "S4R AgC", 1, "%"}};
    Table det;
    det.name = "table_6_3_nlu_details";
    det.title =
        "NLU details per corpus: action P/R/F, AgC exact and head-only, argument micro P/R/F";
    det.notes =
        "agc_* = mean per-class F1 (thesis definition); args_* = all arguments pooled (micro). "
        "Head-only: an argument is correct when its semantic head word matches (HuRIC 2.1 "
        "heads).";
    det.columns = {{"corpus", "corpus", 0, ""},
                   {"asr", "ASR", 0, ""},
                   {"nlu", "NLU", 0, ""},
                   {"utterances", "utterances", 0, ""},
                   {"frames_gold", "gold frames", 0, ""},
                   {"frames_sys", "system frames", 0, ""},
                   {"acc_p", "AcC P", 1, "%"},
                   {"acc_r", "AcC R", 1, "%"},
                   {"acc_f", "AcC F", 1, "%"},
                   {"agc_exact", "AgC exact", 1, "%"},
                   {"agc_head", "AgC head", 1, "%"},
                   {"args_p", "args P", 1, "%"},
                   {"args_r", "args R", 1, "%"},
                   {"args_f", "args F", 1, "%"},
                   {"args_head_f", "args F head", 1, "%"}};
    Table tt;
    tt.name = "table_6_parser_time";
    tt.timing = true;
    tt.title = "Parser time per utterance on this machine (thesis Table 7.3: 0.06 s NLP)";
    tt.columns = {{"corpus", "corpus", 0, ""},
                  {"nlu", "NLU", 0, ""},
                  {"utterances", "utterances", 0, ""},
                  {"ms_per_utterance", "ms per utterance", 4, "ms"},
                  {"train_ms", "training", 1, "ms"}};
    for (const auto& key : order) {
      std::vector<Cell> r = {Cell(AsrLabel(key.first)), Cell(NluLabel(key.second))};
      for (const auto& c : corpora) {
        auto it = by_system[key].find(c);
        if (it == by_system[key].end()) {
          r.push_back(Cell::Empty());
          r.push_back(Cell::Empty());
          continue;
        }
        r.push_back(Cell(it->second->at("acc_f").get<double>()));
        r.push_back(Cell(it->second->at("agc_exact").get<double>()));
      }
      t63.AddRow(std::move(r));
    }
    for (const auto& c : corpora)
      for (const auto& key : order) {
        auto it = by_system[key].find(c);
        if (it == by_system[key].end()) continue;
        const nlohmann::json& j = *it->second;
        std::vector<Cell> r = {Cell(c),
                               Cell(AsrLabel(key.first)),
                               Cell(NluLabel(key.second)),
                               Cell(j.at("utterances").get<int64_t>()),
                               Cell(j.at("frames_gold").get<int64_t>()),
                               Cell(j.at("frames_sys").get<int64_t>())};
        for (const char* k : {"acc_p", "acc_r", "acc_f", "agc_exact", "agc_head", "args_p",
                              "args_r", "args_f", "args_head_f"})
          r.push_back(Cell(j.at(k).get<double>()));
        det.AddRow(std::move(r));
        tt.AddRow({Cell(c), Cell(NluLabel(key.second)), Cell(j.at("utterances").get<int64_t>()),
                   Cell(j.at("ms_per_utterance").get<double>()),
                   Cell(j.at("train_ms").get<double>())});
      }
    // Findings: the issue's bars on gold transcriptions.
    for (const auto& c : corpora) {
      auto u = by_system.find({"gold", "ursus"});
      auto f = by_system.find({"gold", "floor"});
      if (u == by_system.end() || !u->second.count(c)) continue;
      const nlohmann::json& j = *u->second.at(c);
      std::string line = StrCat(c, " (gold transcriptions): URSUS-style AcC ",
                                FormatReal(j.at("acc_f").get<double>(), 1), "%, AgC ",
                                FormatReal(j.at("agc_exact").get<double>(), 1), "% (head-only ",
                                FormatReal(j.at("agc_head").get<double>(), 1), "%)");
      if (f != by_system.end() && f->second.count(c))
        line += StrCat("; verb floor AcC ",
                       FormatReal(f->second.at(c)->at("acc_f").get<double>(), 1), "%");
      out.findings.push_back(line + ".");
    }
    out.findings.push_back(
        "Not reproduced: the cloud recognisers (Google, IBM, Bing), HuRIC v1.2's audio, LU4R and "
        "SENNA are not available offline; our parser is a re-implementation of the rule stage "
        "on a shallow chunker, with lexicons estimated from the other HuRIC subsets.");
    out.tables.push_back(std::move(t63));
    out.tables.push_back(std::move(det));
    out.tables.push_back(std::move(tt));
    return out;
  }
};

HRIBENCH_REGISTER_EXPERIMENT(Chapter6Experiment);

}  // namespace
}  // namespace hribench::exp
