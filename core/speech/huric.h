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

}  // namespace hribench::speech
