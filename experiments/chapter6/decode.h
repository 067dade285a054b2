// Chapter 6's recognition stage: pocketsphinx over the synthetic audio of `hribench data speech`
// (its manifest), with the generic en-us LM, a domain trigram LM or a JSGF grammar of the domain,
// the last two learned from the training subsets (leave-one-subset-out).
#pragma once

#include <string>
#include <vector>

#include "core/speech/huric.h"
#include "experiments/chapter6/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch6 {

// One line of a `hribench data speech` manifest.
struct SpeechItem {
  std::string corpus, id, voice, condition, wav, transcript;
};
// The manifest's items (wav paths made relative to the manifest's folder). Throws hribench::Error
// naming the file and line when it is missing or malformed.
std::vector<SpeechItem> ReadManifest(const std::string& path);

// What decoding the test commands gave.
struct Decoded {
  std::vector<std::vector<std::string>> hyps;  // one normalised hypothesis per test command
  double audio_s = 0;                          // seconds of audio decoded
  double decode_s = 0;                         // seconds of decoding (when computed)
};

// pocketsphinx (system o.asr) over the manifest's audio of `test` with voice o.voice and
// condition o.condition. Cached as a stage keyed by the audio's and the LM's content.
Decoded Decode(JobContext& ctx, const Chapter6Options& o, const speech::ThesisCorpus& corpus,
               const std::vector<const speech::HuricCommand*>& test,
               const std::vector<speech::HuricCommand>& train);

// A file-name-safe form of `s` (letters, digits, '-', '_'; anything else -> '_').
std::string Slug(std::string s);

}  // namespace hribench::exp::ch6
