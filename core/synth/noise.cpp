#include "core/synth/noise.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "core/util/error.h"

namespace hribench::synth {

double NormaliseMesh(Mesh* mesh, double diagonal) {
  HRIBENCH_CHECK(mesh != nullptr && diagonal > 0);
  if (mesh->vertices.empty()) return 1.0;
  Eigen::Vector3f lo = mesh->vertices[0], hi = lo;
  for (const auto& v : mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d c = 0.5 * (lo + hi).cast<double>();
  const double d = (hi - lo).cast<double>().norm();
  if (!(d > 0))
    throw Error(StrCat("mesh ", mesh->name, ": all vertices coincide, cannot normalise"));
  const double s = diagonal / d;
  for (auto& v : mesh->vertices) v = ((v.cast<double>() - c) * s).cast<float>();
  return s;
}

namespace {

// One clustering pass with cell size h; returns the new mesh.
Mesh Cluster(const Mesh& m, double h) {
  Eigen::Vector3f lo = m.vertices[0];
  for (const auto& v : m.vertices) lo = lo.cwiseMin(v);
  std::unordered_map<uint64_t, int> cell_of_key;
  std::vector<int> cluster(m.vertices.size());
  std::vector<Eigen::Vector3d> sum;
  std::vector<int> count;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3d q = (m.vertices[i] - lo).cast<double>() / h;
    const uint64_t key = (static_cast<uint64_t>(q.x()) & 0x1fffff) |
                         ((static_cast<uint64_t>(q.y()) & 0x1fffff) << 21) |
                         ((static_cast<uint64_t>(q.z()) & 0x1fffff) << 42);
    auto [it, inserted] = cell_of_key.emplace(key, static_cast<int>(sum.size()));
    if (inserted) {
      sum.push_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    cluster[i] = it->second;
    sum[it->second] += m.vertices[i].cast<double>();
    ++count[it->second];
  }
  // Representative: the member nearest the cluster mean (lowest index on ties), so the decimated
  // mesh keeps real scanned vertices.
  std::vector<int> rep(sum.size(), -1);
  std::vector<double> best(sum.size(), 0.0);
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const int c = cluster[i];
    const double d = (m.vertices[i].cast<double>() - sum[c] / count[c]).squaredNorm();
    if (rep[c] < 0 || d < best[c]) {
      rep[c] = static_cast<int>(i);
      best[c] = d;
    }
  }
  Mesh out;
  out.name = m.name;
  for (size_t c = 0; c < rep.size(); ++c) {
    out.vertices.push_back(m.vertices[rep[c]]);
    if (!m.vertex_colors.empty()) out.vertex_colors.push_back(m.vertex_colors[rep[c]]);
  }
  std::vector<Eigen::Vector3i> faces;
  for (const auto& f : m.faces) {
    const Eigen::Vector3i g(cluster[f[0]], cluster[f[1]], cluster[f[2]]);
    if (g[0] == g[1] || g[1] == g[2] || g[0] == g[2]) continue;
    faces.push_back(g);
  }
  // Remove duplicates (same vertex set, any order), keeping the first occurrence's winding.
  std::vector<std::pair<std::array<int, 3>, size_t>> keyed;
  for (size_t i = 0; i < faces.size(); ++i) {
    std::array<int, 3> k = {faces[i][0], faces[i][1], faces[i][2]};
    std::sort(k.begin(), k.end());
    keyed.emplace_back(k, i);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<char> keep(faces.size(), 0);
  for (size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) keep[keyed[i].second] = 1;
  }
  for (size_t i = 0; i < faces.size(); ++i) {
    if (keep[i]) out.faces.push_back(faces[i]);
  }
  return out;
}

}  // namespace

void DecimateMesh(Mesh* mesh, size_t max_vertices) {
  HRIBENCH_CHECK(mesh != nullptr);
  if (max_vertices == 0 || mesh->vertices.size() <= max_vertices) return;
  Eigen::Vector3f lo = mesh->vertices[0], hi = lo;
  for (const auto& v : mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // A surface of extent D sampled on a grid of cell h has ~ c (D/h)^2 cells; start finer than
  // needed and coarsen.
  double h = (hi - lo).cast<double>().norm() / std::sqrt(static_cast<double>(max_vertices)) * 0.5;
  for (int iter = 0; iter < 200; ++iter, h *= 1.1) {
    Mesh out = Cluster(*mesh, h);
    if (out.vertices.size() <= max_vertices) {
      *mesh = std::move(out);
      return;
    }
  }
  HRIBENCH_CHECK_MSG(false, "DecimateMesh did not converge");
}

namespace {

// A face's half-edge f[k] -> f[k + 1], keyed by its undirected edge (lo < hi).
struct HalfEdge {
  int lo = 0, hi = 0, face = 0;
  bool forward = true;  // traversed lo -> hi
};

// Half-edges of the non-degenerate edges, sorted by (lo, hi, face): one run per undirected edge.
std::vector<HalfEdge> SortedHalfEdges(const std::vector<Eigen::Vector3i>& faces) {
  std::vector<HalfEdge> he;
  he.reserve(3 * faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = faces[f][k], b = faces[f][(k + 1) % 3];
      if (a == b) continue;
      he.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), a < b});
    }
  }
  std::sort(he.begin(), he.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.face, x.forward) < std::tie(y.lo, y.hi, y.face, y.forward);
  });
  return he;
}

// Calls fn(first, count) for each run of half-edges of one undirected edge.
template <typename Fn>
void ForEachEdge(const std::vector<HalfEdge>& he, Fn fn) {
  for (size_t i = 0; i < he.size();) {
    size_t j = i + 1;
    while (j < he.size() && he[j].lo == he[i].lo && he[j].hi == he[i].hi) ++j;
    fn(i, j - i);
    i = j;
  }
}

// Components through manifold edges, in order of their lowest face; `flip[f]` says whether f must
// be reversed to be wound like its component's lowest face (breadth-first, first winding wins).
std::vector<int> WindingComponents(const std::vector<Eigen::Vector3i>& faces,
                                   const std::vector<HalfEdge>& he, std::vector<char>* flip,
                                   int* count) {
  std::vector<std::vector<std::pair<int, char>>> adj(faces.size());
  ForEachEdge(he, [&](size_t i, size_t n) {
    if (n != 2 || he[i].face == he[i + 1].face) return;
    const char same = he[i].forward == he[i + 1].forward;  // same direction: windings disagree
    adj[he[i].face].emplace_back(he[i + 1].face, same);
    adj[he[i + 1].face].emplace_back(he[i].face, same);
  });
  std::vector<int> comp(faces.size(), -1);
  flip->assign(faces.size(), 0);
  *count = 0;
  std::vector<int> queue;
  for (size_t s = 0; s < faces.size(); ++s) {
    if (comp[s] >= 0) continue;
    comp[s] = *count;
    queue.assign(1, static_cast<int>(s));
    for (size_t q = 0; q < queue.size(); ++q) {
      const int u = queue[q];
      for (const auto& [v, same] : adj[u]) {
        if (comp[v] >= 0) continue;
        comp[v] = *count;
        (*flip)[v] = static_cast<char>((*flip)[u] ^ same);
        queue.push_back(v);
      }
    }
    ++*count;
  }
  return comp;
}

double FaceArea(const Mesh& m, const Eigen::Vector3i& f) {
  const Eigen::Vector3d a = m.vertices[f[0]].cast<double>(), b = m.vertices[f[1]].cast<double>(),
                        c = m.vertices[f[2]].cast<double>();
  return 0.5 * (b - a).cross(c - a).norm();
}

void Reverse(Eigen::Vector3i* f) { std::swap((*f)[1], (*f)[2]); }

// Caps the boundary loop v[0] -> v[1] -> ... -> v[0] (the faces' own direction) as described in
// noise.h; returns false (and adds nothing) when its perimeter is below `min_perimeter` (its
// vertices coincide up to rounding).
bool CapLoop(const std::vector<int>& v, double min_perimeter, Mesh* m, MeshRepairSummary* s) {
  const size_t n = v.size();
  auto P = [&](size_t i) { return m->vertices[v[i % n]].cast<double>(); };
  std::vector<double> arc(n + 1, 0.0);  // arc length at v[i], arc[n] = perimeter
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    arc[i + 1] = arc[i] + (P(i + 1) - P(i)).norm();
    c += P(i) / static_cast<double>(n);
  }
  const double perimeter = arc[n];
  if (!(perimeter > min_perimeter)) return false;
  const auto add_face = [&](int a, int b, int d) {
    m->faces.emplace_back(a, b, d);
    ++s->added_faces;
  };
  if (n == 3) {
    add_face(v[2], v[1], v[0]);
    return true;
  }
  const auto add_vertex = [&](const Eigen::Vector3d& p, size_t colour_of) {
    m->vertices.push_back(p.cast<float>());
    if (!m->vertex_colors.empty()) m->vertex_colors.push_back(m->vertex_colors[v[colour_of]]);
    ++s->added_vertices;
    return static_cast<int>(m->vertices.size()) - 1;
  };
  double radius = 0;
  for (size_t i = 0; i < n; ++i) radius += (P(i) - c).norm() / static_cast<double>(n);
  const int rings = std::max(1, static_cast<int>(std::lround(radius * n / perimeter)));
  // Ring r (0 = the loop) as vertex ids and arc parameters in [0, 1).
  std::vector<int> outer(v.begin(), v.end());
  std::vector<double> outer_t(n);
  for (size_t i = 0; i < n; ++i) outer_t[i] = arc[i] / perimeter;
  for (int r = 1; r <= rings; ++r) {
    const size_t p = outer.size();
    if (r == rings) {  // fan to the centre
      const int ci = add_vertex(c, 0);
      for (size_t i = 0; i < p; ++i) add_face(outer[(i + 1) % p], outer[i], ci);
      break;
    }
    const double scale = 1.0 - static_cast<double>(r) / rings;
    const size_t q = std::max<size_t>(3, std::lround(n * scale));
    std::vector<int> inner(q);
    std::vector<double> inner_t(q);
    size_t seg = 0;
    for (size_t k = 0; k < q; ++k) {
      inner_t[k] = static_cast<double>(k) / q;
      const double at = inner_t[k] * perimeter;
      while (seg + 1 < n && arc[seg + 1] <= at) ++seg;
      const double len = arc[seg + 1] - arc[seg];
      const double w = len > 0 ? (at - arc[seg]) / len : 0.0;
      const Eigen::Vector3d b = (1 - w) * P(seg) + w * P(seg + 1);
      inner[k] = add_vertex(c + scale * (b - c), seg);
    }
    // Zip the two rings, advancing on the one whose next vertex comes first along the loop.
    size_t i = 0, k = 0;
    while (i < p || k < q) {
      const double next_outer = i + 1 < p ? outer_t[i + 1] : 1.0;
      const double next_inner = k + 1 < q ? inner_t[k + 1] : 1.0;
      if (k == q || (i < p && next_outer <= next_inner)) {
        add_face(outer[(i + 1) % p], outer[i % p], inner[k % q]);
        ++i;
      } else {
        add_face(outer[i % p], inner[k % q], inner[(k + 1) % q]);
        ++k;
      }
    }
    outer = std::move(inner);
    outer_t = std::move(inner_t);
  }
  return true;
}

}  // namespace

std::string MeshRepairSummary::ToString() const {
  return StrCat(components, " components (", closed_components, " closed), ", flipped_faces,
                " faces flipped, ", boundary_edges, " boundary and ", non_manifold_edges,
                " non-manifold edges, ", holes_closed, " holes closed (", added_vertices,
                " vertices, ", added_faces, " faces added), ", holes_left_open, " left open");
}

MeshRepairSummary RepairMeshSurface(Mesh* mesh, bool close_holes) {
  HRIBENCH_CHECK(mesh != nullptr);
  MeshRepairSummary s;
  auto& faces = mesh->faces;
  // 1. Consistent winding per component, the larger part (by area) keeping its own.
  {
    const std::vector<HalfEdge> he = SortedHalfEdges(faces);
    std::vector<char> flip;
    int count = 0;
    const std::vector<int> comp = WindingComponents(faces, he, &flip, &count);
    std::vector<double> kept(count, 0.0), flipped(count, 0.0);
    for (size_t f = 0; f < faces.size(); ++f)
      (flip[f] ? flipped : kept)[comp[f]] += FaceArea(*mesh, faces[f]);
    for (size_t f = 0; f < faces.size(); ++f) {
      if (flip[f] != (flipped[comp[f]] > kept[comp[f]])) {
        Reverse(&faces[f]);
        ++s.flipped_faces;
      }
    }
  }
  // 2. Boundary loops.
  {
    const std::vector<HalfEdge> he = SortedHalfEdges(faces);
    std::vector<std::pair<int, int>> boundary;  // (from, to) in the face's direction
    ForEachEdge(he, [&](size_t i, size_t n) {
      if (n > 2) ++s.non_manifold_edges;
      if (n != 1) return;
      ++s.boundary_edges;
      boundary.push_back(he[i].forward ? std::make_pair(he[i].lo, he[i].hi)
                                       : std::make_pair(he[i].hi, he[i].lo));
    });
    if (close_holes && !boundary.empty()) {
      // Coincident up to float rounding (a grid sphere's pole: sin(pi) != 0) encloses nothing.
      Eigen::Vector3f lo = mesh->vertices[0], hi = lo;
      for (const auto& p : mesh->vertices) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      const double min_perimeter = 1e-6 * (hi - lo).cast<double>().norm();
      std::vector<int> starts(mesh->vertices.size(), 0), ends(mesh->vertices.size(), 0);
      std::vector<int> from(mesh->vertices.size(), -1);  // boundary edge starting at a vertex
      for (size_t e = 0; e < boundary.size(); ++e) {
        ++starts[boundary[e].first];
        ++ends[boundary[e].second];
        from[boundary[e].first] = static_cast<int>(e);
      }
      std::vector<char> done(boundary.size(), 0);
      for (size_t e0 = 0; e0 < boundary.size(); ++e0) {
        if (done[e0]) continue;
        std::vector<int> loop;
        bool simple = true;
        for (size_t e = e0;;) {
          done[e] = 1;
          loop.push_back(boundary[e].first);
          const int to = boundary[e].second;
          if (starts[to] != 1 || ends[to] != 1) {
            simple = false;
            break;
          }
          e = static_cast<size_t>(from[to]);
          if (e == e0) break;
          if (done[e]) {
            simple = false;
            break;
          }
        }
        if (!simple) {
          ++s.holes_left_open;
        } else if (CapLoop(loop, min_perimeter, mesh, &s)) {
          ++s.holes_closed;
        }
      }
    }
  }
  // 3. Closed components outward (positive signed volume).
  {
    const std::vector<HalfEdge> he = SortedHalfEdges(faces);
    std::vector<char> flip;
    int count = 0;
    const std::vector<int> comp = WindingComponents(faces, he, &flip, &count);
    std::vector<char> open(count, 0);
    ForEachEdge(he, [&](size_t i, size_t n) {
      if (n == 2) return;
      for (size_t k = i; k < i + n; ++k) open[comp[he[k].face]] = 1;
    });
    std::vector<double> volume(count, 0.0);
    for (size_t f = 0; f < faces.size(); ++f) {
      const Eigen::Vector3d a = mesh->vertices[faces[f][0]].cast<double>(),
                            b = mesh->vertices[faces[f][1]].cast<double>(),
                            c = mesh->vertices[faces[f][2]].cast<double>();
      volume[comp[f]] += a.dot(b.cross(c)) / 6.0;
    }
    s.components = count;
    for (int k = 0; k < count; ++k) s.closed_components += open[k] ? 0 : 1;
    for (size_t f = 0; f < faces.size(); ++f) {
      if (!open[comp[f]] && volume[comp[f]] < 0) {
        Reverse(&faces[f]);
        ++s.flipped_faces;
      }
    }
  }
  return s;
}

void AddGaussianNoise(std::vector<Eigen::Vector3f>* points, double sigma, Rng* rng) {
  if (sigma <= 0) return;
  for (auto& p : *points) {
    for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(p[k] + sigma * rng->Normal());
  }
}

std::string KinectProfile::Check() const {
  if (!(sigma_coeff >= 0)) return StrCat("kinect.sigma_coeff: expected >= 0, got ", sigma_coeff);
  if (!(baseline > 0)) return StrCat("kinect.baseline: expected > 0, got ", baseline);
  if (!(disparity_step >= 0))
    return StrCat("kinect.disparity_step: expected >= 0, got ", disparity_step);
  if (!(max_incidence_deg > 0 && max_incidence_deg <= 90)) {
    return StrCat("kinect.max_incidence_deg: expected (0, 90], got ", max_incidence_deg);
  }
  if (!(min_range >= 0 && max_range > min_range)) {
    return StrCat("kinect.min_range/max_range: expected 0 <= min < max, got ", min_range, ", ",
                  max_range);
  }
  if (!(dropout >= 0 && dropout < 1))
    return StrCat("kinect.dropout: expected [0, 1), got ", dropout);
  return "";
}

std::vector<float> ApplyKinectProfile(const ViewBuffers& view, const PinholeCamera& cam,
                                      const Rigid3d& T_world_camera, const KinectProfile& p,
                                      Rng* rng) {
  std::vector<float> out(view.depth.size(), 0.f);
  const double cos_max = std::cos(p.max_incidence_deg * M_PI / 180.0);
  const Eigen::Matrix3d R = T_world_camera.linear();
  const double fb = cam.fx * p.baseline;  // disparity (px) = fx * b / z
  for (int v = 0; v < view.height; ++v) {
    for (int u = 0; u < view.width; ++u) {
      const size_t i = static_cast<size_t>(v) * view.width + u;
      if (view.geom_id[i] < 0) continue;
      const double z = view.depth[i];
      if (z < p.min_range || z > p.max_range) continue;
      const Eigen::Vector3d d =
          (R * Eigen::Vector3d((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0)).normalized();
      if (std::abs(d.dot(view.normal[i].cast<double>())) < cos_max) continue;  // grazing
      if (rng->Uniform() < p.dropout) continue;
      double zn = z + p.sigma_coeff * z * z * rng->Normal();
      if (p.disparity_step > 0 && zn > 0) {
        const double disp = std::round(fb / zn / p.disparity_step) * p.disparity_step;
        if (disp <= 0) continue;
        zn = fb / disp;
      }
      if (zn < p.min_range || zn > p.max_range) continue;
      out[i] = static_cast<float>(zn);
    }
  }
  return out;
}

std::vector<Eigen::Vector3f> BackProject(const std::vector<float>& depth,
                                         const PinholeCamera& cam) {
  HRIBENCH_CHECK(depth.size() == static_cast<size_t>(cam.width) * cam.height);
  std::vector<Eigen::Vector3f> out(
      depth.size(), Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      const double z = depth[i];
      if (!(z > 0)) continue;
      out[i] =
          Eigen::Vector3d(z * (u - cam.cx) / cam.fx, z * (v - cam.cy) / cam.fy, z).cast<float>();
    }
  }
  return out;
}

Mesh TriangulateRangeImage(const std::vector<Eigen::Vector3f>& grid, int width, int height,
                           const PinholeCamera& cam, double max_edge_factor,
                           std::vector<int>* pixel_of_vertex) {
  HRIBENCH_CHECK(grid.size() == static_cast<size_t>(width) * height);
  std::vector<int> index(grid.size(), -1);
  Mesh m;
  if (pixel_of_vertex) pixel_of_vertex->clear();
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!grid[i].allFinite()) continue;
    index[i] = static_cast<int>(m.vertices.size());
    m.vertices.push_back(grid[i]);
    if (pixel_of_vertex) pixel_of_vertex->push_back(static_cast<int>(i));
  }
  const auto ok = [&](size_t a, size_t b, size_t c) {
    if (index[a] < 0 || index[b] < 0 || index[c] < 0) return false;
    const double z = (grid[a].z() + grid[b].z() + grid[c].z()) / 3.0;
    const double lim = max_edge_factor * z / cam.fx;
    const double l2 = lim * lim;
    return (grid[a] - grid[b]).squaredNorm() < l2 && (grid[b] - grid[c]).squaredNorm() < l2 &&
           (grid[a] - grid[c]).squaredNorm() < l2;
  };
  // Counter-clockwise seen from the camera (x right, y down, z forward): (00, 01, 10).
  for (int v = 0; v + 1 < height; ++v) {
    for (int u = 0; u + 1 < width; ++u) {
      const size_t p00 = static_cast<size_t>(v) * width + u, p10 = p00 + 1, p01 = p00 + width,
                   p11 = p01 + 1;
      const bool t1 = ok(p00, p01, p10), t2 = ok(p10, p01, p11);
      if (t1) m.faces.emplace_back(index[p00], index[p01], index[p10]);
      if (t2) m.faces.emplace_back(index[p10], index[p01], index[p11]);
      if (!t1 && !t2) {  // try the other diagonal
        if (ok(p00, p01, p11)) m.faces.emplace_back(index[p00], index[p01], index[p11]);
        if (ok(p00, p11, p10)) m.faces.emplace_back(index[p00], index[p11], index[p10]);
      }
    }
  }
  return m;
}

}  // namespace hribench::synth
