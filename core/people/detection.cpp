#include "core/people/detection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/util/error.h"
#include "core/util/timer.h"

namespace hribench::people {

std::string BackgroundModelOptions::Check() const {
  if (!(voxel_size > 0)) return "background.voxel_size: expected > 0";
  if (min_hits < 1) return "background.min_hits: expected >= 1";
  if (dilation < 0 || dilation > 5) return "background.dilation: expected 0..5";
  return "";
}

std::string DetectorOptions::Check() const {
  if (auto e = background.Check(); !e.empty()) return e;
  if (!(outlier_radius > 0)) return "outlier_radius: expected > 0";
  if (outlier_min_neighbors < 0) return "outlier_min_neighbors: expected >= 0";
  if (!(cluster_tolerance > 0)) return "cluster_tolerance: expected > 0";
  if (min_cluster_points < 1 || max_cluster_points < min_cluster_points)
    return "min/max_cluster_points: expected 1 <= min <= max";
  if (!(robot_radius >= 0)) return "robot_radius: expected >= 0";
  return "";
}

const char* ClusteringModeName(ClusteringMode m) {
  return m == ClusteringMode::kGround2D ? "ground2d" : "3d";
}
std::vector<std::string> ClusteringModeNames() { return {"ground2d", "3d"}; }
ClusteringMode ParseClusteringMode(const std::string& name) {
  if (name == "ground2d") return ClusteringMode::kGround2D;
  if (name == "3d") return ClusteringMode::k3D;
  throw Error(StrCat("clustering: unknown mode '", name, "', expected one of: ground2d, 3d"));
}

namespace {
int64_t PackKey(int x, int y, int z) {
  return (static_cast<int64_t>(x & 0x1FFFFF) << 42) | (static_cast<int64_t>(y & 0x1FFFFF) << 21) |
         static_cast<int64_t>(z & 0x1FFFFF);
}
int Cell(float v, double size) { return static_cast<int>(std::floor(v / size)); }
}  // namespace

BackgroundModel::BackgroundModel(BackgroundModelOptions options) : options_(options) {
  HRIBENCH_CHECK_MSG(options_.Check().empty(), options_.Check());
}

int64_t BackgroundModel::Key(int x, int y, int z) const { return PackKey(x, y, z); }

void BackgroundModel::AddFrame(const std::vector<Eigen::Vector3f>& points) {
  HRIBENCH_CHECK_MSG(!built_, "BackgroundModel::AddFrame after Build");
  std::unordered_set<int64_t> seen;
  const double s = options_.voxel_size;
  for (const auto& p : points) seen.insert(Key(Cell(p.x(), s), Cell(p.y(), s), Cell(p.z(), s)));
  for (int64_t k : seen) ++hits_[k];
}

void BackgroundModel::Build() {
  const int d = options_.dilation;
  for (const auto& [k, n] : hits_) {
    if (n < options_.min_hits) continue;
    // Unpack (sign-extend the 21-bit fields).
    const auto field = [](int64_t v) {
      int x = static_cast<int>(v & 0x1FFFFF);
      return x >= (1 << 20) ? x - (1 << 21) : x;
    };
    const int x = field(k >> 42), y = field(k >> 21), z = field(k);
    for (int dx = -d; dx <= d; ++dx)
      for (int dy = -d; dy <= d; ++dy)
        for (int dz = -d; dz <= d; ++dz) background_.insert(Key(x + dx, y + dy, z + dz));
  }
  built_ = true;
}

bool BackgroundModel::IsBackground(const Eigen::Vector3f& p) const {
  HRIBENCH_CHECK_MSG(built_, "BackgroundModel used before Build");
  const double s = options_.voxel_size;
  return background_.count(Key(Cell(p.x(), s), Cell(p.y(), s), Cell(p.z(), s))) > 0;
}

std::vector<std::vector<int>> EuclideanClustersReference(const std::vector<Eigen::Vector3f>& pts,
                                                         double tol, bool use_z) {
  const int n = static_cast<int>(pts.size());
  std::unordered_map<int64_t, std::vector<int>> grid;
  const auto key = [&](const Eigen::Vector3f& p, int dx, int dy, int dz) {
    return PackKey(Cell(p.x(), tol) + dx, Cell(p.y(), tol) + dy, use_z ? Cell(p.z(), tol) + dz : 0);
  };
  for (int i = 0; i < n; ++i) grid[key(pts[i], 0, 0, 0)].push_back(i);
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const double tol2 = tol * tol;
  const int zr = use_z ? 1 : 0;
  for (int i = 0; i < n; ++i) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -zr; dz <= zr; ++dz) {
          const auto it = grid.find(key(pts[i], dx, dy, dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= i) continue;
            Eigen::Vector3f d = pts[i] - pts[j];
            if (!use_z) d.z() = 0;
            if (d.squaredNorm() <= tol2) {
              const int a = find(i), b = find(j);
              if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
  }
  std::unordered_map<int, int> cluster_of_root;
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    auto it = cluster_of_root.find(r);
    if (it == cluster_of_root.end()) {
      it = cluster_of_root.emplace(r, static_cast<int>(clusters.size())).first;
      clusters.emplace_back();
    }
    clusters[it->second].push_back(i);
  }
  return clusters;
}

namespace {
// A point's cell of edge `tol`: EuclideanClustersReference joins only points whose cells differ by
// at most one in each used axis.
struct ClusterPoint {
  int cx, cy, cz;  // cell of edge tol (cz = 0 in 2D), as in the reference
};
}  // namespace

// Same graph as the reference (edges: neighbouring tol-cells and float distance <= tol), found
// on a finer grid: cells of edge s = 0.999 tol / sqrt(dims), whose points are all within
// 0.999 tol of each other (and in neighbouring tol-cells), so a fine cell is one node of the
// union-find without any pairwise test; two fine cells (at most 2 apart per axis) are joined by
// the first reference edge between their points, and pairs of fine cells already joined or whose
// bounding boxes are farther apart than the tolerance are not tested at all. The components, and
// so the clusters and their order, are those of the reference (core/people/detection_test.cpp
// compares them on random, dense and tie inputs).
std::vector<std::vector<int>> EuclideanClusters(const std::vector<Eigen::Vector3f>& pts, double tol,
                                                bool use_z) {
  const int n = static_cast<int>(pts.size());
  const int dims = use_z ? 3 : 2;
  const double fine = 0.999 * tol / std::sqrt(static_cast<double>(dims));
  // Fine cells must fit the 21-bit fields of PackKey without wrapping (else: the reference).
  constexpr int kMaxCell = (1 << 20) - 4;
  std::vector<int64_t> fine_key(n, 0);
  std::vector<ClusterPoint> cp(n);
  std::vector<char> finite(n, 1);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = pts[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || (use_z && !std::isfinite(p.z()))) {
      finite[i] = 0;  // never within the tolerance of anything: a cluster of its own
      continue;
    }
    const double fx = std::floor(p.x() / fine), fy = std::floor(p.y() / fine),
                 fz = use_z ? std::floor(p.z() / fine) : 0.0;
    if (std::abs(fx) > kMaxCell || std::abs(fy) > kMaxCell || std::abs(fz) > kMaxCell)
      return EuclideanClustersReference(pts, tol, use_z);
    fine_key[i] = PackKey(static_cast<int>(fx), static_cast<int>(fy), static_cast<int>(fz));
    cp[i] = {Cell(p.x(), tol), Cell(p.y(), tol), use_z ? Cell(p.z(), tol) : 0};
  }
  // Fine cells: points sorted by key, one run per cell.
  std::vector<int> order;
  order.reserve(n);
  for (int i = 0; i < n; ++i)
    if (finite[i]) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return fine_key[a] != fine_key[b] ? fine_key[a] < fine_key[b] : a < b;
  });
  struct FineCell {
    int begin, end;  // range in `order`
    int x, y, z;
    Eigen::Vector3f lo, hi;  // bounding box of the points
  };
  std::vector<FineCell> cells;
  std::vector<int> node_of(n, -1);
  std::unordered_map<int64_t, int> cell_of_key;
  for (int k = 0; k < static_cast<int>(order.size());) {
    const int64_t key = fine_key[order[k]];
    FineCell c;
    c.begin = k;
    const Eigen::Vector3f& p = pts[order[k]];
    c.x = static_cast<int>(std::floor(p.x() / fine));
    c.y = static_cast<int>(std::floor(p.y() / fine));
    c.z = use_z ? static_cast<int>(std::floor(p.z() / fine)) : 0;
    c.lo = c.hi = p;
    for (; k < static_cast<int>(order.size()) && fine_key[order[k]] == key; ++k) {
      c.lo = c.lo.cwiseMin(pts[order[k]]);
      c.hi = c.hi.cwiseMax(pts[order[k]]);
      node_of[order[k]] = static_cast<int>(cells.size());
    }
    c.end = k;
    cell_of_key.emplace(key, static_cast<int>(cells.size()));
    cells.push_back(c);
  }
  const int nc = static_cast<int>(cells.size());
  std::vector<int> parent(nc);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  const double tol2 = tol * tol;
  const double prune2 = tol2 * (1 + 1e-4);  // bounding boxes farther apart: no edge (float slack)
  const int zr = use_z ? 2 : 0;
  for (int a = 0; a < nc; ++a) {
    const FineCell& A = cells[a];
    for (int dx = -2; dx <= 2; ++dx)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dz = -zr; dz <= zr; ++dz) {
          const auto it = cell_of_key.find(PackKey(A.x + dx, A.y + dy, A.z + dz));
          if (it == cell_of_key.end() || it->second <= a) continue;
          const int b = it->second;
          if (find(a) == find(b)) continue;
          const FineCell& B = cells[b];
          double gap2 = 0;
          for (int ax = 0; ax < dims; ++ax) {
            const double g = std::max({0.0, static_cast<double>(B.lo[ax]) - A.hi[ax],
                                       static_cast<double>(A.lo[ax]) - B.hi[ax]});
            gap2 += g * g;
          }
          if (gap2 > prune2) continue;
          bool joined = false;
          for (int u = A.begin; u < A.end && !joined; ++u) {
            const int i = order[u];
            for (int v = B.begin; v < B.end; ++v) {
              const int j = order[v];
              if (std::abs(cp[i].cx - cp[j].cx) > 1 || std::abs(cp[i].cy - cp[j].cy) > 1 ||
                  std::abs(cp[i].cz - cp[j].cz) > 1)
                continue;
              Eigen::Vector3f d = pts[std::min(i, j)] - pts[std::max(i, j)];
              if (!use_z) d.z() = 0;
              if (d.squaredNorm() <= tol2) {
                joined = true;
                break;
              }
            }
          }
          if (joined) {
            const int ra = find(a), rb = find(b);
            parent[std::max(ra, rb)] = std::min(ra, rb);
          }
        }
  }
  std::vector<int> cluster_of_root(nc, -1);
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < n; ++i) {
    if (node_of[i] < 0) {  // non-finite point
      clusters.push_back({i});
      continue;
    }
    const int r = find(node_of[i]);
    if (cluster_of_root[r] < 0) {
      cluster_of_root[r] = static_cast<int>(clusters.size());
      clusters.emplace_back();
    }
    clusters[cluster_of_root[r]].push_back(i);
  }
  return clusters;
}

const char* ClusterFateName(ClusterFate f) {
  switch (f) {
    case ClusterFate::kDetection:
      return "detection";
    case ClusterFate::kRobot:
      return "robot";
    case ClusterFate::kTooSmall:
      return "too_small";
    case ClusterFate::kTooLarge:
      return "too_large";
  }
  return "?";
}

DetectionResult DetectPeople(const std::vector<Eigen::Vector3f>& points,
                             const BackgroundModel& background, const DetectorOptions& o,
                             const Eigen::Vector2d* robot_xy, DetectionTrace* trace) {
  HRIBENCH_CHECK_MSG(o.Check().empty(), o.Check());
  DetectionResult r;
  Timer t;
  std::vector<Eigen::Vector3f> fg;
  for (const auto& p : points)
    if (!background.IsBackground(p)) fg.push_back(p);
  r.foreground_points = fg.size();
  r.background_ms = t.Millis();
  t.Restart();
  // Outliers: neighbours counted on a grid of cell outlier_radius.
  std::vector<Eigen::Vector3f> kept;
  std::vector<int> kept_from;  // foreground index of each kept return (trace only)
  if (o.outlier_min_neighbors > 0) {
    const double rad = o.outlier_radius, rad2 = rad * rad;
    std::unordered_map<int64_t, std::vector<int>> grid;
    for (int i = 0; i < static_cast<int>(fg.size()); ++i)
      grid[PackKey(Cell(fg[i].x(), rad), Cell(fg[i].y(), rad), Cell(fg[i].z(), rad))].push_back(i);
    for (int i = 0; i < static_cast<int>(fg.size()); ++i) {
      int count = 0;
      const int cx = Cell(fg[i].x(), rad), cy = Cell(fg[i].y(), rad), cz = Cell(fg[i].z(), rad);
      for (int dx = -1; dx <= 1 && count < o.outlier_min_neighbors; ++dx)
        for (int dy = -1; dy <= 1 && count < o.outlier_min_neighbors; ++dy)
          for (int dz = -1; dz <= 1 && count < o.outlier_min_neighbors; ++dz) {
            const auto it = grid.find(PackKey(cx + dx, cy + dy, cz + dz));
            if (it == grid.end()) continue;
            for (int j : it->second)
              if (j != i && (fg[i] - fg[j]).squaredNorm() <= rad2) ++count;
          }
      if (count >= o.outlier_min_neighbors) {
        kept.push_back(fg[i]);
        if (trace) kept_from.push_back(i);
      }
    }
  } else {
    kept = fg;
    if (trace)
      for (int i = 0; i < static_cast<int>(fg.size()); ++i) kept_from.push_back(i);
  }
  r.kept_points = kept.size();
  r.outlier_ms = t.Millis();
  t.Restart();
  const auto clusters =
      EuclideanClusters(kept, o.cluster_tolerance, o.clustering == ClusteringMode::k3D);
  if (trace) {
    trace->foreground = fg;
    trace->cluster_of.assign(fg.size(), -1);
    for (size_t k = 0; k < clusters.size(); ++k)
      for (int i : clusters[k]) trace->cluster_of[kept_from[i]] = static_cast<int>(k);
    trace->clusters.assign(clusters.size(), ClusterFate::kDetection);
    trace->detection_of.assign(clusters.size(), -1);
  }
  for (size_t k = 0; k < clusters.size(); ++k) {
    const auto& c = clusters[k];
    const int n = static_cast<int>(c.size());
    if (n < o.min_cluster_points || n > o.max_cluster_points) {
      if (trace)
        trace->clusters[k] =
            n < o.min_cluster_points ? ClusterFate::kTooSmall : ClusterFate::kTooLarge;
      continue;
    }
    Detection d;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    d.min_z = d.max_z = kept[c[0]].z();
    for (int i : c) {
      sum += kept[i].head<2>().cast<double>();
      d.min_z = std::min(d.min_z, kept[i].z());
      d.max_z = std::max(d.max_z, kept[i].z());
    }
    d.position = sum / n;
    d.num_points = n;
    if (robot_xy && (d.position - *robot_xy).norm() < o.robot_radius) {
      ++r.robot_clusters;
      if (trace) trace->clusters[k] = ClusterFate::kRobot;
      continue;
    }
    if (trace) trace->detection_of[k] = static_cast<int>(r.detections.size());
    r.detections.push_back(d);
  }
  r.clustering_ms = t.Millis();
  return r;
}

}  // namespace hribench::people
