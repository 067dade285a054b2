// Step 3 of thesis 3.1: chi2 distance matrices of one descriptor (stage "ch3_dist": training x
// training and (all tests) x training, stored as float). The pipeline streams them: each
// descriptor's matrices are computed (or read), used for its evaluation and dropped; the
// combinations read the selected ones again from the stage cache. Peak memory is then a few
// descriptors' matrices, not all 42 (~32 GB as double for the full profile).
#pragma once

#include <cstddef>

#include "core/learn/types.h"
#include "experiments/chapter3/words.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

// The two matrices of a "ch3_dist" artifact, kept in float as stored: the pipeline holds one
// descriptor's matrices at a time (the full profile has 7,112 x 13,580 per descriptor: 386 MB as
// float, twice that as double) and converts to double only where it trains.
struct DistPair {
  learn::FeatureMatrix train;  // training x training
  learn::FeatureMatrix test;   // (all tests) x training
  size_t bytes() const { return sizeof(float) * static_cast<size_t>(train.size() + test.size()); }
};

// The distances of descriptor s of `h`, whose first `ntr` rows are the training frames.
DistPair Distances(JobContext& ctx, const Histograms& h, size_t s, size_t ntr);

}  // namespace hribench::exp::ch3
