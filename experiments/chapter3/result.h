// What a chapter3 job returns (Chapter3Experiment::RunJob) and what aggregation reads: one typed
// struct, converted to and from the job's JSON record with the keys and JSON types the record has
// always had (results.jsonl and cached job results stay readable both ways).
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hribench::exp::ch3 {

// ImageCLEF score of one classifier on one test sequence (Fig. 3.8): +1 correct, -1 wrong,
// 0 unclassified.
struct ImageClefScores {
  int score = 0;              // every frame classified
  int score_thresholded = 0;  // frames below the margin threshold left unclassified
  int unclassified = 0;       // how many were
};

struct DescriptorTest {
  double accuracy = 0;  // percent
  ImageClefScores imageclef;
};
// One of the 42 descriptors: Table 3.3 (CV) and its train/test accuracy.
struct DescriptorResult {
  std::string name;      // DescSpec::Name()
  std::string modality;  // "visual" or "depth"
  int dictionary_size = 0;
  int level = 0;
  std::string division;  // "X", "Y", "XY" or "none" (level 0)
  int size = 0;          // |x|
  double cv_mean = 0, cv_std = 0;
  std::vector<double> cv_folds;
  std::vector<DescriptorTest> test;  // per test sequence, in Chapter3Result::tests order
};

// A descriptor kept by the selection rule (Table 3.4).
struct SelectedResult {
  std::string id;         // "V1", "D3": per modality, in selection order
  size_t descriptor = 0;  // index into Chapter3Result::descriptors
  int interval = 0;       // 1-based size interval
  double weight = 0;      // Eq. 3.4
};

struct CombinationTest {
  double a = 0, b = 0;  // the parents' accuracies, percent
  double clc = 0, dlc = 0;
  ImageClefScores dlc_imageclef;
};
// A pair of selected descriptors (Tables 3.5, 3.6).
struct CombinationResult {
  std::string kind;  // "visual_visual", "depth_depth" or "depth_visual"
  std::string a, b;  // selection ids of the parents
  int size_a = 0, size_b = 0;
  std::vector<CombinationTest> test;  // per test sequence
};

// PCA of the concatenated descriptors to k dimensions (Figs. 3.5, 3.6).
struct PcaResult {
  int k = 0;
  double cv_mean = 0, cv_std = 0;
  std::vector<double> test;  // accuracy per test sequence
};

// Per-frame timings on this machine (Tables 3.1, 3.2).
struct PhaseTiming {
  std::string phase, parameter;
  double wall_s = 0, cpu_s = 0;  // medians over the timed frames
};
struct SupportVectorCount {
  std::string descriptor;
  size_t support_vectors = 0;
};
struct DlcFrameTiming {
  std::string descriptor;  // "A + B"
  int size = 0;
  size_t support_vectors = 0;
  std::vector<std::pair<int, double>> per_threads;  // (threads, median wall seconds per frame)
  std::vector<double> accuracy;                     // per test sequence
};
struct FrameTimings {
  bool measured = false;  // false: the record has no phases (nothing below is set)
  std::vector<PhaseTiming> phases;
  std::map<std::string, SupportVectorCount> classify_support_vectors;  // by "x=<size>"
  std::optional<DlcFrameTiming> dlc_frame;  // absent without the |D|=100 L=2 Y descriptors
  std::string machine;
  size_t frames = 0;
  double load_before = 0, load_after = 0;  // 1-minute load average
};

// Continual learning (issue 19, params.classifier = oisvm_online): one step per training sequence.
struct ContinualStep {
  std::string after;    // the training sequence just learnt
  int frames = 0;       // training frames seen so far
  int basis = 0;        // the online OISVM's basis size
  int batch_basis = 0;  // the batch OISVM's, retrained on the same frames (-1: not recorded)
  double update_s = 0, refit_s = 0, batch_retrain_s = 0;  // this machine
  std::vector<double> online, refit, batch;               // test accuracy (%) per test sequence
};
struct ContinualResult {
  std::string descriptor;  // the best single descriptor (CV mean)
  std::vector<ContinualStep> steps;
};

// Seconds per step of the job.
struct StepSeconds {
  double dictionaries = 0, words = 0, distances = 0, single = 0, combinations = 0,
         frame_timings = 0, pca = 0, total = 0;
};

struct Chapter3Result {
  std::vector<std::string> categories;
  std::vector<std::string> tests;  // test sequence names
  size_t train_frames = 0, test_frames = 0;
  std::vector<DescriptorResult> descriptors;
  std::vector<SelectedResult> selected;
  std::vector<CombinationResult> combinations;
  std::vector<PcaResult> pca;
  std::vector<std::vector<int>> fold_class_counts;  // [fold][category] (Fig. 3.3)
  FrameTimings frame_timings;
  std::string classifier;  // "libsvm C-SVC (C 10)"; empty when the record has none
  std::optional<ContinualResult> continual;  // "continual" in the record, only with oisvm_online
  StepSeconds timing_s;
};

nlohmann::json ToJson(const Chapter3Result& r);
// Throws nlohmann::json::exception when a key is missing or of another type.
Chapter3Result Chapter3ResultFromJson(const nlohmann::json& j);

}  // namespace hribench::exp::ch3
