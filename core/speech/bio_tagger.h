// A learned baseline for Chapter 6's understanding step: an averaged-perceptron BIO tagger (ours;
// NOT LU4R, whose discriminative models and SENNA features the thesis compared with, 6.3.2).
//
// Every word of a command gets one tag: "B-V:ACTION" / "I-V:ACTION" for the words of a predicate
// that evokes an FBM3 action (the lexical unit of a kept HuRIC frame), "B-role" / "I-role" for the
// words of a frame element kept as an FBM3 argument (theme, goal, source, ...), "O" otherwise.
// Training tags come from the gold frames (a word in two kept frames keeps its first label).
// Decoding is first-order Viterbi over these tags (an I- tag only after B-/I- of the same label),
// and the tags are read back as frames: every predicate span opens a frame of its action; every
// argument span joins the nearest predicate to its left (else the first to its right) when the
// role is one of that action's roles (thesis 6.1), and is dropped otherwise. An argument's head is
// the last noun of its first noun run (nouns and pronouns by the lexicon tag), else its last word.
//
// Features of word i (features never seen in training are ignored): the word, its lemma and POS
// (from UrsusParser's lexicon, rule 1: most frequent tag of the word in training, suffix guess
// otherwise), the same of words i-2..i+2, POS bigrams around i, a 3-letter suffix, first/last
// position, the lemma of the nearest verb to the left and the nearest preposition to the left
// since that verb; plus tag-transition weights. Weights are learned by the structured perceptron
// (Collins 2002) over `epochs` passes in a seeded order, and averaged over every step.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/speech/cfr.h"
#include "core/speech/huric.h"
#include "core/speech/parser.h"

namespace hribench::speech {

struct BioTaggerOptions {
  // Passes over the training commands (structured perceptron, Collins 2002).
  int epochs = 10;
  // Seed of the order the commands are visited in each pass (core/util/rng.h).
  uint64_t seed = 1;
  std::string Check() const;  // "" when valid, else what is wrong
};

class BioTagger {
 public:
  explicit BioTagger(BioTaggerOptions options = {});
  // Learns the lexicon and the weights from gold-annotated commands.
  void Train(const std::vector<HuricCommand>& commands);
  // Parses lower-case words (a transcription or an ASR hypothesis).
  Cfr Parse(const std::vector<std::string>& words) const;
  // The tag of every word (for tests).
  std::vector<std::string> Tag(const std::vector<std::string>& words) const;
  // The gold tags of a training command (the reverse of the decoding above, for tests).
  static std::vector<std::string> GoldTags(const HuricCommand& c);
  const std::vector<std::string>& tags() const { return tags_; }

 private:
  // Feature ids of every word (ids < 0: unseen; `grow` adds unseen features).
  std::vector<std::vector<int>> Features(const std::vector<std::string>& words, bool grow);
  std::vector<std::vector<int>> FeaturesConst(const std::vector<std::string>& words) const;
  std::vector<std::vector<std::string>> FeatureStrings(const std::vector<std::string>& words) const;
  // Best tag sequence under weights `w` (emission: feature x tag; transition: (prev + 1) x tag,
  // prev = -1 the start).
  std::vector<int> Viterbi(const std::vector<std::vector<int>>& feats, const std::vector<double>& w,
                           const std::vector<double>& trans) const;

  BioTaggerOptions o_;
  UrsusParser lexicon_;  // rule 1's tags and lemmas
  std::vector<std::string> tags_;
  std::unordered_map<std::string, int> tag_id_;
  std::unordered_map<std::string, int> feature_id_;
  std::vector<double> w_, trans_;  // averaged weights
  std::vector<char> allowed_;      // (prev + 1) x tag: transition allowed
};

}  // namespace hribench::speech
