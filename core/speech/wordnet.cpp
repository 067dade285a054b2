#include "core/speech/wordnet.h"

#include <wn.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <mutex>

#include "core/util/error.h"

namespace hribench::speech {
namespace {

std::mutex& Mutex() {
  static std::mutex mu;
  return mu;
}

std::string Folder() {
  const char* env = std::getenv("WNSEARCHDIR");
  return env && *env ? env : "/usr/share/wordnet";  // libwordnet's compiled-in default on Debian
}

// Base form of `word` as part of speech `pos`, or "". Caller holds the mutex.
std::string BaseForm(const std::string& word, int pos) {
  std::string buf = word;
  if (in_wn(buf.data(), pos) != 0) return word;
  const char* m = morphstr(buf.data(), pos);
  return m ? std::string(m) : std::string();
}

}  // namespace

WordNet::WordNet() {
  std::lock_guard<std::mutex> lock(Mutex());
  if (wninit() != 0)
    throw Error(StrCat("WordNet: cannot open the database in ", Folder(),
                       " (Debian package wordnet-base; or set WNSEARCHDIR)"));
}

const WordNet& WordNet::Get() {
  static const WordNet db;
  return db;
}

WordNet::Forms WordNet::Lookup(const std::string& word) const {
  Forms f;
  if (word.empty() || word.size() > 100) return f;
  for (char c : word)
    if (!std::isalpha(static_cast<unsigned char>(c)) && c != '-' && c != '\'') return f;
  std::lock_guard<std::mutex> lock(Mutex());
  f.noun = BaseForm(word, NOUN);
  f.verb = BaseForm(word, VERB);
  f.adj = BaseForm(word, ADJ);
  f.adv = BaseForm(word, ADV);
  return f;
}

std::vector<std::string> WordNet::VerbSynonyms(const std::string& verb) const {
  std::vector<std::string> out;
  if (verb.empty() || verb.size() > 100) return out;
  std::lock_guard<std::mutex> lock(Mutex());
  std::string buf = verb;
  SynsetPtr head = findtheinfo_ds(buf.data(), VERB, SYNS, ALLSENSES);
  for (SynsetPtr s = head; s != nullptr; s = s->nextss) {
    for (int i = 0; i < s->wcount; ++i) {
      std::string w = s->words[i];
      if (w.find('_') != std::string::npos || w.find(' ') != std::string::npos) continue;
      std::transform(w.begin(), w.end(), w.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (w != verb) out.push_back(w);
    }
  }
  if (head) free_syns(head);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hribench::speech
