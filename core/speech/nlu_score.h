// Action and argument classification (thesis 6.3.2, after the FBM3 evaluation script and the
// CoNLL SRL scheme).
//
// AcC: precision = correctly tagged frames / frames tagged by the system, recall = correctly
// tagged frames / gold frames, F1 their harmonic mean, counted over the corpus. A system frame is
// correct when it is matched to a gold frame of the same action in the same utterance (frames
// matched one-to-one, in order: each gold frame takes the first unmatched system frame with its
// action).
//
// AgC: for every argument class (action f, role r), precision = correct arguments of class
// (f, r) / those the system tagged, recall = correct / gold ones, F1; the AgC F-measure is the
// sum of the per-class F1 divided by the number of classes (classes that occur in the gold or
// the system output; a class the system invents and the gold never has scores F1 = 0). An
// argument is correct when it is in a matched frame pair, has the same role and
//   - kExact: the same text (word-for-word span), or
//   - kHead:  the same semantic head word (the head-only variant HuRIC 2.1 enables).
// Each gold argument is matched at most once. The micro-averaged argument P/R/F are reported too.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "core/speech/cfr.h"

namespace hribench::speech {

enum class ArgMatch { kExact, kHead };
const char* ArgMatchName(ArgMatch m);
// "exact" or "head"; throws hribench::Error listing the valid names otherwise.
ArgMatch ArgMatchFromString(const std::string& s);

struct Prf {
  int tp = 0, sys = 0, gold = 0;
  double Precision() const { return sys ? 100.0 * tp / sys : 0.0; }
  double Recall() const { return gold ? 100.0 * tp / gold : 0.0; }
  double F1() const;  // percent; 0 when P + R = 0
};

struct NluScores {
  Prf action;                                                      // AcC
  std::map<std::pair<std::string, std::string>, Prf> arg_classes;  // (action, role) -> counts
  Prf args_micro;                                                  // all arguments pooled
  double AcC() const { return action.F1(); }
  double AgC() const;  // mean per-class F1 (percent), 0 with no classes
  std::string Summary() const;
};

class NluScorer {
 public:
  explicit NluScorer(ArgMatch match = ArgMatch::kExact) : match_(match) {}
  void Add(const Cfr& gold, const Cfr& system);
  const NluScores& scores() const { return s_; }

 private:
  ArgMatch match_;
  NluScores s_;
};

}  // namespace hribench::speech
