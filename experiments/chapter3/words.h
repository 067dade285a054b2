// Steps 1-2 of thesis 3.1: dense SIFT -> dictionaries per image type and |D| (stages
// "ch3_dict_samples", "ch3_dict") -> visual words per frame (stage "ch3_words") -> the spatial-
// pyramid histograms of every descriptor (Eq. 3.3), concatenated per frame.
#pragma once

#include <string>
#include <vector>

#include "core/image/dictionary.h"
#include "core/learn/types.h"
#include "experiments/chapter3/frames.h"
#include "experiments/chapter3/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

struct Dictionaries {
  std::vector<image::Dictionary> dicts[2];  // per image type, in the order of o.dict_sizes
  std::string keys[2];  // the dictionaries' content hashes, concatenated per image type
  // Index of |D| = size in o.dict_sizes (its size when absent).
  static int IndexOf(const Chapter3Options& o, int size);
};

// Dictionaries from descriptors sampled on the training frames.
Dictionaries BuildDictionaries(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames);

struct Histograms {
  std::vector<DescSpec> specs;
  // All descriptors of all frames, concatenated in spec order (rows: FrameSet::all): 11,220
  // floats per frame at full size. Descriptor s is the column block [col_off[s], col_off[s] +
  // size). This is also the PCA input.
  std::vector<Eigen::Index> col_off;
  learn::FeatureMatrix cat;
  // Content hash of each descriptor's histograms (all frames): the input of its distance stage
  // and of every evaluation stage built on it.
  std::vector<std::string> hash;
  // The histograms of descriptor s (all frames).
  learn::FeatureMatrix Block(size_t s) const { return cat.middleCols(col_off[s], specs[s].size()); }
};

// Words of every frame and image type, turned into every histogram of the frame right away and
// dropped: holding them for all frames (~90 KB per frame and image type) would cost more than the
// histograms.
Histograms ComputeHistograms(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                             const Dictionaries& dicts);

}  // namespace hribench::exp::ch3
