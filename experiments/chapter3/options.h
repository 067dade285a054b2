// Chapter 3.1's options, bound once to the config keys (experiments/harness/params.h): every field
// is defaulted here, and `hribench list`'s chapter3 schema is read off BindChapter3Options.
// The descriptor vocabulary shared by the stage modules (image types, DescSpec) lives here too.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/eval/folds.h"
#include "core/eval/imageclef_score.h"
#include "core/eval/selection.h"
#include "core/image/dsift.h"
#include "core/image/imageclef.h"
#include "core/image/pyramid.h"
#include "core/learn/oisvm.h"
#include "core/learn/svm.h"
#include "core/util/error.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch3 {

// The two image types of a frame, in the order of FrameRef::path and of the descriptor list.
constexpr const char* kTypes[2] = {"visual", "depth"};

// Which image SIFT runs on for depth (params.depth_source).
enum class DepthSource {
  kCoded,  // the colour-coded depth PNG, as grey (as the thesis)
  kRaw,    // the 16-bit depth in mm, / 10 m
};
std::string DepthSourceToString(DepthSource d);

// Which classifier a job trains (params.classifier): libsvm's C-SVC, the batch OISVM
// (core/learn/oisvm.h) or the incremental OISVM (core/learn/oisvm_online.h: frames offered one by
// one in training order, then Refit; the batch form's basis and margins up to rounding).
enum class ClassifierKind { kLibsvm, kOisvm, kOisvmOnline };
struct ClassifierOptions {
  ClassifierKind kind = ClassifierKind::kLibsvm;
  learn::SvmOptions svm;              // svm.c is also the OISVM's C (see Chapter3FromParams)
  learn::OisvmOptions oisvm_options;  // the online form takes c, eta and max_newton from here
  // Either OISVM form (the model is a learn::OneVsAllOisvm).
  bool oisvm() const { return kind != ClassifierKind::kLibsvm; }
  bool online() const { return kind == ClassifierKind::kOisvmOnline; }
  // The classifier's name in stage keys: "libsvm", "oisvm" or "oisvm_online".
  const char* Name() const {
    return kind == ClassifierKind::kOisvmOnline ? "oisvm_online"
           : kind == ClassifierKind::kOisvm     ? "oisvm"
                                                : "libsvm";
  }
};

struct Chapter3Options {
  // ---- dataset.* ----
  // ImageCLEF 2012 layout root (hribench data rooms, or the real dataset).
  std::string root = "data/imageclef2012-synth";
  // Training sequences, merged (thesis 3.1.4.2).
  std::vector<std::string> training = {"training1", "training2", "training3"};
  // Test sequences (Tables 3.5, 3.6).
  std::vector<std::string> tests = {"test1", "test2"};
  // At most this many frames per sequence, evenly spaced (0 = all).
  int max_frames = 0;
  // dataset.layout.*: file patterns of the copy (layout.h); the 2012 defaults.
  imageclef::LayoutPatterns layout = imageclef::DefaultPatterns(imageclef::Edition::k2012);

  // ---- params.* ----
  DepthSource depth_source = DepthSource::kCoded;
  // Dense SIFT (thesis 3.1.4.1): backend, step and bin size are parameters; magnification is the
  // struct's default and enters the stage keys.
  image::DsiftOptions dsift;
  // Dictionary sizes |D| (thesis 3.1.4.1) and the descriptors sampled for k-means.
  std::vector<int> dict_sizes = {20, 50, 100};
  int dict_samples = 50000;
  // Pyramid levels L and divisions S (Eq. 3.3): level 0 once per |D|, every division above it.
  std::vector<int> levels = {0, 1, 2};
  std::vector<image::Division> divisions = {image::Division::kX, image::Division::kY,
                                            image::Division::kXY};
  ClassifierOptions classifier;
  // 10-fold block cross-validation (thesis 3.1.4.2); folds.seed is derived from `seed`.
  eval::BlockFoldOptions folds;
  // The selection rule (Eq. 3.4, Algorithm 1).
  eval::SelectionOptions selection;
  // PCA output dimensions k (Figs. 3.5, 3.6); k larger than training frames - 1 is skipped.
  std::vector<int> pca_dims = {20, 50, 100, 200, 400, 800};
  // Seed of the dictionary sampling, k-means++ and the fold assignment (STYLE 8). One seed,
  // independent of the other parameters, so a sweep over e.g. svm.c reuses every cached stage.
  int64_t seed = 1;
  // ImageCLEF score (Fig. 3.8): frames whose best margin is below min_margin stay unclassified.
  eval::MarginThresholdOptions score = {-0.5};

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

// Binds every chapter3 key to its field of `o` (the schema is Specs() of this binding).
void BindChapter3Options(ParamBinder& b, Chapter3Options* o);
std::vector<ParamSpec> Chapter3Schema();
// The options of a job's resolved parameters; derived fields (the OISVM's C, the folds' seed,
// the SVM's threads) are filled in. Throws hribench::Error naming a bad key or a failed Check().
Chapter3Options Chapter3FromParams(const ParamMap& params, int threads);

// Descriptor identity: image type, |D|, L, S.
struct DescSpec {
  int type = 0;
  int dict = 0;
  image::PyramidOptions pyr;
  int size() const { return image::PyramidSize(dict, pyr); }
  // "visual |D|=100 L=2 S=Y": the name in stage keys, results and tables.
  std::string Name() const {
    return StrCat(kTypes[type], " |D|=", dict, " L=", pyr.level, " S=", Division());
  }
  std::string Division() const {
    return pyr.level == 0 ? "none" : image::DivisionToString(pyr.division);
  }
};
// The 42 descriptors of the defaults (21 per image type) in the order of every stage and table:
// image type, then |D|, then L, then S.
std::vector<DescSpec> MakeDescSpecs(const Chapter3Options& o);

}  // namespace hribench::exp::ch3
