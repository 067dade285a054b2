// Chapter 4's options, bound once to the config keys (experiments/harness/params.h): every default
// is the initialiser of a field here or in the option structs of core/, and `hribench list`'s
// chapter4 schema is read off BindChapter4Options.
#pragma once

#include <cstdint>
#include <vector>

#include "core/semantic/labeller.h"
#include "core/synth/home.h"
#include "experiments/chapter4/pipeline.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch4 {

struct Chapter4Options {
  Setup setup;               // the job's pipeline (derived seeds and the camera filled in later)
  double image_scale = 1.0;  // Kinect image size and focal length scale (0.5: 320x240)
  // The bow_svm labeller's training: homes (seeds, never the test home), views per home, and the
  // labeller itself (dictionary.seed = params.train.seed).
  std::vector<int64_t> train_homes = {101, 102, 103};
  synth::ViewOptions views;
  // > 0: train on segment-like crops instead of the rendered object views: this many frames of
  // each training home's tour, segmented by the job's segmenter (SegmentCrops). 0: the rendered
  // views. Small profile, Eq. 4.3 mean IoU after the tour, 0 -> 30: sliding window 0.0002 ->
  // 0.0114, detector 0.0018 -> 0.0371, CPC 0.0256 -> 0.0687, RGS 0.0301 -> 0.0989.
  int train_segment_frames = 30;
  semantic::BowLabellerOptions bow;
  // Chapter 4's defaults where they differ from core's: 0.1 m bins, 8 views per object, a
  // changed home on the revisit, dictionary seed 1.
  Chapter4Options();
};

// Binds every chapter4 key to its field of `o` (the schema is Specs() of this binding).
void BindChapter4Options(ParamBinder& b, Chapter4Options* o);
// The options of a job's resolved parameters, with the derived fields filled in: the camera
// scaled by image_scale, the tour's noise seed (= the home's), the detector's, oracle's and
// revisit's seeds derived from `job_seed`, the labeller's threads. Throws ConfigError naming the
// key group of a failed Check().
Chapter4Options Chapter4FromParams(const ParamMap& params, uint64_t job_seed, int threads);

}  // namespace hribench::exp::ch4
