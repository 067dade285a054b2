// Step 0 of thesis 3.1: the frames of the training and test sequences (ImageCLEF 2012 layout),
// their labels, content hashes and the fold assignment of the training frames.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "experiments/chapter3/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch3 {

struct FrameRef {
  std::string seq;
  int seq_index = 0;  // index of the sequence in the training or test list
  int category = 0;
  std::string path[2];  // visual, depth image
};

// Every frame of a job. Rows of every per-frame matrix follow `all`: the training frames, then
// the test sequences in order.
struct FrameSet {
  FrameSet() = default;
  FrameSet(const FrameSet&) = delete;  // `all` points into train and tests
  FrameSet(FrameSet&&) = default;      // moving the vectors keeps their elements in place
  std::vector<FrameRef> train;
  std::vector<std::vector<FrameRef>> tests;  // per test sequence
  std::vector<const FrameRef*> all;
  // Content hash of each frame's visual and depth image (rows of `all`): they identify the frames
  // in stage keys.
  std::vector<std::array<std::string, 2>> file_hash;
  int classes = 0;
  std::vector<int> y_train;              // labels of the training frames
  std::vector<std::vector<int>> y_test;  // labels per test sequence
  std::vector<int> folds;                // fold of each training frame (eval::BlockFolds)
  size_t ntr() const { return train.size(); }
  size_t num_test() const { return all.size() - train.size(); }
};

// Loads the frame lists (at most o.max_frames per sequence, evenly spaced), hashes the images
// through the runner's hash cache and assigns the training frames to the block folds.
FrameSet LoadFrames(JobContext& ctx, const Chapter3Options& o);

// The grey image SIFT runs on: image type t (0 visual, 1 depth) of frame f.
ImageF ReadGrey(const FrameRef& f, int t, const Chapter3Options& o);

// The dsift parameters every stage built on SIFT is keyed by.
ParamMap DsiftStageParams(const Chapter3Options& o);

}  // namespace hribench::exp::ch3
