#include "core/speech/wer.h"

#include <cctype>
#include <sstream>

#include "core/util/error.h"

namespace hribench::speech {

WordAlignment AlignWords(const std::vector<std::string>& ref, const std::vector<std::string>& hyp) {
  const size_t n = ref.size(), m = hyp.size();
  // cost[i][j] = (errors, substitutions): fewest errors first, then fewest substitutions.
  struct Cost {
    int err = 0, sub = 0;
    bool operator<(const Cost& o) const { return err != o.err ? err < o.err : sub < o.sub; }
  };
  std::vector<std::vector<Cost>> c(n + 1, std::vector<Cost>(m + 1));
  for (size_t i = 1; i <= n; ++i) c[i][0] = {static_cast<int>(i), 0};
  for (size_t j = 1; j <= m; ++j) c[0][j] = {static_cast<int>(j), 0};
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const bool same = ref[i - 1] == hyp[j - 1];
      Cost diag = c[i - 1][j - 1];
      if (!same) diag = {diag.err + 1, diag.sub + 1};
      Cost del = {c[i - 1][j].err + 1, c[i - 1][j].sub};
      Cost ins = {c[i][j - 1].err + 1, c[i][j - 1].sub};
      Cost best = diag;
      if (del < best) best = del;
      if (ins < best) best = ins;
      c[i][j] = best;
    }
  }
  WordAlignment a;
  size_t i = n, j = m;
  while (i > 0 || j > 0) {
    if (i > 0 && j > 0) {
      const bool same = ref[i - 1] == hyp[j - 1];
      const Cost& d = c[i - 1][j - 1];
      const Cost via = same ? d : Cost{d.err + 1, d.sub + 1};
      if (via.err == c[i][j].err && via.sub == c[i][j].sub) {
        (same ? a.correct : a.substitutions)++;
        --i, --j;
        continue;
      }
    }
    if (i > 0 && c[i - 1][j].err + 1 == c[i][j].err && c[i - 1][j].sub == c[i][j].sub) {
      ++a.deletions;
      --i;
    } else {
      HRIBENCH_CHECK(j > 0);
      ++a.insertions;
      --j;
    }
  }
  return a;
}

std::vector<std::string> NormaliseWords(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  std::string w;
  while (is >> w) {
    std::string clean;
    for (char ch : w) {
      if (std::string(".,;:!?\"").find(ch) != std::string::npos) continue;
      clean += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
    if (!clean.empty()) out.push_back(std::move(clean));
  }
  return out;
}

void WerCounter::Add(const std::vector<std::string>& ref, const std::vector<std::string>& hyp) {
  const WordAlignment a = AlignWords(ref, hyp);
  total_.correct += a.correct;
  total_.substitutions += a.substitutions;
  total_.deletions += a.deletions;
  total_.insertions += a.insertions;
  ++utterances_;
  if (a.errors() > 0) ++sentence_errors_;
}

double WerCounter::Wer() const {
  const int n = total_.ref_words();
  return n ? 100.0 * total_.errors() / n : 0.0;
}
double WerCounter::Ser() const {
  return utterances_ ? 100.0 * sentence_errors_ / utterances_ : 0.0;
}
std::string WerCounter::Summary() const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "WER " << Wer() << "% (S=" << total_.substitutions << " D=" << total_.deletions
     << " I=" << total_.insertions << " N=" << total_.ref_words() << "), SER " << Ser() << "% ("
     << utterances_ << " utterances)";
  return os.str();
}

}  // namespace hribench::speech
