// Word and sentence error rates (thesis 6.3.1): WER = (S + D + I) / N over a corpus, from a
// minimum-edit-distance alignment of each hypothesis to its reference; SER = fraction of
// utterances whose hypothesis is not word-for-word the reference.
//
// The alignment minimises S + D + I (Levenshtein, unit costs, as the thesis defines WER); among
// alignments with the fewest errors it takes the one with the fewest substitutions, which is the
// split NIST sclite reports: its costs (substitution 4, insertion and deletion 3) give 3E + S, so
// for equal E it prefers a deletion plus an insertion to two substitutions ("a b" -> "b c" is
// D=1 I=1, not S=2). wer_test.cpp runs sclite on thousands of pairs and expects the same counts.
#pragma once

#include <string>
#include <vector>

namespace hribench::speech {

struct WordAlignment {
  int correct = 0, substitutions = 0, deletions = 0, insertions = 0;
  int errors() const { return substitutions + deletions + insertions; }
  int ref_words() const { return correct + substitutions + deletions; }
};

WordAlignment AlignWords(const std::vector<std::string>& ref, const std::vector<std::string>& hyp);

// Splits on whitespace, lower-cases, and drops the punctuation .,;:!? (transcripts are compared
// as words, the way sclite compares its trn files).
std::vector<std::string> NormaliseWords(const std::string& text);

// Corpus accumulator.
class WerCounter {
 public:
  void Add(const std::vector<std::string>& ref, const std::vector<std::string>& hyp);
  const WordAlignment& totals() const { return total_; }
  int utterances() const { return utterances_; }
  int sentence_errors() const { return sentence_errors_; }
  double Wer() const;           // percent; 0 with no reference words
  double Ser() const;           // percent; 0 with no utterances
  std::string Summary() const;  // "WER 12.3% (S=.. D=.. I=.. N=..), SER 40.0% (n utterances)"

 private:
  WordAlignment total_;
  int utterances_ = 0, sentence_errors_ = 0;
};

}  // namespace hribench::speech
