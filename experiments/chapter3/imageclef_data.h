// A copy of the real RobotVision@ImageCLEF 2012 / 2013 data from the command line (issue 19):
//   hribench data imageclef-inspect [DIR] [--config DATASET.yaml] [key=value ...]
//     loads every sequence (dataset.training, dataset.tests) through dataset.layout.* (layout.h;
//     dataset.edition picks the defaults), checks that every listed image
//     (and 2013 cloud) exists, and prints the frames per sequence and room beside the thesis's
//     Table 2.1 (2012) or 2.2 (2013) from results/reference/thesis/. Exit 0 when every count
//     matches the thesis, 1 when some differ (listed), 2 on bad input.
//   hribench data imageclef-score RUN_FILE GROUND_TRUTH [edition=2012] [wrong=-0.5]
//     scores a participant's run file ("00001 Corridor" per line; a number alone = not
//     classified) against a ground-truth list ("rgb_00001.jpg: Corridor" per line) with the
//     ImageCLEF 2012 rules: +1 per correctly classified frame, `wrong` (-0.5) per misclassified
//     one, 0 per frame not classified or not in the run file.
// Bad input (missing file, malformed line, unknown room, a run frame the ground truth lacks) is an
// error naming the file, the line and what was expected; the command exits non-zero.
#pragma once

#include <string>
#include <vector>

#include "core/eval/imageclef_score.h"
#include "core/image/imageclef.h"

namespace hribench::exp::ch3 {

// Points of a run under the given rules (correct: +1 each, wrong: `wrong` each, unclassified 0).
struct RunScore {
  eval::ImageClefScore counts;  // correct / wrong / unclassified (counts.score: the -1 rule)
  size_t frames = 0;            // frames of the ground truth
  double points = 0;            // counts.correct + wrong * counts.wrong
};

// Scores `run` against `truth` (frames matched by number; ground-truth frames absent from the run
// are unclassified). Throws hribench::Error "RUN_SOURCE:LINE: frame N is not in GT_SOURCE" for a
// run frame the ground truth does not list (`run_lines[i]` is entry i's line; may be empty).
RunScore ScoreRun(const std::vector<imageclef::RunEntry>& run, const std::vector<int>& run_lines,
                  const std::vector<imageclef::GroundTruthLine>& truth, imageclef::Edition e,
                  double wrong, const std::string& run_source, const std::string& truth_source);
// 1-based numbers of the lines of `text` that are not blank (ParseRunFile's entries, in order).
std::vector<int> NonBlankLines(const std::string& text);

}  // namespace hribench::exp::ch3
