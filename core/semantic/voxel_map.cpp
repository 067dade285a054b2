#include "core/semantic/voxel_map.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace hribench::semantic {
namespace {
const char* const kRuleNames[] = {"thesis", "log_odds", "counting"};
}  // namespace

const char* UpdateRuleName(UpdateRule r) { return kRuleNames[static_cast<int>(r)]; }
std::vector<std::string> UpdateRuleNames() { return {kRuleNames, kRuleNames + 3}; }
UpdateRule UpdateRuleFromName(const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (name == kRuleNames[i]) return static_cast<UpdateRule>(i);
  throw Error(StrCat("unknown update rule '", name, "' (valid: thesis, log_odds, counting)"));
}

std::string VoxelMapOptions::Check() const {
  if (!(voxel_size > 0)) return "voxel_size: expected > 0";
  if (!((max_corner - min_corner).array() > 0).all()) return "max_corner: expected > min_corner";
  if (num_classes < 2) return "num_classes: expected >= 2";
  if (!(alpha > 0 && alpha <= 1)) return "alpha: expected in (0, 1]";
  if (!(p_meas > 1.0 / num_classes && p_meas < 1)) return "p_meas: expected in (1/N, 1)";
  const double bins = std::ceil((max_corner.x() - min_corner.x()) / voxel_size) *
                      std::ceil((max_corner.y() - min_corner.y()) / voxel_size) *
                      std::ceil((max_corner.z() - min_corner.z()) / voxel_size);
  if (bins * num_classes > 2e9) return "voxel_size: grid too large (> 2e9 values)";
  return "";
}

SemanticVoxelMap::SemanticVoxelMap(const VoxelMapOptions& options) : options_(options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error("VoxelMapOptions: " + err);
  const Eigen::Vector3d ext = options.max_corner - options.min_corner;
  nx_ = static_cast<int>(std::ceil(ext.x() / options.voxel_size));
  ny_ = static_cast<int>(std::ceil(ext.y() / options.voxel_size));
  nz_ = static_cast<int>(std::ceil(ext.z() / options.voxel_size));
  const int n = options.num_classes;
  float init = 1.f / static_cast<float>(n);
  if (options.rule == UpdateRule::kLogOdds) init = std::log(init);
  if (options.rule == UpdateRule::kCounting) init = 0.f;
  values_.assign(num_bins() * n, init);
  observed_.assign(num_bins(), 0);
  log_hit_ = static_cast<float>(std::log(options.p_meas));
  log_miss_ = static_cast<float>(std::log((1.0 - options.p_meas) / (n - 1)));
}

int64_t SemanticVoxelMap::BinOf(const Eigen::Vector3f& p) const {
  if (!p.allFinite()) return -1;
  const double s = options_.voxel_size;
  const int x = static_cast<int>(std::floor((p.x() - options_.min_corner.x()) / s));
  const int y = static_cast<int>(std::floor((p.y() - options_.min_corner.y()) / s));
  const int z = static_cast<int>(std::floor((p.z() - options_.min_corner.z()) / s));
  if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || z >= nz_) return -1;
  return (static_cast<int64_t>(z) * ny_ + y) * nx_ + x;
}

Eigen::Vector3f SemanticVoxelMap::BinCentre(int64_t bin) const {
  const int x = static_cast<int>(bin % nx_);
  const int y = static_cast<int>((bin / nx_) % ny_);
  const int z = static_cast<int>(bin / (static_cast<int64_t>(nx_) * ny_));
  const double s = options_.voxel_size;
  return (options_.min_corner + Eigen::Vector3d((x + 0.5) * s, (y + 0.5) * s, (z + 0.5) * s))
      .cast<float>();
}

std::vector<int64_t> SemanticVoxelMap::BinsOfBox(const Eigen::Vector3f& lo,
                                                 const Eigen::Vector3f& hi) const {
  std::vector<int64_t> out;
  const double s = options_.voxel_size;
  int a[3], b[3];
  const int n[3] = {nx_, ny_, nz_};
  for (int k = 0; k < 3; ++k) {
    // Bins whose centre min + (i + 0.5) s lies in [lo, hi].
    a[k] = std::max(0, static_cast<int>(std::ceil((lo[k] - options_.min_corner[k]) / s - 0.5)));
    b[k] = std::min(n[k] - 1,
                    static_cast<int>(std::floor((hi[k] - options_.min_corner[k]) / s - 0.5)));
  }
  for (int z = a[2]; z <= b[2]; ++z)
    for (int y = a[1]; y <= b[1]; ++y)
      for (int x = a[0]; x <= b[0]; ++x)
        out.push_back((static_cast<int64_t>(z) * ny_ + y) * nx_ + x);
  if (out.empty()) {
    const int64_t c = BinOf(0.5f * (lo + hi));
    if (c >= 0) out.push_back(c);
  }
  return out;
}

std::vector<int64_t> SemanticVoxelMap::BinsOfPoints(
    const std::vector<Eigen::Vector3f>& points) const {
  std::vector<int64_t> out;
  out.reserve(points.size());
  for (const auto& p : points) {
    const int64_t b = BinOf(p);
    if (b >= 0) out.push_back(b);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void SemanticVoxelMap::Integrate(const std::vector<int64_t>& bins,
                                 const std::vector<float>& probs) {
  const int n = options_.num_classes;
  HRIBENCH_CHECK(static_cast<int>(probs.size()) == n);
  const int top = static_cast<int>(std::max_element(probs.begin(), probs.end()) - probs.begin());
  const float alpha = static_cast<float>(options_.alpha);
  for (int64_t bin : bins) {
    HRIBENCH_CHECK(bin >= 0 && static_cast<size_t>(bin) < num_bins());
    float* v = &values_[static_cast<size_t>(bin) * n];
    switch (options_.rule) {
      case UpdateRule::kThesis:  // Eq. 4.3
        for (int c = 0; c < n; ++c) v[c] = (1.f - alpha) * v[c] + alpha * probs[c];
        break;
      case UpdateRule::kLogOdds: {
        for (int c = 0; c < n; ++c) v[c] += c == top ? log_hit_ : log_miss_;
        // Keep the values bounded: subtract the max (the normalised distribution is unchanged).
        const float mx = *std::max_element(v, v + n);
        for (int c = 0; c < n; ++c) v[c] -= mx;
        break;
      }
      case UpdateRule::kCounting:
        v[top] += 1.f;
        break;
    }
    ++observed_[static_cast<size_t>(bin)];
  }
}

std::vector<float> SemanticVoxelMap::Distribution(int64_t bin) const {
  const int n = options_.num_classes;
  const float* v = &values_[static_cast<size_t>(bin) * n];
  std::vector<float> out(v, v + n);
  if (options_.rule == UpdateRule::kLogOdds) {
    const float mx = *std::max_element(out.begin(), out.end());
    double sum = 0;
    for (float& x : out) sum += (x = std::exp(x - mx));
    for (float& x : out) x = static_cast<float>(x / sum);
  } else if (options_.rule == UpdateRule::kCounting) {
    double sum = 0;
    for (float x : out) sum += x;
    for (float& x : out) x = sum > 0 ? static_cast<float>(x / sum) : 1.f / n;
  }
  return out;
}

int SemanticVoxelMap::Label(int64_t bin) const {
  if (observed_[static_cast<size_t>(bin)] == 0) return -1;
  const int n = options_.num_classes;
  const float* v = &values_[static_cast<size_t>(bin) * n];
  // argmax of the stored values is the argmax of the distribution for all three rules.
  return static_cast<int>(std::max_element(v, v + n) - v);
}

size_t SemanticVoxelMap::MemoryBytes() const {
  return sizeof(*this) + values_.capacity() * sizeof(float) +
         observed_.capacity() * sizeof(uint32_t);
}

}  // namespace hribench::semantic
