#include "experiments/chapter6/tables.h"

#include <map>
#include <string>
#include <utility>

#include "core/util/error.h"

namespace hribench::exp::ch6 {

Table Table61(const std::vector<JobOutcome>& jobs) {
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
    for (const auto& c : Corpora())
      r.push_back(stats.count(c) ? Cell(stats[c].at(key).get<int64_t>()) : Cell::Empty());
    t61.AddRow(std::move(r));
  }
  return t61;
}

namespace {

Table EmptyTable63() {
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
  return t63;
}

Table EmptyDetails() {
  Table det;
  det.name = "table_6_3_nlu_details";
  det.title = "NLU details per corpus: action P/R/F, AgC exact and head-only, argument micro P/R/F";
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
  return det;
}

Table EmptyTimeTable() {
  Table tt;
  tt.name = "table_6_parser_time";
  tt.timing = true;
  tt.title = "Parser time per utterance on this machine (thesis Table 7.3: 0.06 s NLP)";
  tt.columns = {{"corpus", "corpus", 0, ""},
                {"nlu", "NLU", 0, ""},
                {"utterances", "utterances", 0, ""},
                {"ms_per_utterance", "ms per utterance", 4, "ms"},
                {"train_ms", "training", 1, "ms"}};
  return tt;
}

Table EmptyTable62() {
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
  return t62;
}

Table EmptySpeedTable() {
  Table rtf;
  rtf.name = "table_6_asr_speed";
  rtf.timing = true;
  rtf.title = "pocketsphinx real-time factor on this machine (decoding seconds / audio seconds)";
  rtf.columns = {{"asr", "ASR", 0, ""},
                 {"corpus", "corpus", 0, ""},
                 {"audio_s", "audio", 1, "s"},
                 {"decode_s", "decoding", 1, "s"},
                 {"rtf", "real-time factor", 3, ""}};
  return rtf;
}

}  // namespace

NluTables MakeNluTables(const Ch6Jobs& g) {
  NluTables t{EmptyTable63(), EmptyDetails(), EmptyTimeTable()};
  for (const auto& key : g.order) {
    std::vector<Cell> r = {Cell(key.first), Cell(NluLabel(key.second))};
    for (const auto& c : Corpora()) {
      const nlohmann::json* j = g.Find(key, c);
      if (!j) {
        r.push_back(Cell::Empty());
        r.push_back(Cell::Empty());
        continue;
      }
      r.push_back(Cell(j->at("acc_f").get<double>()));
      r.push_back(Cell(j->at("agc_exact").get<double>()));
    }
    t.acc_agc.AddRow(std::move(r));
  }
  for (const auto& c : Corpora())
    for (const auto& key : g.order) {
      const nlohmann::json* jp = g.Find(key, c);
      if (!jp) continue;
      const nlohmann::json& j = *jp;
      std::vector<Cell> r = {Cell(c),
                             Cell(key.first),
                             Cell(NluLabel(key.second)),
                             Cell(j.at("utterances").get<int64_t>()),
                             Cell(j.at("frames_gold").get<int64_t>()),
                             Cell(j.at("frames_sys").get<int64_t>())};
      for (const char* k : {"acc_p", "acc_r", "acc_f", "agc_exact", "agc_head", "args_p", "args_r",
                            "args_f", "args_head_f"})
        r.push_back(Cell(j.at(k).get<double>()));
      t.details.AddRow(std::move(r));
      t.time.AddRow({Cell(c), Cell(NluLabel(key.second)), Cell(j.at("utterances").get<int64_t>()),
                     Cell(j.at("ms_per_utterance").get<double>()),
                     Cell(j.at("train_ms").get<double>())});
    }
  return t;
}

void AddAsrTables(const Ch6Jobs& g, AggregateOutput* out) {
  Table t62 = EmptyTable62();
  Table rtf = EmptySpeedTable();
  std::vector<std::string> asr_rows;
  std::map<std::string, std::map<std::string, const nlohmann::json*>> asr_by;
  for (const auto& key : g.order) {
    if (key.first == "Gold") continue;
    if (!asr_by.count(key.first)) asr_rows.push_back(key.first);
    for (const auto& [c, j] : g.by_system.at(key))
      if (!asr_by[key.first].count(c)) asr_by[key.first][c] = j;
  }
  for (const auto& row : asr_rows) {
    std::vector<Cell> r = {Cell(row)};
    for (const auto& c : Corpora()) {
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
    out->tables.push_back(std::move(t62));
    out->tables.push_back(std::move(rtf));
  }
}

}  // namespace hribench::exp::ch6
