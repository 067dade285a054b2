// "chapter6": speech understanding for robot commands (thesis Chapter 6, RoCKIn@Home FBM3).
// One job = one corpus (RC, GG, S4R; Table 6.1) x one transcription source (gold, or pocketsphinx
// on synthetic speech: decode.h) x one NLU system (our URSUS-style rule parser, the verb-lexicon
// floor, or our averaged-perceptron BIO tagger, a learned baseline that is not LU4R). The parser's
// lexicons are estimated leave-one-subset-out: on every HuRIC subset of params.train_subsets except
// the one standing in for the tested corpus. Aggregation builds Tables 6.1-6.3 beside the thesis's
// (tables.h), a detailed NLU table (P/R/F, exact-span and head-only AgC), the parser's time per
// utterance (a timing table), the claims (claims.h) and, with ASR jobs, figures of WER vs SNR and
// AgC vs WER (figures.h).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/speech/bio_tagger.h"
#include "core/speech/huric.h"
#include "core/speech/nlu_score.h"
#include "core/speech/parser.h"
#include "core/speech/wer.h"
#include "core/util/error.h"
#include "core/util/timer.h"
#include "experiments/chapter6/claims.h"
#include "experiments/chapter6/decode.h"
#include "experiments/chapter6/figures.h"
#include "experiments/chapter6/options.h"
#include "experiments/chapter6/results.h"
#include "experiments/chapter6/tables.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using namespace hribench::speech;
using namespace hribench::exp::ch6;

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
    BioTagger bio;  // default options: fixed epochs and seed (BioTaggerOptions)
    Timer train_timer;
    if (nlu == "ursus")
      ursus.Train(train);
    else if (nlu == "bio")
      bio.Train(train);
    else
      floor.Train(train);
    const double train_ms = train_timer.Millis();
    auto parse = [&](const std::vector<std::string>& words) {
      if (nlu == "bio") return bio.Parse(words);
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
      Decoded d = Decode(ctx, o, corpus, test, train);
      hyps = std::move(d.hyps);
      audio_s = d.audio_s;
      decode_s = d.decode_s;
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

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    for (const auto& j : jobs)
      if (j.ok && j.result.contains("cfr_listing"))
        out.files[j.result["cfr_listing"]["file"].get<std::string>()] =
            j.result["cfr_listing"]["text"].get<std::string>();
    out.tables.push_back(Table61(jobs));
    const Ch6Jobs g = GroupJobs(jobs);
    NluTables nlu = MakeNluTables(g);
    AddAsrTables(g, &out);
    AddGoldClaims(g, &out);
    AddAsrFigures(g, &out);
    out.tables.push_back(std::move(nlu.acc_agc));
    out.tables.push_back(std::move(nlu.details));
    out.tables.push_back(std::move(nlu.time));
    return out;
  }
};

HRIBENCH_REGISTER_EXPERIMENT(Chapter6Experiment);

}  // namespace
}  // namespace hribench::exp
