#include "experiments/harness/plot_style.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <utility>
#include <vector>

namespace hribench::exp {

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Colour-blind-friendly base colours (Okabe-Ito and Paul Tol), one per method.
const std::vector<std::pair<std::string, std::string>>& Palette() {
  static const std::vector<std::pair<std::string, std::string>> p = {
      // Chapter 5 descriptors / detectors (Chapter 8 reuses them).
      {"sbp", "#0072b2"},
      {"sbp (rf)", "#56b4e9"},
      {"shot", "#d55e00"},
      {"fpfh", "#009e73"},
      {"si", "#cc79a7"},
      {"iss", "#e69f00"},
      {"harris3d", "#6a3d9a"},
      // Chapter 8 pipelines: the descriptor's colour family.
      {"sbp_ransac", "#0072b2"},
      {"sbp_prerejective", "#56b4e9"},
      {"fpfh_ransac", "#009e73"},
      {"fpfh_prerejective", "#7fc97f"},
      {"shot_ransac", "#d55e00"},
      {"icp", "#666666"},
      // Chapter 7 trackers.
      {"nn", "#e69f00"},
      {"nearest neighbour", "#e69f00"},
      {"kalman", "#0072b2"},
      // Chapter 3 sources, combinations and dimensionality reduction.
      {"visual", "#0072b2"},
      {"depth", "#d55e00"},
      {"visual+depth", "#009e73"},
      {"dlc", "#009e73"},
      {"clc", "#cc79a7"},
      {"pca", "#e69f00"},
      {"single descriptors", "#0072b2"},
      {"descriptors and combinations", "#0072b2"},
      {"imageclef 2012", "#999999"},
      // Chapter 3 rooms (Fig. 3.3's one line per room): Paul Tol's muted scheme for the 2012
      // rooms, his bright one for the three only 2013 has, so the rooms of either edition are
      // pairwise distinct (hashed fallbacks gave LoungeArea, StudentOffice and Toilet one grey).
      {"corridor", "#332288"},
      {"elevatorarea", "#88ccee"},
      {"printerroom", "#44aa99"},
      {"loungearea", "#117733"},
      {"professoroffice", "#999933"},
      {"studentoffice", "#ddcc77"},
      {"visioconference", "#cc6677"},
      {"technicalroom", "#882255"},
      {"toilet", "#aa4499"},
      {"hall", "#4477aa"},
      {"secretary", "#ee6677"},
      {"warehouse", "#ccbb44"},
      // Chapter 6 systems.
      {"gold", "#000000"},
      {"ursus", "#0072b2"},
      {"floor", "#999999"},
      {"bio", "#e69f00"},
      {"ps_generic", "#d55e00"},
      {"ps_domain", "#009e73"},
      {"ps_jsgf", "#cc79a7"},
      // Chapter 5 datasets (figures with one series per dataset).
      {"retrieval", "#882255"},
      {"random views", "#117733"},
      {"kinect", "#332288"},
      {"space time", "#999933"},
      // Chapter 4 semantic classes (Table 4.1), one colour each in Figs. 4.8 and 4.10.
      {"coffee_mug", "#ee6677"},
      {"water_bottle", "#4477aa"},
      {"espresso_maker", "#aa3377"},
      {"laptop", "#228833"},
      {"table", "#994f00"},
      {"couch", "#ccbb44"},
      {"chair", "#66ccee"},
      {"other", "#bbbbbb"},
      // The thesis's own values.
      {"thesis", "#000000"},
  };
  return p;
}

const std::vector<std::string>& Fallback() {
  static const std::vector<std::string> f = {"#4477aa", "#ee6677", "#228833", "#ccbb44",
                                             "#66ccee", "#aa3377", "#bbbbbb", "#994f00",
                                             "#332288", "#882255", "#117733", "#44aa99"};
  return f;
}

}  // namespace

std::string MethodColor(const std::string& key) {
  const std::string k = Lower(key);
  size_t best_len = 0;
  std::string best;
  for (const auto& [name, colour] : Palette()) {
    if (k == name) return colour;
    if (k.size() > name.size() && k.compare(0, name.size(), name) == 0) {
      const char next = k[name.size()];
      if ((next == ' ' || next == '(' || next == '-' || next == ',' || next == ':') &&
          name.size() > best_len) {
        best_len = name.size();
        best = colour;
      }
    }
  }
  if (!best.empty()) return best;
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : k) h = (h ^ c) * 1099511628211ull;
  return Fallback()[h % Fallback().size()];
}

int SecondaryDashType(int i) {
  static const int kDash[] = {1, 2, 4, 5, 3};
  return kDash[((i % 5) + 5) % 5];
}

int SecondaryPointType(int i) {
  static const int kPoint[] = {7, 5, 9, 11, 13};  // filled circle, square, triangle, ...
  return kPoint[((i % 5) + 5) % 5];
}

}  // namespace hribench::exp
