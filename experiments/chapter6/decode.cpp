#include "experiments/chapter6/decode.h"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "core/speech/audio.h"
#include "core/speech/jsgf.h"
#include "core/speech/ngram.h"
#include "core/speech/pocketsphinx_asr.h"
#include "core/speech/wer.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/timer.h"
#include "experiments/harness/home.h"

namespace hribench::exp::ch6 {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kDecodeStage{"ps_decode", "1"};

namespace fs = std::filesystem;
using namespace hribench::speech;

// Writes `text` as run_dir/lm/<file> and returns its path.
std::string WriteModel(const JobContext& ctx, const std::string& file, const std::string& text) {
  const fs::path path = fs::path(ctx.run_dir()) / "lm" / file;
  fs::create_directories(path.parent_path());
  WriteFileAtomic(path.string(), text);
  return path.string();
}

// The language model or grammar of o.asr into `po`; its content hash onto `input_hashes`.
void PrepareModel(JobContext& ctx, const Chapter6Options& o, const ThesisCorpus& corpus,
                  const std::vector<HuricCommand>& train, PocketsphinxOptions* po,
                  std::vector<std::string>* input_hashes) {
  if (o.asr == "ps_domain") {
    // Trigram LM of the training subsets' transcriptions (never the tested subset), words the
    // dictionary lacks mapped to <unk>.
    const std::set<std::string> dict = DictionaryWords(po->dict);
    std::vector<std::vector<std::string>> sentences;
    for (const auto& c : train) {
      std::vector<std::string> w = c.Words();
      for (auto& x : w)
        if (!dict.count(x)) x = "<unk>";
      sentences.push_back(std::move(w));
    }
    const std::string lm_text = TrainArpa(sentences);
    po->lm = WriteModel(ctx, StrCat("domain-", corpus.name, ".arpa"), lm_text);
    input_hashes->push_back(Sha256Hex(lm_text));
  } else if (o.asr == "ps_jsgf") {
    // A grammar of the training subsets' commands (core/speech/jsgf.h: templates with one rule
    // per frame-element type); out-of-dictionary templates and fillers are dropped.
    JsgfStats js;
    const std::string gram = TrainJsgf(train, DictionaryWords(po->dict), &js);
    po->jsgf = WriteModel(ctx, StrCat("grammar-", corpus.name, ".gram"), gram);
    input_hashes->push_back(Sha256Hex(gram));
    ctx.Log(StrCat("JSGF grammar of ", js.commands, " commands: ", js.templates, " templates (",
                   js.dropped_templates, " dropped), ", js.rules, " rules, ", js.fillers,
                   " fillers (", js.dropped_fillers, " dropped)"));
  }
}

}  // namespace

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

std::string Slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s;
}

Decoded Decode(JobContext& ctx, const Chapter6Options& o, const ThesisCorpus& corpus,
               const std::vector<const HuricCommand*>& test,
               const std::vector<HuricCommand>& train) {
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
  PrepareModel(ctx, o, corpus, train, &po, &input_hashes);
  const StageSpec spec{
      kDecodeStage.name, {{"asr", Value(o.asr)}}, input_hashes, kDecodeStage.version};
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
  Decoded d;
  std::istringstream in(a.data);
  for (std::string line; std::getline(in, line);) d.hyps.push_back(NormaliseWords(line));
  HRIBENCH_CHECK(d.hyps.size() == test.size());
  d.audio_s = a.timings.size() > 0 ? a.timings[0] : 0.0;
  d.decode_s = a.timings.size() > 1 ? a.timings[1] : 0.0;
  return d;
}

}  // namespace hribench::exp::ch6
