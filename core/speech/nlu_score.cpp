#include "core/speech/nlu_score.h"

#include <sstream>
#include <vector>

#include "core/util/error.h"

namespace hribench::speech {

const char* ArgMatchName(ArgMatch m) { return m == ArgMatch::kExact ? "exact" : "head"; }

ArgMatch ArgMatchFromString(const std::string& s) {
  if (s == "exact") return ArgMatch::kExact;
  if (s == "head") return ArgMatch::kHead;
  throw Error("argument match '" + s + "': expected one of exact, head");
}

double Prf::F1() const {
  const double p = Precision(), r = Recall();
  return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
}

double NluScores::AgC() const {
  if (arg_classes.empty()) return 0.0;
  double sum = 0;
  for (const auto& [k, prf] : arg_classes) sum += prf.F1();
  return sum / static_cast<double>(arg_classes.size());
}

std::string NluScores::Summary() const {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << "AcC P " << action.Precision() << " R " << action.Recall() << " F " << AcC() << "; AgC "
     << AgC() << " over " << arg_classes.size() << " argument classes (micro F " << args_micro.F1()
     << ")";
  return os.str();
}

void NluScorer::Add(const Cfr& gold, const Cfr& sys) {
  std::vector<int> match(gold.size(), -1);  // gold frame -> system frame
  std::vector<bool> used(sys.size(), false);
  for (size_t g = 0; g < gold.size(); ++g) {
    for (size_t k = 0; k < sys.size(); ++k) {
      if (!used[k] && sys[k].action == gold[g].action) {
        used[k] = true;
        match[g] = static_cast<int>(k);
        break;
      }
    }
  }
  s_.action.gold += static_cast<int>(gold.size());
  s_.action.sys += static_cast<int>(sys.size());
  for (int m : match) s_.action.tp += m >= 0;

  for (const auto& f : gold)
    for (const auto& a : f.args) {
      ++s_.arg_classes[{f.action, a.role}].gold;
      ++s_.args_micro.gold;
    }
  for (const auto& f : sys)
    for (const auto& a : f.args) {
      ++s_.arg_classes[{f.action, a.role}].sys;
      ++s_.args_micro.sys;
    }
  for (size_t g = 0; g < gold.size(); ++g) {
    if (match[g] < 0) continue;
    const CommandFrame& gf = gold[g];
    const CommandFrame& sf = sys[match[g]];
    std::vector<bool> taken(gf.args.size(), false);
    for (const auto& sa : sf.args) {
      for (size_t i = 0; i < gf.args.size(); ++i) {
        const auto& ga = gf.args[i];
        if (taken[i] || ga.role != sa.role) continue;
        const bool same = match_ == ArgMatch::kExact ? ga.text == sa.text : ga.head == sa.head;
        if (!same) continue;
        taken[i] = true;
        ++s_.arg_classes[{gf.action, ga.role}].tp;
        ++s_.args_micro.tp;
        break;
      }
    }
  }
}

}  // namespace hribench::speech
