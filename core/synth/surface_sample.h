// Even point sampling of a mesh surface (issue 12): what a model point cloud made by merging scans
// looks like (uniform density, every point on the surface), as opposed to a mesh's vertices, whose
// density follows the modeller's or the decimation's triangles. Poisson-disk by dart throwing:
// candidates drawn uniformly by area, accepted in their (seeded) draw order when no accepted
// point lies within `min_distance`. Each point carries its face's unit normal (the mesh's
// orientation), so normals estimated on the samples can be oriented like the mesh.
#pragma once

#include <vector>

#include "core/cloud/types.h"
#include "core/util/rng.h"

namespace hribench::synth {

struct SurfaceSample {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;  // unit face normal of the triangle each point lies on
};

// `candidates_per_point`: candidates drawn per expected accepted point (more: closer to maximal
// packing). Deterministic for a given rng state. Throws hribench::Error on a mesh without faces
// or min_distance <= 0.
SurfaceSample SampleSurfacePoissonDisk(const Mesh& mesh, double min_distance, Rng* rng,
                                       double candidates_per_point = 12.0);

}  // namespace hribench::synth
