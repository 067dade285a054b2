#include "core/cloud/stanford.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "core/cloud/benchmark.h"
#include "core/cloud/io.h"
#include "core/cloud/kdtree.h"
#include "core/cloud/resolution.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"

namespace hribench::cloud {

namespace {

std::vector<std::string> SplitWs(std::string_view line) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    size_t j = i;
    while (j < line.size() && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    if (j > i) out.emplace_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

double Number(const std::string& s, const std::string& where, const char* what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(StrCat(where, ": ", what, ": expected a finite number, got '", s, "'"));
  return v;
}

// "KEYWORD NAME tx ty tz qx qy qz qw" (name_tokens = 1) or "camera tx ... qw" (0).
StanfordScanEntry Entry(const std::vector<std::string>& t, size_t name_tokens,
                        const std::string& where) {
  if (t.size() != 1 + name_tokens + 7)
    throw Error(StrCat(where, ": ", t[0], ": expected ", name_tokens ? "FILE " : "",
                       "tx ty tz qx qy qz qw (", name_tokens + 7, " values), got ", t.size() - 1));
  StanfordScanEntry e;
  size_t k = 1;
  if (name_tokens) e.file = t[k++];
  const char* names[7] = {"tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  double v[7];
  for (int i = 0; i < 7; ++i) v[i] = Number(t[k + i], where, names[i]);
  e.t = Eigen::Vector3d(v[0], v[1], v[2]);
  const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);  // Eigen: (w, x, y, z)
  const double n = q.norm();
  if (!(n > 1e-9))
    throw Error(StrCat(where, ": ", t[0], ": quaternion (qx qy qz qw) has zero norm"));
  e.q = q.normalized();
  return e;
}

}  // namespace

StanfordConf ParseStanfordConf(std::string_view text, const std::string& label) {
  StanfordConf conf;
  size_t pos = 0;
  int line_no = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (const size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const std::vector<std::string> t = SplitWs(line);
    if (t.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const std::string where = StrCat(label, ":", line_no);
    if (t[0] == "camera") {
      Entry(t, 0, where);  // validated, unused
    } else if (t[0] == "bmesh" || t[0] == "mesh") {
      StanfordScanEntry e = Entry(t, 1, where);
      e.line = line_no;
      (t[0] == "bmesh" ? conf.scans : conf.meshes).push_back(std::move(e));
    } else {
      throw Error(StrCat(where, ": unknown keyword '", t[0], "', expected camera, mesh or bmesh"));
    }
    if (end == text.size()) break;
  }
  if (conf.scans.empty())
    throw Error(StrCat(label, ": no 'bmesh FILE tx ty tz qx qy qz qw' line (no range scans)"));
  return conf;
}

Rigid3d StanfordPose(const StanfordScanEntry& e, StanfordPoseConvention c) {
  Rigid3d T = Rigid3d::Identity();
  const Eigen::Matrix3d R = e.q.toRotationMatrix();
  T.linear() = c == StanfordPoseConvention::kTransposed ? Eigen::Matrix3d(R.transpose()) : R;
  T.translation() = e.t;
  return T;
}

}  // namespace hribench::cloud

// ---- the dataset layout (BenchmarkLayout::use_stanford) ----------------------------------------

namespace hribench::cloud::internal {

namespace {
namespace fs = std::filesystem;

struct Scan {
  std::string name, path;
  std::vector<Eigen::Vector3f> points;
  size_t dropped_nan = 0;
  Rigid3d T_common_scan = Rigid3d::Identity();
  double mr = 0.0;
};

// The scanner rule unless the layout's viewpoint overrides it.
void ScanOrientation(const BenchmarkPatterns& P, NormalOrientation* rule, Eigen::Vector3f* vp) {
  if (P.viewpoint.size() == 3) {
    *rule = NormalOrientation::kLayoutViewpoint;
    *vp = Eigen::Vector3d(P.viewpoint[0], P.viewpoint[1], P.viewpoint[2]).cast<float>();
  } else {
    *rule = NormalOrientation::kStanfordScan;
    *vp = StanfordScanViewpoint();
  }
}
}  // namespace

BenchmarkDataset LoadStanfordBenchmark(const BenchmarkLayout& L) {
  const StanfordLayout& S = L.stanford;
  const std::string& F = L.patterns.field_prefix;
  const fs::path conf_path = fs::path(L.root) / S.conf;
  if (!FileExists(conf_path.string()))
    throw Error(StrCat(F, "conf: '", conf_path.string(), "' does not exist"));
  const StanfordConf conf = ParseStanfordConf(ReadFile(conf_path.string()), conf_path.string());
  const fs::path dir = conf_path.parent_path();

  std::vector<Scan> scans(conf.scans.size());
  ParallelFor(scans.size(), L.threads, [&](size_t k) {
    const StanfordScanEntry& e = conf.scans[k];
    Scan& s = scans[k];
    s.path = (dir / e.file).lexically_normal().string();
    s.name = fs::path(e.file).stem().string();
    if (!FileExists(s.path))
      throw Error(
          StrCat(conf_path.string(), ":", e.line, ": bmesh file '", s.path, "' does not exist"));
    CloudReadResult c = ReadCloud(s.path);
    for (const auto& p : c.cloud.points)
      if (p.allFinite()) s.points.push_back(p);
    s.dropped_nan = c.dropped_nan;
    if (s.points.size() < 2) throw Error(StrCat(s.path, ": scan has fewer than 2 valid points"));
    s.T_common_scan = StanfordPose(e, S.pose);
    s.mr = MeanNearestNeighbourDistance(s.points, 20000);
  });
  {
    std::map<std::string, std::string> seen;
    for (const Scan& s : scans)
      if (!seen.emplace(s.name, s.path).second)
        throw Error(StrCat(conf_path.string(), ": two bmesh lines name scan '", s.name, "'"));
  }

  BenchmarkDataset ds;
  ds.name = L.name;
  ds.root = L.root;
  ds.resolution_method = L.resolution_method;
  auto scene_of = [&](const Scan& s, const std::string& name) {
    BenchmarkScene sc;
    sc.name = name;
    sc.path = s.path;
    sc.config_path = conf_path.string();
    sc.noise_mr = L.patterns.noise_mr;
    sc.cloud.points = s.points;
    sc.dropped_nan = s.dropped_nan;
    sc.mesh_resolution = s.mr;
    ScanOrientation(L.patterns, &sc.normal_orientation, &sc.viewpoint);
    return sc;
  };

  if (!S.reconstruction.empty()) {
    // Scan-vs-model: every scan is a scene of the reconstruction (common frame).
    const std::string file = (fs::path(L.root) / S.reconstruction).lexically_normal().string();
    if (!FileExists(file)) throw Error(StrCat(F, "reconstruction: '", file, "' does not exist"));
    MeshReadResult r = ReadMesh(file);
    BenchmarkModel m;
    m.name = fs::path(file).stem().string();
    m.path = file;
    m.mesh = std::move(r.mesh);
    m.mesh.name = m.name;
    m.dropped_nan = r.dropped_nan;
    if (m.mesh.vertices.size() < 2)
      throw Error(StrCat(file, ": model has fewer than 2 valid vertices"));
    if (r.normals.size() == m.mesh.vertices.size()) m.normals = std::move(r.normals);
    OrientNormals(L.patterns, !m.mesh.faces.empty(), !m.normals.empty(), r.viewpoint,
                  &m.normal_orientation, &m.viewpoint);
    m.mesh_resolution = MeshResolution(m.mesh, L.resolution_method);
    ds.mesh_resolution = m.mesh_resolution;
    ds.models.push_back(std::move(m));
    for (const Scan& s : scans) {
      if (L.max_scenes > 0 && ds.scenes.size() >= L.max_scenes) break;
      BenchmarkScene sc = scene_of(s, s.name);
      BenchmarkInstance inst;
      inst.model = ds.models[0].name;
      inst.model_index = 0;
      inst.T_scene_model = s.T_common_scan.inverse();
      inst.xf_path = conf_path.string();
      sc.instances.push_back(inst);
      ds.scenes.push_back(std::move(sc));
    }
  } else {
    // Scan-vs-scan: pairs (i < j in .conf order) by measured overlap.
    std::vector<std::unique_ptr<KdTree>> trees(scans.size());
    ParallelFor(scans.size(), L.threads,
                [&](size_t k) { trees[k] = std::make_unique<KdTree>(scans[k].points); });
    struct Pair {
      size_t i, j;
      double overlap;
    };
    std::vector<Pair> candidates;
    for (size_t i = 0; i < scans.size(); ++i)
      for (size_t j = 0; j < scans.size(); ++j)
        if (i != j) candidates.push_back({i, j, 0.0});
    ParallelFor(candidates.size(), L.threads, [&](size_t c) {
      Pair& p = candidates[c];
      const Rigid3d T = scans[p.i].T_common_scan.inverse() * scans[p.j].T_common_scan;
      p.overlap = InstanceOverlap(scans[p.j].points, T, *trees[p.i],
                                  static_cast<float>(scans[p.j].mr * L.overlap_radius_mr));
    });
    // Each scan in .conf order is the scene of its `partners` best-overlapping other scans (at
    // least min_pair_overlap), skipping a pair already taken the other way round.
    std::map<size_t, bool> used;  // model scans, sorted by conf order
    std::vector<Pair> pairs;
    std::set<std::pair<size_t, size_t>> taken;
    for (size_t i = 0; i < scans.size(); ++i) {
      std::vector<Pair> mine;
      for (const Pair& p : candidates)
        if (p.i == i && p.overlap >= S.min_pair_overlap && p.overlap >= L.min_overlap)
          mine.push_back(p);
      std::stable_sort(mine.begin(), mine.end(),
                       [](const Pair& a, const Pair& b) { return a.overlap > b.overlap; });
      int n = 0;
      for (const Pair& p : mine) {
        if (n >= S.partners) break;
        if (taken.count({p.j, p.i})) continue;
        if (L.max_scenes > 0 && pairs.size() >= L.max_scenes) break;
        taken.insert({p.i, p.j});
        pairs.push_back(p);
        used[p.j] = true;
        ++n;
      }
    }
    if (pairs.empty()) {
      double best = 0;
      for (const Pair& p : candidates) best = std::max(best, p.overlap);
      throw Error(StrCat(conf_path.string(), ": no scan pair overlaps by at least ", F,
                         "min_pair_overlap = ", S.min_pair_overlap, " (best pair: ", best, ")"));
    }
    std::map<std::string, size_t> by_name;  // models sorted by name, as the other layouts
    for (const auto& [j, u] : used) by_name[scans[j].name] = j;
    std::map<size_t, int> model_index;
    double mr_sum = 0;
    for (const auto& [name, j] : by_name) {
      BenchmarkModel m;
      m.name = name;
      m.path = scans[j].path;
      m.mesh.vertices = scans[j].points;
      m.mesh.name = name;
      m.dropped_nan = scans[j].dropped_nan;
      m.mesh_resolution = scans[j].mr;
      ScanOrientation(L.patterns, &m.normal_orientation, &m.viewpoint);
      mr_sum += m.mesh_resolution;
      model_index[j] = static_cast<int>(ds.models.size());
      ds.models.push_back(std::move(m));
    }
    ds.mesh_resolution = mr_sum / static_cast<double>(ds.models.size());
    for (const Pair& p : pairs) {
      BenchmarkScene sc = scene_of(scans[p.i], StrCat(scans[p.i].name, "~", scans[p.j].name));
      BenchmarkInstance inst;
      inst.model = scans[p.j].name;
      inst.model_index = model_index.at(p.j);
      inst.T_scene_model = scans[p.i].T_common_scan.inverse() * scans[p.j].T_common_scan;
      inst.xf_path = conf_path.string();
      inst.overlap = p.overlap;
      sc.instances.push_back(inst);
      ds.scenes.push_back(std::move(sc));
    }
  }
  return ds;
}

}  // namespace hribench::cloud::internal
