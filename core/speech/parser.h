// A URSUS-style rule parser for robot commands (thesis 6.2.2): words -> command frames (CFR).
//
// The thesis's URSUS ran SENNA's semantic role labeller, then rules: (1) the predicate verb (or
// verbs) picks the action from a verb lexicon (with synonyms; a sentence with no known verb is not
// interpretable); (2) rules map each labelled role to a frame argument. SENNA is not packaged, so
// the roles come from a shallow chunker instead; the rules are:
//   1. POS and lemma of each word from a lexicon estimated on training commands (most frequent
//      tag and lemma of the word). A word the lexicon lacks gets its tag and base form from
//      WordNet 3.0 (core/speech/wordnet.h): a verb when its WordNet synonyms reach an action of
//      the lexicon (rule 2), else noun before verb before adjective before adverb, as most
//      unseen words of a command are object names; else a suffix guess: -ing VBG, -ly RB, else
//      NN.
//   2. Predicates: words whose lemma the verb lexicon maps to an FBM3 action more often than to
//      "no FBM3 frame", tagged as a verb or starting a clause (sentence start, after and/then/
//      please/","). Each predicate opens a clause that runs to the next predicate, so "take the
//      box and bring it to the bedroom" is TAKING(...) # BRINGING(...). A verb the lexicon lacks
//      takes the pooled action counts of its WordNet synonyms that the lexicon has, each
//      synonym's counts normalised to one ("fetch" -> bring, get: BRINGING, TAKING).
//   3. Chunks: the clause after its verb is cut before every preposition/particle (IN, TO, RP),
//      adverb (RB) and before a determiner, adjective or pronoun that follows a noun or pronoun
//      ("bring | me | the cup | to the kitchen"). A chunk's cue is its first word when that is a
//      preposition or adverb (or next/close/near), the pronoun itself for a lone pronoun, and
//      _np1, _np2 for the first and second bare noun phrases.
//   4. Action of an ambiguous verb (take: TAKING or BRINGING; get; move): the clause is read
//      with each action the verb can evoke (rule 5) and scored P(action | lemma) *
//      P(set of roles filled | action) * prod over chunks of P(label | action, cue) (Laplace-
//      smoothed counts): "take the mug to the kitchen" is BRINGING (a goal), "take the mug"
//      TAKING (BRINGING frames seldom lack a goal or beneficiary).
//   5. Roles (counts per action and cue given the previous chunk's kind, backing off to the
//      cue, then to the chunk kind): each chunk either attaches to the argument before it (when
//      P(attach | action, cue) > attach_threshold: "the mug | on the table" inside a BRINGING
//      theme) or becomes the argument argmax_role P(role | action, cue) over the action's roles not
//      filled yet, or is dropped when "no argument" is likelier ("pick | up").
//   6. Head of an argument: the last noun or pronoun of its first chunk that has one.
// All counts are estimated from training commands (HuRIC gold frames), so an evaluation must train
// on other subsets than it tests on (the chapter6 experiment trains leave-one-subset-out).
//
// VerbFloor is the trivial baseline: every word whose training lexicon maps it to an action gives
// that action's frame (most frequent action, no arguments, no context).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/speech/cfr.h"
#include "core/speech/huric.h"

namespace hribench::speech {

struct UrsusOptions {
  // Probability above which a chunk extends the previous argument instead of opening one (rule 5).
  double attach_threshold = 0.5;
  // Laplace pseudo-count for the action, cue and role distributions (rules 4, 5).
  double smoothing = 0.5;
  // Rule 4 on/off (off: the verb's most frequent action).
  bool disambiguate = true;
  // Seed verbs from the thesis's own FBM3 examples (Section 6.1: go, move; search, find; take,
  // grab, remove; put, drop; bring), each counted once for its action, so the lexicon is not
  // empty on any training set.
  bool thesis_seed_verbs = true;
  // WordNet fallbacks of rules 1 and 2 (tags of unseen words, actions of unseen verbs).
  bool wordnet = true;
  std::string Check() const;  // "" when valid, else what is wrong
};

// The learned tables.
struct UrsusModel {
  struct WordInfo {
    std::string pos, lemma;
  };
  std::map<std::string, WordInfo> words;                              // rule 1
  std::map<std::string, std::map<std::string, double>> verb_actions;  // lemma -> action|"" -> n
  // action -> sorted set of its roles in a gold frame ("goal,theme") -> n (rule 4)
  std::map<std::string, std::map<std::string, double>> role_sets;
  // (action or "*" for all, cue key) -> role ("" = no argument, "^" = attach to the previous
  // argument) -> n
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> cue_roles;
  int training_commands = 0;
};

// One chunk of a clause (rule 3); exposed for tests.
struct Chunk {
  int begin = 0, end = 0;  // word indices [begin, end)
  std::string cue;
  int head = -1;  // word index of the last noun/pronoun, -1 if none
};

class UrsusParser {
 public:
  explicit UrsusParser(UrsusOptions options = {});
  // Estimates the tables from gold-annotated commands (their tokens, POS, lemmas, frames).
  void Train(const std::vector<HuricCommand>& commands);
  // Parses lower-case words (a transcription or an ASR hypothesis).
  Cfr Parse(const std::vector<std::string>& words) const;
  const UrsusModel& model() const { return m_; }

  // Rule 1 for one word.
  UrsusModel::WordInfo Tag(const std::string& word) const;
  // Rule 3 on words[begin, end) with their tags.
  std::vector<Chunk> ChunkClause(const std::vector<std::string>& words,
                                 const std::vector<std::string>& tags, int begin, int end) const;

 private:
  // The action counts of a verb lemma (rule 2): the lexicon's, else (wordnet) the pooled,
  // normalised counts of its WordNet synonyms in the lexicon; nullptr when neither has any.
  const std::map<std::string, double>* VerbCounts(const std::string& lemma) const;
  std::vector<int> Predicates(const std::vector<std::string>& words,
                              const std::vector<std::string>& tags,
                              const std::vector<std::string>& lemmas) const;
  // Where the clause of a predicate ends: before the next finite verb or modal that does not
  // follow a relative pronoun, or before a pronoun subject of one ("... bring it here | it is
  // on the table"), and before trailing and/then/please/",".
  int ClauseEnd(const std::vector<std::string>& words, const std::vector<std::string>& tags,
                int begin, int limit) const;
  // The keys chunk k's label is counted under, most specific first: its cue given the kind of
  // the chunk before it ("on<_pp"), the cue ("on"), a pronoun cue's preposition ("to person" ->
  // "to"), its kind given the previous kind ("_pp<_np") and its kind (_np, _pron, _pp, _cc).
  static std::vector<std::string> CueKeys(const std::vector<Chunk>& chunks, size_t k);
  // Label counts of chunk k under `action`: the first lexical key of CueKeys seen with that
  // action, else with any action (pooled, action "*": labels the action lacks are then lost
  // mass, which penalises reading "get me ..." as TAKING), else the same for the kind keys;
  // nullptr if none.
  const std::map<std::string, double>* CueCounts(const std::string& action,
                                                 const std::vector<Chunk>& chunks, size_t k) const;
  // Rule 5 for one action; returns the log-probability of the labels chosen.
  double AssignRoles(const std::string& action, const std::vector<Chunk>& chunks,
                     const std::vector<std::string>& words, std::vector<CfrArgument>* args) const;

  UrsusOptions o_;
  UrsusModel m_;
  // VerbCounts' synonym results per lemma (an empty map: none), filled on first use.
  struct SynonymCache {
    std::mutex mu;
    std::map<std::string, std::map<std::string, double>> counts;
  };
  std::shared_ptr<SynonymCache> synonyms_ = std::make_shared<SynonymCache>();
};

class VerbFloor {
 public:
  void Train(const std::vector<HuricCommand>& commands);
  Cfr Parse(const std::vector<std::string>& words) const;

 private:
  std::map<std::string, std::string> word_action_;
};

}  // namespace hribench::speech
