#include "core/synth/noise.h"

#include <catch.hpp>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "core/synth/tombari_test_options.h"

using namespace hribench;
using namespace hribench::synth;

namespace {

// Large square through `centre` with unit normal `n`, as two triangles.
void AddPlane(RayCaster& rc, const Eigen::Vector3f& centre, const Eigen::Vector3f& n, float half) {
  const Eigen::Vector3f a = n.unitOrthogonal(), b = n.cross(a);
  rc.AddMesh({centre - half * a - half * b, centre + half * a - half * b,
              centre + half * a + half * b, centre - half * a + half * b},
             {{0, 1, 2}, {0, 2, 3}});
}

PinholeCamera SmallCamera() {
  PinholeCamera c;
  c.width = 160;
  c.height = 120;
  c.fx = c.fy = 131.25;
  c.cx = 79.5;
  c.cy = 59.5;
  return c;
}

}  // namespace

TEST_CASE("Kinect profile: depth noise grows as z^2 and depths sit on the disparity grid") {
  const PinholeCamera cam = SmallCamera();
  for (double z : {1.0, 2.0}) {
    RayCaster rc;
    AddPlane(rc, {0, 0, static_cast<float>(z)}, {0, 0, -1}, 50.f);
    rc.Commit();
    const ViewBuffers vb = rc.Render(cam, Rigid3d::Identity());
    // Without quantisation: zero-mean noise of sigma_coeff * z^2.
    KinectProfile p;
    p.dropout = 0;
    p.disparity_step = 0;
    Rng rng(5);
    auto depth = ApplyKinectProfile(vb, cam, Rigid3d::Identity(), p, &rng);
    double ss = 0, sum = 0;
    for (float d : depth) {
      REQUIRE(d > 0);  // fronto-parallel, in range, no dropout: every pixel returns
      ss += (d - z) * (d - z);
      sum += d - z;
    }
    const double n = static_cast<double>(depth.size()), sigma = p.sigma_coeff * z * z;
    CHECK(std::abs(std::sqrt(ss / n) / sigma - 1.0) < 0.05);
    CHECK(std::abs(sum / n) < 4 * sigma / std::sqrt(n));
    // With 1/8 px disparity steps every depth is fx * b / (k / 8) and within a step or two of z.
    p.disparity_step = 0.125;
    Rng rng2(5);
    depth = ApplyKinectProfile(vb, cam, Rigid3d::Identity(), p, &rng2);
    const double fb = cam.fx * p.baseline, step = z * z * p.disparity_step / fb;
    for (float d : depth) {
      REQUIRE(d > 0);
      const double k = fb / d / p.disparity_step;
      REQUIRE(std::abs(k - std::round(k)) < 1e-3);
      REQUIRE(std::abs(d - z) < 2 * step + 5 * sigma);
    }
  }
}

TEST_CASE("Kinect profile: no returns at grazing incidence, out of range or dropped") {
  const PinholeCamera cam = SmallCamera();
  KinectProfile p;
  p.dropout = 0;
  const auto returns = [&](double tilt_deg, double z) {
    RayCaster rc;
    const double t = tilt_deg * M_PI / 180.0;
    AddPlane(
        rc, {0, 0, static_cast<float>(z)},
        Eigen::Vector3f(static_cast<float>(std::sin(t)), 0.f, static_cast<float>(-std::cos(t))),
        50.f);
    rc.Commit();
    const ViewBuffers vb = rc.Render(cam, Rigid3d::Identity());
    Rng rng(1);
    const auto depth = ApplyKinectProfile(vb, cam, Rigid3d::Identity(), p, &rng);
    // Count at the centre column only (the incidence angle there is the tilt).
    int hit = 0;
    for (int v = 0; v < cam.height; ++v) hit += depth[v * cam.width + 80] > 0;
    return hit;
  };
  CHECK(returns(60, 1.5) == cam.height);
  CHECK(returns(85, 1.5) == 0);  // beyond max_incidence_deg = 75
  CHECK(returns(0, 0.3) == 0);   // nearer than min_range
  CHECK(returns(0, 5.0) == 0);   // beyond max_range
  p.dropout = 0.5;
  const int half = returns(0, 1.5);
  CHECK(half > cam.height / 4);
  CHECK(half < 3 * cam.height / 4);
  CHECK_THAT(KinectProfile{}.Check(), Catch::Equals(""));
  KinectProfile bad;
  bad.max_incidence_deg = 120;
  CHECK_THAT(bad.Check(), Catch::Contains("kinect.max_incidence_deg"));
}

TEST_CASE("Back-projection inverts the pinhole; triangulation does not bridge depth jumps") {
  const PinholeCamera cam = SmallCamera();
  RayCaster rc;
  AddPlane(rc, {0, 0, 1.0f}, {0, 0, -1}, 50.f);
  AddPlane(rc, {-0.2f, 0, 0.7f}, {0, 0, -1}, 0.15f);  // a nearer square on the left
  rc.Commit();
  const ViewBuffers vb = rc.Render(cam, Rigid3d::Identity());
  const auto grid = BackProject(vb.depth, cam);
  for (int v = 0; v < cam.height; v += 11) {
    for (int u = 0; u < cam.width; u += 7) {
      const auto& p = grid[v * cam.width + u];
      REQUIRE(p.allFinite());
      CHECK(std::abs(cam.fx * p.x() / p.z() + cam.cx - u) < 1e-3);
      CHECK(std::abs(cam.fy * p.y() / p.z() + cam.cy - v) < 1e-3);
    }
  }
  std::vector<int> pix;
  const Mesh m = TriangulateRangeImage(grid, cam.width, cam.height, cam, 6.0, &pix);
  CHECK(m.vertices.size() == static_cast<size_t>(cam.width * cam.height));
  CHECK(pix.size() == m.vertices.size());
  size_t near = 0, far = 0;
  for (const auto& f : m.faces) {
    const float z0 = m.vertices[f[0]].z(), z1 = m.vertices[f[1]].z(), z2 = m.vertices[f[2]].z();
    REQUIRE(std::max({z0, z1, z2}) - std::min({z0, z1, z2}) < 0.01f);  // no face across the jump
    (z0 < 0.85f ? near : far)++;
    // Counter-clockwise seen from the camera: the face normal points towards it (-z).
    const Eigen::Vector3f n =
        (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
    REQUIRE(n.z() < 0);
  }
  CHECK(near > 100);
  CHECK(far > 1000);
  // A full grid of W x H valid pixels gives 2 (W-1)(H-1) triangles minus those cut at the jump.
  CHECK(m.faces.size() < static_cast<size_t>(2 * (cam.width - 1) * (cam.height - 1)));
  CHECK(m.faces.size() > static_cast<size_t>(2 * (cam.width - 1) * (cam.height - 1)) * 9 / 10);
}

TEST_CASE("NormaliseMesh: bounding-box diagonal and centre; Gaussian noise has the asked sigma") {
  Mesh m;
  m.vertices = {{1, 2, 3}, {5, 2, 3}, {1, 5, 3}, {1, 2, 15}};
  NormaliseMesh(&m, 0.2);
  Eigen::Vector3f lo = m.vertices[0], hi = lo;
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  CHECK(std::abs((hi - lo).norm() - 0.2f) < 1e-6f);
  CHECK((lo + hi).norm() < 1e-6f);
  std::vector<Eigen::Vector3f> pts(20000, Eigen::Vector3f::Zero());
  Rng rng(2);
  AddGaussianNoise(&pts, 0.003, &rng);
  double ss = 0;
  for (const auto& p : pts) ss += p.squaredNorm();
  CHECK(std::abs(std::sqrt(ss / (3.0 * pts.size())) / 0.003 - 1.0) < 0.02);
}

namespace {

// Edges of a mesh: with one face (boundary), more than two (non-manifold), and manifold edges
// whose two faces traverse them in the same direction (inconsistent winding).
struct EdgeCounts {
  int boundary = 0, non_manifold = 0, inconsistent = 0;
};

EdgeCounts CountEdges(const Mesh& m) {
  std::map<std::pair<int, int>, std::vector<int>> dirs;  // +1: lo -> hi
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      const int a = f[k], b = f[(k + 1) % 3];
      dirs[{std::min(a, b), std::max(a, b)}].push_back(a < b ? 1 : -1);
    }
  }
  EdgeCounts c;
  for (const auto& [e, d] : dirs) {
    if (d.size() == 1) ++c.boundary;
    if (d.size() > 2) ++c.non_manifold;
    if (d.size() == 2 && d[0] == d[1]) ++c.inconsistent;
  }
  return c;
}

double SignedVolume(const Mesh& m) {
  double v = 0;
  for (const auto& f : m.faces) {
    v += m.vertices[f[0]].cast<double>().dot(
             m.vertices[f[1]].cast<double>().cross(m.vertices[f[2]].cast<double>())) /
         6.0;
  }
  return v;
}

// Outward-wound octahedron of radius 1 (volume 4/3).
Mesh Octahedron() {
  Mesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// Outward-wound cup: a cylinder of radius 1 and height about 2 (`segments` around, rows one
// segment apart) with a closed bottom (fan at z = 0) and an open top.
Mesh Cup(int segments) {
  Mesh m;
  const double step = 2 * M_PI / segments, dz = 2 * std::sin(step / 2);
  const int rows = static_cast<int>(std::lround(2.0 / dz));
  for (int i = 0; i <= rows; ++i) {
    for (int j = 0; j < segments; ++j)
      m.vertices.emplace_back(std::cos(j * step), std::sin(j * step), i * dz);
  }
  const auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < segments; ++j) {
      m.faces.emplace_back(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      m.faces.emplace_back(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  }
  m.vertices.emplace_back(0, 0, 0);
  const int c = static_cast<int>(m.vertices.size()) - 1;
  for (int j = 0; j < segments; ++j) m.faces.emplace_back(c, id(0, j + 1), id(0, j));
  return m;
}

double MeanEdge(const Mesh& m, size_t first_face) {
  double sum = 0;
  for (size_t f = first_face; f < m.faces.size(); ++f) {
    for (int k = 0; k < 3; ++k)
      sum += (m.vertices[m.faces[f][k]] - m.vertices[m.faces[f][(k + 1) % 3]]).norm();
  }
  return sum / (3.0 * (m.faces.size() - first_face));
}

}  // namespace

TEST_CASE("RepairMeshSurface: a flipped face is turned back, an inside-out mesh outward") {
  const Mesh good = Octahedron();
  REQUIRE(SignedVolume(good) == Approx(4.0 / 3.0));
  Mesh m = good;
  const MeshRepairSummary same = RepairMeshSurface(&m);
  CHECK(m.faces == good.faces);  // closed, consistent and outward: unchanged
  CHECK(m.vertices == good.vertices);
  CHECK(same.flipped_faces == 0);
  CHECK(same.closed_components == 1);

  m = good;
  std::swap(m.faces[3][1], m.faces[3][2]);
  REQUIRE(CountEdges(m).inconsistent == 3);
  const MeshRepairSummary one = RepairMeshSurface(&m);
  INFO(one.ToString());
  CHECK(one.flipped_faces == 1);
  CHECK(CountEdges(m).inconsistent == 0);
  CHECK(SignedVolume(m) == Approx(4.0 / 3.0));

  m = good;
  for (auto& f : m.faces) std::swap(f[1], f[2]);
  const MeshRepairSummary all = RepairMeshSurface(&m);
  CHECK(all.flipped_faces == 8);
  CHECK(SignedVolume(m) == Approx(4.0 / 3.0));

  // Two flipped faces of a cup next to its hole: turned back, then the hole is capped outward.
  m = Cup(32);
  std::swap(m.faces[m.faces.size() - 40][1], m.faces[m.faces.size() - 40][2]);
  std::swap(m.faces[10][1], m.faces[10][2]);
  const MeshRepairSummary cup = RepairMeshSurface(&m);
  INFO(cup.ToString());
  CHECK(cup.flipped_faces == 2);
  CHECK(cup.holes_closed == 1);
  const EdgeCounts e = CountEdges(m);
  CHECK((e.boundary == 0 && e.non_manifold == 0 && e.inconsistent == 0));
  CHECK(SignedVolume(m) > 0);
}

TEST_CASE("RepairMeshSurface: holes are capped like their surroundings, at the mesh's edge") {
  const Mesh cup = Cup(48);
  REQUIRE(CountEdges(cup).boundary == 48);
  Mesh m = cup;
  const MeshRepairSummary s = RepairMeshSurface(&m);
  INFO(s.ToString());
  CHECK(s.flipped_faces == 0);  // the cap is wound like the wall: nothing to turn outward
  CHECK(s.boundary_edges == 48);
  CHECK(s.holes_closed == 1);
  CHECK(s.holes_left_open == 0);
  CHECK(s.closed_components == 1);
  CHECK(s.added_faces == static_cast<int>(m.faces.size() - cup.faces.size()));
  const EdgeCounts e = CountEdges(m);
  CHECK((e.boundary == 0 && e.non_manifold == 0 && e.inconsistent == 0));
  // A 48-gon prism of the cup's height: the cap is the flat lid.
  const double height = cup.vertices[cup.vertices.size() - 2].z();
  const double lid = 0.5 * 48 * std::sin(2 * M_PI / 48);
  CHECK(SignedVolume(m) == Approx(lid * height).epsilon(1e-5));
  // Cap edges about as long as the loop's (mean edge length kept), no degenerate cap face.
  const double loop_edge = 2 * std::sin(M_PI / 48);
  const double cap_edge = MeanEdge(m, cup.faces.size());
  CHECK(cap_edge > 0.7 * loop_edge);
  CHECK(cap_edge < 1.4 * loop_edge);
  for (size_t f = cup.faces.size(); f < m.faces.size(); ++f) {
    const Eigen::Vector3f a = m.vertices[m.faces[f][0]], b = m.vertices[m.faces[f][1]],
                          c = m.vertices[m.faces[f][2]];
    CHECK((b - a).cross(c - a).norm() > 1e-4f * loop_edge * loop_edge);
  }
  // Without close_holes only the winding is repaired.
  m = cup;
  CHECK(RepairMeshSurface(&m, false).holes_closed == 0);
  CHECK(m.faces == cup.faces);

  // A 3-edge hole gets one triangle; a grid sphere's poles (coincident vertices) are left alone.
  m = Octahedron();
  m.faces.erase(m.faces.begin() + 2);
  const MeshRepairSummary t = RepairMeshSurface(&m);
  CHECK(t.added_faces == 1);
  CHECK(t.added_vertices == 0);
  CHECK(SignedVolume(m) == Approx(4.0 / 3.0));
  Mesh sphere = GridSphereMesh(8, [](double th, double ph) {
    return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  });
  const size_t nv = sphere.vertices.size(), nf = sphere.faces.size();
  const MeshRepairSummary p = RepairMeshSurface(&sphere);
  CHECK(p.holes_closed == 0);
  CHECK(sphere.vertices.size() == nv);
  CHECK(sphere.faces.size() == nf);
}
