// HuRIC (Human Robot Interaction Corpus, Bastianelli et al. LREC 2014; version 2.1, crux82/huric,
// vendored in third_party/huric/) and its mapping to the command frames of thesis Section 6.1
// (RoCKIn@Home FBM3).
//
// A .hrc file is one <huricExample> with one <command>: <sentence>, <tokens> (id, surface, lemma,
// POS), <dependencies>, and <semantics><frames>: each <frame name=...> has a <lexicalUnit> (token
// ids) and <frameElements>; a <frameElement type=... semanticHead=...> lists its token ids.
#pragma once

#include <string>
#include <vector>

#include "core/speech/cfr.h"

namespace hribench::speech {

struct HuricToken {
  int id = 0;           // 1-based, as in the file
  std::string surface;  // as written in the file
  std::string lemma;
  std::string pos;  // Penn Treebank tag
};

struct HuricFrameElement {
  std::string type;         // FrameNet element name: Theme, Goal, Sought_entity, ...
  int semantic_head = 0;    // token id of the semantic head (HuRIC 2.1) inside the span, 0 if none
  std::vector<int> tokens;  // token ids of the span, ascending
};

struct HuricFrame {
  std::string name;                         // FrameNet frame: Motion, Bringing, Locating, ...
  std::vector<int> lexical_unit;            // token ids of the predicate
  std::vector<HuricFrameElement> elements;  // in file order
};

struct HuricCommand {
  std::string id;        // huricExample id attribute
  std::string subset;    // folder name (Robocup, S4R, ...)
  std::string file;      // path it was read from
  std::string sentence;  // the <sentence> text
  std::vector<HuricToken> tokens;
  std::vector<HuricFrame> frames;
  // Frame elements whose semanticHead was missing, out of range or outside their span (a defect
  // of the corpus; such heads are set to 0 and GoldCfr uses the span's last token).
  int repaired_heads = 0;

  // Surface of token `id` lower-cased; HRIBENCH_CHECKs that it exists.
  std::string Word(int id) const;
  // Lower-cased surfaces of every token, in order.
  std::vector<std::string> Words() const;
};

// Reads one .hrc document. `source` names it in errors. Throws hribench::Error naming the file,
// line and field on malformed or inconsistent input (token ids out of range, missing attributes).
HuricCommand ParseHuric(const std::string& xml, const std::string& source,
                        const std::string& subset);
HuricCommand ReadHuricFile(const std::string& path, const std::string& subset);
// Every <root>/<subset>/*.hrc, ordered by numeric example id (then file name).
std::vector<HuricCommand> ReadHuricSubset(const std::string& root, const std::string& subset);

// The thesis's frames (6.1) from HuRIC's FrameNet frames: Motion -> MOTION,
// Locating -> SEARCHING, Taking -> TAKING, Placing -> PLACING, Bringing -> BRINGING; and their
// arguments: MOTION(goal <- Goal, path <- Path), SEARCHING(theme <- Sought_entity,
// ground <- Ground), TAKING(theme <- Theme, source <- Source), PLACING(theme <- Theme,
// goal <- Goal), BRINGING(theme <- Theme, goal <- Goal, source <- Source,
// beneficiary <- Beneficiary). Other frames and elements (Cotheme, Being_located, Agent, Manner,
// Direction, ...) are not in FBM3 and are dropped. Returns "" for a frame not kept.
std::string ThesisAction(const std::string& huric_frame);
std::string ThesisRole(const std::string& huric_frame, const std::string& element_type);
// The thesis actions, in the order of Section 6.1.
const std::vector<std::string>& ThesisActions();
// The roles the thesis defines for `action` (empty if unknown).
const std::vector<std::string>& ThesisRoles(const std::string& action);

// The gold CFR of a command: kept frames in order of their predicate, each with its kept
// arguments in order of their first token; argument text = the span's tokens lower-cased and
// joined by single spaces, head = the semantic head's token (last token of the span if absent).
Cfr GoldCfr(const HuricCommand& c);

// The thesis's three HuRIC v1.2 corpora (Table 6.1) and the HuRIC 2.1 subsets standing in for
// them: RC (RoboCup) <- Robocup, GG (GrammarGenerated) <- Simpleset, S4R (S4R Experiment) <- S4R.
// Robocup and S4R keep their v1.2 names. Simpleset is 2.1's set of short, regular, single-clause
// commands, which is what v1.2's grammar-generated sentences were; it is the closest of the
// remaining subsets (Rockin1/2 are RoCKIn competition recordings, Release1/2 later additions).
struct ThesisCorpus {
  std::string name;    // RC, GG, S4R
  std::string subset;  // HuRIC 2.1 folder
};
const std::vector<ThesisCorpus>& ThesisCorpora();
// "RC" -> its corpus; throws hribench::Error listing the valid names otherwise.
const ThesisCorpus& FindThesisCorpus(const std::string& name);
// Every English subset of HuRIC 2.1.
const std::vector<std::string>& HuricSubsets();

// Table 6.1's statistics of a subset. "Used" = commands with at least one FBM3 frame (the thesis
// kept the audio files "limited to the possible actions/frames" of 6.1).
struct CorpusStats {
  int commands = 0;                 // .hrc files
  int used = 0;                     // with a non-empty GoldCfr
  int distinct_transcriptions = 0;  // different sentences among the used (lower-cased words)
  int frames = 0;                   // FBM3 frames of the used
  int arguments = 0;                // FBM3 arguments of the used
  int vocabulary = 0;               // different words among the used
  int repaired_heads = 0;           // HuricCommand::repaired_heads summed
};
CorpusStats ComputeCorpusStats(const std::vector<HuricCommand>& commands);

}  // namespace hribench::speech
