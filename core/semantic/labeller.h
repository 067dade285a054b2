// Labellers of the segments' sub-images (thesis 4.1.1: a CNN gives P_CNN_i over N labels, grouped
// into the classes of Table 4.1). No pretrained CNN is reachable (issue 18), so:
//
//  - BowSvmLabeller (the system's path): the Chapter 3 machinery - VLFeat dense SIFT on the grey
//    sub-image, a k-means visual dictionary, a spatial pyramid histogram (Sect. 3.1.2), one-vs-all
//    SVMs on the exponential chi-square kernel (3.1.4.2) - trained on rendered crops of the object
//    classes (synth::RenderObjectViews). P_CNN is replaced by a softmax over the one-vs-all margins
//    (temperature below): a distribution, as Eq. 4.3 needs, not a calibrated probability.
//  - OracleLabel (UPPER BOUND, never the system's numbers): the segment's ground-truth class with
//    seeded confusion: with probability `confusion` the top label is another class drawn
//    uniformly; the top label's confidence is uniform in [min_conf, max_conf], the rest shared
//    equally.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image/dictionary.h"
#include "core/image/dsift.h"
#include "core/image/image.h"
#include "core/image/pyramid.h"
#include "core/learn/svm.h"
#include "core/learn/types.h"

namespace hribench::semantic {

enum class LabellerKind { kBowSvm, kOracle };
// "bow_svm", "oracle"; FromName throws listing the valid names.
const char* LabellerName(LabellerKind k);
LabellerKind LabellerFromName(const std::string& name);
std::vector<std::string> LabellerNames();

struct BowLabellerOptions {
  image::DsiftOptions dsift;            // step/bin below (sub-images are small)
  int image_size = 96;                  // px, longer side of a sub-image before dense SIFT
  int min_side = 24;                    // px, shorter side at least this (aspect clamped)
  image::DictionaryOptions dictionary;  // |D| and k-means sampling
  image::PyramidOptions pyramid;        // default below: level 1, XY (4 cells)
  learn::SvmOptions svm;
  double temperature = 0.5;  // softmax temperature over the SVM margins
  int threads = 1;           // results do not depend on it
  BowLabellerOptions() {
    dsift.step = 4;
    dsift.bin_size = 4;
    dictionary.size = 100;
    dictionary.samples = 40000;
    pyramid.level = 1;
    pyramid.division = image::Division::kXY;
  }
  std::string Check() const;
};

// A sub-image: a box of an RGB frame (inclusive pixel bounds).
struct Subimage {
  const ImageU8* rgb = nullptr;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class BowSvmLabeller {
 public:
  // Trains on whole images (crops) with class labels in [0, num_classes). Throws hribench::Error
  // on invalid options or an empty training set.
  static BowSvmLabeller Train(const std::vector<ImageU8>& crops, const std::vector<int>& labels,
                              int num_classes, const BowLabellerOptions& options);
  // Distribution over the classes (softmax of the one-vs-all margins).
  std::vector<float> Predict(const Subimage& s) const;
  std::vector<float> Predict(const ImageU8& crop) const;
  int num_classes() const { return svm_.num_classes(); }
  // "100 words, 400-D pyramid, 8 classes, 312 SVs (union) of 800 training samples".
  std::string Summary() const;
  // Exact binary round trip of the trained model (dictionary, training histograms, kernel
  // normaliser, SVMs) for the stage cache; `options` must be the training options. Deserialize
  // throws hribench::Error on a malformed buffer.
  std::string Serialize() const;
  static BowSvmLabeller Deserialize(const std::string& bytes, const BowLabellerOptions& options);

 private:
  std::vector<float> Histogram(const ImageF& grey) const;
  BowLabellerOptions options_;
  image::Dictionary dictionary_;
  learn::FeatureMatrix train_;  // training histograms (rows indexed as the SVM's samples)
  double a_ = 1.0;              // kernel normaliser (mean chi2 over training pairs)
  learn::OneVsAllSvm svm_;
  std::vector<int> sv_;  // SupportVectors()
};

// Grey [0, 1] sub-image resized (bilinear) so its longer side is `size` and its shorter at least
// `min_side`.
ImageF ResizedGrey(const Subimage& s, int size, int min_side);

struct OracleOptions {
  double confusion = 0.2;  // probability the top label is wrong
  double min_conf = 0.5, max_conf = 0.95;
  uint64_t seed = 1;
  std::string Check() const;
};
// `draw` identifies the draw (frame and segment), so labels do not depend on processing order.
std::vector<float> OracleLabel(int true_class, int num_classes, const OracleOptions& options,
                               uint64_t draw);

}  // namespace hribench::semantic
