#include "core/speech/pocketsphinx_asr.h"

#include <pocketsphinx.h>
#include <sphinxbase/err.h>

#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/util/error.h"

namespace hribench::speech {

std::string PocketsphinxOptions::Check() const {
  namespace fs = std::filesystem;
  if (!fs::is_directory(hmm))
    return "hmm: '" + hmm + "' is not a folder (package pocketsphinx-en-us)";
  if (!fs::is_regular_file(dict)) return "dict: '" + dict + "' not found";
  if (!jsgf.empty()) return fs::is_regular_file(jsgf) ? "" : "jsgf: '" + jsgf + "' not found";
  if (!fs::is_regular_file(lm)) return "lm: '" + lm + "' not found";
  return "";
}

struct PocketsphinxRecognizer::Impl {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
};

namespace {

// sphinxbase keeps one process-wide log FILE*. With "-logfn", every ps_init fopen()s a new log and
// fclose()s the previous one, so two decoders built in two worker threads closed each other's
// FILE while it was written to (CI abort "malloc(): unaligned tcache chunk detected" in
// chapter6-asr-small on 2 threads). Logging is switched off once, before any decoder exists, and
// decoders are built and freed under one lock; decoding itself uses only the decoder's own state.
std::mutex& DecoderLifetimeMutex() {
  static std::mutex m;
  return m;
}

void DisableSphinxLogOnce() {
  static std::once_flag once;
  std::call_once(once, [] { err_set_logfp(nullptr); });
}

}  // namespace

PocketsphinxRecognizer::PocketsphinxRecognizer(const PocketsphinxOptions& o)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string err = o.Check(); !err.empty()) throw Error("pocketsphinx: " + err);
  DisableSphinxLogOnce();
  std::lock_guard<std::mutex> lock(DecoderLifetimeMutex());
  const bool grammar = !o.jsgf.empty();
  impl_->config =
      cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", o.hmm.c_str(), "-dict", o.dict.c_str(),
                  grammar ? "-jsgf" : "-lm", grammar ? o.jsgf.c_str() : o.lm.c_str(), "-samprate",
                  "16000", nullptr);
  if (!impl_->config) throw Error("pocketsphinx: bad configuration (hmm " + o.hmm + ")");
  impl_->ps = ps_init(impl_->config);
  if (!impl_->ps) {
    cmd_ln_free_r(impl_->config);
    throw Error("pocketsphinx: could not load the models (" +
                (grammar ? "jsgf '" + o.jsgf : "lm '" + o.lm) + "', dict '" + o.dict + "', hmm '" +
                o.hmm + "')");
  }
}

PocketsphinxRecognizer::~PocketsphinxRecognizer() {
  std::lock_guard<std::mutex> lock(DecoderLifetimeMutex());
  if (impl_->ps) ps_free(impl_->ps);
  if (impl_->config) cmd_ln_free_r(impl_->config);
}

std::vector<std::string> PocketsphinxRecognizer::Recognize(const Audio& audio) {
  if (audio.sample_rate != 16000)
    throw Error("pocketsphinx: audio at " + std::to_string(audio.sample_rate) +
                " Hz, expected 16000");
  const std::vector<int16_t> pcm = ToPcm16(audio);
  HRIBENCH_CHECK(ps_start_utt(impl_->ps) == 0);
  ps_process_raw(impl_->ps, pcm.data(), pcm.size(), FALSE, TRUE);
  HRIBENCH_CHECK(ps_end_utt(impl_->ps) == 0);
  int32 score = 0;
  const char* hyp = ps_get_hyp(impl_->ps, &score);
  std::vector<std::string> words;
  std::istringstream is(hyp ? hyp : "");
  std::string w;
  while (is >> w) {
    if (w.front() == '<' || w.front() == '[') continue;  // <s>, </s>, <sil>, [NOISE]
    const size_t paren = w.find('(');
    if (paren != std::string::npos) w = w.substr(0, paren);
    words.push_back(w);
  }
  return words;
}

std::set<std::string> DictionaryWords(const std::string& dict_path) {
  std::ifstream in(dict_path);
  if (!in) throw Error(dict_path + ": cannot read the pocketsphinx dictionary");
  std::set<std::string> words;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string w;
    if (!(ls >> w)) continue;
    const size_t paren = w.find('(');
    words.insert(paren == std::string::npos ? w : w.substr(0, paren));
  }
  return words;
}

}  // namespace hribench::speech
