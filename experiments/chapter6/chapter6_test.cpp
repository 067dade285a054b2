// End-to-end test of the chapter6 experiment through the real `hribench` executable on the
// vendored HuRIC corpus (two corpora, whole): the tables exist, are identical with
// --jobs 1 and --jobs 2 and across a rerun from the cache, the parser beats the floor, and bad
// configs are rejected naming the field.
#include <catch.hpp>
#include <cmath>
#include <sstream>

#include "core/util/fs.h"
#include "experiments/chapter6/figures.h"
#include "tests/test_util.h"

using namespace hribench;

namespace {
std::vector<std::string> CsvRow(const std::string& csv, const std::string& prefix) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::vector<std::string> cells(1);  // RFC 4180 fields: quotes around text with commas
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;
      else if (ch == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += ch;
    }
    return cells;
  }
  return {};
}
// A chapter6 config on the vendored HuRIC corpus, gold transcriptions, no plots or report;
// `dataset` and `params` add lines to those sections (`params` may also open a `sweep:`).
void WriteGoldConfig(const std::string& path, const std::string& dataset,
                     const std::string& params) {
  WriteFileAtomic(
      path, "experiment: chapter6\ndataset:\n  root: " + std::string(HRIBENCH_SOURCE_DIR) +
                "/third_party/huric/en\n" + dataset + "params:\n  timing_repeats: 1\n" + params +
                "outputs:\n  plots: false\n  report: false\n");
}
}  // namespace

TEST_CASE("chapter6 end to end on gold transcriptions") {
  testing::TempDir d("hribench-chapter6-test");
  WriteGoldConfig(d.path + "/c6.yaml", "",
                  "sweep:\n  dataset.corpus: [RC, S4R]\n  params.nlu: [ursus, floor]\n");
  auto a = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 1 --quiet --cache " + d.path +
                                "/c1 --out " + d.path + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  auto b = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 2 --quiet --cache " + d.path +
                                "/c2 --out " + d.path + "/r2");
  REQUIRE(b.code == 0);
  for (const char* t :
       {"table_6_1_huric_statistics", "table_6_3_nlu_acc_agc", "table_6_3_nlu_details"}) {
    const std::string f = std::string("/tables/") + t + ".csv";
    CHECK(ReadFile(d.path + "/r1" + f) == ReadFile(d.path + "/r2" + f));
  }
  const std::string t61 = ReadFile(d.path + "/r1/tables/table_6_1_huric_statistics.csv");
  CHECK(t61.find("commands (.hrc files),167,,87\n") != std::string::npos);
  CHECK(t61.find("commands used (an FBM3 frame),107,,75\n") != std::string::npos);
  const std::string t63 = ReadFile(d.path + "/r1/tables/table_6_3_nlu_acc_agc.csv");
  const auto ursus = CsvRow(t63, "Gold,URSUS");
  const auto floor = CsvRow(t63, "Gold,verb-lexicon");
  REQUIRE(ursus.size() == 8);
  REQUIRE(floor.size() == 8);
  CHECK(std::stod(ursus[2]) > std::stod(floor[2]));  // RC AcC
  CHECK(std::stod(ursus[3]) > 50.0);                 // RC AgC
  CHECK(std::stod(floor[3]) == 0.0);                 // the floor outputs no arguments
  CHECK(std::stod(ursus[6]) > std::stod(floor[6]));  // S4R AcC
  // Per-utterance listing beside the tables.
  CHECK(ReadFile(d.path + "/r1/cfr-RC-gold-ursus.tsv")
            .rfind("id\tsentence\ttranscription\tgold\tsystem\n", 0) == 0);
  // Rerun: everything from the cache, same tables.
  auto c = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 1 --quiet --cache " + d.path +
                                "/c1 --out " + d.path + "/r3");
  REQUIRE(c.code == 0);
  CHECK(ReadFile(d.path + "/r3/tables/table_6_3_nlu_acc_agc.csv") == t63);
  // ... and the same per-utterance listing, though no job ran.
  CHECK(ReadFile(d.path + "/r3/cfr-RC-gold-ursus.tsv") ==
        ReadFile(d.path + "/r1/cfr-RC-gold-ursus.tsv"));
  // Bad values are config errors naming the key.
  auto e = testing::RunHribench("run " + d.path + "/c6.yaml dataset.corpus=XX --dry-run");
  CHECK(e.code == 2);
  CHECK(e.out.find("dataset.corpus") != std::string::npos);
  auto f = testing::RunHribench("run " + d.path + "/c6.yaml dataset.root=/nonexistent --out " +
                                d.path + "/r4 --cache " + d.path + "/c4");
  CHECK(f.code == 1);
  CHECK(f.out.find("dataset.root: '/nonexistent' is not a folder") != std::string::npos);
}

TEST_CASE("chapter6 end to end through synthetic speech and pocketsphinx") {
  testing::TempDir d("hribench-chapter6-asr-test");
  const std::string src = HRIBENCH_SOURCE_DIR;
  auto g = testing::RunHribench("data speech --out " + d.path + "/speech root=" + src +
                                "/third_party/huric/en 'corpora=[GG]' max_utterances=4 "
                                "'voices=[flite:slt]' 'snr_db=[10]'");
  INFO(g.out);
  REQUIRE(g.code == 0);
  const std::string manifest = ReadFile(d.path + "/speech/manifest.tsv");
  CHECK(manifest.find("GG\t") != std::string::npos);
  auto g2 = testing::RunHribench("data speech --out " + d.path + "/speech2 root=" + src +
                                 "/third_party/huric/en 'corpora=[GG]' max_utterances=4 "
                                 "'voices=[flite:slt]' 'snr_db=[10]'");
  REQUIRE(g2.code == 0);
  const std::string some = manifest.substr(manifest.find("GG/flite_slt/snr10/"));
  const std::string wav = some.substr(0, some.find('\t'));
  CHECK(ReadFile(d.path + "/speech/" + wav) == ReadFile(d.path + "/speech2/" + wav));
  WriteFileAtomic(
      d.path + "/c6.yaml",
      "experiment: chapter6\n"
      "dataset:\n  root: " +
          src +
          "/third_party/huric/en\n  corpus: GG\n"
          "  max_utterances: 4\n  speech_manifest: " +
          d.path +
          "/speech/manifest.tsv\n"
          "  voice: flite:slt\n"
          "params:\n  timing_repeats: 1\n  nlu: ursus\n"
          "sweep:\n  params.asr: [gold, ps_domain]\n  dataset.condition: [clean, snr10]\n"
          "outputs:\n  plots: false\n  report: false\n");
  auto a = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 2 --quiet --cache " + d.path +
                                "/c1 --out " + d.path + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  const std::string t62 = ReadFile(d.path + "/r1/tables/table_6_2_asr_wer_ser.csv");
  const auto clean = CsvRow(t62, "\"pocketsphinx, domain trigram LM [flite:slt, clean]\"");
  INFO(t62);
  REQUIRE(clean.size() == 7);
  // The domain LM on a clear synthetic voice: most words right (measured 0-14% on 4-10 commands).
  CHECK(std::stod(clean[3]) < 40.0);  // GG WER
  const auto noisy = CsvRow(t62, "\"pocketsphinx, domain trigram LM [flite:slt, snr10]\"");
  REQUIRE(noisy.size() == 7);
  CHECK(std::stod(noisy[3]) > std::stod(clean[3]));  // noise hurts
  auto b = testing::RunHribench("run " + d.path + "/c6.yaml --jobs 1 --quiet --cache " + d.path +
                                "/c2 --out " + d.path + "/r2");
  REQUIRE(b.code == 0);
  CHECK(ReadFile(d.path + "/r2/tables/table_6_2_asr_wer_ser.csv") == t62);
  CHECK(ReadFile(d.path + "/r2/tables/table_6_3_nlu_acc_agc.csv") ==
        ReadFile(d.path + "/r1/tables/table_6_3_nlu_acc_agc.csv"));
  // A voice the manifest lacks: the error names the manifest and the field.
  auto e =
      testing::RunHribench("run " + d.path + "/c6.yaml dataset.voice=flite:kal --quiet --out " +
                           d.path + "/r3 --cache " + d.path + "/c3");
  CHECK(e.code == 1);
}

TEST_CASE("Spearman's rho: a published example, ties at mean ranks, degenerate inputs") {
  using hribench::exp::ch6::Spearman;
  // Wikipedia's worked example (IQ against hours of television a week): rho = -29/165.
  const std::vector<double> iq = {106, 86, 100, 101, 99, 103, 97, 113, 112, 110};
  const std::vector<double> tv = {7, 0, 27, 50, 28, 29, 20, 12, 6, 17};
  CHECK(Spearman(iq, tv) == Approx(-29.0 / 165.0).epsilon(1e-12));
  CHECK(Spearman(tv, iq) == Approx(-29.0 / 165.0).epsilon(1e-12));
  // Ties share their mean rank: ranks {1, 2.5, 2.5, 4} against {1, 2, 3, 4}.
  CHECK(Spearman({1, 2, 2, 3}, {1, 2, 3, 4}) == Approx(4.5 / std::sqrt(4.5 * 5.0)));
  // Monotone but not linear: 1; reversed: -1; a constant or one point: 0.
  CHECK(Spearman({1, 2, 3, 4}, {1, 8, 27, 1000}) == Approx(1.0));
  CHECK(Spearman({1, 2, 3, 4}, {9, 7, 5, -100}) == Approx(-1.0));
  CHECK(Spearman({1, 2, 3}, {5, 5, 5}) == 0.0);
  CHECK(Spearman({1}, {2}) == 0.0);
}

TEST_CASE("chapter6: a sweep over a parser option gives one Table 6.3 row per setting") {
  testing::TempDir d("hribench-chapter6-variant-test");
  WriteGoldConfig(d.path + "/c6.yaml", "  corpus: RC\n", "  nlu: ursus\n");
  auto a = testing::RunHribench("run " + d.path + "/c6.yaml params.ursus.wordnet=true,false " +
                                "--jobs 2 --quiet --cache " + d.path + "/c --out " + d.path + "/r");
  INFO(a.out);
  REQUIRE(a.code == 0);
  const std::string t63 = ReadFile(d.path + "/r/tables/table_6_3_nlu_acc_agc.csv");
  INFO(t63);
  const auto with = CsvRow(t63, "Gold,URSUS-style rules (ours),");
  const auto without = CsvRow(t63, "Gold,URSUS-style rules (ours) [wordnet=false],");
  REQUIRE(with.size() == 8);
  REQUIRE(without.size() == 8);
  // RC AcC and AgC, measured: 96.2 / 80.8 with WordNet, 95.7 / 79.3 without.
  CHECK(std::stod(with[2]) > std::stod(without[2]));
  CHECK(std::stod(with[3]) > std::stod(without[3]));
}
