// Mesh and point helpers for the synthetic benchmarks: normalisation, decimation, surface repair,
// Gaussian noise and a Kinect-like sensor profile applied to ray-cast views (issue 3; thesis
// 2.1.3.2, 5.1.4).
#pragma once

#include <string>
#include <vector>

#include "core/cloud/types.h"
#include "core/synth/raycaster.h"
#include "core/util/rng.h"

namespace hribench::synth {

// Centres the mesh on its bounding-box centre and scales it so that the bounding-box diagonal is
// `diagonal` (scene units, metres in our datasets). Returns the scale factor applied.
double NormaliseMesh(Mesh* mesh, double diagonal);

// Vertex-clustering decimation: vertices are merged per cubic cell (the representative is the
// vertex nearest the cell's mean, ties -> lower index), faces remapped, degenerate and duplicate
// faces removed. The cell size grows by 10% steps from a first guess until at most
// `max_vertices` remain. 0 or a mesh already small enough: unchanged. Deterministic.
void DecimateMesh(Mesh* mesh, size_t max_vertices);

// Orientation and hole capping of a scanned model mesh, before it is sampled or rendered (issue
// 12). Scans are often open shells: CGAL's lion has 5 boundary loops (205 of 22,391 edges; the
// largest 115 and 36 edges long, the unscanned base among them), so a view through a hole sees
// the inside of a zero-thickness wall, whose scene normals (towards the camera) oppose the model's
// face normals: 17-64% normal agreement on a third of the lion's Random Views instances.
//  1. Orientation: per component (faces connected through manifold edges, i.e. edges of exactly
//     two faces), faces are flipped so that the two faces of every manifold edge traverse it in
//     opposite directions, keeping the winding of the larger part by area (a consistently wound
//     mesh is left unchanged). A non-orientable component keeps the first winding reached.
//  2. Holes (`close_holes`): each boundary loop whose vertices each start and end exactly one
//     boundary edge is capped, wound like the faces around it: 3 edges by one triangle, longer
//     loops by rings shrinking linearly towards the loop's vertex mean, about one mean loop
//     edge apart and with about that spacing along each ring (so the mesh resolution is kept).
//     Loops of coincident vertices (perimeter under 1e-6 of the bounding-box diagonal, e.g. a
//     grid sphere's poles) enclose nothing and stay as they are; loops through a vertex with
//     several boundary edges stay open (counted).
//  3. Outward: a component with neither boundary nor non-manifold edges (after 2) whose signed
//     volume is negative is flipped whole.
// Deterministic; vertex colours, if any, are extended to the added vertices. A closed,
// consistently and outward wound mesh is returned unchanged.
struct MeshRepairSummary {
  int components = 0;          // after capping, connected through manifold edges
  int closed_components = 0;   // of those, without boundary or non-manifold edges
  int flipped_faces = 0;       // windings reversed by steps 1 and 3
  int boundary_edges = 0;      // before capping
  int non_manifold_edges = 0;  // edges of 3 or more faces, before capping (left alone)
  int holes_closed = 0;        // boundary loops capped
  int holes_left_open = 0;     // boundary loops through a vertex with several boundary edges
  int added_vertices = 0, added_faces = 0;
  std::string ToString() const;  // one line
};
MeshRepairSummary RepairMeshSurface(Mesh* mesh, bool close_holes = true);

// Adds isotropic Gaussian noise of standard deviation `sigma` (scene units) to every coordinate.
void AddGaussianNoise(std::vector<Eigen::Vector3f>* points, double sigma, Rng* rng);

// Kinect v1-like depth sensor (Khoshelham & Elberink 2012; structured light, baseline 7.5 cm):
// depth noise sigma_z = sigma_coeff * z^2, depth quantised through 1/8-pixel disparity steps,
// no return beyond `max_incidence_deg` from the surface normal (grazing angles) or outside
// [min_range, max_range], plus random pixel dropout.
struct KinectProfile {
  double sigma_coeff = 1.425e-3;    // 1/m: sigma_z(z) = sigma_coeff * z^2 (z in m)
  double baseline = 0.075;          // m, projector-camera baseline
  double disparity_step = 0.125;    // px, disparity quantisation (1/8 px)
  double max_incidence_deg = 75.0;  // deg between ray and surface normal beyond which no return
  double min_range = 0.5, max_range = 4.0;  // m, valid depth range
  double dropout = 0.01;                    // probability that a valid pixel returns nothing
  std::string Check() const;                // "" when valid
};

// Depth map (z, 0 = no return) after applying the profile to a rendered view. `rng` is consumed
// in row-major pixel order, so the result depends only on the seed.
std::vector<float> ApplyKinectProfile(const ViewBuffers& view, const PinholeCamera& camera,
                                      const Rigid3d& T_world_camera, const KinectProfile& profile,
                                      Rng* rng);

// Organised back-projection: pixel (u, v) with depth z > 0 -> z * ((u - cx)/fx, (v - cy)/fy, 1)
// in the camera frame; NaN where z == 0.
std::vector<Eigen::Vector3f> BackProject(const std::vector<float>& depth,
                                         const PinholeCamera& camera);

// Triangulates an organised point grid (width x height, NaN = invalid) into a 2.5D mesh: each
// 2x2 pixel block gives up to two triangles whose edges are all shorter than
// `max_edge_factor` times the local pixel footprint (z / fx), so depth discontinuities between
// objects are not bridged. Returns the mesh on the valid points only (compacted, row-major order)
// and, through `pixel_of_vertex`, the pixel index each vertex came from.
Mesh TriangulateRangeImage(const std::vector<Eigen::Vector3f>& grid, int width, int height,
                           const PinholeCamera& camera, double max_edge_factor,
                           std::vector<int>* pixel_of_vertex = nullptr);

}  // namespace hribench::synth
