// Loader for the 3D Keypoint Detection Benchmark of Tombari, Salti and Di Stefano (thesis 2.1.3.2,
// used in 5.1.4) and for hribench's Tombari-style generator output (core/synth/tombari.h).
//
// Two ways to find the files (every path relative to `BenchmarkLayout::root`):
//
// 1. hribench layout (the generator's output; BenchmarkLayout::use_patterns = false):
//   <models_dir>/<model>.{ply,off}          full model meshes (the benchmark's "3D models")
//   scenes per noise level                  meshes or clouds (.ply/.off/.pcd), any folder
//   ground truth, one .xf per (scene,model) ASCII 4x4 T_scene_model, last row 0 0 0 1
//   one scene config per scene              text, lists the scene file and its models (below)
//   optional index file (JSON)              lists the scene configs and per-dataset metadata
//
// 2. Pattern layout (a user's copy of the real benchmark; use_patterns = true, BenchmarkPatterns
//    below, filled from a dataset YAML such as configs/datasets/tombari-real.yaml): no index and
//    no hribench scene configs; models, scenes, noise levels and ground truths are discovered
//    from path patterns (core/cloud/path_pattern.h), and the models of a scene come either from
//    the existence of its ground-truth files or from a per-scene config in the real benchmark's
//    INI format (ParseTombariSceneIni below).
//
// Scene config format (one directive per line, '#' starts a comment, paths relative to root,
// a path containing spaces may be double-quoted):
//   scene    <scene file>
//   noise_mr <sigma of the added Gaussian noise, in model mesh resolutions>   (optional, default 0)
//   viewpoint <x> <y> <z>  the sensor's position in the scene frame (optional; BenchmarkScene::
//                          viewpoint, what clouds cut out of the scene orient their normals to)
//   model    <model name> <model file> <ground-truth .xf file>                 (one or more)
//
// Index file (JSON, written by the generator; optional for user copies of the real benchmark):
//   {"format": "hribench-tombari-1", "dataset": "random_views",
//    "mesh_resolution_method": "mean_edge_length", "mesh_resolution": 0.0021,
//    "noise_levels_mr": [0.1, 0.3, 0.5],
//    "models": [{"name": "bunny00", "file": "models/bunny00.ply", "mesh_resolution": 0.0021}],
//    "scenes": [{"name": "scene_000", "noise_mr": 0.1, "config": "configs/0.1/scene_000.txt"}]}
// Without an index, every file ending in `scene_config_ext` under `scene_config_dir` is a scene
// config (sorted by path, so the order is deterministic).
//
// What is known of the real benchmark's own layout (docs/datasets.md says how; none of it
// could be checked against the distributed archives, which are not available offline): third-
// party code that reads it keeps each dataset under "<copy>/3D models/Stanford/Retrieval",
// "<copy>/3D models/Stanford/RandomViews" and "<copy>/3D models/Mian" (Laser Scanner), with one
// "ConfigScene<N>.ini" per scene there (INI: [SCENE] path=..., [MODELS] number=..., model_<i>=...,
// model_<i>_groundtruth=..., values double-quoted, paths relative to <copy>), ground truths read
// as whitespace-separated 4x4 matrices, and a scene's noisy versions named "<stem>_<noise><ext>"
// next to the path listed in its config ("Scene3_0.1.ply"). Hence every element below is a
// pattern with those names as defaults in the YAML, not a hard-coded form.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/cloud/path_pattern.h"
#include "core/cloud/resolution.h"
#include "core/cloud/stanford.h"
#include "core/cloud/types.h"

namespace hribench::cloud {

// Format of the per-scene config files of a pattern layout.
enum class SceneConfigFormat {
  kTombariIni,  // the real benchmark's ConfigScene<N>.ini (ParseTombariSceneIni)
  kHribench,    // hribench's own format (ParseSceneConfig), paths relative to config_paths_base
};
const char* SceneConfigFormatName(SceneConfigFormat f);  // "tombari_ini", "hribench"
// Inverse of SceneConfigFormatName; throws hribench::Error listing the valid names.
SceneConfigFormat ParseSceneConfigFormat(const std::string& name);
std::vector<std::string> SceneConfigFormatNames();

// Pattern layout (way 2 at the top of this file). Patterns are relative to BenchmarkLayout::root;
// placeholders {model}, {scene}, {noise} (a decimal number: the noise sigma in mesh resolutions,
// as written in the file names), and in config_scene_file / config_model_file {dir}, {stem},
// {ext} of the path a scene config lists ("3D models/Stanford/RandomViews", "Scene3", ".ply").
// Either scene_configs is set (a scene's models and ground truths are those its config lists), or
// models + scenes + ground_truth are (a model is in a scene iff its ground-truth file exists).
struct BenchmarkPatterns {
  // Without scene configs:
  std::string models;        // model files, {model} = model name: "3D models/Stanford/{model}.ply"
  std::string scenes;        // scene files, {scene} required, {noise} optional:
                             // "3D models/Stanford/RandomViews/{scene}_{noise}.ply"
  std::string ground_truth;  // T_scene_model of {model} in {scene} ({noise} optional): a model
                             // is in a scene iff this file exists. "gt/{scene}_{model}.xf"
  // With scene configs:
  std::string scene_configs;  // config files: "3D models/Stanford/RandomViews/ConfigScene*.ini"
  SceneConfigFormat scene_config_format = SceneConfigFormat::kTombariIni;
  std::string config_paths_base;  // folder the paths inside configs are relative to ("" = root)
  // The file loaded for a scene / model a config lists. {noise} in config_scene_file makes one
  // scene per noise level found (or listed in noise_levels); the .xf files are shared by them.
  std::string config_scene_file = "{dir}/{stem}{ext}";
  std::string config_model_file = "{dir}/{stem}{ext}";
  // Both:
  std::vector<std::string> noise_levels;  // {noise} values to load, as written in the file
                                          // names ("0.1"); each must exist. Empty: all found
  double noise_mr = 0.0;     // noise level (mr) of scenes whose patterns have no {noise}: real
                             // sensor data (Laser Scanner, Space Time, Kinect) has no added noise
  std::string field_prefix;  // prepended to field names in messages, e.g. "dataset.layout."
  // Sensor position (scene units) that normals of clouds without faces are oriented towards
  // (issue 12): empty = the per-format rule (PCD VIEWPOINT, Stanford scan frame), else the
  // origin. Applies to every layout, also the hribench one (set through dataset.layout.viewpoint).
  std::vector<double> viewpoint;

  // Returns "" when valid, else "<prefix>FIELD: expected ..." (STYLE 3).
  std::string Check() const;
  std::string CheckViewpoint() const;  // the viewpoint field only (every layout mode)
};

// Stanford range-scan layout (core/cloud/stanford.h): one .conf with range images and their poses.
// Scan-vs-scan (no reconstruction): each scan, in .conf order, is the scene of the `partners`
// other scans that overlap it most (measured: InstanceOverlap of the model scan moved into the
// scene scan, radius overlap_radius_mr), if at least min_pair_overlap, skipping a pair already
// taken the other way round; one scene per pair ("<scene>~<model>"). Scan-vs-model (a
// reconstruction in the common frame is given): every scan is a scene with that one model.
struct StanfordLayout {
  std::string conf;            // .conf file, relative to BenchmarkLayout::root
  std::string reconstruction;  // optional model mesh/cloud in the .conf's common frame
  double min_pair_overlap = 0.3;
  int partners = 1;
  StanfordPoseConvention pose = StanfordPoseConvention::kTransposed;
};

// How a cloud's normals are oriented (issue 12), as the report names it.
enum class NormalOrientation {
  kFaces,            // like the mesh's area-weighted face normals (meshes keep their orientation)
  kFileNormals,      // like the normals the file carries (PLY nx/ny/nz, PCD normal_x..z)
  kPcdViewpoint,     // towards the VIEWPOINT of the PCD header
  kStanfordScan,     // towards the scanner of a Stanford range image (StanfordScanViewpoint)
  kLayoutViewpoint,  // towards dataset.layout.viewpoint
  kOrigin,           // towards the origin (a view in camera frame; the default for other clouds)
};
const char* NormalOrientationName(NormalOrientation o);  // "faces", "pcd_viewpoint", ...

// Where a dataset lives and how to check it. Filled from a dataset YAML in experiments/.
struct BenchmarkLayout {
  std::string name;                          // dataset name for messages ("random_views")
  std::string root;                          // dataset folder; all other paths are relative to it
  std::string index_file = "index.json";     // "" = do not look for an index
  std::string scene_config_dir = "configs";  // scanned (recursively) when there is no index
  std::string scene_config_ext = ".txt";
  // Pattern layout instead of index / scene configs (way 2 at the top of this file).
  bool use_patterns = false;
  BenchmarkPatterns patterns;
  // Stanford range-scan layout instead (core/cloud/stanford.h); patterns.viewpoint still applies.
  bool use_stanford = false;
  StanfordLayout stanford;
  std::vector<double> noise_levels_mr;  // load only scenes with these noise levels; empty = all
  size_t max_scenes = 0;                // 0 = all; else the first N (in index/sorted order)
  // Mesh resolution convention used for models and scenes (thesis 5.1.4: mean edge length).
  MeshResolutionMethod resolution_method = MeshResolutionMethod::kMeanEdgeLength;
  // Sanity checks (issue 3): T_scene_model rotation orthonormal and det +1 within this tolerance.
  double rigid_tolerance = 1e-4;
  // Overlap check: at least `min_overlap` of (up to 2000 evenly strided) model vertices, moved by
  // T_scene_model, must have a scene point within `overlap_radius_mr` model mesh resolutions
  // (plus 3 noise sigmas). 0 disables the check. 2.5D views see at most about half of a model.
  double min_overlap = 0.02;
  double overlap_radius_mr = 3.0;
  // Threads for loading scenes (<= 0: all cores); the result does not depend on it.
  int threads = 1;

  // Returns "" when valid, else a message naming the field and what was expected (STYLE 3).
  std::string Check() const;
};

// The layout's settable fields as an experiment exposes them (as dataset.layout.<name>): one
// definition of names, defaults, choices and docs for the experiments' schemas, which turn them
// into ParamSpecs (YAML stays in experiments/, STYLE 5). Fields: mode (hribench | patterns ->
// use_patterns), every BenchmarkPatterns field but field_prefix, resolution (resolution_method)
// and min_overlap.
struct BenchmarkLayoutField {
  enum class Kind { kText, kTextList, kReal, kRealList };
  std::string name;  // "scenes"
  Kind kind = Kind::kText;
  std::string default_text;                   // kText
  double default_real = 0, min = 0, max = 0;  // kReal: default and inclusive range (also each
                                              // element of kRealList, whose default is [])
  std::vector<std::string> choices;           // kText with a fixed set of values; empty = free text
  std::string doc;                            // meaning, placeholders, example
};
std::vector<BenchmarkLayoutField> BenchmarkLayoutFields();
// A field's value: `text` for kText, `list` for kTextList, `real` for kReal.
struct BenchmarkLayoutValue {
  std::string text;
  std::vector<std::string> list;
  double real = 0;
  std::vector<double> reals;  // kRealList
};
// Sets field `name` of `layout`; throws hribench::Error naming the field on an unknown name or
// an invalid choice. (Patterns themselves are checked by BenchmarkLayout::Check.)
void SetBenchmarkLayoutField(const std::string& name, const BenchmarkLayoutValue& value,
                             BenchmarkLayout* layout);

// One model of the dataset, loaded once and shared by the scenes that list it.
struct BenchmarkModel {
  std::string name;        // e.g. "bunny00"
  std::string path;        // absolute or root-relative path as resolved
  Mesh mesh;               // full model (vertices + faces; faces may be empty for point models)
  size_t dropped_nan = 0;  // NaN vertices removed on load
  double mesh_resolution = 0.0;  // with BenchmarkLayout::resolution_method, in model units
  // Normals of models without faces (scans used as models) are oriented towards `viewpoint`
  // (model frame); meshes by their faces.
  NormalOrientation normal_orientation = NormalOrientation::kFaces;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> normals;  // the file's normals (one per vertex) or empty
};

// A model's instance in a scene: p_scene = T_scene_model * p_model.
struct BenchmarkInstance {
  std::string model;     // BenchmarkModel::name
  int model_index = -1;  // index into BenchmarkDataset::models
  Rigid3d T_scene_model = Rigid3d::Identity();
  std::string xf_path;   // ground-truth file it came from
  double overlap = 0.0;  // fraction measured by the overlap check (0 if the check is disabled)
};

struct BenchmarkScene {
  std::string name;         // config file stem ("scene_003"); pattern layout: {scene}, or the
                            // stem of the scene path its config lists ("Scene3")
  std::string path;         // scene file
  std::string config_path;  // scene config it came from ("" for a pattern layout without configs)
  double noise_mr = 0.0;    // Gaussian noise sigma in model mesh resolutions (0.1, 0.3, 0.5...)
  PointCloud cloud;         // scene points (mesh vertices for mesh scenes), NaN-free
  std::vector<Eigen::Vector3i> faces;  // scene mesh faces if the file had any (2.5D meshes)
  size_t dropped_nan = 0;              // NaN points removed on load
  double mesh_resolution = 0.0;        // of the scene itself (faces -> edges, else NN distance)
  std::vector<BenchmarkInstance> instances;
  // Normals: by the faces when there are any, else like the file's normals (cloud.normals), else
  // towards `viewpoint` (scene frame), by the rule `normal_orientation` says
  // (BenchmarkPatterns::viewpoint, the PCD header, the scan frame). A scene config's `viewpoint`
  // line sets `viewpoint` whatever the rule (a mesh scene keeps kFaces; clouds cut out of it use
  // the viewpoint).
  NormalOrientation normal_orientation = NormalOrientation::kOrigin;
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
};

struct BenchmarkDataset {
  std::string name;
  std::string root;
  MeshResolutionMethod resolution_method = MeshResolutionMethod::kMeanEdgeLength;
  double mesh_resolution = 0.0;  // mean of the models' mesh resolutions (the benchmark's "mr")
  std::vector<BenchmarkModel> models;  // sorted by name
  std::vector<BenchmarkScene> scenes;  // index order (or sorted config paths); pattern layout:
                                       // by noise level, then natural order of the files

  // Index into `models` or -1.
  int FindModel(const std::string& name) const;
  // One line: "random_views: 6 models, 36 scenes, 123456 points, mr 0.0021 (mean_edge_length)";
  // says when models without faces used the nearest-neighbour distance instead.
  std::string Summary() const;
  // The resolution convention actually used: resolution_method, or "mean_nn_distance" when it
  // asked for edges and no model has faces, or "mixed" when only some have.
  std::string ResolutionUsed() const;
};

// A parsed scene config (format at the top of this file); paths as written (root-relative).
struct BenchmarkSceneConfig {
  struct Model {
    std::string name, file, xf;
  };
  std::string scene;
  double noise_mr = 0.0;
  std::optional<Eigen::Vector3f> viewpoint;  // the 'viewpoint' line, if any
  std::vector<Model> models;
};
// Parses a scene config; throws hribench::Error "LABEL:LINE: ..." on an unknown directive, a
// malformed line, a missing scene line or no model line.
BenchmarkSceneConfig ParseSceneConfig(std::string_view text, const std::string& label);

// Parses a per-scene config of the real benchmark (format inferred from code that reads it, see
// the top of this file and docs/datasets.md):
//   [SCENE]                                                (file names illustrative)
//   path="/3D models/Stanford/RandomViews/Scene3.ply"
//   [MODELS]
//   number="2"
//   model_0="/3D models/Stanford/bunny.ply"
//   model_0_groundtruth="/3D models/Stanford/RandomViews/GroundTruth/Scene3-bunny.xf"
//   model_1=...
// Sections and keys are case-insensitive, values may be double-quoted, ';' and '#' start comment
// lines, '=' or ':' separates key and value, unknown sections and keys are ignored (the real files
// may carry more). Paths: '\' becomes '/', leading and repeated separators are dropped (readers
// join them onto the dataset folder without a separator), so they are relative to the copy's root
// (BenchmarkPatterns::config_paths_base).
// Model names are the model files' stems. noise_mr is 0 (the INI does not carry it).
// Throws hribench::Error "LABEL:LINE: ..." on a malformed line, a missing [SCENE] path, a
// missing or non-positive number, a missing model_<i> / model_<i>_groundtruth for i < number.
BenchmarkSceneConfig ParseTombariSceneIni(std::string_view text, const std::string& label);

// Fraction of (up to `max_samples` evenly strided) model vertices that, moved by T_scene_model,
// have a scene point within `radius` (scene units): the overlap measure of the loader's check,
// shared with the generator so that every instance it lists passes it.
class KdTree;
double InstanceOverlap(const std::vector<Eigen::Vector3f>& model_vertices,
                       const Rigid3d& T_scene_model, const KdTree& scene_tree, float radius,
                       size_t max_samples = 2000);

// Loads and checks a dataset. Throws hribench::Error naming the file (and line/byte where it
// applies) on a missing file, a parse error, a non-rigid ground truth, an unknown model or a
// failed overlap check; for a pattern layout also naming the field (with patterns.field_prefix)
// on a pattern that matches nothing (with the folder where the search stopped), a listed noise
// level without scenes, two model files with one name, or a scene without any ground truth.
BenchmarkDataset LoadBenchmark(const BenchmarkLayout& layout);

// Normal orientation rule of a cloud (faces first, then the file's normals, then the file's
// viewpoint, then patterns.viewpoint, then the origin); used by every loader.
void OrientNormals(const BenchmarkPatterns& patterns, bool has_faces, bool has_file_normals,
                   const std::optional<Eigen::Vector3f>& file_viewpoint, NormalOrientation* rule,
                   Eigen::Vector3f* viewpoint);

namespace internal {
// The Stanford layout (stanford.cpp), called by LoadBenchmark after the common checks.
BenchmarkDataset LoadStanfordBenchmark(const BenchmarkLayout& layout);
}  // namespace internal

}  // namespace hribench::cloud
