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
#include <sstream>
#include <tuple>

#include "core/speech/audio.h"
#include "core/speech/huric.h"
#include "core/speech/jsgf.h"
#include "core/speech/ngram.h"
#include "core/speech/nlu_score.h"
#include "core/speech/parser.h"
#include "core/speech/pocketsphinx_asr.h"
#include "core/speech/wer.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/timer.h"
#include "experiments/chapter6/options.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"

namespace hribench::exp {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kDecodeStage{"ps_decode", "1"};
}  // namespace
namespace {

namespace fs = std::filesystem;
using namespace hribench::speech;
using ch6::Chapter6FromParams;
using ch6::Chapter6Options;

std::string NluLabel(const std::string& nlu) {
  return nlu == "ursus" ? "URSUS-style rules (ours)" : "verb-lexicon floor (ours)";
}
std::string AsrLabel(const std::string& asr) {
  if (asr == "gold") return "Gold";
  if (asr == "ps_jsgf") return "pocketsphinx, JSGF grammar of the domain";
  return asr == "ps_generic" ? "pocketsphinx, generic en-us LM" : "pocketsphinx, domain trigram LM";
}

std::string AsrRowLabel(const Chapter6Options& o) {
  if (o.asr == "gold") return "Gold";
  return StrCat(AsrLabel(o.asr), " [", o.voice, ", ", o.condition, "]");
}

// One line of a `hribench data speech` manifest.
struct SpeechItem {
  std::string corpus, id, voice, condition, wav, transcript;
};

std::vector<SpeechItem> ReadManifest(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw Error(StrCat("dataset.speech_manifest: '", path,
                       "' not found (expected the manifest.tsv of `hribench data speech`)"));
  std::istringstream in(ReadFile(path));
  std::string line;
  std::getline(in, line);
  if (line != "corpus\tid\tvoice\tcondition\twav\ttranscript")
    throw Error(StrCat(path,
                       ":1: expected the header corpus, id, voice, condition, wav, transcript "
                       "(tab-separated)"));
  std::vector<SpeechItem> items;
  for (int n = 2; std::getline(in, line); ++n) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, '\t');) f.push_back(x);
    if (f.size() != 6)
      throw Error(StrCat(path, ":", n, ": expected 6 tab-separated fields, got ", f.size()));
    items.push_back({f[0], f[1], f[2], f[3], (fs::path(path).parent_path() / f[4]).string(), f[5]});
  }
  return items;
}

// dataset.root as given, else relative to the source tree (so a run from any folder finds the
// vendored corpus).
std::string Slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

class Chapter6Experiment : public Experiment {
 public:
  std::string name() const override { return "chapter6"; }
  std::string description() const override {
    return "Speech understanding (Chapter 6): HuRIC commands -> command frames, AcC/AgC "
           "(Tables 6.1, 6.3)";
  }
  std::vector<ParamSpec> params() const override { return ch6::Chapter6Schema(); }

  nlohmann::json RunJob(JobContext& ctx) const override {
    const Chapter6Options o = Chapter6FromParams(ctx.params());
    const std::string root = ResolveDataPath(o.root);
    if (!fs::is_directory(root))
      throw Error(StrCat("dataset.root: '", o.root,
                         "' is not a folder (expected HuRIC 2.1's English folder, with one "
                         "sub-folder of .hrc files per subset: Robocup/, S4R/, Simpleset/, ...)"));
    const ThesisCorpus& corpus = FindThesisCorpus(o.corpus);
    const std::string& nlu = o.nlu;
    const std::string& asr = o.asr;
    std::vector<HuricCommand> train;
    std::vector<std::string> trained_on;
    for (const auto& s : o.train_subsets) {
      if (s == corpus.subset) continue;
      trained_on.push_back(s);
      for (auto& c : ReadHuricSubset(root, s)) train.push_back(std::move(c));
    }
    const std::vector<HuricCommand> all = ReadHuricSubset(root, corpus.subset);
    const CorpusStats stats = ComputeCorpusStats(all);
    std::vector<const HuricCommand*> test;
    const auto max_utt = static_cast<size_t>(o.max_utterances);
    for (const auto& c : all)
      if (!GoldCfr(c).empty() && (max_utt == 0 || test.size() < max_utt)) test.push_back(&c);
    ctx.Log(StrCat(corpus.name, " <- ", corpus.subset, ": ", stats.commands, " commands, ",
                   stats.used, " used, testing ", test.size(), "; training on ", train.size(),
                   " commands of ", trained_on.size(), " subsets"));

    const UrsusOptions& uo = o.ursus;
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

    // Transcriptions: gold words, or pocketsphinx hypotheses (a cached stage shared by the NLU
    // systems of the same audio).
    std::vector<std::vector<std::string>> hyps;
    WerCounter wer;
    double audio_s = 0, decode_s = 0;
    if (asr == "gold") {
      for (const HuricCommand* c : test) hyps.push_back(c->Words());
    } else {
      std::tie(hyps, audio_s, decode_s) = Decode(ctx, o, corpus, test, train);
      for (size_t i = 0; i < test.size(); ++i) wer.Add(test[i]->Words(), hyps[i]);
      ctx.Log(StrCat(AsrLabel(asr), ": ", wer.Summary(), "; real-time factor ",
                     audio_s > 0 ? decode_s / audio_s : 0.0));
    }
    NluScorer exact(ArgMatch::kExact), head(ArgMatch::kHead);
    std::string listing = "id\tsentence\ttranscription\tgold\tsystem\n";
    for (size_t i = 0; i < test.size(); ++i) {
      const HuricCommand* c = test[i];
      const Cfr gold = GoldCfr(*c), sys = parse(hyps[i]);
      exact.Add(gold, sys);
      head.Add(gold, sys);
      std::string h;
      for (const auto& w : hyps[i]) h += (h.empty() ? "" : " ") + w;
      listing += c->id + "\t" + c->sentence + "\t" + h + "\t" + FormatCfr(gold) + "\t" +
                 FormatCfr(sys) + "\n";
    }
    const std::string tag = asr == "gold" ? asr : StrCat(asr, "-", o.voice, "-", o.condition);
    // Into the result (written by Aggregate), so a rerun from the cache has the listing too.
    const std::string listing_file = StrCat("cfr-", corpus.name, "-", Slug(tag), "-", nlu, ".tsv");
    // Time per utterance: the whole test set parsed timing_repeats times.
    const int64_t repeats = o.timing_repeats;
    Timer t;
    size_t sink = 0;
    for (int64_t r = 0; r < repeats; ++r)
      for (const auto& h : hyps) sink += parse(h).size();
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
            {"cfr_listing", {{"file", listing_file}, {"text", listing}}},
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
            {"wer", wer.Wer()},
            {"ser", wer.Ser()},
            {"wer_errors", wer.totals().errors()},
            {"wer_ref_words", wer.totals().ref_words()},
            {"audio_s", audio_s},
            {"decode_s", decode_s},
            {"train_ms", train_ms}};
  }

  // pocketsphinx over the manifest's audio of the test commands: (hypotheses, seconds of audio,
  // seconds of decoding). Cached as a stage keyed by the audio's and the LM's content.
  std::tuple<std::vector<std::vector<std::string>>, double, double> Decode(
      JobContext& ctx, const Chapter6Options& o, const ThesisCorpus& corpus,
      const std::vector<const HuricCommand*>& test, const std::vector<HuricCommand>& train) const {
    const std::string& asr = o.asr;
    const std::string manifest = ResolveDataPath(o.speech_manifest);
    const std::string &voice = o.voice, &condition = o.condition;
    std::map<std::string, const SpeechItem*> by_id;
    const std::vector<SpeechItem> items = ReadManifest(manifest);
    for (const auto& it : items)
      if (it.corpus == corpus.name && it.voice == voice && it.condition == condition)
        by_id[it.id] = &it;
    std::vector<std::string> wavs;
    std::vector<std::string> input_hashes;
    for (const HuricCommand* c : test) {
      auto it = by_id.find(c->id);
      if (it == by_id.end())
        throw Error(StrCat(manifest, ": no audio for ", corpus.name, " command ", c->id,
                           " with voice '", voice, "' and condition '", condition,
                           "' (dataset.voice / dataset.condition; regenerate with hribench data "
                           "speech)"));
      wavs.push_back(it->second->wav);
      input_hashes.push_back(Sha256Hex(ReadFile(it->second->wav)));
    }
    PocketsphinxOptions po;
    if (asr == "ps_domain") {
      // Trigram LM of the training subsets' transcriptions (never the tested subset), words the
      // dictionary lacks mapped to <unk>.
      const std::set<std::string> dict = DictionaryWords(po.dict);
      std::vector<std::vector<std::string>> sentences;
      for (const auto& c : train) {
        std::vector<std::string> w = c.Words();
        for (auto& x : w)
          if (!dict.count(x)) x = "<unk>";
        sentences.push_back(std::move(w));
      }
      const std::string lm_text = TrainArpa(sentences);
      const fs::path lm = fs::path(ctx.run_dir()) / "lm" / StrCat("domain-", corpus.name, ".arpa");
      fs::create_directories(lm.parent_path());
      WriteFileAtomic(lm.string(), lm_text);
      po.lm = lm.string();
      input_hashes.push_back(Sha256Hex(lm_text));
    } else if (asr == "ps_jsgf") {
      // A grammar of the training subsets' commands (core/speech/jsgf.h: templates with one rule
      // per frame-element type); out-of-dictionary templates and fillers are dropped.
      JsgfStats js;
      const std::string gram = TrainJsgf(train, DictionaryWords(po.dict), &js);
      const fs::path path =
          fs::path(ctx.run_dir()) / "lm" / StrCat("grammar-", corpus.name, ".gram");
      fs::create_directories(path.parent_path());
      WriteFileAtomic(path.string(), gram);
      po.jsgf = path.string();
      input_hashes.push_back(Sha256Hex(gram));
      ctx.Log(StrCat("JSGF grammar of ", js.commands, " commands: ", js.templates, " templates (",
                     js.dropped_templates, " dropped), ", js.rules, " rules, ", js.fillers,
                     " fillers (", js.dropped_fillers, " dropped)"));
    }
    const StageSpec spec{
        kDecodeStage.name, {{"asr", Value(asr)}}, input_hashes, kDecodeStage.version};
    const Artifact a = ctx.Stage(spec, [&] {
      PocketsphinxRecognizer rec(po);
      std::string data;
      double audio = 0;
      Timer t;
      for (const auto& w : wavs) {
        const Audio au = ReadWav(w);
        audio += au.Seconds();
        std::string line;
        for (const auto& x : rec.Recognize(au)) line += (line.empty() ? "" : " ") + x;
        data += line + "\n";
      }
      return StageOutput{data, {audio, t.Seconds()}};
    });
    std::vector<std::vector<std::string>> hyps;
    std::istringstream in(a.data);
    for (std::string line; std::getline(in, line);) hyps.push_back(NormaliseWords(line));
    HRIBENCH_CHECK(hyps.size() == test.size());
    return {hyps, a.timings.size() > 0 ? a.timings[0] : 0.0,
            a.timings.size() > 1 ? a.timings[1] : 0.0};
  }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    for (const auto& j : jobs)
      if (j.ok && j.result.contains("cfr_listing"))
        out.files[j.result["cfr_listing"]["file"].get<std::string>()] =
            j.result["cfr_listing"]["text"].get<std::string>();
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
      const Chapter6Options o = Chapter6FromParams(j.params);
      const std::pair<std::string, std::string> key = {AsrRowLabel(o), o.nlu};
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
      std::vector<Cell> r = {Cell(key.first), Cell(NluLabel(key.second))};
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
                               Cell(key.first),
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
    // Table 6.2: WER/SER per recogniser (voice, condition), from the URSUS job of each (the NLU
    // system does not change the transcription).
    Table t62;
    t62.name = "table_6_2_asr_wer_ser";
    t62.thesis_reference = "table_6_2_asr_wer_ser";
    t62.title =
        "Table 6.2: WER and SER (%) of offline stand-ins: pocketsphinx on synthetic voices "
        "(the thesis: Google, IBM, Bing on HuRIC v1.2's recordings)";
    t62.notes =
        "Stand-ins: the audio is text-to-speech (espeak-ng, flite; `hribench data speech`), the "
        "recogniser pocketsphinx 5prealpha with the en-us acoustic model; the domain LM is a "
        "trigram and the JSGF grammar (core/speech/jsgf.h) are learned from the other HuRIC "
        "subsets' commands (leave-one-subset-out). WER by our "
        "alignment (checked against NIST sclite in wer_test).";
    t62.columns = {{"asr", "ASR", 0, ""},         {"rc_wer", "RC WER", 1, "%"},
                   {"rc_ser", "RC SER", 1, "%"},  {"gg_wer", "GG WER", 1, "%"},
                   {"gg_ser", "GG SER", 1, "%"},  {"s4r_wer", "S4R WER", 1, "%"},
                   {"s4r_ser", "S4R SER", 1, "%"}};
    Table rtf;
    rtf.name = "table_6_asr_speed";
    rtf.timing = true;
    rtf.title = "pocketsphinx real-time factor on this machine (decoding seconds / audio seconds)";
    rtf.columns = {{"asr", "ASR", 0, ""},
                   {"corpus", "corpus", 0, ""},
                   {"audio_s", "audio", 1, "s"},
                   {"decode_s", "decoding", 1, "s"},
                   {"rtf", "real-time factor", 3, ""}};
    std::vector<std::string> asr_rows;
    std::map<std::string, std::map<std::string, const nlohmann::json*>> asr_by;
    for (const auto& key : order) {
      if (key.first == "Gold") continue;
      if (!asr_by.count(key.first)) asr_rows.push_back(key.first);
      for (const auto& [c, j] : by_system[key])
        if (!asr_by[key.first].count(c)) asr_by[key.first][c] = j;
    }
    for (const auto& row : asr_rows) {
      std::vector<Cell> r = {Cell(row)};
      for (const auto& c : corpora) {
        auto it = asr_by[row].find(c);
        if (it == asr_by[row].end()) {
          r.push_back(Cell::Empty());
          r.push_back(Cell::Empty());
          continue;
        }
        r.push_back(Cell(it->second->at("wer").get<double>()));
        r.push_back(Cell(it->second->at("ser").get<double>()));
        const double au = it->second->at("audio_s").get<double>();
        const double de = it->second->at("decode_s").get<double>();
        rtf.AddRow({Cell(row), Cell(c), Cell(au), Cell(de), Cell(au > 0 ? de / au : 0.0)});
      }
      t62.AddRow(std::move(r));
    }
    if (!asr_rows.empty()) {
      out.tables.push_back(std::move(t62));
      out.tables.push_back(std::move(rtf));
    }
    // Findings: the issue's bars on gold transcriptions.
    for (const auto& c : corpora) {
      auto u = by_system.find({"Gold", "ursus"});
      auto f = by_system.find({"Gold", "floor"});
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
    {
      // Claims of 6.3 on gold transcriptions (Table 6.3).
      static const std::map<std::string, std::string> kThesisAcc = {
          {"RC", "97.4"}, {"GG", "96.7"}, {"S4R", "99.6"}};
      Claim acc;
      acc.section = "6.3, Table 6.3";
      acc.claim =
          "The NLU results obtained with our system (URSUS) are almost perfect for AcC (Action "
          "Classification)";
      acc.link = "table_6_3_nlu_acc_agc";
      std::string thesis_list, ours_list;
      bool all_high = true;
      int n = 0;
      auto u = by_system.find({"Gold", "ursus"});
      for (const auto& c : corpora) {
        if (u == by_system.end() || !u->second.count(c)) continue;
        const double a = u->second.at(c)->at("acc_f").get<double>();
        ++n;
        all_high = all_high && a >= 90.0;
        ours_list += StrCat(ours_list.empty() ? "" : ", ", c, " ", FormatReal(a, 1), "%");
        const auto t = kThesisAcc.find(c);
        thesis_list += StrCat(thesis_list.empty() ? "" : ", ", c, " ",
                              t == kThesisAcc.end() ? "?" : t->second + "%");
      }
      acc.thesis = thesis_list.empty() ? "RC 97.4%, GG 96.7%, S4R 99.6%" : "AcC F " + thesis_list;
      if (n > 0) {
        acc.ours = "AcC F on gold transcriptions: " + ours_list;
        acc.verdict = all_high ? Verdict::kHolds : Verdict::kDoesNotHold;
        acc.why =
            "almost perfect = AcC F >= 90% on every corpus; our parser re-implements the rule "
            "stage, the thesis's is not available";
      } else {
        acc.why = "this run has no URSUS-style parser on gold transcriptions";
      }
      out.claims.push_back(acc);
      Claim lu;
      lu.section = "6.3, Table 6.3";
      lu.claim = "[URSUS obtains] in both cases [AcC and AgC] a performance 20% greater than LU4R";
      lu.thesis = "Gold: URSUS AcC 97.4 vs LU4R 78.7 (RC)";
      lu.ours = "no LU4R";
      lu.why = "not checked: LU4R (and SENNA) are not available offline";
      lu.link = "table_6_3_nlu_acc_agc";
      out.claims.push_back(lu);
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
