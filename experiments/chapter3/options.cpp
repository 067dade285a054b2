#include "experiments/chapter3/options.h"

#include "core/util/rng.h"
#include "experiments/chapter3/layout.h"

namespace hribench::exp::ch3 {

std::string DepthSourceToString(DepthSource d) { return d == DepthSource::kRaw ? "raw" : "coded"; }

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter3Options(ParamBinder& b, Chapter3Options* o) {
  b.Path("dataset.root", &o->root,
         "ImageCLEF 2012 layout root (hribench data rooms, or the real dataset)");
  b.StrList("dataset.training", &o->training, {}, "training sequences (merged, thesis 3.1.4.2)");
  b.StrList("dataset.tests", &o->tests, {}, "test sequences (Tables 3.5, 3.6)");
  b.Int("dataset.max_frames", &o->max_frames, 0, {},
        "use at most this many frames per sequence, evenly spaced (0 = all)");
  BindLayout(b, &o->layout, false);
  b.Enum("params.depth_source", &o->depth_source,
         EnumNames<DepthSource>{{"coded", DepthSource::kCoded}, {"raw", DepthSource::kRaw}},
         "coded: SIFT on the colour-coded depth image as the thesis (grey of the PNG); raw: 16-bit "
         "mm / 10 m");
  b.Enum("params.dsift.backend", &o->dsift.backend,
         EnumNames<image::DsiftBackend>{{"vlfeat", image::DsiftBackend::kVlfeat},
                                        {"opencv", image::DsiftBackend::kOpencv}},
         "dense SIFT backend");
  b.Int("params.dsift.step", &o->dsift.step, 1, 64, "grid step, pixels");
  b.Int("params.dsift.bin_size", &o->dsift.bin_size, 1, 64, "SIFT bin width, pixels");
  b.IntList("params.dictionary.sizes", &o->dict_sizes, 2, 10000, "|D| (thesis 3.1.4.1)");
  b.Int("params.dictionary.samples", &o->dict_samples, 100, {},
        "descriptors sampled from the training frames for k-means");
  b.IntList("params.pyramid.levels", &o->levels, 0, 4, "pyramid levels L");
  b.EnumList(
      "params.pyramid.divisions", &o->divisions,
      EnumNames<image::Division>{
          {"X", image::Division::kX}, {"Y", image::Division::kY}, {"XY", image::Division::kXY}},
      "divisions S");
  b.Enum("params.classifier", &o->classifier.kind,
         EnumNames<ClassifierKind>{{"libsvm", ClassifierKind::kLibsvm},
                                   {"oisvm", ClassifierKind::kOisvm},
                                   {"oisvm_online", ClassifierKind::kOisvmOnline}},
         "libsvm: C-SVC on the precomputed kernel; oisvm: online independent SVM (thesis 3.1, "
         "core/learn/oisvm.h, batch form); oisvm_online: the same learnt one frame at a time "
         "(core/learn/oisvm_online.h), then refitted, with the continual-learning table");
  b.Real("params.svm.c", &o->classifier.svm.c, 1e-6, 1e9, "C-SVC cost (also the OISVM's C)");
  b.Real("params.oisvm.eta", &o->classifier.oisvm_options.eta, 1e-9, 1,
         "OISVM independence threshold (kernel units; larger = smaller basis)");
  b.Int("params.folds.block_size", &o->folds.block_size, 1, {}, "consecutive frames per block");
  b.Int("params.folds.num_folds", &o->folds.num_folds, 2, 100, "cross-validation folds");
  b.RealList("params.selection.intervals", &o->selection.boundaries, 1, {},
             "interior size-interval boundaries (Sect. 3.1.4.3)");
  b.Real("params.selection.ratio", &o->selection.ratio, 0.01, 1, "Algorithm 1 ratio");
  b.IntList("params.pca.dims", &o->pca_dims, 1, 100000,
            "PCA output dimensions (k larger than training frames - 1 is skipped)");
  b.Int("params.seed", &o->seed, 0, {},
        "seed of the dictionary sampling, k-means++ and the fold assignment");
  b.Real("params.score.min_margin", &o->score.min_margin, {}, {},
         "ImageCLEF score: frames whose best margin is below this stay unclassified");
}

std::vector<ParamSpec> Chapter3Schema() {
  Chapter3Options o;
  ParamBinder b;
  BindChapter3Options(b, &o);
  return b.Specs();
}

Chapter3Options Chapter3FromParams(const ParamMap& params, int threads) {
  Chapter3Options o;
  ParamBinder b;
  BindChapter3Options(b, &o);
  b.Apply(params);
  o.classifier.oisvm_options.c = o.classifier.svm.c;
  o.classifier.svm.threads = threads;
  o.folds.seed = DeriveSeed(static_cast<uint64_t>(o.seed), "folds");
  const std::string err = o.Check();
  if (!err.empty()) throw Error("chapter3: " + err);
  return o;
}

std::string Chapter3Options::Check() const {
  if (training.empty()) return "dataset.training: no training sequence";
  if (dict_sizes.empty()) return "params.dictionary.sizes: no dictionary size";
  if (const std::string e = layout.Check(); !e.empty()) return "dataset." + e;
  for (const std::string& e :
       {dsift.Check(), classifier.svm.Check(), classifier.oisvm_options.Check(), folds.Check(),
        selection.Check(), score.Check()})
    if (!e.empty()) return e;
  return "";
}

std::vector<DescSpec> MakeDescSpecs(const Chapter3Options& o) {
  std::vector<DescSpec> specs;
  for (int t = 0; t < 2; ++t)
    for (int dict : o.dict_sizes)
      for (int l : o.levels) {
        for (image::Division s : o.divisions) {
          DescSpec d;
          d.type = t;
          d.dict = dict;
          d.pyr.level = l;
          d.pyr.division = s;
          specs.push_back(d);
          if (l == 0) break;  // level 0 once per |D|
        }
      }
  return specs;
}

}  // namespace hribench::exp::ch3
