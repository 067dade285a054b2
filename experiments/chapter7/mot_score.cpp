// `hribench data mot-score GT TRACKER [max_distance=0.5] [min_confidence=-1]`: CLEAR-MOT, IDF1
// and HOTA of a tracker's MOTChallenge 2D file against a ground truth, with the IoU matching of
// the MOTChallenge devkit and py-motmetrics (core/people/mot_challenge.h), so a tracker evaluated
// elsewhere can be put beside Chapter 7's numbers.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/people/mot_challenge.h"
#include "core/util/error.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/text.h"

namespace hribench::exp {
namespace {

double Number(const std::string& key, const std::string& text) {
  return NumberArg("data mot-score", key, text);
}

int RunMotScore(const DataCommandArgs& args) {
  std::vector<std::string> files;
  double max_distance = 0.5, min_confidence = -1;
  for (const std::string& a : args.overrides) {
    const size_t eq = a.find('=');
    if (eq == std::string::npos) {
      files.push_back(a);
    } else if (a.substr(0, eq) == "max_distance") {
      max_distance = Number("max_distance", a.substr(eq + 1));
      if (!(max_distance > 0 && max_distance <= 1))
        throw ConfigError("data mot-score: max_distance: expected (0, 1] (1 - IoU)");
    } else if (a.substr(0, eq) == "min_confidence") {
      min_confidence = Number("min_confidence", a.substr(eq + 1));
    } else {
      throw ConfigError(StrCat("data mot-score: unknown option '", a.substr(0, eq),
                               "': expected max_distance=D or min_confidence=C"));
    }
  }
  if (files.size() != 2)
    throw ConfigError(StrCat("data mot-score: ", files.size(),
                             " files given: expected GROUND_TRUTH TRACKER (MOTChallenge 2D txt)"));
  const auto gt = people::ReadMotChallenge(files[0]);
  const auto hyp = people::ReadMotChallenge(files[1], min_confidence);
  const people::MotSummary s = people::EvaluateMotChallenge(gt, hyp, max_distance);
  std::printf("%s against %s: %d frames, %ld ground-truth boxes, %ld tracker boxes\n",
              files[1].c_str(), files[0].c_str(), s.num_frames, s.num_objects, s.num_predictions);
  std::printf("MOTA %.4f  MOTP %.4f (mean 1 - IoU)  FP %ld  FN %ld  IDSW %ld\n", s.mota, s.motp,
              s.num_false_positives, s.num_misses, s.num_switches);
  std::printf("IDF1 %.4f  IDP %.4f  IDR %.4f  recall %.4f  precision %.4f\n", s.idf1, s.idp, s.idr,
              s.recall, s.precision);
  std::printf("HOTA %.4f  DetA %.4f  AssA %.4f  LocA %.4f\n", s.hota, s.deta, s.assa, s.loca);
  return 0;
}

}  // namespace

HRIBENCH_REGISTER(RegisterDataCommand(
    {"mot-score",
     "CLEAR-MOT, IDF1 and HOTA of a tracker's MOTChallenge 2D file against a ground truth (GT "
     "TRACKER [max_distance=0.5] [min_confidence=-1]; IoU matching as py-motmetrics)",
     RunMotScore}));

}  // namespace hribench::exp
