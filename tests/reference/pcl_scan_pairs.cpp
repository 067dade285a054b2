// pcl_scan_pairs_reference: an independent, minimal PCL computation of the Chapter 5 descriptor
// matching protocol (thesis 5.1.4.2, Eq. 5.10-5.12) on pairs of Stanford range scans (issue 12).
// It uses only PCL, Eigen and the standard library - none of the harness's code (core/,
// experiments/) - so that the harness's SHOT / FPFH / Spin Image AUCs can be checked against it.
//
// Usage
//   pcl_scan_pairs_reference --conf FILE.conf --pairs S:M[,S:M...] [--scales 10,15]
//       [--descriptors shot,fpfh,si] [--points 1000] [--seed 1] [--noise-mr 0]
//       [--viewpoint z|origin|X,Y,Z] [--mr model|mean] [--json OUT.json] [--quiet]
//       [--compare HARNESS_table_5_matching_auc.csv [--tolerance 0.3]]
//   pcl_scan_pairs_reference --conf FILE.conf --conventions [--pairs S:M,...]
//
//   A pair item S:M is (scene scan S, model scan M). A scan is named by the suffix of its file
//   stem after the last '_' (dragonSideRight_24.ply -> "24"), by its whole stem, or by "#K", the
//   K-th bmesh line of the .conf (0-based). `--pairs consecutive` = every scan against the next
//   one in .conf order, cyclically (0:24, 24:48, ..., 336:0 on the dragon).
//   Output: one line per (pair, descriptor, scale): mr, correspondences, invalid queries,
//   references, AUC, seconds; with several pairs, per (descriptor, scale) the mean AUC over the
//   pairs and the pooled AUC (one curve over all pairs' matches, what a single job over a dataset
//   of all pairs computes; JSON records with scene = model = "pooled"). `--json` writes the
//   records. `--mr mean`: every pair uses the mean of all scans' mr (a dataset-level mr, as the
//   harness's mean over its models) instead of its model scan's.
//   `--conventions` prints the evidence for the pose convention and the sensor viewpoint below.
//
// Input
//   .conf lines: `camera tx ty tz qx qy qz qw` (ignored: the viewer's camera), `mesh ...`
//   (ignored: a reconstruction), `bmesh FILE tx ty tz qx qy qz qw` (a scan and its pose). Files
//   are relative to the .conf's folder. PLY: ASCII, `obj_info` lines, a `vertex` element with
//   x, y, z and any other elements (e.g. Cyberware's `range_grid`), which are skipped. The reader
//   is our own (a few lines); pcl::io::loadPLYFile also copes with these files (it turns the
//   range_grid into an organised 494 x 184 cloud with NaN holes: same 25,914 finite points on
//   dragonSideRight_0, checked by --conventions), but ours keeps the file's vertex order and
//   needs no NaN filtering.
//
// Scan-frame conventions, measured on ../shared/data/stanford-scans/dragon_side (15 scans, 24
// degrees apart) with --conventions --pairs consecutive (numbers in FINDINGS.md of issue 12):
//   (a) pose: with q = (qx, qy, qz, qw), p_common = R(q)^T p_scan + t. Median distance of a scan's
//       points (every 10th) to the next scan's nearest point, both in the common frame, over the
//       15 consecutive pairs: 0.34-0.57 mm (0.60-1.00 mr) with R(q)^T; 11.5-25.1 mm (20-45 mr)
//       with R(q).
//   (b) sensor: far along +z of each scan's own frame (the Cyberware scanner looks down -z).
//       Normals (5 mr) oriented towards a candidate viewpoint in each scan's own frame, rotated
//       into the common frame: % of ground-truth correspondences (every 5th scene point with a
//       model point within 2 mr) with agreeing normals (dot > 0), min / mean / max over the 15
//       consecutive pairs, and % of all normals pointing away from the merged centroid
//       ("outward"; the dragon is not convex):
//         (0, 0, +1e3)  99.8 / 99.9 / 100.0 %, outward 84.5 %   <- the rule
//         (0, 0, -1e3)  99.8 / 99.9 / 100.0 %, outward 15.5 %   (consistent but inward)
//         origin        93.9 / 96.2 / 97.8 %,  outward 23.7 %   (mostly inward: the origin lies
//                                                               inside the scans' depth range)
//         (0, 1e3, 0)   93.8 / 96.0 / 97.4 %,  outward 47.0 %
//         (1e3, 0, 0)   63.4 / 75.9 / 86.8 %,  outward 67.2 %
//       Hence the default --viewpoint z = (0, 0, 1e3) in the scan frame.
//
// Cost: about 15 s CPU per dragon pair for SHOT + FPFH + SI at 10, 15 and 20 mr (FPFH ~80%).
// Measured AUCs and their sampling spread: FINDINGS.md of branch issue-12-ref.
//
// Protocol (the same definitions and values as the harness's Chapter 5 descriptor jobs):
//   mr = mean nearest-neighbour distance of the model cloud (all points; clouds without faces);
//   support radius R = scale x mr; normals by pcl::NormalEstimation, radius 5 mr, oriented towards
//   the scan's sensor (computed in the scan frame, then rotated into the common frame); eps = 2 mr;
//   optional Gaussian noise N(0, (noise_mr x mr)^2) on each scene coordinate before the normals;
//   `points` scene points drawn in a seeded random order (std::mt19937_64) among those with a model
//   point within eps after the ground truth (the nearest one is their ground-truth model point);
//   references = the valid model descriptors at the distinct ground-truth model points of the
//   sample; each valid scene descriptor's nearest and second-nearest reference (exhaustive L2);
//   ratio = d1 / d2 (1 when d2 = 0, 0 when there is a single reference); a match is correct when
//   its nearest reference's model point, in the scene's frame, is within eps of the scene point;
//   correspondences = all sampled points (invalid scene descriptors count as missed). AUC =
//   sum over the distinct ratios r < 1 in increasing order of (recall(r) - recall(prev)) x
//   precision(r), with precision = correct / matches and recall = correct / correspondences
//   among the records with ratio <= r (Eq. 5.10-5.12).
//   A descriptor is invalid when any value is non-finite or its point's normal is not finite.
//   SHOT352 (PCL defaults, LRF radius = R), FPFH33, Spin Image 153 (image width 8, support angle
//   cosine 0, minimum neighbours 0); the whole cloud is the search surface; single-threaded.
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/shot.h>
#include <pcl/features/spin_image.h>
#include <pcl/io/ply_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Normals = pcl::PointCloud<pcl::Normal>;

[[noreturn]] void Fail(const std::string& msg) { throw std::runtime_error(msg); }

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep))
    if (!cur.empty()) out.push_back(cur);
  return out;
}

// ---- input ----------------------------------------------------------------------------------

struct Scan {
  std::string file, stem, name;  // name: the stem's suffix after the last '_'
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // (qx, qy, qz, qw) of the .conf
  std::vector<Eigen::Vector3f> points;                    // scan frame
};

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

// Vertices of an ASCII PLY (x, y, z of the `vertex` element; other elements skipped).
std::vector<Eigen::Vector3f> ReadPlyVertices(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail("cannot open " + path);
  std::string line;
  std::getline(in, line);
  if (Trim(line) != "ply") Fail(path + ": not a PLY file");
  struct Element {
    std::string name;
    size_t count = 0;
    std::vector<std::string> props;  // scalar property names ("" for a list property)
  };
  std::vector<Element> elements;
  bool ascii = false;
  while (std::getline(in, line)) {
    std::istringstream ls(Trim(line));
    std::string w;
    ls >> w;
    if (w == "end_header") break;
    if (w == "format") {
      std::string f;
      ls >> f;
      ascii = f == "ascii";
    } else if (w == "element") {
      Element e;
      ls >> e.name >> e.count;
      elements.push_back(e);
    } else if (w == "property") {
      if (elements.empty()) Fail(path + ": property before any element");
      std::string type, name;
      ls >> type;
      if (type == "list") {
        std::string ct, it;
        ls >> ct >> it >> name;
        elements.back().props.push_back("");
      } else {
        ls >> name;
        elements.back().props.push_back(name);
      }
    }
  }
  if (!ascii) Fail(path + ": only ASCII PLY is supported");
  std::vector<Eigen::Vector3f> pts;
  for (const Element& e : elements) {
    if (e.name != "vertex") {
      for (size_t i = 0; i < e.count; ++i) std::getline(in, line);
      continue;
    }
    int ix = -1, iy = -1, iz = -1;
    for (size_t k = 0; k < e.props.size(); ++k) {
      if (e.props[k] == "x") ix = static_cast<int>(k);
      if (e.props[k] == "y") iy = static_cast<int>(k);
      if (e.props[k] == "z") iz = static_cast<int>(k);
      if (e.props[k].empty()) Fail(path + ": list properties in vertex are not supported");
    }
    if (ix < 0 || iy < 0 || iz < 0) Fail(path + ": vertex without x, y, z");
    pts.reserve(e.count);
    std::vector<double> v(e.props.size());
    for (size_t i = 0; i < e.count; ++i) {
      if (!std::getline(in, line)) Fail(path + ": truncated vertex list");
      std::istringstream ls(line);
      for (double& x : v)
        if (!(ls >> x)) Fail(path + ": bad vertex line " + std::to_string(i));
      pts.emplace_back(v[ix], v[iy], v[iz]);
    }
    break;
  }
  return pts;
}

std::vector<Scan> ReadConf(const std::string& path) {
  std::ifstream in(path);
  if (!in) Fail("cannot open " + path);
  std::string dir =
      path.substr(0, path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  std::vector<Scan> scans;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(Trim(line));
    std::string w;
    ls >> w;
    if (w != "bmesh") continue;  // camera, mesh: not scans
    Scan s;
    double qx, qy, qz, qw;
    if (!(ls >> s.file >> s.t.x() >> s.t.y() >> s.t.z() >> qx >> qy >> qz >> qw))
      Fail(path + ": bad bmesh line: " + line);
    s.q = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    s.stem = s.file.substr(0, s.file.find_last_of('.'));
    const size_t us = s.stem.find_last_of('_');
    s.name = us == std::string::npos ? s.stem : s.stem.substr(us + 1);
    s.file = dir + s.file;
    scans.push_back(s);
  }
  if (scans.empty()) Fail(path + ": no bmesh line");
  return scans;
}

int FindScan(const std::vector<Scan>& scans, const std::string& name) {
  if (!name.empty() && name[0] == '#') {
    const int k = std::atoi(name.c_str() + 1);
    if (k < 0 || k >= static_cast<int>(scans.size())) Fail("no scan " + name);
    return k;
  }
  for (size_t i = 0; i < scans.size(); ++i)
    if (scans[i].name == name || scans[i].stem == name) return static_cast<int>(i);
  Fail("no scan named '" + name + "' in the .conf");
}

// p_common = R(q)^T p_scan + t (measured, see the header); `transpose` false gives R(q) instead.
Eigen::Matrix3d Rot(const Scan& s, bool transpose = true) {
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  return transpose ? Eigen::Matrix3d(R.transpose()) : R;
}

Cloud::Ptr ToCommon(const Scan& s, const std::vector<Eigen::Vector3f>& pts, bool transpose = true) {
  const Eigen::Matrix3f R = Rot(s, transpose).cast<float>();
  const Eigen::Vector3f t = s.t.cast<float>();
  auto c = pcl::make_shared<Cloud>();
  c->reserve(pts.size());
  for (const auto& p : pts) {
    const Eigen::Vector3f q = R * p + t;
    c->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  return c;
}

Cloud::Ptr ToPcl(const std::vector<Eigen::Vector3f>& pts) {
  auto c = pcl::make_shared<Cloud>();
  c->reserve(pts.size());
  for (const auto& p : pts) c->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return c;
}

// ---- geometry -------------------------------------------------------------------------------

double MeanNnDistance(const Cloud::Ptr& c) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(c);
  std::vector<int> idx(2);
  std::vector<float> d2(2);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < c->size(); ++i) {
    if (tree.nearestKSearch((*c)[i], 2, idx, d2) < 2) continue;
    // the first hit is the point itself (or a duplicate at distance 0: counted as 0, like a
    // nearest-neighbour search that skips only the query's own index)
    const int other = idx[0] == static_cast<int>(i) ? 1 : 0;
    sum += std::sqrt(static_cast<double>(d2[other]));
    ++n;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

// PCA normals in the scan frame oriented towards `viewpoint` (scan frame), rotated by R.
Normals::Ptr ScanNormals(const std::vector<Eigen::Vector3f>& scan_pts, double radius,
                         const Eigen::Vector3f& viewpoint, const Eigen::Matrix3f& R) {
  auto c = ToPcl(scan_pts);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(c);
  ne.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  ne.setRadiusSearch(radius);
  ne.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  auto n = pcl::make_shared<Normals>();
  ne.compute(*n);
  for (auto& x : *n) {
    const Eigen::Vector3f v = R * Eigen::Vector3f(x.normal_x, x.normal_y, x.normal_z);
    x.normal_x = v.x();
    x.normal_y = v.y();
    x.normal_z = v.z();
  }
  return n;
}

bool FiniteNormal(const pcl::Normal& n) {
  return std::isfinite(n.normal_x) && std::isfinite(n.normal_y) && std::isfinite(n.normal_z);
}

// ---- descriptors ------------------------------------------------------------------------------

struct Descriptors {
  int length = 0;
  std::vector<float> data;
  std::vector<char> valid;
};

template <typename Sig, typename Est, typename Get>
Descriptors Run(Est& est, const Cloud::Ptr& c, const Normals::Ptr& n, const std::vector<int>& idx,
                double radius, int length, Get get) {
  auto ind = pcl::make_shared<pcl::Indices>(idx.begin(), idx.end());
  est.setInputCloud(c);
  est.setIndices(ind);
  est.setInputNormals(n);
  est.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  est.setRadiusSearch(radius);
  pcl::PointCloud<Sig> out;
  est.compute(out);
  if (out.size() != idx.size()) Fail("estimator returned a wrong number of descriptors");
  Descriptors d;
  d.length = length;
  d.data.resize(idx.size() * length);
  d.valid.resize(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) {
    const float* v = get(out[i]);
    bool ok = FiniteNormal((*n)[idx[i]]);
    for (int k = 0; k < length; ++k) {
      ok = ok && std::isfinite(v[k]);
      d.data[i * length + k] = v[k];
    }
    d.valid[i] = ok;
  }
  return d;
}

Descriptors Compute(const std::string& type, const Cloud::Ptr& c, const Normals::Ptr& n,
                    const std::vector<int>& idx, double radius) {
  if (type == "shot") {
    pcl::SHOTEstimation<pcl::PointXYZ, pcl::Normal, pcl::SHOT352> est;
    return Run<pcl::SHOT352>(est, c, n, idx, radius, 352,
                             [](const pcl::SHOT352& s) { return s.descriptor; });
  }
  if (type == "fpfh") {
    pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> est;
    return Run<pcl::FPFHSignature33>(est, c, n, idx, radius, 33,
                                     [](const pcl::FPFHSignature33& s) { return s.histogram; });
  }
  if (type == "si") {
    using SI = pcl::Histogram<153>;
    pcl::SpinImageEstimation<pcl::PointXYZ, pcl::Normal, SI> est(8, 0.0, 0);
    return Run<SI>(est, c, n, idx, radius, 153, [](const SI& s) { return s.histogram; });
  }
  Fail("unknown descriptor '" + type + "' (shot, fpfh, si)");
}

// ---- matching and AUC -------------------------------------------------------------------------

struct Record {
  double ratio;
  bool correct;
};

double Auc(std::vector<Record> rec, size_t correspondences) {
  if (correspondences == 0) return 0.0;
  std::stable_sort(rec.begin(), rec.end(),
                   [](const Record& a, const Record& b) { return a.ratio < b.ratio; });
  double auc = 0, prev_recall = 0;
  size_t matches = 0, correct = 0;
  for (size_t i = 0; i < rec.size() && rec[i].ratio < 1.0;) {
    const double r = rec[i].ratio;
    for (; i < rec.size() && rec[i].ratio == r; ++i) {
      ++matches;
      correct += rec[i].correct;
    }
    const double recall = static_cast<double>(correct) / correspondences;
    auc += (recall - prev_recall) * (static_cast<double>(correct) / matches);
    prev_recall = recall;
  }
  return auc;
}

struct Result {
  std::string scene, model, descriptor;
  double scale = 0, mr = 0, noise_mr = 0, auc = 0, seconds = 0;
  size_t correspondences = 0, invalid = 0, references = 0;
  std::vector<Record> records;  // for the pooled AUC over pairs
};

struct Options {
  std::vector<double> scales{10, 15};
  std::vector<std::string> descriptors{"shot", "fpfh", "si"};
  size_t points = 1000;
  uint64_t seed = 1;
  double noise_mr = 0;
  Eigen::Vector3f viewpoint{0.f, 0.f, 1e3f};
  bool quiet = false;
  double fixed_mr = 0;  // > 0: this mr for every pair (--mr mean) instead of the model's
};

struct Loaded {
  Cloud::Ptr common;     // common frame
  Normals::Ptr normals;  // common frame
};

Loaded Prepare(const Scan& s, std::vector<Eigen::Vector3f> pts, double normal_radius,
               const Eigen::Vector3f& viewpoint) {
  Loaded l;
  l.normals = ScanNormals(pts, normal_radius, viewpoint, Rot(s).cast<float>());
  l.common = ToCommon(s, pts);
  return l;
}

std::vector<Result> RunPair(const std::vector<Scan>& scans, int si, int mi, const Options& o) {
  const Scan& S = scans[si];
  const Scan& M = scans[mi];
  const auto t0 = std::chrono::steady_clock::now();
  const double mr = o.fixed_mr > 0 ? o.fixed_mr : MeanNnDistance(ToPcl(M.points));
  const double eps = 2.0 * mr;
  std::vector<Eigen::Vector3f> spts = S.points;
  if (o.noise_mr > 0) {
    std::seed_seq ss{static_cast<uint32_t>(o.seed), static_cast<uint32_t>(o.seed >> 32),
                     static_cast<uint32_t>(si), static_cast<uint32_t>(mi), 7u};
    std::mt19937_64 nrng(ss);
    std::normal_distribution<double> g(0.0, o.noise_mr * mr);
    for (auto& p : spts)
      for (int k = 0; k < 3; ++k) p[k] += static_cast<float>(g(nrng));
  }
  const Loaded sc = Prepare(S, spts, 5.0 * mr, o.viewpoint);
  const Loaded mc = Prepare(M, M.points, 5.0 * mr, o.viewpoint);
  // Sample: scene points in a seeded random order, kept when a model point is within eps.
  pcl::KdTreeFLANN<pcl::PointXYZ> mtree;
  mtree.setInputCloud(mc.common);
  std::vector<int> order(sc.common->size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(o.seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::pair<int, int>> sample;  // (scene point, ground-truth model point)
  std::vector<int> nn(1);
  std::vector<float> d2(1);
  for (int i : order) {
    if (sample.size() >= o.points) break;
    if (mtree.nearestKSearch((*sc.common)[i], 1, nn, d2) == 1 && d2[0] <= eps * eps)
      sample.push_back({i, nn[0]});
  }
  std::sort(sample.begin(), sample.end());
  std::vector<int> scene_idx, model_idx;
  for (const auto& [i, v] : sample) {
    scene_idx.push_back(i);
    model_idx.push_back(v);
  }
  std::vector<int> refs_v(model_idx);
  std::sort(refs_v.begin(), refs_v.end());
  refs_v.erase(std::unique(refs_v.begin(), refs_v.end()), refs_v.end());
  const double prep = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::vector<Result> results;
  for (double scale : o.scales) {
    for (const std::string& type : o.descriptors) {
      const auto t1 = std::chrono::steady_clock::now();
      const double R = scale * mr;
      const Descriptors sd = Compute(type, sc.common, sc.normals, scene_idx, R);
      const Descriptors md = Compute(type, mc.common, mc.normals, refs_v, R);
      std::vector<int> ref_rows;
      for (size_t r = 0; r < refs_v.size(); ++r)
        if (md.valid[r]) ref_rows.push_back(static_cast<int>(r));
      Result res;
      res.scene = S.name;
      res.model = M.name;
      res.descriptor = type;
      res.scale = scale;
      res.mr = mr;
      res.noise_mr = o.noise_mr;
      res.correspondences = sample.size();
      res.references = ref_rows.size();
      std::vector<Record> records;
      const int L = sd.length;
      for (size_t q = 0; q < scene_idx.size(); ++q) {
        if (!sd.valid[q]) {
          ++res.invalid;
          continue;
        }
        if (ref_rows.empty()) continue;
        double b1 = std::numeric_limits<double>::infinity(), b2 = b1;
        int best = -1;
        const float* a = sd.data.data() + q * L;
        for (int r : ref_rows) {
          const float* b = md.data.data() + static_cast<size_t>(r) * L;
          double s = 0;
          for (int k = 0; k < L; ++k) {
            const double d = static_cast<double>(a[k]) - b[k];
            s += d * d;
          }
          if (s < b1) {
            b2 = b1;
            b1 = s;
            best = r;
          } else if (s < b2) {
            b2 = s;
          }
        }
        Record rec;
        if (ref_rows.size() == 1)
          rec.ratio = 0.0;
        else if (b2 == 0.0)
          rec.ratio = 1.0;
        else
          rec.ratio = std::sqrt(b1) / std::sqrt(b2);
        const auto& mp = (*mc.common)[refs_v[best]].getVector3fMap();
        const auto& sp = (*sc.common)[scene_idx[q]].getVector3fMap();
        rec.correct = (mp - sp).norm() <= eps;
        records.push_back(rec);
      }
      res.auc = Auc(records, res.correspondences);
      res.records = std::move(records);
      res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() +
                    (results.empty() ? prep : 0.0);
      if (!o.quiet)
        std::printf(
            "pair %s:%s  %-4s  scale %4.1f mr  mr %.4g  noise %.2f mr  corr %zu  invalid %zu  "
            "refs %zu  AUC %.4f  %.1f s\n",
            res.scene.c_str(), res.model.c_str(), type.c_str(), scale, mr, o.noise_mr,
            res.correspondences, res.invalid, res.references, res.auc, res.seconds);
      std::fflush(stdout);
      results.push_back(res);
    }
  }
  return results;
}

// ---- conventions evidence ----------------------------------------------------------------------

double Median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Median distance from every 10th scene point to the model's nearest point, common frame.
double MedianDistance(const Cloud::Ptr& s, const Cloud::Ptr& m) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(m);
  std::vector<int> nn(1);
  std::vector<float> d2(1);
  std::vector<double> d;
  for (size_t i = 0; i < s->size(); i += 10)
    if (tree.nearestKSearch((*s)[i], 1, nn, d2) == 1) d.push_back(std::sqrt(d2[0]));
  return Median(d);
}

void Conventions(const std::vector<Scan>& scans, const std::vector<std::pair<int, int>>& pairs) {
  // PLY reader cross-check against PCL's on the first scan.
  {
    Cloud pc;
    if (pcl::io::loadPLYFile(scans[0].file, pc) == 0) {
      size_t finite = 0;
      Eigen::Vector3d sum_pcl = Eigen::Vector3d::Zero(), sum_own = Eigen::Vector3d::Zero();
      for (const auto& p : pc)
        if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
          ++finite;
          sum_pcl += p.getVector3fMap().cast<double>();
        }
      for (const auto& p : scans[0].points) sum_own += p.cast<double>();
      std::printf(
          "PLY %s: our reader %zu vertices; pcl::io::loadPLYFile %zu points (%u x %u, "
          "organised %d), %zu finite, |sum difference| %.3g\n",
          scans[0].file.c_str(), scans[0].points.size(), pc.size(), pc.width, pc.height,
          pc.isOrganized() ? 1 : 0, finite, (sum_pcl - sum_own).norm());
    } else {
      std::printf("PLY %s: pcl::io::loadPLYFile failed\n", scans[0].file.c_str());
    }
  }
  for (const Scan& s : scans) {
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
    for (const auto& p : s.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    std::printf(
        "scan %-4s %6zu points, scan-frame box x [%.4f, %.4f] y [%.4f, %.4f] z [%.4f, %.4f]\n",
        s.name.c_str(), s.points.size(), lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  }
  // (a) pose convention.
  std::printf("\n(a) pose convention: median scene-to-model distance (mm), common frame\n");
  for (const auto& [a, b] : pairs) {
    const double dT = MedianDistance(ToCommon(scans[a], scans[a].points, true),
                                     ToCommon(scans[b], scans[b].points, true));
    const double dR = MedianDistance(ToCommon(scans[a], scans[a].points, false),
                                     ToCommon(scans[b], scans[b].points, false));
    const double mr = MeanNnDistance(ToPcl(scans[b].points));
    std::printf("  %s:%s  R^T p + t: %.3f mm (%.2f mr)   R p + t: %.3f mm (%.2f mr)\n",
                scans[a].name.c_str(), scans[b].name.c_str(), dT * 1e3, dT / mr, dR * 1e3, dR / mr);
  }
  // (b) viewpoint: agreement of ground-truth correspondences' normals, and outwardness.
  struct Cand {
    std::string name;
    Eigen::Vector3f vp;
  };
  const std::vector<Cand> cands = {{"+z far (0,0,1e3)", {0, 0, 1e3f}},
                                   {"-z far (0,0,-1e3)", {0, 0, -1e3f}},
                                   {"origin (0,0,0)", {0, 0, 0}},
                                   {"+x far (1e3,0,0)", {1e3f, 0, 0}},
                                   {"+y far (0,1e3,0)", {0, 1e3f, 0}}};
  // Object centre: centroid of all scans in the common frame.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  size_t total = 0;
  std::vector<Cloud::Ptr> common(scans.size());
  for (size_t i = 0; i < scans.size(); ++i) {
    common[i] = ToCommon(scans[i], scans[i].points);
    for (const auto& p : *common[i]) centre += p.getVector3fMap().cast<double>();
    total += common[i]->size();
  }
  centre /= static_cast<double>(total);
  std::printf(
      "\n(b) sensor viewpoint in the scan frame: %% of ground-truth correspondences "
      "(scene point with a model point within 2 mr) whose normals agree (dot > 0), and %% of "
      "all normals pointing away from the object's centroid (n . (p - c) > 0)\n");
  for (const Cand& c : cands) {
    std::vector<Normals::Ptr> n(scans.size());
    std::vector<double> mr(scans.size());
    double outward = 0;
    size_t nfin = 0;
    for (size_t i = 0; i < scans.size(); ++i) {
      mr[i] = MeanNnDistance(ToPcl(scans[i].points));
      n[i] = ScanNormals(scans[i].points, 5.0 * mr[i], c.vp, Rot(scans[i]).cast<float>());
      for (size_t k = 0; k < n[i]->size(); ++k) {
        const auto& x = (*n[i])[k];
        if (!FiniteNormal(x)) continue;
        const Eigen::Vector3d p = (*common[i])[k].getVector3fMap().cast<double>() - centre;
        outward += (Eigen::Vector3d(x.normal_x, x.normal_y, x.normal_z).dot(p) > 0);
        ++nfin;
      }
    }
    std::printf("  %-20s outward %.1f%%; agreement per pair:", c.name.c_str(),
                100.0 * outward / std::max<size_t>(1, nfin));
    double lo = 101, hi = -1, sum = 0;
    for (const auto& [a, b] : pairs) {
      pcl::KdTreeFLANN<pcl::PointXYZ> tree;
      tree.setInputCloud(common[b]);
      std::vector<int> nn(1);
      std::vector<float> d2(1);
      size_t agree = 0, cnt = 0;
      const double eps = 2.0 * mr[b];
      for (size_t i = 0; i < common[a]->size(); i += 5) {
        if (tree.nearestKSearch((*common[a])[i], 1, nn, d2) != 1 || d2[0] > eps * eps) continue;
        const auto& na = (*n[a])[i];
        const auto& nb = (*n[b])[nn[0]];
        if (!FiniteNormal(na) || !FiniteNormal(nb)) continue;
        ++cnt;
        agree +=
            na.normal_x * nb.normal_x + na.normal_y * nb.normal_y + na.normal_z * nb.normal_z > 0;
      }
      const double pct = cnt ? 100.0 * agree / cnt : 0.0;
      std::printf(" %s:%s %.1f", scans[a].name.c_str(), scans[b].name.c_str(), pct);
      lo = std::min(lo, pct);
      hi = std::max(hi, pct);
      sum += pct;
    }
    std::printf("\n  %-20s agreement min %.1f%% mean %.1f%% max %.1f%%\n", "", lo,
                sum / std::max<size_t>(1, pairs.size()), hi);
  }
}

// ---- main ---------------------------------------------------------------------------------------

std::string JsonEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

void WriteJson(const std::string& path, const std::vector<Result>& rs) {
  std::ofstream out(path);
  if (!out) Fail("cannot write " + path);
  out << "[\n";
  for (size_t i = 0; i < rs.size(); ++i) {
    const Result& r = rs[i];
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "  {\"scene\": \"%s\", \"model\": \"%s\", \"descriptor\": \"%s\", \"scale\": %g, "
                  "\"mr\": %.9g, \"noise_mr\": %g, \"correspondences\": %zu, \"invalid\": %zu, "
                  "\"references\": %zu, \"auc\": %.9g, \"seconds\": %.3f}%s\n",
                  JsonEscape(r.scene).c_str(), JsonEscape(r.model).c_str(), r.descriptor.c_str(),
                  r.scale, r.mr, r.noise_mr, r.correspondences, r.invalid, r.references, r.auc,
                  r.seconds, i + 1 < rs.size() ? "," : "");
    out << buf;
  }
  out << "]\n";
}

// --compare CSV: the harness's table_5_matching_auc.csv (columns dataset, noise_mr, scale, method,
// correspondences, invalid, auc; only its text is read, none of its code) beside this program's
// pooled AUCs at the same scales: prints both, their ratio, and whether they agree within
// `tolerance` (relative to this program's value). Returns the number of disagreements.
int Compare(const std::string& csv_path, const std::vector<Result>& pooled, double tolerance) {
  std::ifstream in(csv_path);
  if (!in) Fail(csv_path + ": cannot open");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = Split(line, ',');
  auto col = [&](const char* name) {
    for (size_t i = 0; i < head.size(); ++i)
      if (head[i] == name) return i;
    Fail(csv_path + ": header: no column '" + name + "'");
    return size_t{0};
  };
  const size_t cs = col("scale"), cm = col("method"), ca = col("auc");
  std::map<std::pair<std::string, double>, double> harness;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto f = Split(line, ',');
    if (f.size() < head.size()) Fail(csv_path + ": short row '" + line + "'");
    std::string m = f[cm];
    for (auto& ch : m) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    harness[{m, std::stod(f[cs])}] = std::stod(f[ca]);
  }
  int bad = 0;
  std::printf("\n%-5s %6s %10s %10s %7s  %s\n", "desc", "scale", "reference", "harness", "ratio",
              "within");
  for (const auto& p : pooled) {
    std::string d = p.descriptor;
    for (auto& ch : d) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    const auto it = harness.find({d, p.scale});
    if (it == harness.end()) {
      std::printf("%-5s %6.1f %10.4f %10s %7s  missing in %s\n", d.c_str(), p.scale, p.auc, "-",
                  "-", csv_path.c_str());
      ++bad;
      continue;
    }
    const double ratio = p.auc > 0 ? it->second / p.auc : 0.0;
    const bool ok = std::abs(it->second - p.auc) <= tolerance * p.auc;
    bad += ok ? 0 : 1;
    std::printf("%-5s %6.1f %10.4f %10.4f %7.3f  %s\n", d.c_str(), p.scale, p.auc, it->second,
                ratio, ok ? "yes" : "NO");
  }
  std::printf("%d of %zu outside %.0f%%\n", bad, pooled.size(), tolerance * 100.0);
  return bad;
}

int Main(int argc, char** argv) {
  std::string conf, pairs_arg, json, compare;
  double tolerance = 0.3;
  bool conventions = false;
  Options o;
  std::string vp = "z", mr_mode = "model";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) Fail(a + ": missing value");
      return argv[++i];
    };
    if (a == "--conf")
      conf = next();
    else if (a == "--pairs")
      pairs_arg = next();
    else if (a == "--scales") {
      o.scales.clear();
      for (const auto& s : Split(next(), ',')) o.scales.push_back(std::stod(s));
    } else if (a == "--descriptors")
      o.descriptors = Split(next(), ',');
    else if (a == "--points")
      o.points = std::stoul(next());
    else if (a == "--seed")
      o.seed = std::stoull(next());
    else if (a == "--noise-mr")
      o.noise_mr = std::stod(next());
    else if (a == "--viewpoint")
      vp = next();
    else if (a == "--json")
      json = next();
    else if (a == "--conventions")
      conventions = true;
    else if (a == "--quiet")
      o.quiet = true;
    else if (a == "--mr")
      mr_mode = next();
    else if (a == "--compare")
      compare = next();
    else if (a == "--tolerance")
      tolerance = std::stod(next());
    else if (a == "-h" || a == "--help") {
      std::printf("see the header comment of tests/reference/pcl_scan_pairs.cpp\n");
      return 0;
    } else {
      Fail("unknown argument '" + a + "'");
    }
  }
  if (conf.empty()) Fail("--conf FILE is required");
  if (vp == "z")
    o.viewpoint = {0.f, 0.f, 1e3f};
  else if (vp == "origin")
    o.viewpoint = Eigen::Vector3f::Zero();
  else {
    const auto v = Split(vp, ',');
    if (v.size() != 3) Fail("--viewpoint: expected z, origin or X,Y,Z");
    o.viewpoint = {std::stof(v[0]), std::stof(v[1]), std::stof(v[2])};
  }
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  std::vector<Scan> scans = ReadConf(conf);
  std::vector<std::pair<int, int>> pairs;
  if (pairs_arg.empty() || pairs_arg == "consecutive") {
    for (size_t i = 0; i < scans.size(); ++i)
      if (scans.size() > 1)
        pairs.push_back({static_cast<int>(i), static_cast<int>((i + 1) % scans.size())});
  } else {
    for (const auto& item : Split(pairs_arg, ',')) {
      const size_t c = item.find(':');
      if (c == std::string::npos) Fail("--pairs: expected S:M, got '" + item + "'");
      pairs.push_back({FindScan(scans, item.substr(0, c)), FindScan(scans, item.substr(c + 1))});
    }
  }
  std::vector<char> need(scans.size(), conventions ? 1 : 0);
  for (const auto& [a, b] : pairs) need[a] = need[b] = 1;
  for (size_t i = 0; i < scans.size(); ++i)
    if (need[i]) {
      scans[i].points = ReadPlyVertices(scans[i].file);
      if (scans[i].points.size() < 10) Fail(scans[i].file + ": fewer than 10 vertices");
    }
  if (conventions) {
    Conventions(scans, pairs);
    return 0;
  }
  if (mr_mode == "mean") {  // the mean over every scan of the .conf (a dataset-level mr)
    double sum = 0;
    for (auto& s : scans) {
      if (s.points.empty()) s.points = ReadPlyVertices(s.file);
      sum += MeanNnDistance(ToPcl(s.points));
    }
    o.fixed_mr = sum / static_cast<double>(scans.size());
    if (!o.quiet) std::printf("mr = %.6g (mean over the %zu scans)\n", o.fixed_mr, scans.size());
  } else if (mr_mode != "model") {
    Fail("--mr: expected model or mean");
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Result> all;
  for (const auto& [a, b] : pairs) {
    const auto r = RunPair(scans, a, b, o);
    all.insert(all.end(), r.begin(), r.end());
  }
  // Over pairs per (descriptor, scale): the mean AUC (with its range) and the pooled AUC (one
  // precision-recall curve over every pair's records, as one harness job over all pairs gives).
  if (pairs.size() > 1) {
    std::vector<Result> pooled;
    for (double s : o.scales)
      for (const auto& d : o.descriptors) {
        double sum = 0, lo = 1e9, hi = -1e9;
        int n = 0;
        Result p;
        p.scene = p.model = "pooled";
        p.descriptor = d;
        p.scale = s;
        p.noise_mr = o.noise_mr;
        for (const auto& r : all)
          if (r.scale == s && r.descriptor == d) {
            sum += r.auc;
            lo = std::min(lo, r.auc);
            hi = std::max(hi, r.auc);
            ++n;
            p.correspondences += r.correspondences;
            p.invalid += r.invalid;
            p.references += r.references;
            p.seconds += r.seconds;
            p.mr += r.mr / static_cast<double>(pairs.size());
            p.records.insert(p.records.end(), r.records.begin(), r.records.end());
          }
        p.auc = Auc(p.records, p.correspondences);
        if (!o.quiet)
          std::printf(
              "over %d pairs %-4s scale %4.1f mr noise %.2f mr: mean AUC %.4f [%.4f, %.4f], "
              "pooled AUC %.4f\n",
              n, d.c_str(), s, o.noise_mr, sum / n, lo, hi, p.auc);
        pooled.push_back(std::move(p));
      }
    all.insert(all.end(), pooled.begin(), pooled.end());
  }
  if (!o.quiet)
    std::printf("total %.1f s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!json.empty()) WriteJson(json, all);
  if (!compare.empty()) {
    std::vector<Result> pooled;
    for (const auto& r : all)
      if (r.scene == "pooled" || pairs.size() == 1) pooled.push_back(r);
    return Compare(compare, pooled, tolerance) == 0 ? 0 : 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_scan_pairs_reference: %s\n", e.what());
    return 2;
  }
}
