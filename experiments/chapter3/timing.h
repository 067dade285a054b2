// Step 9 of thesis 3.1: per-frame phase times on this machine (Tables 3.1, 3.2). The online phases
// of the thesis (3.1.3) on real frames of the data set, one thread, with the dictionaries and SVMs
// trained by the job: dense SIFT, word assignment per |D|, histograms per sub-image size, PCA
// projection per k, classification per class and |x|; then the whole per-frame pipeline of the
// largest DLC descriptor of the thesis (Table 3.2) at 1 and 2 threads. Image decoding is not timed
// (the thesis's phases start from the image).
#pragma once

#include <vector>

#include "experiments/chapter3/evaluate.h"
#include "experiments/chapter3/result.h"
#include "experiments/chapter3/words.h"

namespace hribench::exp::ch3 {

// The sizes |x| and PCA dimensions k the thesis's Table 3.1 has rows for.
inline const std::vector<int> kTable31Sizes = {20, 50, 100, 200, 400, 800};

// `models`: the single descriptors' models (SingleOutcome::models); `dlc` trains (or reads) the
// Table 3.2 DLC model.
FrameTimings MeasureFrameTimings(const Chapter3Options& o, const FrameSet& frames,
                                 const Histograms& hist, const Dictionaries& dicts,
                                 const std::vector<TrainedModel>& models, DlcEvaluator& dlc);

}  // namespace hribench::exp::ch3
