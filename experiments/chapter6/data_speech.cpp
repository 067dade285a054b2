// `hribench data speech --config FILE [--out DIR]`: synthetic spoken commands for Chapter 6. The
// used commands of the HuRIC subsets standing in for RC, GG and S4R are spoken by text-to-speech
// voices (espeak-ng, flite, festival; stand-ins for the thesis's human speakers, whose recordings
// are not public), resampled to 16 kHz, and copied with seeded white noise at each SNR. Writes
// <out>/<corpus>/<voice>/<condition>/<id>.wav and <out>/manifest.tsv
// (corpus, id, voice, condition, wav, transcript). Same config and seed: byte-identical files.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include "core/speech/audio.h"
#include "core/speech/huric.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "experiments/harness/config.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/home.h"

extern char** environ;

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;
using namespace hribench::speech;

std::vector<ParamSpec> SpeechSpecs() {
  using L = std::vector<Value>;
  return {
      {"root",
       ParamType::kString,
       Value("third_party/huric/en"),
       {},
       {},
       {},
       "HuRIC 2.1 English folder"},
      {"corpora",
       ParamType::kStringList,
       Value(L{"RC", "GG", "S4R"}),
       {},
       {},
       {"RC", "GG", "S4R"},
       "thesis corpora to speak (their HuRIC subsets' used commands)"},
      {"max_utterances",
       ParamType::kInt,
       Value(0),
       0,
       1e9,
       {},
       "first N used commands per corpus (0: all)"},
      {"voices",
       ParamType::kStringList,
       Value(L{"espeak-ng:en-us", "flite:slt"}),
       {},
       {},
       {},
       "TTS voices as engine:voice; engines espeak-ng (any espeak-ng -v name, e.g. en-us, "
       "en-gb+f3) "
       "flite (kal, kal16, awb, rms, slt) and festival (its voice_NAME, e.g. kal_diphone, "
       "cmu_us_slt_arctic_hts)"},
      {"snr_db",
       ParamType::kRealList,
       Value(L{Value(10.0)}),
       -20.0,
       100.0,
       {},
       "SNRs (dB) of the noisy copies; the clean copy is always written"},
      {"seed",
       ParamType::kInt,
       Value(6),
       0,
       {},
       {},
       "noise seed (same seed -> byte-identical files)"},
      {"out", ParamType::kString, Value("data/speech"), {}, {}, {}, "output folder"},
  };
}

// Runs argv (no shell); throws naming the program on failure.
void Spawn(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0)
    throw Error(StrCat(argv[0], ": cannot run it (", std::strerror(rc),
                       "); scripts/setup.sh installs espeak-ng, flite and festival"));
  int st = 0;
  waitpid(pid, &st, 0);
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0)
    throw Error(StrCat(argv[0], " failed (exit ", WIFEXITED(st) ? WEXITSTATUS(st) : -1, ")"));
}

// One utterance from a voice "engine:name", at the engine's own rate.
Audio Speak(const std::string& voice, const std::string& text, const std::string& tmp_wav) {
  const size_t colon = voice.find(':');
  if (colon == std::string::npos)
    throw ConfigError("voices: '" + voice +
                      "': expected engine:voice (espeak-ng:en-us, flite:slt)");
  const std::string engine = voice.substr(0, colon), name = voice.substr(colon + 1);
  if (engine == "espeak-ng")
    Spawn({"espeak-ng", "-v", name, "-w", tmp_wav, text});
  else if (engine == "flite")
    Spawn({"flite", "-voice", name, "-t", text, "-o", tmp_wav});
  else if (engine == "festival") {
    // The name goes into a Scheme expression: letters, digits and '_' only.
    if (name.empty() || !std::all_of(name.begin(), name.end(), [](char ch) {
          return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
        }))
      throw ConfigError("voices: '" + voice +
                        "': expected a festival voice name of letters, digits and '_' "
                        "(festival:kal_diphone, festival:cmu_us_slt_arctic_hts)");
    const std::string tmp_txt = tmp_wav + ".txt";
    WriteFileAtomic(tmp_txt, text + "\n");
    Spawn({"text2wave", "-eval", "(voice_" + name + ")", "-o", tmp_wav, tmp_txt});
    std::filesystem::remove(tmp_txt);
  } else
    throw ConfigError("voices: engine '" + engine + "': expected espeak-ng, flite or festival");
  return ReadWav(tmp_wav);
}

std::string Slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  return s;
}

int RunSpeech(const DataCommandArgs& args) {
  const ConfigNode node =
      args.config_path.empty() ? ConfigNode{} : LoadConfigFile(args.config_path);
  const ParamMap p = ResolveFlatConfig(node, SpeechSpecs(), args.overrides);
  std::string root = p.at("root").as_string();
  root = ResolveDataPath(root);
  const std::string out = args.out_dir.empty() ? p.at("out").as_string() : args.out_dir;
  const auto max_utt = static_cast<size_t>(p.at("max_utterances").as_int());
  const uint64_t seed = static_cast<uint64_t>(p.at("seed").as_int());
  std::vector<std::string> conditions = {"clean"};
  std::vector<double> snrs;
  for (const auto& v : p.at("snr_db").as_list()) {
    snrs.push_back(v.as_real());
    conditions.push_back("snr" + Value(v.as_real()).ToString());
  }
  fs::create_directories(out);
  const std::string tmp = (fs::path(out) / ".tts.wav").string();
  std::string manifest = "corpus\tid\tvoice\tcondition\twav\ttranscript\n";
  size_t files = 0;
  double seconds = 0;
  for (const auto& cv : p.at("corpora").as_list()) {
    const ThesisCorpus& corpus = FindThesisCorpus(cv.as_string());
    std::vector<HuricCommand> used;
    for (auto& c : ReadHuricSubset(root, corpus.subset))
      if (!GoldCfr(c).empty() && (max_utt == 0 || used.size() < max_utt))
        used.push_back(std::move(c));
    for (const auto& vv : p.at("voices").as_list()) {
      const std::string voice = vv.as_string();
      for (const auto& c : used) {
        std::string text;
        for (const auto& w : c.Words()) text += (text.empty() ? "" : " ") + w;
        const Audio clean = Resample(Speak(voice, text, tmp), 16000);
        for (size_t k = 0; k < conditions.size(); ++k) {
          Audio a = clean;
          if (k > 0)
            AddNoise(&a, snrs[k - 1],
                     HexPrefixToU64(Sha256Hex(StrCat(seed, ":", corpus.name, ":", c.id, ":", voice,
                                                     ":", conditions[k]))));
          const std::string rel =
              StrCat(corpus.name, "/", Slug(voice), "/", conditions[k], "/", c.id, ".wav");
          fs::create_directories((fs::path(out) / rel).parent_path());
          WriteFileAtomic((fs::path(out) / rel).string(), EncodeWav(a));
          manifest += StrCat(corpus.name, "\t", c.id, "\t", voice, "\t", conditions[k], "\t", rel,
                             "\t", text, "\n");
          ++files;
          seconds += a.Seconds();
        }
      }
      std::fprintf(stderr, "speech: %s %s: %zu utterances\n", corpus.name.c_str(), voice.c_str(),
                   used.size());
    }
  }
  fs::remove(tmp);
  WriteFileAtomic((fs::path(out) / "manifest.tsv").string(), manifest);
  std::printf("speech: %zu files, %.1f s of audio, manifest %s\n", files, seconds,
              (fs::path(out) / "manifest.tsv").c_str());
  return 0;
}

HRIBENCH_REGISTER(RegisterDataCommand(
    {"speech", "synthetic spoken HuRIC commands (espeak-ng, flite, festival; 16 kHz; seeded noise)",
     RunSpeech}));

}  // namespace
}  // namespace hribench::exp
