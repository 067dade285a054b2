// CMU pocketsphinx (Debian libpocketsphinx-dev 5prealpha, model pocketsphinx-en-us) through its C
// API: the offline recogniser standing in for the thesis's cloud ASRs (Google, IBM, Bing; 6.2.1).
// Only this translation unit includes pocketsphinx headers.
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/speech/audio.h"

namespace hribench::speech {

struct PocketsphinxOptions {
  // Acoustic model, dictionary and language model (the generic en-us trigram by default).
  std::string hmm = "/usr/share/pocketsphinx/model/en-us/en-us";
  std::string dict = "/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict";
  std::string lm = "/usr/share/pocketsphinx/model/en-us/en-us.lm.bin";  // ARPA or binary
  // A JSGF grammar file (core/speech/jsgf.h) decoded instead of `lm` when not empty.
  std::string jsgf;
  std::string Check() const;  // "" when the files exist
};

class PocketsphinxRecognizer {
 public:
  // Loads the models; throws hribench::Error naming the file on failure.
  explicit PocketsphinxRecognizer(const PocketsphinxOptions& options);
  ~PocketsphinxRecognizer();
  PocketsphinxRecognizer(const PocketsphinxRecognizer&) = delete;
  PocketsphinxRecognizer& operator=(const PocketsphinxRecognizer&) = delete;
  // Decodes one 16 kHz utterance; returns the hypothesis words (lower case, fillers removed).
  std::vector<std::string> Recognize(const Audio& audio);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The words of a pocketsphinx dictionary (first column, alternates "word(2)" folded).
std::set<std::string> DictionaryWords(const std::string& dict_path);

}  // namespace hribench::speech
