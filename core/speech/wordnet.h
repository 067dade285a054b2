// WordNet 3.0 (Princeton; Debian's wordnet-base database, read through libwordnet from
// wordnet-dev) for the URSUS-style parser (core/speech/parser.h): the part of speech and base form
// of words the training lexicon has never seen, and the verb synonyms that let a verb the training
// commands lack ("fetch") reach the action of one they have ("bring").
//
// The library keeps its open files and search buffers in globals, so every call goes through one
// process-wide mutex; results depend only on the database, never on call order or threads.
#pragma once

#include <string>
#include <vector>

namespace hribench::speech {

class WordNet {
 public:
  // The database, opened on first use (WNSEARCHDIR, else the library's compiled-in
  // /usr/share/wordnet). Throws hribench::Error naming the folder when it cannot be opened.
  static const WordNet& Get();

  // Base forms of a lower-case word in each part of speech ("" where WordNet does not have it):
  // the word itself when it is an entry, else its base form by WordNet's morphology
  // ("fetched" -> verb "fetch", "cups" -> noun "cup").
  struct Forms {
    std::string noun, verb, adj, adv;
    bool any() const { return !noun.empty() || !verb.empty() || !adj.empty() || !adv.empty(); }
  };
  Forms Lookup(const std::string& word) const;

  // The single-word members (lower case, sorted, unique, `verb` itself excluded) of every synset
  // of the verb `verb` (a base form), all senses.
  std::vector<std::string> VerbSynonyms(const std::string& verb) const;

 private:
  WordNet();
};

}  // namespace hribench::speech
