// MOTChallenge 2D text files (gt.txt / tracker output): one box per line,
//   frame, id, x, y, width, height, confidence, class, visibility, unused
// (comma separated, frames and ids integers, the box in pixels with (x, y) its top-left corner),
// and their evaluation with the IoU distance the MOTChallenge devkit and py-motmetrics use:
// d = 1 - IoU, pairs with d > max_distance (0.5) not matchable, HOTA similarity = IoU.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/people/mot_metrics.h"

namespace hribench::people {

struct MotBox {
  int id = 0;
  double x = 0, y = 0, w = 0, h = 0;
  double confidence = 1;
};

// Boxes by frame, each frame's boxes in file order. Throws hribench::Error naming the file, the
// line and what was expected (a field that is not a number, fewer than 6 fields, a repeated id in
// a frame, a negative width or height). Lines with confidence < min_confidence are skipped.
std::map<int, std::vector<MotBox>> ReadMotChallenge(const std::string& path,
                                                    double min_confidence = -1);

// 1 - intersection / union of two boxes; NaN when the union is empty.
double IouDistance(const MotBox& a, const MotBox& b);

// CLEAR-MOT, IDF1 and HOTA of `hyp` against `gt` over every frame either of them holds.
MotSummary EvaluateMotChallenge(const std::map<int, std::vector<MotBox>>& gt,
                                const std::map<int, std::vector<MotBox>>& hyp,
                                double max_distance = 0.5);

}  // namespace hribench::people
