// Tabletop scenes with ground truth for Chapter 8 (thesis 8.2.2.2, issue 15): the Chapter 5 model
// meshes (data/meshes, loaded and normalised like the Tombari generator's) and procedural
// distractors (boxes, cylinders) standing on a table, seen by a robot's Kinect from in front of
// the table, through the same ray caster (raycaster.h) and Kinect profile (noise.h KinectProfile)
// as the Tombari generator's Kinect set. SYNTHETIC: the thesis's scenes were real Kinect views.
//
// The world ("base") frame: z up, the floor at z = 0, the table centred on the origin, its top at
// `table_height`. A model stands on the table in a resting pose: of the six axis-aligned
// orientations of its normalised mesh, the one whose centroid is lowest above its support (a
// stable pose, not necessarily the object's natural upright; the meshes carry no "up"), turned by
// a random yaw, its lowest point on the table top. Footprints (xy bounding circles) keep
// `object_gap` apart, so objects are separate Euclidean clusters. The camera stands in front of
// the table (the -y side) at a random height, distance and yaw, looking at the objects' centre,
// upright (no roll). Scenes are written in the base frame (as a robot hands its view to the
// segmentation after transforming it with its head's pose), so "up" is +z for every scene.
//
// Output (readable by cloud::LoadBenchmark like the Tombari generator's Kinect set):
//   <out>/models/<model>.ply                 normalised model meshes (binary PLY)
//   <out>/scenes/kinect/<scene>.ply          2.5D Kinect view, triangulated, base frame
//   <out>/gt/kinect/<scene>-<model>.xf       T_scene_model (scene = base frame)
//   <out>/configs/kinect/<scene>.txt         per-scene config (cloud/benchmark.h), the camera's
//                                            position as its `viewpoint` (views cut out of the
//                                            scene orient their normals towards it)
//   <out>/index.json                         the loader's index, plus "up", "table_height" and
//                                            per scene the camera pose and distractor count
// Same options (seed included) -> byte-identical files, whatever `threads` is.
#pragma once

#include <string>
#include <vector>

#include "core/cloud/io.h"
#include "core/cloud/resolution.h"
#include "core/synth/noise.h"
#include "core/synth/raycaster.h"

namespace hribench::synth {

struct TabletopScenesOptions {
  std::vector<std::string> model_paths;  // meshes (.off/.ply); model name = file stem
  double model_diagonal = 0.2;           // m, bounding-box diagonal after normalisation
  size_t max_model_vertices = 0;         // > 0: decimate models to at most this many vertices
  cloud::MeshResolutionMethod resolution_method = cloud::MeshResolutionMethod::kMeanEdgeLength;
  int scenes = 8;
  int min_models = 2, max_models = 3;  // distinct models per scene
  int max_distractors = 2;             // 0..max procedural boxes / cylinders per scene
  double table_height = 0.75;          // m, top surface above the floor (a typical table)
  double table_width = 1.2;            // m, along x
  double table_depth = 0.8;            // m, along y
  double table_thickness = 0.04;       // m (the top slab; four legs below it)
  double table_margin = 0.12;          // m, objects keep this far from the table's edges
  bool wall = true;                    // a wall behind the table (y = depth / 2 + wall_distance)
  double wall_distance = 0.4;          // m
  double object_gap = 0.05;            // m between footprints (> the clustering tolerance)
  double camera_height_min = 1.15, camera_height_max = 1.35;    // m (a robot's head)
  double camera_distance_min = 0.6, camera_distance_max = 0.9;  // m, horizontal, to the target
  double camera_yaw_max_deg = 25.0;     // deg, view direction around the table's front normal
  double triangulation_max_edge = 6.0;  // pixel footprints, see TriangulateRangeImage
  int min_visible_pixels = 150;         // an instance seen on fewer pixels is not listed
  double min_listed_overlap = 0.05;     // nor one whose InstanceOverlap (3 mr) is below this
  PinholeCamera camera;                 // Kinect v1 intrinsics by default
  KinectProfile kinect;
  cloud::PlyFormat scene_format = cloud::PlyFormat::kBinaryLittleEndian;
  uint64_t seed = 1;
  int threads = 1;  // scenes are generated in parallel; output does not depend on it

  std::string Check() const;  // "" when valid, else "field: expected ..., got ..."
};

struct TabletopScenesSummary {
  int scenes = 0;
  int instances = 0;          // (scene, model) ground truths written
  int dropped_instances = 0;  // placed but not listed (hidden or barely visible)
  int distractors = 0;
  size_t points = 0;
  double mesh_resolution = 0.0;
  std::vector<std::string> files;  // every file written, relative to the output folder, sorted
  std::string ToString() const;
};

// Writes the dataset into `out_dir` (created if missing). Throws hribench::Error on invalid
// options or unreadable models.
TabletopScenesSummary GenerateTabletopScenes(const TabletopScenesOptions& options,
                                             const std::string& out_dir);

// The resting pose of a centred mesh (rotation only): of the six axis-aligned orientations, the
// one with the lowest centroid above the mesh's lowest point (ties: the first in +z, -z, +x, -x,
// +y, -y order of the axis turned up). Exposed for tests.
Eigen::Matrix3d RestingRotation(const Mesh& mesh);

}  // namespace hribench::synth
