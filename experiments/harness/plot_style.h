// One look for every figure of every chapter: a fixed colour per method (keyed by the method's
// name, so SBP is the same blue in Chapter 5's repeatability plot and in Chapter 8's registration
// plot), one dash pattern and point type per value of a secondary variable (noise level, pyramid
// level), and the colour of the thesis's own values drawn beside ours.
#pragma once

#include <string>

namespace hribench::exp {

// "#rrggbb" for a method name or series label. Lookup, case-insensitive: the exact name in the
// palette, else the longest palette name the label starts with followed by a space, '(' or '-'
// ("SBP noise 0.1" -> SBP, "SI s10 n0.3" -> SI), else a colour chosen from a fixed fallback list
// by a hash of the whole key (stable across runs and machines). Palette (by chapter):
//   5/8 descriptors and detectors: SBP, SHOT, FPFH, SI, ISS, Harris3D, "SBP (RF)";
//   8 pipelines: sbp_ransac, fpfh_ransac, fpfh_prerejective, ...;  7 trackers: nn, kalman;
//   3 sources and combinations: visual, depth, DLC, CLC, PCA;  3 ImageCLEF rooms (2012 and 2013:
//   Corridor, ..., VisioConference, Hall, Secretary, Warehouse);  6 NLU and ASR systems: gold,
//   ursus, floor, bio, ps_generic, ps_domain, ps_jsgf;  5 datasets: Retrieval, Random
//   Views, Kinect, Space Time;  4 semantic classes: coffee_mug, water_bottle, ...;
//   thesis values: "Thesis".
std::string MethodColor(const std::string& key);

// Colour of the thesis's own values (markers or bars beside ours).
inline const char* ThesisColor() { return "#000000"; }

// gnuplot dash type (1 = solid, 2.. = dashed patterns) and point type for the i-th value of a
// secondary variable (i = 0 solid with circles, 1 dashed with squares, ...; cycles after 5).
int SecondaryDashType(int i);
int SecondaryPointType(int i);

}  // namespace hribench::exp
