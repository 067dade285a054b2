#include "experiments/chapter6/options.h"

namespace hribench::exp::ch6 {
namespace {

using namespace hribench::speech;

const std::vector<std::string> kNlu = {"ursus", "floor", "bio"};
const std::vector<std::string> kAsr = {"gold", "ps_generic", "ps_domain", "ps_jsgf"};

}  // namespace

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter6Options(ParamBinder& b, Chapter6Options* o) {
  b.Str("dataset.root", &o->root,
        "HuRIC 2.1 English folder (one sub-folder of .hrc files per subset)");
  b.Choice("dataset.corpus", &o->corpus, {"RC", "GG", "S4R"},
           "thesis corpus tested: RC <- Robocup, GG <- Simpleset, S4R <- S4R (Table 6.1)");
  b.Int("dataset.max_utterances", &o->max_utterances, 0, 1e9,
        "test on the first N used commands of the corpus (0: all)");
  b.Str("dataset.speech_manifest", &o->speech_manifest,
        "audio of the commands (hribench data speech); ASR jobs only");
  b.Str("dataset.voice", &o->voice,
        "synthetic voice of the audio decoded (a manifest voice); ASR jobs only");
  b.Str("dataset.condition", &o->condition, "clean or snrN (a manifest condition); ASR jobs only");
  b.StrList("params.train_subsets", &o->train_subsets, HuricSubsets(),
            "subsets the parser's lexicons are estimated on; the tested corpus's subset is always "
            "left out (leave-one-subset-out)");
  b.Choice("params.asr", &o->asr, kAsr,
           "transcription source: gold = the corpus's transcriptions (Table 6.3, row Gold); "
           "ps_generic / ps_domain / ps_jsgf = pocketsphinx with its generic en-us LM / a trigram "
           "LM / a JSGF grammar learned from the training subsets' commands (stand-ins for the "
           "thesis's Google, IBM, Bing)");
  b.Choice(
      "params.nlu", &o->nlu, kNlu,
      "ursus: our URSUS-style rule parser (6.2.2); floor: every lexicon verb -> its frame; bio: "
      "ours (averaged-perceptron BIO tagger), not LU4R");
  b.Real("params.ursus.attach_threshold", &o->ursus.attach_threshold, 0.0, 1.0,
         "P(attach) above which a chunk extends the previous argument");
  b.Real("params.ursus.smoothing", &o->ursus.smoothing, 1e-6, 100.0,
         "Laplace pseudo-count of the parser's distributions");
  b.Bool("params.ursus.disambiguate", &o->ursus.disambiguate,
         "choose the action of an ambiguous verb from its arguments (rule 4)");
  b.Bool("params.ursus.thesis_seed_verbs", &o->ursus.thesis_seed_verbs,
         "add the verbs of the thesis's 6.1 examples to the verb lexicon");
  b.Bool("params.ursus.wordnet", &o->ursus.wordnet,
         "WordNet 3.0 fallbacks: tags of words the training lexicon lacks, actions of unseen verbs "
         "through their WordNet synonyms");
  b.Int("params.code_version", &o->code_version, 1, 1000000,
        "part of every job's hash: bumped when the reader, parser or scoring change their "
        "output, so cached job results are recomputed");
  b.Int("params.timing_repeats", &o->timing_repeats, 1, 100000,
        "parses of the test set timed for the per-utterance time (timing table only)");
}

Chapter6Options Chapter6FromParams(const ParamMap& params) {
  Chapter6Options o;
  ParamBinder b;
  BindChapter6Options(b, &o);
  b.Apply(params);
  return o;
}

std::vector<ParamSpec> Chapter6Schema() {
  Chapter6Options o;
  ParamBinder b;
  BindChapter6Options(b, &o);
  return b.Specs();
}

}  // namespace hribench::exp::ch6
