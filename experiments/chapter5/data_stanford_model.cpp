// `hribench data stanford-model CONF OUT [holdout=FILE,...] [spacing_mr=1]
// [normals_radius_mr=5] [mls_radius_mr=3]`: scan-vs-MODEL datasets from Stanford range scans (issue
// 12), the protocol of the thesis's Random Views and of Tombari's benchmark (a partial view against
// a full model merged from other scans), where the scan pairs of configs/chapter5-stanford.yaml
// match a view against another view.
//
// For every held-out scan H (default: the first, middle and last scan of the .conf) it writes
// OUT/<H's stem>/:
//   model.pcd   every OTHER scan of the .conf in the common frame, normals estimated per scan
//               (PCA, oriented towards that scan's scanner, then rotated into the common frame),
//               merged and thinned by a seeded Poisson-disk pass to `spacing_mr` x the scans'
//               mean nearest-neighbour distance, then projected onto the moving-least-squares
//               surface of all merged points (`mls_radius_mr`, default 3; 0 keeps the raw points,
//               whose registration residual leaves a layered shell ~1 mr thick: a reconstruction
//               such as Stanford's VRIP models is one smooth surface); the held-out scan's own
//               points are never in it
//   scan.conf   one bmesh line: H (absolute path) and its pose, as in the input .conf
// so that `dataset.layout.mode: stanford` with `reconstruction: model.pcd` makes H the one scene
// of that folder (configs/chapter5-stanford-model.yaml).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/cloud/io.h"
#include "core/cloud/resolution.h"
#include "core/cloud/stanford.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/pcl_mls.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/text.h"

namespace hribench::exp {
namespace {

namespace fs = std::filesystem;

struct ModelArgs {
  std::string conf, out;
  std::vector<std::string> holdout;  // file names as in the .conf
  double spacing_mr = 1.0;
  double normals_radius_mr = 5.0;
  double mls_radius_mr = 3.0;  // 0: no smoothing (the merged scans' points as they are)
};

double PositiveNumber(const std::string& key, const std::string& text) {
  return NumberArg("data stanford-model", key, text, /*positive=*/true);
}

ModelArgs ParseArgs(const DataCommandArgs& args) {
  ModelArgs a;
  std::vector<std::string> positional;
  for (const std::string& s : args.overrides) {
    const size_t eq = s.find('=');
    const std::string key = eq == std::string::npos ? "" : s.substr(0, eq);
    const std::string value = eq == std::string::npos ? s : s.substr(eq + 1);
    if (key.empty()) {
      positional.push_back(s);
    } else if (key == "holdout") {
      a.holdout = SplitNonEmpty(value, ',');
    } else if (key == "spacing_mr") {
      a.spacing_mr = PositiveNumber(key, value);
    } else if (key == "normals_radius_mr") {
      a.normals_radius_mr = PositiveNumber(key, value);
    } else if (key == "mls_radius_mr") {
      a.mls_radius_mr = value == "0" ? 0.0 : PositiveNumber(key, value);
    } else {
      throw ConfigError(StrCat("data stanford-model: unknown option '", key,
                               "': expected holdout=FILE[,FILE], spacing_mr=X, "
                               "normals_radius_mr=X or mls_radius_mr=X"));
    }
  }
  if (!args.out_dir.empty()) positional.push_back(args.out_dir);
  if (positional.size() != 2)
    throw ConfigError(StrCat("data stanford-model: ", positional.size(),
                             " paths given: expected CONF (a Stanford .conf) and OUT (a folder)"));
  a.conf = positional[0];
  a.out = positional[1];
  return a;
}

// Greedy Poisson-disk thinning: points visited in a seeded random order, kept when no kept point
// is closer than `r` (a hash grid of cell r). Deterministic for a given input and seed.
std::vector<size_t> PoissonDiskThin(const std::vector<Eigen::Vector3f>& p, float r, uint64_t seed) {
  std::vector<size_t> order(p.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::mt19937_64 rng(seed);
  for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
  auto cell = [r](const Eigen::Vector3f& x) {
    return Eigen::Vector3i(static_cast<int>(std::floor(x.x() / r)),
                           static_cast<int>(std::floor(x.y() / r)),
                           static_cast<int>(std::floor(x.z() / r)));
  };
  auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(c.x())) * 73856093u) ^
           (static_cast<uint64_t>(static_cast<uint32_t>(c.y())) * 19349663u << 21) ^
           (static_cast<uint64_t>(static_cast<uint32_t>(c.z())) * 83492791u << 42);
  };
  std::unordered_map<uint64_t, std::vector<size_t>> grid;
  std::vector<size_t> kept;
  const float r2 = r * r;
  for (size_t i : order) {
    const Eigen::Vector3i c = cell(p[i]);
    bool free = true;
    for (int dx = -1; dx <= 1 && free; ++dx)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dz = -1; dz <= 1 && free; ++dz) {
          auto it = grid.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == grid.end()) continue;
          for (size_t j : it->second)
            if ((p[j] - p[i]).squaredNorm() < r2) {
              free = false;
              break;
            }
        }
    if (!free) continue;
    grid[key(c)].push_back(i);
    kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());  // the input's order in the written file
  return kept;
}

struct LoadedScan {
  std::string file;  // as in the .conf
  std::string path;
  Rigid3d T_common_scan;
  std::vector<Eigen::Vector3f> points, normals;  // common frame
  double mr = 0.0;
};

int RunStanfordModel(const DataCommandArgs& args) {
  const ModelArgs a = ParseArgs(args);
  const std::string text = ReadFile(a.conf);
  const cloud::StanfordConf conf = cloud::ParseStanfordConf(text, a.conf);
  if (conf.scans.size() < 2)
    throw Error(StrCat(a.conf, ": ", conf.scans.size(),
                       " bmesh lines: a model needs at least 2 scans (one held out)"));
  std::vector<std::string> holdout = a.holdout;
  if (holdout.empty()) {
    const size_t n = conf.scans.size();
    for (size_t k : std::set<size_t>{0, n / 2, n - 1}) holdout.push_back(conf.scans[k].file);
  }
  for (const std::string& h : holdout) {
    const bool known = std::any_of(conf.scans.begin(), conf.scans.end(),
                                   [&](const auto& e) { return e.file == h; });
    if (!known)
      throw ConfigError(
          StrCat("data stanford-model: holdout '", h, "' is not a bmesh file of ", a.conf));
  }

  const fs::path dir = fs::absolute(fs::path(a.conf)).parent_path();
  std::vector<LoadedScan> scans(conf.scans.size());
  const int threads = args.threads > 0 ? args.threads : HardwareThreads();
  ParallelFor(scans.size(), threads, [&](size_t k) {
    LoadedScan& s = scans[k];
    s.file = conf.scans[k].file;
    s.path = (dir / s.file).lexically_normal().string();
    s.T_common_scan = cloud::StanfordPose(conf.scans[k]);
    const cloud::MeshReadResult r = cloud::ReadMesh(s.path);
    s.mr = cloud::MeanNearestNeighbourDistance(r.mesh.vertices);
    features3d::PclNormalOptions no;
    no.radius = a.normals_radius_mr * s.mr;
    no.viewpoint = cloud::StanfordScanViewpoint();
    const std::vector<Eigen::Vector3f> n =
        features3d::ComputeOrientedNormals(r.mesh.vertices, {}, no);
    const Eigen::Matrix3f R = s.T_common_scan.linear().cast<float>();
    const Eigen::Vector3f t = s.T_common_scan.translation().cast<float>();
    for (size_t i = 0; i < r.mesh.vertices.size(); ++i) {
      if (!n[i].allFinite()) continue;  // too few neighbours for a normal
      s.points.push_back(R * r.mesh.vertices[i] + t);
      s.normals.push_back(R * n[i]);
    }
  });
  double mr = 0.0;
  for (const LoadedScan& s : scans) mr += s.mr / static_cast<double>(scans.size());
  std::printf("%zu scans of %s, mean nearest-neighbour distance %.4g (cloud units)\n", scans.size(),
              a.conf.c_str(), mr);

  for (const std::string& h : holdout) {
    PointCloud model;
    for (const LoadedScan& s : scans) {
      if (s.file == h) continue;
      model.points.insert(model.points.end(), s.points.begin(), s.points.end());
      model.normals.insert(model.normals.end(), s.normals.begin(), s.normals.end());
    }
    const std::vector<size_t> keep =
        PoissonDiskThin(model.points, static_cast<float>(a.spacing_mr * mr), 1);
    PointCloud thin;
    if (a.mls_radius_mr > 0) {
      // The kept points projected onto the MLS surface of ALL merged points: one smooth surface
      // instead of the scans' layered shell (their registration residual, ~1 mr).
      features3d::MlsOptions mo;
      mo.radius = a.mls_radius_mr * mr;
      features3d::MlsResult s = features3d::MlsProject(
          model.points, model.normals, std::vector<int>(keep.begin(), keep.end()), mo);
      thin.points = std::move(s.points);
      thin.normals = std::move(s.normals);
    } else {
      for (size_t i : keep) {
        thin.points.push_back(model.points[i]);
        thin.normals.push_back(model.normals[i]);
      }
    }
    const auto it =
        std::find_if(scans.begin(), scans.end(), [&](const LoadedScan& s) { return s.file == h; });
    const fs::path out = fs::path(a.out) / fs::path(h).stem();
    MakeDirs(out.string());
    cloud::WritePcd((out / "model.pcd").string(), thin);
    const auto& e = conf.scans[static_cast<size_t>(it - scans.begin())];
    char line[512];
    std::snprintf(line, sizeof line, "bmesh %s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                  it->path.c_str(), e.t.x(), e.t.y(), e.t.z(), e.q.x(), e.q.y(), e.q.z(), e.q.w());
    WriteFileAtomic((out / "scan.conf").string(),
                    StrCat("# hribench data stanford-model: ", h, " held out of ", a.conf,
                           "; model.pcd holds the other ", scans.size() - 1, " scans\n", line));
    std::printf(
        "%s: model of %zu other scans, %zu points merged, %zu kept at %.3g mr spacing, %s "
        "(model mean NN distance %.4g)\n",
        out.string().c_str(), scans.size() - 1, model.size(), thin.size(), a.spacing_mr,
        a.mls_radius_mr > 0 ? StrCat("MLS-smoothed at ", a.mls_radius_mr, " mr").c_str()
                            : "not smoothed",
        cloud::MeanNearestNeighbourDistance(thin.points));
  }
  return 0;
}

}  // namespace

HRIBENCH_REGISTER(RegisterDataCommand(
    {"stanford-model",
     "scan-vs-model datasets from Stanford range scans (CONF OUT [holdout=FILE,...] "
     "[spacing_mr=1] [normals_radius_mr=5] [mls_radius_mr=3]): each held-out scan against a "
     "model merged from "
     "the other scans",
     RunStanfordModel}));

}  // namespace hribench::exp
