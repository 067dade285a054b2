// Tombari-style benchmark generator (issue 3): the Retrieval and Random Views datasets of the 3D
// Keypoint Detection Benchmark (Tombari, Salti, Di Stefano; thesis 2.1.3.2, used in 5.1.4), built
// from real scanned meshes (data/meshes, CGAL's copies of Stanford and other scans), plus a
// Kinect-like variant of Random Views.
//
//  - retrieval:    per model, `retrieval_scenes_per_model` scenes made of the full model mesh under
//                  a random rigid transform, with Gaussian noise of sigma = noise_mr * mr.
//  - random_views: `random_views_scenes` placements of 3..6 distinct models (bounding spheres
//                  disjoint: no interpenetration), each seen from `views_per_scene` random
//                  viewpoints, ray-cast with Embree (self- and mutual occlusion are real), the 2.5D
//                  view triangulated into a mesh, same noise levels.
//  - kinect:       the same placements and viewpoints through KinectProfile (one level,
//                  noise_mr recorded as 0, "noise_model": "kinect" in the index, and per scene
//                  "sensor_sigma_mr": the sensor's depth sigma at the view's mean depth, in mr).
// mr is the dataset's mesh resolution: mean over models of `resolution_method` (thesis 5.1.4:
// mean edge length), after normalisation and decimation.
//
// Output (readable by cloud::LoadBenchmark, one folder per dataset under the output root):
//   <dataset>/models/<model>.ply                        normalised model meshes (binary PLY)
//   <dataset>/scenes/<noise>/<scene>.ply                scene meshes (noise "0.1", ..., "kinect")
//   <dataset>/gt/<noise>/<scene>-<model>.xf             T_scene_model
//   <dataset>/configs/<noise>/<scene>.txt               per-scene config (see cloud/benchmark.h)
//   <dataset>/index.json                                the loader's index
//   <dataset>/previews/<scene>_<noise>.png              depth-coloured previews (first few views)
//   datasets.json                                       the datasets written and the options used
// Scenes of random_views/kinect are in the camera frame (z forward, metres), like a sensor view.
// Same options (seed included) -> byte-identical files, whatever `threads` is.
#pragma once

#include <string>
#include <vector>

#include "core/cloud/io.h"
#include "core/cloud/resolution.h"
#include "core/synth/noise.h"
#include "core/synth/raycaster.h"

namespace hribench::synth {

enum class TombariDataset { kRetrieval, kRandomViews, kKinect };
const char* TombariDatasetName(TombariDataset d);  // "retrieval", "random_views", "kinect"
TombariDataset ParseTombariDataset(const std::string& name);  // throws listing the valid names
std::vector<std::string> TombariDatasetNames();

struct TombariOptions {
  std::vector<std::string> model_paths;  // meshes (.off/.ply); model name = file stem
  std::vector<TombariDataset> datasets = {TombariDataset::kRetrieval, TombariDataset::kRandomViews,
                                          TombariDataset::kKinect};
  double model_diagonal = 0.2;    // m, bounding-box diagonal after normalisation (Stanford-sized)
  size_t max_model_vertices = 0;  // > 0: decimate models to at most this many vertices
  // Before decimation, wind each model's faces consistently, cap its holes and turn closed parts
  // outward (RepairMeshSurface, noise.h; issue 12): an open scan seen through a hole shows the
  // inside of its wall, whose rendered normals oppose the model's (CGAL's lion: 17-64% normal
  // agreement on a third of its Random Views instances). false = the meshes as read.
  bool repair_models = true;
  // Random Views and Kinect model files (issue 12): 0 = the mesh (vertices + faces); > 0 = an
  // even Poisson-disk sample of the mesh surface with this minimum distance in the mesh's mr,
  // written as points with their face normals and no faces, like a model merged from scans (the
  // scenes are still rendered from the mesh). The datasets' mr is then the samples' mean
  // nearest-neighbour distance, and noise and overlaps are in that mr.
  double model_sample_spacing_mr = 0.0;
  cloud::MeshResolutionMethod resolution_method = cloud::MeshResolutionMethod::kMeanEdgeLength;
  std::vector<double> noise_levels_mr = {0.1, 0.3, 0.5};  // Gaussian sigma in mr (Tombari et al.)

  int retrieval_scenes_per_model = 3;  // 6 models x 3 = 18 scenes, as the real Retrieval set
  int random_views_scenes = 12;        // placements
  int views_per_scene = 3;             // 12 x 3 = 36 views, as the real Random Views set
  int min_models_per_scene = 3, max_models_per_scene = 6;
  double placement_gap = 0.01;  // m, minimum gap between bounding spheres
  // m, camera to placement centre; raised per view so that the whole placement is in the field of
  // view and its nearest point is beyond kinect.min_range + 0.1 m.
  double view_distance_min = 0.6, view_distance_max = 0.9;
  double triangulation_max_edge = 6.0;  // pixel footprints, see TriangulateRangeImage
  // Random Views rendered at this many times the camera's width and height (same field of view;
  // min_visible_pixels scales with it): the real benchmark's views are renderings, not Kinect
  // frames, and their density relative to the model is what the descriptors see (issue 12). The
  // Kinect set keeps the camera's resolution.
  int random_views_supersample = 1;
  int min_visible_pixels = 150;      // an instance seen on fewer pixels is not listed
  double min_listed_overlap = 0.05;  // nor one whose InstanceOverlap (3 mr) is below this
  PinholeCamera camera;              // Kinect v1 intrinsics by default
  KinectProfile kinect;

  cloud::PlyFormat scene_format = cloud::PlyFormat::kBinaryLittleEndian;
  int previews = 4;  // depth-coloured PNGs per view dataset (first views, first noise level)
  uint64_t seed = 1;
  int threads = 1;  // scenes are generated in parallel; output does not depend on it

  std::string Check() const;  // "" when valid, else "field: expected ..., got ..."
};

struct TombariSummary {
  struct Dataset {
    std::string name;
    int scenes = 0;             // scene files written (all noise levels)
    int instances = 0;          // (scene, model) ground truths written
    int dropped_instances = 0;  // placed but not listed (hidden or barely visible)
    size_t points = 0;          // scene points written
    double mesh_resolution = 0.0;
  };
  std::vector<Dataset> datasets;
  std::vector<std::string> models;
  std::vector<std::string> files;  // every file written, relative to the output root, sorted
  double seconds = 0.0;
  std::string ToString() const;  // one line per dataset
};

// Loads, normalises, repairs (options.repair_models) and (optionally) decimates the models named
// in options.model_paths; `repairs` (if given) receives one summary per model (all zero when not
// repaired).
std::vector<Mesh> LoadTombariModels(const TombariOptions& options,
                                    std::vector<MeshRepairSummary>* repairs = nullptr);

// Writes the datasets under `out_root` (created if missing). Throws hribench::Error on invalid
// options or unreadable models.
TombariSummary GenerateTombari(const TombariOptions& options, const std::string& out_root);

// A random placement of models (Random Views): indices into the model list and T_world_model,
// bounding spheres disjoint by at least `gap`. Exposed for the render benchmark and tests.
struct Placement {
  std::vector<int> models;
  std::vector<Rigid3d> T_world_model;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mean of the model centres
  double radius = 0.0;  // of a sphere around `centre` containing every model
};
Placement PlaceModels(const std::vector<Mesh>& models, int count, double gap, Rng* rng);
// Camera looking at `target` from `distance` along a uniformly random direction, random roll.
Rigid3d RandomLookAt(const Eigen::Vector3d& target, double distance, Rng* rng);
// Uniformly random rotation (quaternion from 4 normals).
Eigen::Matrix3d RandomRotation(Rng* rng);

}  // namespace hribench::synth
