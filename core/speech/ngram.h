// A word trigram language model written as an ARPA file (no LM toolkit is packaged): counts from
// training sentences (with <s> and </s>), absolute discounting with back-off (Ney, Essen and
// Kneser 1994): P(w | h) = max(c(h w) - D, 0) / c(h) for seen h w, else alpha(h) P(w | h'),
// alpha(h) chosen so each distribution sums to one. Unigrams are interpolated with a uniform
// distribution over the vocabulary plus <unk> so that every word has mass.
#pragma once

#include <string>
#include <vector>

namespace hribench::speech {

struct NgramOptions {
  int order = 3;          // 1..3
  double discount = 0.5;  // D in (0, 1)
  std::string Check() const;
};

// The ARPA text (\data\, \1-grams:, \2-grams:, \3-grams:, \end\) of the model of `sentences`
// (each a list of words). Deterministic: n-grams are written in sorted order, probabilities with
// 6 decimals.
std::string TrainArpa(const std::vector<std::vector<std::string>>& sentences,
                      const NgramOptions& options = {});

}  // namespace hribench::speech
