#include "core/semantic/segment.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::semantic {
namespace {
const char* const kSegNames[] = {"sliding_window", "region_growing", "cpc", "detector"};

bool Valid(const Eigen::Vector3f& p) { return std::isfinite(p.z()); }

// Poisson draw by inversion (small means).
int Poisson(Rng& rng, double mean) {
  const double l = std::exp(-mean);
  int k = 0;
  double p = rng.Uniform();
  while (p > l && k < 100) {
    p *= rng.Uniform();
    ++k;
  }
  return k;
}
}  // namespace

const char* SegmenterName(SegmenterKind k) { return kSegNames[static_cast<int>(k)]; }
std::vector<std::string> SegmenterNames() { return {kSegNames, kSegNames + 4}; }
SegmenterKind SegmenterFromName(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kSegNames[i]) return static_cast<SegmenterKind>(i);
  throw Error(StrCat("unknown segmenter '", name,
                     "' (valid: sliding_window, region_growing, cpc, detector)"));
}

bool ComputeGeometry(const PointCloud& cloud, Segment* s) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t n = 0;
  for (int i : s->pixels) {
    const Eigen::Vector3f& p = cloud.points[static_cast<size_t>(i)];
    if (!Valid(p)) continue;
    if (n == 0) s->bb_min = s->bb_max = p;
    s->bb_min = s->bb_min.cwiseMin(p);
    s->bb_max = s->bb_max.cwiseMax(p);
    sum += p.cast<double>();
    ++n;
  }
  if (n == 0) return false;
  s->centroid = (sum / static_cast<double>(n)).cast<float>();
  return true;
}

std::string SlidingWindowOptions::Check() const {
  if (divisions < 1) return "divisions: expected >= 1";
  if (steps < 1) return "steps: expected >= 1";
  if (!(central_fraction > 0 && central_fraction <= 1))
    return "central_fraction: expected in (0, 1]";
  if (min_points < 1) return "min_points: expected >= 1";
  return "";
}

std::vector<Segment> SlidingWindowSegments(const PointCloud& cloud, const SlidingWindowOptions& o) {
  HRIBENCH_CHECK(cloud.organised());
  const int W = cloud.width, H = cloud.height;
  const int ww = W / o.divisions, wh = H / o.divisions;
  std::vector<Segment> out;
  for (int sy = 0; sy < o.steps; ++sy) {
    for (int sx = 0; sx < o.steps; ++sx) {
      Segment s;
      s.x0 = o.steps > 1 ? (W - ww) * sx / (o.steps - 1) : 0;
      s.y0 = o.steps > 1 ? (H - wh) * sy / (o.steps - 1) : 0;
      s.x1 = s.x0 + ww - 1;
      s.y1 = s.y0 + wh - 1;
      const int cw = std::max(1, static_cast<int>(std::lround(ww * o.central_fraction)));
      const int ch = std::max(1, static_cast<int>(std::lround(wh * o.central_fraction)));
      const int cx0 = s.x0 + (ww - cw) / 2, cy0 = s.y0 + (wh - ch) / 2;
      for (int v = cy0; v < cy0 + ch; ++v)
        for (int u = cx0; u < cx0 + cw; ++u) {
          const int i = v * W + u;
          if (Valid(cloud.points[static_cast<size_t>(i)])) s.pixels.push_back(i);
        }
      if (static_cast<int>(s.pixels.size()) < o.min_points) continue;
      ComputeGeometry(cloud, &s);
      out.push_back(std::move(s));
    }
  }
  return out;
}

std::string SubimageOptions::Check() const {
  if (!(padding >= 0 && padding <= 1)) return "padding: expected in [0, 1]";
  if (min_side < 1) return "min_side: expected >= 1 px";
  if (min_points < 1) return "min_points: expected >= 1";
  return "";
}

std::vector<Segment> ClustersToSegments(const PointCloud& cloud,
                                        const std::vector<std::vector<int>>& clusters,
                                        const SubimageOptions& o) {
  std::vector<Segment> out;
  const int W = cloud.width, H = cloud.height;
  for (const auto& c : clusters) {
    if (static_cast<int>(c.size()) < o.min_points) continue;
    Segment s;
    s.pixels = c;
    std::sort(s.pixels.begin(), s.pixels.end());
    int x0 = W, y0 = H, x1 = -1, y1 = -1;
    for (int i : s.pixels) {
      const int u = i % W, v = i / W;
      x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
    if (x1 - x0 + 1 < o.min_side || y1 - y0 + 1 < o.min_side) continue;
    const int pw = static_cast<int>(o.padding * (x1 - x0 + 1)),
              ph = static_cast<int>(o.padding * (y1 - y0 + 1));
    s.x0 = std::max(0, x0 - pw), s.x1 = std::min(W - 1, x1 + pw);
    s.y0 = std::max(0, y0 - ph), s.y1 = std::min(H - 1, y1 + ph);
    if (!ComputeGeometry(cloud, &s)) continue;
    out.push_back(std::move(s));
  }
  // Deterministic order whatever the segmenter's internal order: by first pixel.
  std::sort(out.begin(), out.end(),
            [](const Segment& a, const Segment& b) { return a.pixels.front() < b.pixels.front(); });
  return out;
}

std::string DetectorStandInOptions::Check() const {
  if (!(max_recall >= 0 && max_recall <= 1)) return "max_recall: expected in [0, 1]";
  if (!(half_recall_pixels > 0)) return "half_recall_pixels: expected > 0";
  if (min_pixels < 1) return "min_pixels: expected >= 1";
  if (!(box_jitter >= 0)) return "box_jitter: expected >= 0";
  if (!(false_positives >= 0)) return "false_positives: expected >= 0";
  return "";
}

std::vector<Segment> DetectorStandInSegments(const PointCloud& cloud,
                                             const std::vector<int16_t>& instance,
                                             const std::vector<bool>& detectable,
                                             const DetectorStandInOptions& o, uint64_t frame_seed) {
  const int W = cloud.width, H = cloud.height;
  HRIBENCH_CHECK(instance.size() == static_cast<size_t>(W) * H);
  struct Box {
    int x0, y0, x1, y1, n;
  };
  std::map<int, Box> boxes;  // ordered by instance id: deterministic
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const int id = instance[static_cast<size_t>(v) * W + u];
      if (id < 0 || static_cast<size_t>(id) >= detectable.size() ||
          !detectable[static_cast<size_t>(id)])
        continue;
      auto it = boxes.find(id);
      if (it == boxes.end()) it = boxes.emplace(id, Box{u, v, u, v, 0}).first;
      Box& b = it->second;
      b.x0 = std::min(b.x0, u), b.x1 = std::max(b.x1, u), b.y0 = std::min(b.y0, v),
      b.y1 = std::max(b.y1, v);
      ++b.n;
    }
  Rng rng(DeriveSeed(o.seed, frame_seed));
  std::vector<Box> kept;
  for (const auto& [id, b] : boxes) {
    const double p = b.n < o.min_pixels ? 0.0 : o.max_recall * b.n / (b.n + o.half_recall_pixels);
    const double u = rng.Uniform();
    const double jw = o.box_jitter * (b.x1 - b.x0 + 1), jh = o.box_jitter * (b.y1 - b.y0 + 1);
    Box j = b;
    j.x0 = static_cast<int>(std::lround(b.x0 + rng.Normal() * jw));
    j.x1 = static_cast<int>(std::lround(b.x1 + rng.Normal() * jw));
    j.y0 = static_cast<int>(std::lround(b.y0 + rng.Normal() * jh));
    j.y1 = static_cast<int>(std::lround(b.y1 + rng.Normal() * jh));
    if (u < p) kept.push_back(j);
  }
  const int fps = Poisson(rng, o.false_positives);
  for (int k = 0; k < fps; ++k) {
    const int bw = static_cast<int>(rng.UniformInt(30, W / 3)),
              bh = static_cast<int>(rng.UniformInt(30, H / 3));
    const int x0 = static_cast<int>(rng.UniformInt(0, W - bw)),
              y0 = static_cast<int>(rng.UniformInt(0, H - bh));
    kept.push_back({x0, y0, x0 + bw - 1, y0 + bh - 1, 0});
  }
  std::vector<Segment> out;
  for (const Box& b : kept) {
    Segment s;
    s.x0 = std::clamp(std::min(b.x0, b.x1), 0, W - 1),
    s.x1 = std::clamp(std::max(b.x0, b.x1), 0, W - 1);
    s.y0 = std::clamp(std::min(b.y0, b.y1), 0, H - 1),
    s.y1 = std::clamp(std::max(b.y0, b.y1), 0, H - 1);
    for (int v = s.y0; v <= s.y1; ++v)
      for (int u = s.x0; u <= s.x1; ++u)
        if (Valid(cloud.points[static_cast<size_t>(v) * W + u])) s.pixels.push_back(v * W + u);
    if (s.pixels.empty()) continue;
    ComputeGeometry(cloud, &s);
    out.push_back(std::move(s));
  }
  return out;
}

SegmentTruth TruthOfSegment(const Segment& s, const std::vector<int16_t>& instance) {
  std::map<int, int> count;
  for (int i : s.pixels) ++count[instance[static_cast<size_t>(i)]];
  SegmentTruth t;
  int best = 0;
  for (const auto& [id, n] : count)
    if (n > best) best = n, t.instance = id;
  t.purity = s.pixels.empty() ? 0.0 : static_cast<double>(best) / s.pixels.size();
  return t;
}

}  // namespace hribench::semantic
