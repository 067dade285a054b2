#include "core/synth/tombari.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/cloud/benchmark.h"
#include "core/cloud/kdtree.h"
#include "core/synth/preview.h"
#include "core/synth/surface_sample.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"

namespace hribench::synth {

namespace fs = std::filesystem;
using nlohmann::json;

const char* TombariDatasetName(TombariDataset d) {
  switch (d) {
    case TombariDataset::kRetrieval:
      return "retrieval";
    case TombariDataset::kRandomViews:
      return "random_views";
    case TombariDataset::kKinect:
      return "kinect";
  }
  return "?";
}

std::vector<std::string> TombariDatasetNames() { return {"retrieval", "random_views", "kinect"}; }

TombariDataset ParseTombariDataset(const std::string& name) {
  for (TombariDataset d :
       {TombariDataset::kRetrieval, TombariDataset::kRandomViews, TombariDataset::kKinect}) {
    if (name == TombariDatasetName(d)) return d;
  }
  throw Error(
      StrCat("Tombari dataset: expected one of retrieval, random_views, kinect, got '", name, "'"));
}

std::string TombariOptions::Check() const {
  if (model_paths.empty()) return "models: expected at least one mesh file";
  if (datasets.empty()) return "datasets: expected at least one of retrieval, random_views, kinect";
  if (!(model_diagonal > 0))
    return StrCat("model_diagonal: expected > 0 (m), got ", model_diagonal);
  if (random_views_supersample < 1 || random_views_supersample > 8)
    return StrCat("random_views.supersample: expected 1..8, got ", random_views_supersample);
  if (!(model_sample_spacing_mr >= 0 && model_sample_spacing_mr <= 10))
    return StrCat("model_sample_spacing_mr: expected 0 (mesh) or a value in (0, 10], got ",
                  model_sample_spacing_mr);
  if (max_model_vertices != 0 && max_model_vertices < 100) {
    return StrCat("max_model_vertices: expected 0 (keep) or >= 100, got ", max_model_vertices);
  }
  for (double n : noise_levels_mr) {
    if (!(n >= 0 && n <= 10)) return StrCat("noise_levels_mr: expected values in [0, 10], got ", n);
  }
  if (noise_levels_mr.empty()) return "noise_levels_mr: expected at least one level";
  if (retrieval_scenes_per_model < 1)
    return StrCat("retrieval_scenes_per_model: expected >= 1, got ", retrieval_scenes_per_model);
  if (random_views_scenes < 1)
    return StrCat("random_views_scenes: expected >= 1, got ", random_views_scenes);
  if (views_per_scene < 1) return StrCat("views_per_scene: expected >= 1, got ", views_per_scene);
  if (min_models_per_scene < 1 || max_models_per_scene < min_models_per_scene) {
    return StrCat("min_models_per_scene/max_models_per_scene: expected 1 <= min <= max, got ",
                  min_models_per_scene, ", ", max_models_per_scene);
  }
  if (!(placement_gap >= 0)) return StrCat("placement_gap: expected >= 0, got ", placement_gap);
  if (!(view_distance_min > 0 && view_distance_max >= view_distance_min)) {
    return StrCat("view_distance_min/max: expected 0 < min <= max, got ", view_distance_min, ", ",
                  view_distance_max);
  }
  if (!(triangulation_max_edge > 1))
    return StrCat("triangulation_max_edge: expected > 1, got ", triangulation_max_edge);
  if (min_visible_pixels < 1)
    return StrCat("min_visible_pixels: expected >= 1, got ", min_visible_pixels);
  if (!(min_listed_overlap >= 0 && min_listed_overlap <= 1)) {
    return StrCat("min_listed_overlap: expected [0, 1], got ", min_listed_overlap);
  }
  if (camera.width < 8 || camera.height < 8 || !(camera.fx > 0) || !(camera.fy > 0)) {
    return "camera: expected width, height >= 8 and fx, fy > 0";
  }
  if (previews < 0) return StrCat("previews: expected >= 0, got ", previews);
  const std::string k = kinect.Check();
  if (!k.empty()) return k;
  return "";
}

std::string TombariSummary::ToString() const {
  std::string s;
  for (const auto& d : datasets) {
    s += StrCat(d.name, ": ", d.scenes, " scenes, ", d.instances, " instances (",
                d.dropped_instances, " hidden ones not listed), ", d.points, " points, mr ",
                d.mesh_resolution, "\n");
  }
  s += StrCat(files.size(), " files in ", seconds, " s\n");
  return s;
}

Eigen::Matrix3d RandomRotation(Rng* rng) {
  Eigen::Quaterniond q(rng->Normal(), rng->Normal(), rng->Normal(), rng->Normal());
  if (q.norm() < 1e-12) q = Eigen::Quaterniond::Identity();
  return q.normalized().toRotationMatrix();
}

Rigid3d RandomLookAt(const Eigen::Vector3d& target, double distance, Rng* rng) {
  Eigen::Vector3d dir(rng->Normal(), rng->Normal(), rng->Normal());
  if (dir.norm() < 1e-9) dir = Eigen::Vector3d::UnitX();
  dir.normalize();
  const Eigen::Vector3d z = -dir;  // camera looks at the target
  Eigen::Vector3d a(rng->Normal(), rng->Normal(), rng->Normal());
  a -= a.dot(z) * z;
  if (a.norm() < 1e-6) a = z.unitOrthogonal();
  const Eigen::Vector3d y = a.normalized();
  const Eigen::Vector3d x = y.cross(z);
  Rigid3d T = Rigid3d::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = y;
  T.linear().col(2) = z;
  T.translation() = target + distance * dir;
  return T;
}

namespace {

double BoundingRadius(const Mesh& m) {
  double r = 0;
  for (const auto& v : m.vertices) r = std::max(r, static_cast<double>(v.norm()));
  return r;
}

}  // namespace

Placement PlaceModels(const std::vector<Mesh>& models, int count, double gap, Rng* rng) {
  HRIBENCH_CHECK(!models.empty() && count >= 1);
  count = std::min<int>(count, static_cast<int>(models.size()));
  std::vector<int> ids(models.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<int>(i);
  rng->Shuffle(ids);
  ids.resize(count);
  Placement p;
  std::vector<double> radius;
  std::vector<Eigen::Vector3d> centres;
  double rmax = 0;
  for (int id : ids) rmax = std::max(rmax, BoundingRadius(models[id]));
  double half = rmax * std::cbrt(static_cast<double>(count)) * 0.9;
  for (int id : ids) {
    const double r = BoundingRadius(models[id]);
    Eigen::Vector3d c;
    for (int tries = 0;; ++tries) {
      if (tries > 0 && tries % 100 == 0) half *= 1.1;
      c = Eigen::Vector3d(rng->Uniform(-half, half), rng->Uniform(-half, half),
                          rng->Uniform(-half, half));
      bool free = true;
      for (size_t j = 0; j < centres.size() && free; ++j)
        free = (c - centres[j]).norm() >= r + radius[j] + gap;
      if (free) break;
    }
    Rigid3d T = Rigid3d::Identity();
    T.linear() = RandomRotation(rng);
    T.translation() = c;
    p.models.push_back(id);
    p.T_world_model.push_back(T);
    centres.push_back(c);
    radius.push_back(r);
  }
  for (const auto& c : centres) p.centre += c / static_cast<double>(centres.size());
  for (size_t i = 0; i < centres.size(); ++i)
    p.radius = std::max(p.radius, (centres[i] - p.centre).norm() + radius[i]);
  return p;
}

std::vector<Mesh> LoadTombariModels(const TombariOptions& o,
                                    std::vector<MeshRepairSummary>* repairs) {
  std::vector<Mesh> models;
  if (repairs != nullptr) repairs->clear();
  std::set<std::string> names;
  for (const auto& path : o.model_paths) {
    cloud::MeshReadResult r = cloud::ReadMesh(path);
    Mesh m = std::move(r.mesh);
    m.name = fs::path(path).stem().string();
    if (!names.insert(m.name).second)
      throw Error(StrCat("models: two files named '", m.name, "' (", path, ")"));
    if (m.faces.empty())
      throw Error(StrCat(path, ": model has no faces; the generator needs meshes"));
    m.vertex_colors.clear();
    NormaliseMesh(&m, o.model_diagonal);
    const MeshRepairSummary rep = o.repair_models ? RepairMeshSurface(&m) : MeshRepairSummary{};
    if (repairs != nullptr) repairs->push_back(rep);
    DecimateMesh(&m, o.max_model_vertices);
    // Drop vertices no face uses (scan artefacts, decimation leftovers) so mr and sampling agree.
    std::vector<int> used(m.vertices.size(), -1);
    Mesh c;
    c.name = m.name;
    for (const auto& f : m.faces) {
      Eigen::Vector3i g;
      for (int k = 0; k < 3; ++k) {
        if (used[f[k]] < 0) {
          used[f[k]] = static_cast<int>(c.vertices.size());
          c.vertices.push_back(m.vertices[f[k]]);
        }
        g[k] = used[f[k]];
      }
      c.faces.push_back(g);
    }
    models.push_back(std::move(c));
  }
  return models;
}

namespace {

std::string NoiseDir(double n) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", n);
  return buf;
}

// Shortest %.Ng text that reads back to the same double (0.1 -> "0.1", not 0.10000000000000001).
std::string ShortestReal(double x) {
  char buf[64];
  for (int prec = 6; prec <= 17; ++prec) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

std::string SceneName(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "scene_%03d", i);
  return buf;
}

// Files written by one job, relative to the dataset folder, in the order written.
struct JobOutput {
  struct SceneRec {
    std::string name, config;
    double noise_mr = 0;
    int order_noise = 0;  // position of the noise level, for the index order
    int order_scene = 0;
    double sensor_sigma_mr = -1;  // kinect: sensor depth sigma at the view's mean depth, in mr
  };
  std::vector<SceneRec> scenes;
  std::vector<std::string> files;
  int instances = 0, dropped = 0;
  size_t points = 0;
};

class DatasetWriter {
 public:
  DatasetWriter(std::string root, std::string name)
      : root_(std::move(root)), name_(std::move(name)) {}
  std::string Abs(const std::string& rel) const { return (fs::path(root_) / name_ / rel).string(); }
  void Write(const std::string& rel, const std::string& bytes, JobOutput* out) const {
    if (rel == "index.json") {
      WriteFileAtomic(Abs(rel), bytes);
    } else {
      // Deferred durability: ~1000 small regenerable files; fsyncs dominated the run time. The
      // index files are written last with a full fsync.
      WriteFileAtomic(Abs(rel), bytes, Durability::kDeferred);
    }
    out->files.push_back(name_ + "/" + rel);
  }
  // One scene at one noise level: scene mesh, ground truths, config.
  void WriteScene(const std::string& scene, const std::string& noise_dir, double noise_mr,
                  const Mesh& mesh, const std::vector<std::pair<std::string, Rigid3d>>& instances,
                  cloud::PlyFormat format, int order_noise, int order_scene, JobOutput* out) const {
    const std::string scene_rel = StrCat("scenes/", noise_dir, "/", scene, ".ply");
    Write(scene_rel, cloud::FormatPly(mesh, {}, format), out);
    std::string cfg = StrCat(
        "# hribench Tombari-style scene config (core/cloud/benchmark.h)\nscene ", scene_rel, "\n");
    cfg += StrCat("noise_mr ", ShortestReal(noise_mr), "\n");
    for (const auto& [model, T] : instances) {
      const std::string xf = StrCat("gt/", noise_dir, "/", scene, "-", model, ".xf");
      Write(xf, cloud::FormatXf(T), out);
      cfg += StrCat("model ", model, " models/", model, ".ply ", xf, "\n");
    }
    const std::string cfg_rel = StrCat("configs/", noise_dir, "/", scene, ".txt");
    Write(cfg_rel, cfg, out);
    out->scenes.push_back({scene, cfg_rel, noise_mr, order_noise, order_scene});
    out->points += mesh.vertices.size();
  }

 private:
  std::string root_, name_;
};

// Merges job outputs (in job order) and writes index.json; returns the dataset summary.
TombariSummary::Dataset Finish(const DatasetWriter& w, const std::string& name,
                               const std::vector<JobOutput>& jobs, const std::vector<Mesh>& models,
                               const std::vector<double>& model_mr, double mr,
                               const TombariOptions& o, const std::string& noise_model,
                               const std::vector<double>& levels, JobOutput* models_out,
                               std::vector<std::string>* files) {
  TombariSummary::Dataset d;
  d.name = name;
  d.mesh_resolution = mr;
  std::vector<JobOutput::SceneRec> scenes;
  for (const auto& j : jobs) {
    scenes.insert(scenes.end(), j.scenes.begin(), j.scenes.end());
    files->insert(files->end(), j.files.begin(), j.files.end());
    d.instances += j.instances;
    d.dropped_instances += j.dropped;
    d.points += j.points;
  }
  files->insert(files->end(), models_out->files.begin(), models_out->files.end());
  std::stable_sort(scenes.begin(), scenes.end(), [](const auto& a, const auto& b) {
    return std::make_pair(a.order_noise, a.order_scene) <
           std::make_pair(b.order_noise, b.order_scene);
  });
  d.scenes = static_cast<int>(scenes.size());
  json idx;
  idx["format"] = "hribench-tombari-1";
  idx["dataset"] = name;
  idx["noise_model"] = noise_model;
  idx["mesh_resolution_method"] = cloud::MeshResolutionMethodName(o.resolution_method);
  idx["mesh_resolution"] = mr;
  idx["noise_levels_mr"] = levels;
  idx["seed"] = o.seed;
  idx["units"] = "m";
  json jm = json::array();
  for (size_t i = 0; i < models.size(); ++i) {
    jm.push_back({{"name", models[i].name},
                  {"file", "models/" + models[i].name + ".ply"},
                  {"mesh_resolution", model_mr[i]},
                  {"vertices", models[i].vertices.size()},
                  {"faces", models[i].faces.size()}});
  }
  idx["models"] = jm;
  json js = json::array();
  for (const auto& s : scenes) {
    json e = {{"name", s.name}, {"noise_mr", s.noise_mr}, {"config", s.config}};
    if (s.sensor_sigma_mr >= 0) e["sensor_sigma_mr"] = s.sensor_sigma_mr;
    js.push_back(e);
  }
  idx["scenes"] = js;
  JobOutput tmp;
  w.Write("index.json", idx.dump(1) + "\n", &tmp);
  files->insert(files->end(), tmp.files.begin(), tmp.files.end());
  return d;
}

void WriteModels(const DatasetWriter& w, const std::vector<Mesh>& models, cloud::PlyFormat format,
                 JobOutput* out,
                 const std::vector<std::vector<Eigen::Vector3f>>* normals = nullptr) {
  for (size_t i = 0; i < models.size(); ++i)
    w.Write("models/" + models[i].name + ".ply",
            cloud::FormatPly(models[i], normals ? (*normals)[i] : std::vector<Eigen::Vector3f>{},
                             format),
            out);
}

}  // namespace

// The camera at k x its resolution with the same field of view (pixel centres at (u + 0.5) / k).
static PinholeCamera ScaledCamera(const PinholeCamera& c, int k) {
  if (k <= 1) return c;
  PinholeCamera s = c;
  s.width = c.width * k;
  s.height = c.height * k;
  s.fx = c.fx * k;
  s.fy = c.fy * k;
  s.cx = (c.cx + 0.5) * k - 0.5;
  s.cy = (c.cy + 0.5) * k - 0.5;
  return s;
}

TombariSummary GenerateTombari(const TombariOptions& o, const std::string& out_root) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string err = o.Check();
  if (!err.empty()) throw Error(StrCat("tombari generator: ", err));
  std::vector<MeshRepairSummary> repairs;
  const std::vector<Mesh> models = LoadTombariModels(o, &repairs);
  std::vector<double> model_mr;
  double mr = 0;
  for (const auto& m : models) {
    model_mr.push_back(cloud::MeshResolution(m, o.resolution_method));
    mr += model_mr.back() / static_cast<double>(models.size());
  }
  TombariSummary summary;
  for (const auto& m : models) summary.models.push_back(m.name);
  MakeDirs(out_root);
  const bool want_rv =
      std::count(o.datasets.begin(), o.datasets.end(), TombariDataset::kRandomViews) > 0;
  const bool want_kin =
      std::count(o.datasets.begin(), o.datasets.end(), TombariDataset::kKinect) > 0;
  const bool want_ret =
      std::count(o.datasets.begin(), o.datasets.end(), TombariDataset::kRetrieval) > 0;
  std::vector<std::string> files;

  if (want_ret) {
    DatasetWriter w(out_root, "retrieval");
    JobOutput mo;
    WriteModels(w, models, o.scene_format, &mo);
    const int per = o.retrieval_scenes_per_model;
    const size_t njobs = models.size() * per;
    std::vector<JobOutput> jobs(njobs);
    const uint64_t base = DeriveSeed(o.seed, "retrieval");
    ParallelFor(njobs, o.threads, [&](size_t j) {
      const int mi = static_cast<int>(j) / per;
      Rng rng(DeriveSeed(base, j));
      Rigid3d T = Rigid3d::Identity();
      T.linear() = RandomRotation(&rng);
      const double s = o.model_diagonal;
      T.translation() = Eigen::Vector3d(rng.Uniform(-s, s), rng.Uniform(-s, s), rng.Uniform(-s, s));
      Mesh clean = models[mi];
      for (auto& v : clean.vertices) v = (T * v.cast<double>()).cast<float>();
      for (size_t l = 0; l < o.noise_levels_mr.size(); ++l) {
        Mesh scene = clean;
        Rng nrng(DeriveSeed(DeriveSeed(base, j), 1000 + l));
        AddGaussianNoise(&scene.vertices, o.noise_levels_mr[l] * model_mr[mi], &nrng);
        scene.name = SceneName(static_cast<int>(j));
        w.WriteScene(scene.name, NoiseDir(o.noise_levels_mr[l]), o.noise_levels_mr[l], scene,
                     {{models[mi].name, T}}, o.scene_format, static_cast<int>(l),
                     static_cast<int>(j), &jobs[j]);
        ++jobs[j].instances;
      }
    });
    summary.datasets.push_back(Finish(w, "retrieval", jobs, models, model_mr, mr, o, "gaussian",
                                      o.noise_levels_mr, &mo, &files));
  }

  if (want_rv || want_kin) {
    DatasetWriter wrv(out_root, "random_views"), wkin(out_root, "kinect");
    JobOutput mo_rv, mo_kin;
    // The model files of the view datasets: the meshes, or even samples of their surfaces (then
    // `vmodels` hold the samples as vertices without faces, and the mr is theirs).
    std::vector<Mesh> vmodels = models;
    std::vector<std::vector<Eigen::Vector3f>> vnormals;
    std::vector<double> vmodel_mr = model_mr;
    double vmr = mr;
    TombariOptions vo = o;
    if (o.model_sample_spacing_mr > 0) {
      vnormals.resize(models.size());
      vmr = 0;
      ParallelFor(models.size(), o.threads, [&](size_t i) {
        Rng srng(DeriveSeed(DeriveSeed(o.seed, "model_samples"), models[i].name));
        SurfaceSample smp =
            SampleSurfacePoissonDisk(models[i], o.model_sample_spacing_mr * model_mr[i], &srng);
        vmodels[i].vertices = std::move(smp.points);
        vmodels[i].faces.clear();
        vnormals[i] = std::move(smp.normals);
        vmodel_mr[i] = cloud::MeanNearestNeighbourDistance(vmodels[i].vertices);
      });
      for (double m : vmodel_mr) vmr += m / static_cast<double>(models.size());
      vo.resolution_method = cloud::MeshResolutionMethod::kMeanNearestNeighbour;
    }
    const auto* vn = vnormals.empty() ? nullptr : &vnormals;
    if (want_rv) WriteModels(wrv, vmodels, o.scene_format, &mo_rv, vn);
    if (want_kin) WriteModels(wkin, vmodels, o.scene_format, &mo_kin, vn);
    const size_t njobs = static_cast<size_t>(o.random_views_scenes);
    std::vector<JobOutput> jobs_rv(njobs), jobs_kin(njobs);
    std::vector<std::vector<std::pair<std::string, std::string>>> previews(njobs);  // (rel, png)
    const uint64_t base = DeriveSeed(o.seed, "random_views");
    const double tan_half = std::min(o.camera.cx / o.camera.fx, o.camera.cy / o.camera.fy);
    ParallelFor(njobs, o.threads, [&](size_t j) {
      Rng rng(DeriveSeed(base, j));
      const int k =
          static_cast<int>(rng.UniformInt(o.min_models_per_scene, o.max_models_per_scene));
      const Placement pl = PlaceModels(models, k, o.placement_gap, &rng);
      RayCaster rc;
      for (size_t i = 0; i < pl.models.size(); ++i) {
        Mesh m = models[pl.models[i]];
        for (auto& v : m.vertices) v = (pl.T_world_model[i] * v.cast<double>()).cast<float>();
        rc.AddMesh(m);
      }
      rc.Commit();
      for (int v = 0; v < o.views_per_scene; ++v) {
        const int view_index = static_cast<int>(j) * o.views_per_scene + v;
        Rng vr(DeriveSeed(DeriveSeed(base, j), 100 + v));
        // The whole placement in view, and its nearest point beyond the Kinect's minimum range.
        const double dist =
            std::max({vr.Uniform(o.view_distance_min, o.view_distance_max),
                      1.05 * pl.radius / tan_half, pl.radius + o.kinect.min_range + 0.1});
        const Rigid3d T_world_camera = RandomLookAt(pl.centre, dist, &vr);
        const Rigid3d T_camera_world = T_world_camera.inverse();
        const ViewBuffers view = rc.Render(o.camera, T_world_camera, 1);
        // Random Views at random_views_supersample x the camera's resolution (same field of view).
        const PinholeCamera rv_cam = ScaledCamera(o.camera, o.random_views_supersample);
        const ViewBuffers rv_view = o.random_views_supersample > 1 && want_rv
                                        ? rc.Render(rv_cam, T_world_camera, 1)
                                        : ViewBuffers{};
        const ViewBuffers& rview = o.random_views_supersample > 1 ? rv_view : view;
        const std::string scene = SceneName(view_index);
        // Lists the instances that are visible enough; same list at every noise level.
        const auto list = [&](const ViewBuffers& vb, int pixel_factor, const Mesh& scene_mesh,
                              const std::vector<int>& pix, JobOutput* out) {
          std::vector<int> pixels(pl.models.size(), 0);
          for (int p : pix) {
            if (vb.geom_id[p] >= 0) ++pixels[vb.geom_id[p]];
          }
          cloud::KdTree tree(scene_mesh.vertices);
          std::vector<std::pair<std::string, Rigid3d>> inst;
          for (size_t i = 0; i < pl.models.size(); ++i) {
            const int mi = pl.models[i];
            const Rigid3d T = T_camera_world * pl.T_world_model[i];
            const double ov = pixels[i] >= o.min_visible_pixels * pixel_factor
                                  ? cloud::InstanceOverlap(vmodels[mi].vertices, T, tree,
                                                           static_cast<float>(3.0 * vmodel_mr[mi]))
                                  : 0.0;
            if (ov >= o.min_listed_overlap) {
              inst.emplace_back(models[mi].name, T);
            } else {
              ++out->dropped;
            }
          }
          return inst;
        };
        if (want_rv) {
          const auto grid = BackProject(rview.depth, rv_cam);
          std::vector<int> pix;
          const Mesh clean = TriangulateRangeImage(grid, rv_cam.width, rv_cam.height, rv_cam,
                                                   o.triangulation_max_edge, &pix);
          const int k = o.random_views_supersample;
          const auto inst = list(rview, k * k, clean, pix, &jobs_rv[j]);
          for (size_t l = 0; l < o.noise_levels_mr.size(); ++l) {
            Mesh noisy = clean;
            Rng nrng(DeriveSeed(DeriveSeed(DeriveSeed(base, j), 100 + v), 1000 + l));
            AddGaussianNoise(&noisy.vertices, o.noise_levels_mr[l] * vmr, &nrng);
            wrv.WriteScene(scene, NoiseDir(o.noise_levels_mr[l]), o.noise_levels_mr[l], noisy, inst,
                           o.scene_format, static_cast<int>(l), view_index, &jobs_rv[j]);
            jobs_rv[j].instances += static_cast<int>(inst.size());
          }
          if (view_index < o.previews) {
            previews[j].emplace_back(StrCat("random_views/previews/", scene, ".png"),
                                     EncodeDepthPreviewPng(rview.depth, rview.width, rview.height));
          }
        }
        if (want_kin) {
          Rng krng(DeriveSeed(DeriveSeed(DeriveSeed(base, j), 100 + v), "kinect"));
          const std::vector<float> depth =
              ApplyKinectProfile(view, o.camera, T_world_camera, o.kinect, &krng);
          const auto grid = BackProject(depth, o.camera);
          std::vector<int> pix;
          const Mesh scan = TriangulateRangeImage(grid, o.camera.width, o.camera.height, o.camera,
                                                  o.triangulation_max_edge, &pix);
          // The sensor's noise is recorded as noise_mr 0 (one level, as in tombari.h); its size at
          // this view (sigma_z at the mean depth, in mr) goes into the index as sensor_sigma_mr.
          double zsum = 0;
          for (const auto& p : scan.vertices) zsum += p.z();
          const double zmean = scan.vertices.empty() ? 0.0 : zsum / scan.vertices.size();
          const auto inst = list(view, 1, scan, pix, &jobs_kin[j]);
          wkin.WriteScene(scene, "kinect", 0.0, scan, inst, o.scene_format, 0, view_index,
                          &jobs_kin[j]);
          jobs_kin[j].scenes.back().sensor_sigma_mr = o.kinect.sigma_coeff * zmean * zmean / vmr;
          jobs_kin[j].instances += static_cast<int>(inst.size());
          if (view_index < o.previews) {
            previews[j].emplace_back(StrCat("kinect/previews/", scene, ".png"),
                                     EncodeDepthPreviewPng(depth, view.width, view.height));
          }
        }
      }
    });
    for (auto& pv : previews) {
      for (auto& [rel, png] : pv) {
        WriteFileAtomic((fs::path(out_root) / rel).string(), png, Durability::kDeferred);
        files.push_back(rel);
      }
    }
    if (want_rv) {
      summary.datasets.push_back(Finish(wrv, "random_views", jobs_rv, vmodels, vmodel_mr, vmr, vo,
                                        "gaussian", o.noise_levels_mr, &mo_rv, &files));
    }
    if (want_kin) {
      summary.datasets.push_back(Finish(wkin, "kinect", jobs_kin, vmodels, vmodel_mr, vmr, vo,
                                        "kinect", {0.0}, &mo_kin, &files));
    }
  }

  json top;
  top["format"] = "hribench-tombari-1";
  top["seed"] = o.seed;
  json ds = json::array();
  for (const auto& d : summary.datasets) {
    ds.push_back({{"name", d.name},
                  {"index", d.name + "/index.json"},
                  {"scenes", d.scenes},
                  {"instances", d.instances},
                  {"points", d.points},
                  {"mesh_resolution", d.mesh_resolution}});
  }
  top["datasets"] = ds;
  top["models"] = summary.models;
  if (o.repair_models) {
    json rep;
    for (size_t i = 0; i < models.size(); ++i) {
      const MeshRepairSummary& r = repairs[i];
      rep[models[i].name] = {{"flipped_faces", r.flipped_faces},
                             {"boundary_edges", r.boundary_edges},
                             {"non_manifold_edges", r.non_manifold_edges},
                             {"holes_closed", r.holes_closed},
                             {"holes_left_open", r.holes_left_open},
                             {"added_vertices", r.added_vertices},
                             {"added_faces", r.added_faces},
                             {"closed_components", r.closed_components},
                             {"components", r.components}};
    }
    top["model_repair"] = rep;
  }
  top["options"] = {
      {"model_diagonal", o.model_diagonal},
      {"max_model_vertices", o.max_model_vertices},
      {"repair_models", o.repair_models},
      {"model_sample_spacing_mr", o.model_sample_spacing_mr},
      {"random_views_supersample", o.random_views_supersample},
      {"noise_levels_mr", o.noise_levels_mr},
      {"retrieval_scenes_per_model", o.retrieval_scenes_per_model},
      {"random_views_scenes", o.random_views_scenes},
      {"views_per_scene", o.views_per_scene},
      {"min_models_per_scene", o.min_models_per_scene},
      {"max_models_per_scene", o.max_models_per_scene},
      {"resolution_method", cloud::MeshResolutionMethodName(o.resolution_method)},
      {"scene_format", cloud::PlyFormatName(o.scene_format)},
      {"camera",
       {o.camera.width, o.camera.height, o.camera.fx, o.camera.fy, o.camera.cx, o.camera.cy}}};
  WriteFileAtomic((fs::path(out_root) / "datasets.json").string(), top.dump(1) + "\n");
  files.push_back("datasets.json");
  std::sort(files.begin(), files.end());
  summary.files = std::move(files);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace hribench::synth
