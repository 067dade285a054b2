#include "core/synth/surface_sample.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/util/error.h"

namespace hribench::synth {

SurfaceSample SampleSurfacePoissonDisk(const Mesh& mesh, double min_distance, Rng* rng,
                                       double candidates_per_point) {
  if (mesh.faces.empty()) throw Error("surface sampling: the mesh has no faces");
  if (!(min_distance > 0) || !std::isfinite(min_distance))
    throw Error(StrCat("surface sampling: min_distance: expected > 0, got ", min_distance));
  std::vector<double> cum(mesh.faces.size());
  double area = 0;
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& F = mesh.faces[f];
    const Eigen::Vector3d a = mesh.vertices[F[0]].cast<double>(),
                          b = mesh.vertices[F[1]].cast<double>(),
                          c = mesh.vertices[F[2]].cast<double>();
    area += 0.5 * (b - a).cross(c - a).norm();
    cum[f] = area;
  }
  SurfaceSample out;
  if (!(area > 0)) return out;
  // Hexagonal packing of discs of radius r/2 covers area ~ (sqrt(3)/2) r^2 per point.
  const double expected = area / (0.866 * min_distance * min_distance);
  const size_t n = static_cast<size_t>(std::ceil(candidates_per_point * expected)) + 16;
  const double cell = min_distance;
  const float r2 = static_cast<float>(min_distance * min_distance);
  std::unordered_map<int64_t, std::vector<int>> grid;
  auto key = [&](int64_t x, int64_t y, int64_t z) {
    return ((x & 0x1FFFFF) << 42) | ((y & 0x1FFFFF) << 21) | (z & 0x1FFFFF);
  };
  for (size_t k = 0; k < n; ++k) {
    const double u = rng->Uniform() * area;
    const size_t f =
        std::min(mesh.faces.size() - 1,
                 static_cast<size_t>(std::lower_bound(cum.begin(), cum.end(), u) - cum.begin()));
    double s = rng->Uniform(), t = rng->Uniform();
    if (s + t > 1) s = 1 - s, t = 1 - t;
    const auto& F = mesh.faces[f];
    const Eigen::Vector3d a = mesh.vertices[F[0]].cast<double>(),
                          b = mesh.vertices[F[1]].cast<double>(),
                          c = mesh.vertices[F[2]].cast<double>();
    const Eigen::Vector3f p = (a + s * (b - a) + t * (c - a)).cast<float>();
    const int64_t gx = static_cast<int64_t>(std::floor(p.x() / cell)),
                  gy = static_cast<int64_t>(std::floor(p.y() / cell)),
                  gz = static_cast<int64_t>(std::floor(p.z() / cell));
    bool free = true;
    for (int64_t dx = -1; dx <= 1 && free; ++dx)
      for (int64_t dy = -1; dy <= 1 && free; ++dy)
        for (int64_t dz = -1; dz <= 1 && free; ++dz) {
          const auto it = grid.find(key(gx + dx, gy + dy, gz + dz));
          if (it == grid.end()) continue;
          for (int i : it->second)
            if ((out.points[i] - p).squaredNorm() < r2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    const Eigen::Vector3d nrm = (b - a).cross(c - a);
    if (!(nrm.norm() > 0)) continue;
    grid[key(gx, gy, gz)].push_back(static_cast<int>(out.points.size()));
    out.points.push_back(p);
    out.normals.push_back(nrm.normalized().cast<float>());
  }
  return out;
}

}  // namespace hribench::synth
