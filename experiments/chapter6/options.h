// Chapter 6's options (speech understanding), bound once to the config keys
// (experiments/harness/params.h): every field is defaulted here, and `hribench list`'s chapter6
// schema is read off the binding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/speech/huric.h"
#include "core/speech/parser.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch6 {

// The options of a job, bound once to the config keys (experiments/harness/params.h).
struct Chapter6Options {
  std::string root = "third_party/huric/en";
  std::string corpus = "RC";
  int64_t max_utterances = 0;
  std::string speech_manifest = "data/speech/manifest.tsv";
  std::string voice = "flite:slt";
  std::string condition = "clean";
  std::vector<std::string> train_subsets = speech::HuricSubsets();
  std::string asr = "gold";
  std::string nlu = "ursus";
  speech::UrsusOptions ursus;  // its defaults are the parser's
  int64_t code_version = 1;
  int64_t timing_repeats = 20;
};

// Binds every chapter6 key to its field of `o`.
void BindChapter6Options(ParamBinder& b, Chapter6Options* o);
std::vector<ParamSpec> Chapter6Schema();
// The options of a job's resolved parameters. Throws hribench::Error naming a bad key.
Chapter6Options Chapter6FromParams(const ParamMap& params);

}  // namespace hribench::exp::ch6
