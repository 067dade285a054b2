#include "core/synth/tabletop_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/cloud/benchmark.h"
#include "core/cloud/kdtree.h"
#include "core/synth/tombari.h"
#include "core/synth/vlp16.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"

namespace hribench::synth {

namespace fs = std::filesystem;
using Eigen::Vector3d;
using Eigen::Vector3f;
using nlohmann::json;

std::string TabletopScenesOptions::Check() const {
  if (model_paths.empty()) return "models: expected at least one mesh file";
  if (!(model_diagonal > 0))
    return StrCat("model_diagonal: expected > 0 (m), got ", model_diagonal);
  if (scenes < 1) return StrCat("scenes: expected >= 1, got ", scenes);
  if (min_models < 1 || max_models < min_models)
    return StrCat("min_models/max_models: expected 1 <= min <= max, got ", min_models, ", ",
                  max_models);
  if (max_distractors < 0) return StrCat("max_distractors: expected >= 0, got ", max_distractors);
  if (!(table_height > 0.1 && table_height < 2.0))
    return StrCat("table_height: expected (0.1, 2) m, got ", table_height);
  if (!(table_width > 2 * table_margin && table_depth > 2 * table_margin))
    return "table_width/table_depth: expected more than twice table_margin";
  if (!(table_thickness > 0)) return "table_thickness: expected > 0";
  if (!(object_gap >= 0)) return StrCat("object_gap: expected >= 0, got ", object_gap);
  if (!(camera_height_min > table_height && camera_height_max >= camera_height_min))
    return "camera_height_min/max: expected table_height < min <= max";
  if (!(camera_distance_min > 0 && camera_distance_max >= camera_distance_min))
    return "camera_distance_min/max: expected 0 < min <= max";
  if (!(camera_yaw_max_deg >= 0 && camera_yaw_max_deg <= 80))
    return StrCat("camera_yaw_max_deg: expected [0, 80], got ", camera_yaw_max_deg);
  if (!(triangulation_max_edge > 1)) return "triangulation_max_edge: expected > 1";
  if (min_visible_pixels < 1) return "min_visible_pixels: expected >= 1";
  if (!(min_listed_overlap >= 0 && min_listed_overlap <= 1))
    return "min_listed_overlap: expected [0, 1]";
  if (camera.width < 8 || camera.height < 8 || !(camera.fx > 0) || !(camera.fy > 0))
    return "camera: expected width, height >= 8 and fx, fy > 0";
  return kinect.Check();
}

std::string TabletopScenesSummary::ToString() const {
  return StrCat("tabletop: ", scenes, " scenes, ", instances, " instances (", dropped_instances,
                " hidden ones not listed), ", distractors, " distractors, ", points, " points, mr ",
                mesh_resolution, "\n", files.size(), " files\n");
}

Eigen::Matrix3d RestingRotation(const Mesh& mesh) {
  // Rotations turning +z, -z, +x, -x, +y, -y of the mesh up (to world +z).
  const Eigen::AngleAxisd cand[6] = {Eigen::AngleAxisd(0, Vector3d::UnitX()),
                                     Eigen::AngleAxisd(M_PI, Vector3d::UnitX()),
                                     Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitY()),
                                     Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()),
                                     Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX()),
                                     Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitX())};
  Vector3d centroid = Vector3d::Zero();
  for (const auto& v : mesh.vertices) centroid += v.cast<double>();
  centroid /= static_cast<double>(std::max<size_t>(1, mesh.vertices.size()));
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double best_h = std::numeric_limits<double>::infinity();
  for (const auto& aa : cand) {
    const Eigen::Matrix3d R = aa.toRotationMatrix();
    double zmin = std::numeric_limits<double>::infinity();
    for (const auto& v : mesh.vertices) zmin = std::min(zmin, (R * v.cast<double>()).z());
    const double h = (R * centroid).z() - zmin;
    if (h < best_h - 1e-9) best_h = h, best = R;
  }
  return best;
}

namespace {

std::string SceneName(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "scene_%03d", i);
  return buf;
}

Mesh Transformed(const Mesh& m, const Rigid3d& T) {
  Mesh o = m;
  for (auto& v : o.vertices) v = (T * v.cast<double>()).cast<float>();
  return o;
}

// The static furniture: table top, four legs, floor, optional wall.
std::vector<Mesh> Furniture(const TabletopScenesOptions& o) {
  const float w = static_cast<float>(o.table_width / 2), d = static_cast<float>(o.table_depth / 2);
  const float h = static_cast<float>(o.table_height), t = static_cast<float>(o.table_thickness);
  std::vector<Mesh> f;
  f.push_back(MakeBox({-w, -d, h - t}, {w, d, h}));
  const float l = 0.03f, in = 0.05f;
  for (int i = 0; i < 4; ++i) {
    const float x = (i & 1) ? w - in - l : -w + in, y = (i & 2) ? d - in - l : -d + in;
    f.push_back(MakeBox({x, y, 0.f}, {x + l, y + l, h - t}));
  }
  f.push_back(MakeBox({-4.f, -4.f, -0.02f}, {4.f, 4.f, 0.f}));
  if (o.wall) {
    const float y = d + static_cast<float>(o.wall_distance);
    f.push_back(MakeBox({-4.f, y, 0.f}, {4.f, y + 0.1f, 2.5f}));
  }
  return f;
}

// A procedural distractor standing at the origin (z from 0 up): a box or a cylinder.
Mesh Distractor(Rng* rng) {
  if (rng->Uniform() < 0.5) {
    const float a = static_cast<float>(rng->Uniform(0.03, 0.06));
    const float b = static_cast<float>(rng->Uniform(0.03, 0.06));
    const float c = static_cast<float>(rng->Uniform(0.06, 0.15));
    return MakeBox({-a, -b, 0.f}, {a, b, c});
  }
  return MakeCylinder(static_cast<float>(rng->Uniform(0.025, 0.05)),
                      static_cast<float>(rng->Uniform(0.08, 0.2)), 24);
}

// One object on the table: its mesh in the world and T_world_object.
struct Placed {
  int model = -1;  // index into the models; -1: a distractor
  Mesh mesh;
  Rigid3d T = Rigid3d::Identity();
};

// Places `base` (object frame) upright by R, at a random yaw and free spot of the table top.
// Returns false after 200 tries without a free spot.
bool PlaceOnTable(const Mesh& base, const Eigen::Matrix3d& R, const TabletopScenesOptions& o,
                  std::vector<std::pair<Eigen::Vector2d, double>>* footprints, Rng* rng,
                  Rigid3d* T_out) {
  const double yaw = rng->Uniform(-M_PI, M_PI);
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(yaw, Vector3d::UnitZ()).toRotationMatrix() * R;
  double zmin = std::numeric_limits<double>::infinity(), rad = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : base.vertices) {
    const Vector3d p = Ry * v.cast<double>();
    zmin = std::min(zmin, p.z());
    c += p.head<2>() / static_cast<double>(base.vertices.size());
  }
  for (const auto& v : base.vertices)
    rad = std::max(rad, ((Ry * v.cast<double>()).head<2>() - c).norm());
  const double hx = o.table_width / 2 - o.table_margin, hy = o.table_depth / 2 - o.table_margin;
  for (int tries = 0; tries < 200; ++tries) {
    const Eigen::Vector2d at(rng->Uniform(-hx, hx), rng->Uniform(-hy, hy));
    bool free = true;
    for (const auto& [q, r] : *footprints) free = free && (at - q).norm() >= rad + r + o.object_gap;
    if (!free) continue;
    footprints->emplace_back(at, rad);
    Rigid3d T = Rigid3d::Identity();
    T.linear() = Ry;
    T.translation() = Vector3d(at.x() - c.x(), at.y() - c.y(), o.table_height + 1e-3 - zmin);
    *T_out = T;
    return true;
  }
  return false;
}

// The camera in front of the table looking at `target`, upright (x right, y down, z forward).
Rigid3d CameraPose(const Vector3d& target, const TabletopScenesOptions& o, Rng* rng) {
  const double yaw = rng->Uniform(-o.camera_yaw_max_deg, o.camera_yaw_max_deg) * M_PI / 180.0;
  const double dist = rng->Uniform(o.camera_distance_min, o.camera_distance_max);
  const double height = rng->Uniform(o.camera_height_min, o.camera_height_max);
  const Vector3d eye(target.x() + dist * std::sin(yaw), target.y() - dist * std::cos(yaw), height);
  const Vector3d z = (target - eye).normalized();
  const Vector3d x = z.cross(Vector3d::UnitZ()).normalized();
  const Vector3d y = z.cross(x);
  Rigid3d T = Rigid3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

struct SceneOut {
  std::vector<std::pair<std::string, std::string>> files;  // (relative path, bytes)
  json index_entry;
  int instances = 0, dropped = 0, distractors = 0;
  size_t points = 0;
};

SceneOut MakeScene(int j, const std::vector<Mesh>& models, const std::vector<double>& model_mr,
                   const std::vector<Eigen::Matrix3d>& resting, const TabletopScenesOptions& o) {
  Rng rng(DeriveSeed(DeriveSeed(o.seed, "tabletop"), static_cast<uint64_t>(j)));
  SceneOut out;
  std::vector<int> ids(models.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  rng.Shuffle(ids);
  const int k = std::min<int>(static_cast<int>(rng.UniformInt(o.min_models, o.max_models)),
                              static_cast<int>(ids.size()));
  const int nd = static_cast<int>(rng.UniformInt(0, o.max_distractors));
  std::vector<std::pair<Eigen::Vector2d, double>> footprints;
  std::vector<Placed> placed;
  for (int i = 0; i < k + nd; ++i) {
    Placed p;
    const Mesh base = i < k ? models[ids[i]] : Distractor(&rng);
    const Eigen::Matrix3d R = i < k ? resting[ids[i]] : Eigen::Matrix3d::Identity();
    if (!PlaceOnTable(base, R, o, &footprints, &rng, &p.T)) continue;
    p.model = i < k ? ids[i] : -1;
    p.mesh = Transformed(base, p.T);
    out.distractors += p.model < 0;
    placed.push_back(std::move(p));
  }
  Vector3d target = Vector3d::Zero();
  int nm = 0;
  for (const auto& p : placed)
    if (p.model >= 0) target += p.T.translation(), ++nm;
  target = nm ? Vector3d(target / nm) : Vector3d(0, 0, o.table_height);
  target.z() = o.table_height + 0.05;
  const Rigid3d T_world_camera = CameraPose(target, o, &rng);
  RayCaster rc;
  for (const auto& p : placed) rc.AddMesh(p.mesh);  // geometry ids 0.. = placed objects
  for (const auto& f : Furniture(o)) rc.AddMesh(f);
  rc.Commit();
  const ViewBuffers view = rc.Render(o.camera, T_world_camera, 1);
  const std::vector<float> depth =
      ApplyKinectProfile(view, o.camera, T_world_camera, o.kinect, &rng);
  std::vector<int> pix;
  Mesh scan = TriangulateRangeImage(BackProject(depth, o.camera), o.camera.width, o.camera.height,
                                    o.camera, o.triangulation_max_edge, &pix);
  for (auto& v : scan.vertices) v = (T_world_camera * v.cast<double>()).cast<float>();
  std::vector<int> pixels(placed.size(), 0);
  for (int p : pix)
    if (view.geom_id[p] >= 0 && view.geom_id[p] < static_cast<int>(placed.size()))
      ++pixels[view.geom_id[p]];
  const std::string scene = SceneName(j);
  const std::string scene_rel = StrCat("scenes/kinect/", scene, ".ply");
  out.files.emplace_back(scene_rel, cloud::FormatPly(scan, {}, o.scene_format));
  const Vector3d eye = T_world_camera.translation();
  char vp[128];
  std::snprintf(vp, sizeof vp, "viewpoint %.9g %.9g %.9g\n", eye.x(), eye.y(), eye.z());
  std::string cfg = StrCat("# hribench tabletop scene config (core/cloud/benchmark.h)\nscene ",
                           scene_rel, "\nnoise_mr 0\n", vp);
  const cloud::KdTree tree(scan.vertices);
  for (size_t i = 0; i < placed.size(); ++i) {
    const int mi = placed[i].model;
    if (mi < 0) continue;
    const double ov = pixels[i] >= o.min_visible_pixels
                          ? cloud::InstanceOverlap(models[mi].vertices, placed[i].T, tree,
                                                   static_cast<float>(3.0 * model_mr[mi]))
                          : 0.0;
    if (ov < o.min_listed_overlap) {
      ++out.dropped;
      continue;
    }
    const std::string xf = StrCat("gt/kinect/", scene, "-", models[mi].name, ".xf");
    out.files.emplace_back(xf, cloud::FormatXf(placed[i].T));
    cfg += StrCat("model ", models[mi].name, " models/", models[mi].name, ".ply ", xf, "\n");
    ++out.instances;
  }
  const std::string cfg_rel = StrCat("configs/kinect/", scene, ".txt");
  out.files.emplace_back(cfg_rel, cfg);
  out.points = scan.vertices.size();
  json cam = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) cam.push_back(T_world_camera.matrix()(r, c));
  out.index_entry = {{"name", scene},
                     {"noise_mr", 0.0},
                     {"config", cfg_rel},
                     {"T_scene_camera", cam},
                     {"distractors", out.distractors}};
  return out;
}

}  // namespace

TabletopScenesSummary GenerateTabletopScenes(const TabletopScenesOptions& o,
                                             const std::string& out_dir) {
  const std::string err = o.Check();
  if (!err.empty()) throw Error(StrCat("tabletop generator: ", err));
  TombariOptions to;
  to.model_paths = o.model_paths;
  to.model_diagonal = o.model_diagonal;
  to.max_model_vertices = o.max_model_vertices;
  const std::vector<Mesh> models = LoadTombariModels(to);
  std::vector<double> model_mr;
  std::vector<Eigen::Matrix3d> resting;
  double mr = 0;
  for (const auto& m : models) {
    model_mr.push_back(cloud::MeshResolution(m, o.resolution_method));
    mr += model_mr.back() / static_cast<double>(models.size());
    resting.push_back(RestingRotation(m));
  }
  std::vector<SceneOut> scenes(static_cast<size_t>(o.scenes));
  ParallelFor(scenes.size(), o.threads, [&](size_t j) {
    scenes[j] = MakeScene(static_cast<int>(j), models, model_mr, resting, o);
  });
  MakeDirs(out_dir);
  TabletopScenesSummary s;
  const auto write = [&](const std::string& rel, const std::string& bytes) {
    WriteFileAtomic((fs::path(out_dir) / rel).string(), bytes, Durability::kDeferred);
    s.files.push_back(rel);
  };
  json jm = json::array();
  for (size_t i = 0; i < models.size(); ++i) {
    write("models/" + models[i].name + ".ply", cloud::FormatPly(models[i], {}, o.scene_format));
    jm.push_back({{"name", models[i].name},
                  {"file", "models/" + models[i].name + ".ply"},
                  {"mesh_resolution", model_mr[i]},
                  {"vertices", models[i].vertices.size()},
                  {"faces", models[i].faces.size()}});
  }
  json js = json::array();
  for (const auto& sc : scenes) {
    for (const auto& [rel, bytes] : sc.files) write(rel, bytes);
    js.push_back(sc.index_entry);
    s.instances += sc.instances;
    s.dropped_instances += sc.dropped;
    s.distractors += sc.distractors;
    s.points += sc.points;
  }
  s.scenes = static_cast<int>(scenes.size());
  s.mesh_resolution = mr;
  json idx;
  idx["format"] = "hribench-tombari-1";
  idx["dataset"] = "tabletop";
  idx["noise_model"] = "kinect";
  idx["mesh_resolution_method"] = cloud::MeshResolutionMethodName(o.resolution_method);
  idx["mesh_resolution"] = mr;
  idx["noise_levels_mr"] = {0.0};
  idx["seed"] = o.seed;
  idx["units"] = "m";
  idx["frame"] = "base: z up, floor at z = 0, table centred on the origin";
  idx["up"] = {0.0, 0.0, 1.0};
  idx["table_height"] = o.table_height;
  idx["models"] = jm;
  idx["scenes"] = js;
  WriteFileAtomic((fs::path(out_dir) / "index.json").string(), idx.dump(1) + "\n");
  s.files.push_back("index.json");
  std::sort(s.files.begin(), s.files.end());
  return s;
}

}  // namespace hribench::synth
