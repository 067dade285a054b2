// The 3D semantic map of thesis 4.2: a grid of bins over the environment, each bin storing a
// probability distribution over the N semantic classes, initially uniform. A labelled segment
// (centroid p_i, bounding cube bc_i..BC_i, distribution P_CNN_i, Eq. 4.1) updates the bins it
// covers. Three update rules run side by side on the same observations:
//
//  - kThesis (Eq. 4.3, exactly as written):  P_Bj <- (1 - alpha) P_Bj + alpha P_CNN_i
//  - kLogOdds (Bayesian, as Kimera-Semantics, Rosinol et al. 2020): each bin keeps the
//    log-probability of every class; an observation with top label z multiplies the likelihood
//    L(c) = p_meas if c == z else (1 - p_meas) / (N - 1), i.e. log P(c) += log L(c); the
//    distribution is the normalised exp (log-sum-exp).
//  - kCounting: the bin counts how often each class was the top label; the distribution is the
//    normalised counts (uniform while nothing was counted).
//
// Which bins an observation covers is the caller's choice (thesis 4.2: "extend the update ... to
// the neighbouring bins based on the dimensions of the bounding box"; 4.2.1: "3D clusters allow to
// only update the map bins that belong to the subcloud"): BinsOfBox and BinsOfPoints give the two.
// Each bin is updated at most once per observation. World frame, metres.
//
// The grid is dense (the thesis's "full per-class grid"): bins = nx * ny * nz over `bounds`, each
// with N floats, so MemoryBytes() measures what the thesis argues against in 4.3.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace hribench::semantic {

enum class UpdateRule { kThesis, kLogOdds, kCounting };
// "thesis", "log_odds", "counting"; FromName throws hribench::Error listing the valid names.
const char* UpdateRuleName(UpdateRule r);
UpdateRule UpdateRuleFromName(const std::string& name);
std::vector<std::string> UpdateRuleNames();

struct VoxelMapOptions {
  double voxel_size = 0.05;                              // m, bin edge (not given in the thesis)
  Eigen::Vector3d min_corner = Eigen::Vector3d::Zero();  // m, grid bounds (world frame)
  Eigen::Vector3d max_corner = Eigen::Vector3d(8, 6, 2.7);
  int num_classes = 8;  // N (Table 4.1: 7 classes + other)
  UpdateRule rule = UpdateRule::kThesis;
  double alpha = 0.6;   // Eq. 4.3 learning rate (thesis uses alpha = 0.6 in 4.3.4)
  double p_meas = 0.8;  // kLogOdds: probability that the observed top label is right
  std::string Check() const;
};

// Integer bin coordinates.
struct BinIndex {
  int x = 0, y = 0, z = 0;
};

class SemanticVoxelMap {
 public:
  // Throws hribench::Error on invalid options.
  explicit SemanticVoxelMap(const VoxelMapOptions& options);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  size_t num_bins() const { return static_cast<size_t>(nx_) * ny_ * nz_; }
  const VoxelMapOptions& options() const { return options_; }

  // Linear bin of a world point; -1 outside the grid.
  int64_t BinOf(const Eigen::Vector3f& p) const;
  // Centre of a linear bin.
  Eigen::Vector3f BinCentre(int64_t bin) const;
  // Bins whose centre lies in the axis-aligned box [lo, hi] (at least the bin of the box centre,
  // if inside the grid); sorted, unique.
  std::vector<int64_t> BinsOfBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) const;
  // Bins holding at least one of the points (NaN points skipped); sorted, unique.
  std::vector<int64_t> BinsOfPoints(const std::vector<Eigen::Vector3f>& points) const;

  // One labelled observation: `probs` (N values summing to ~1) updates every listed bin with the
  // configured rule. `bins` must be valid, unique.
  void Integrate(const std::vector<int64_t>& bins, const std::vector<float>& probs);

  // Current distribution of a bin (N values summing to 1).
  std::vector<float> Distribution(int64_t bin) const;
  // argmax of Distribution (ties: lowest class), or -1 if the bin was never updated.
  int Label(int64_t bin) const;
  // Number of observations that updated the bin.
  uint32_t Observations(int64_t bin) const { return observed_[static_cast<size_t>(bin)]; }

  // Bytes held by the grid's buffers (capacity, not size), measured on the containers.
  size_t MemoryBytes() const;

 private:
  VoxelMapOptions options_;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  float log_hit_ = 0.f, log_miss_ = 0.f;  // kLogOdds likelihoods
  std::vector<float> values_;       // num_bins * N: probabilities, log-probabilities or counts
  std::vector<uint32_t> observed_;  // per bin
};

}  // namespace hribench::semantic
