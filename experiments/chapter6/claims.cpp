#include "experiments/chapter6/claims.h"

#include <map>
#include <string>

#include "core/util/error.h"
#include "core/util/table.h"

namespace hribench::exp::ch6 {
namespace {

// The findings line of each corpus with the parser on gold transcriptions.
void AddGoldFindings(const Ch6Jobs& g, AggregateOutput* out) {
  for (const auto& c : Corpora()) {
    const nlohmann::json* u = g.Find({"Gold", "ursus"}, c);
    const nlohmann::json* f = g.Find({"Gold", "floor"}, c);
    if (!u) continue;
    const nlohmann::json& j = *u;
    std::string line = StrCat(c, " (gold transcriptions): URSUS-style AcC ",
                              FormatReal(j.at("acc_f").get<double>(), 1), "%, AgC ",
                              FormatReal(j.at("agc_exact").get<double>(), 1), "% (head-only ",
                              FormatReal(j.at("agc_head").get<double>(), 1), "%)");
    if (f) line += StrCat("; verb floor AcC ", FormatReal(f->at("acc_f").get<double>(), 1), "%");
    if (const nlohmann::json* b = g.Find({"Gold", "bio"}, c))
      line += StrCat("; our averaged-perceptron BIO tagger (not LU4R) AcC ",
                     FormatReal(b->at("acc_f").get<double>(), 1), "%, AgC ",
                     FormatReal(b->at("agc_exact").get<double>(), 1), "%");
    out->findings.push_back(line + ".");
  }
}

Claim AccClaim(const Ch6Jobs& g) {
  static const std::map<std::string, std::string> kThesisAcc = {
      {"RC", "97.4"}, {"GG", "96.7"}, {"S4R", "99.6"}};
  Claim acc;
  acc.section = "6.3, Table 6.3";
  acc.claim =
      "The NLU results obtained with our system (URSUS) are almost perfect for AcC (Action "
      "Classification)";
  acc.link = "table_6_3_nlu_acc_agc";
  std::string thesis_list, ours_list;
  bool all_high = true;
  int n = 0;
  for (const auto& c : Corpora()) {
    const nlohmann::json* u = g.Find({"Gold", "ursus"}, c);
    if (!u) continue;
    const double a = u->at("acc_f").get<double>();
    ++n;
    all_high = all_high && a >= 90.0;
    ours_list += StrCat(ours_list.empty() ? "" : ", ", c, " ", FormatReal(a, 1), "%");
    const auto t = kThesisAcc.find(c);
    thesis_list += StrCat(thesis_list.empty() ? "" : ", ", c, " ",
                          t == kThesisAcc.end() ? "?" : t->second + "%");
  }
  acc.thesis = thesis_list.empty() ? "RC 97.4%, GG 96.7%, S4R 99.6%" : "AcC F " + thesis_list;
  if (n > 0) {
    acc.ours = "AcC F on gold transcriptions: " + ours_list;
    acc.verdict = all_high ? Verdict::kHolds : Verdict::kDoesNotHold;
    acc.why =
        "almost perfect = AcC F >= 90% on every corpus; our parser re-implements the rule "
        "stage, the thesis's is not available";
  } else {
    acc.why = "this run has no URSUS-style parser on gold transcriptions";
  }
  return acc;
}

}  // namespace

void AddGoldClaims(const Ch6Jobs& g, AggregateOutput* out) {
  AddGoldFindings(g, out);
  out->claims.push_back(AccClaim(g));
  Claim lu;
  lu.section = "6.3, Table 6.3";
  lu.claim = "[URSUS obtains] in both cases [AcC and AgC] a performance 20% greater than LU4R";
  lu.thesis = "Gold: URSUS AcC 97.4 vs LU4R 78.7 (RC)";
  lu.ours = "no LU4R";
  lu.why = "not checked: LU4R (and SENNA) are not available offline";
  lu.link = "table_6_3_nlu_acc_agc";
  out->claims.push_back(lu);
  out->findings.push_back(
      "Not reproduced: the cloud recognisers (Google, IBM, Bing), HuRIC v1.2's audio, LU4R and "
      "SENNA are not available offline; our parser is a re-implementation of the rule stage "
      "on a shallow chunker, with lexicons estimated from the other HuRIC subsets.");
}

}  // namespace hribench::exp::ch6
