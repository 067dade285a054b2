// Chapter 3.1's figures and claims derived from its finished tables (so they depend on the
// tables' columns only, not on how the stages compute them).
#pragma once

#include "experiments/harness/experiment.h"

namespace hribench::exp {

// Adds to `out`, from the tables already in it:
//  - figure_3_7_dlc_by_parameter (Fig. 3.7): mean DLC accuracy by the parents' |D|, L and S,
//    grouped bars, same-source vs depth+visual combinations;
//  - figure_3_8_imageclef_scores (Fig. 3.8): ImageCLEF score of the best descriptor per kind, and
//    figure_3_8_descriptor_sizes: their sizes beside the ImageCLEF 2012 top 4's (thesis 3.1.7;
//    the thesis gives the competitors' sizes, not their scores);
//  - the claims of 3.1.6-3.1.7 these tables check (DLC almost always beneficial: 107 of 110;
//    Y divisions outperform X and XY; larger |D| and L better; third in ImageCLEF 2012).
// `reference_dir` holds figure_3_8_imageclef2012_top4.csv. Tables that are absent are skipped.
void AddChapter3Figures(AggregateOutput* out, const std::string& reference_dir);

}  // namespace hribench::exp
