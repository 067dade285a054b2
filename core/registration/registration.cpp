#include "core/registration/registration.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cloud/kdtree.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::registration {
namespace {

using Eigen::Vector3f;

std::vector<size_t> Strided(size_t n, int max_points) {
  std::vector<size_t> idx;
  const size_t m = (max_points <= 0 || n <= static_cast<size_t>(max_points))
                       ? n
                       : static_cast<size_t>(max_points);
  idx.reserve(m);
  for (size_t k = 0; k < m; ++k) idx.push_back(m == n ? k : k * n / m);
  return idx;
}

bool EdgesAgree(double a, double b, double r) {
  if (r <= 0) return true;
  if (a <= 0 || b <= 0) return false;
  const double q = a / b;
  return q >= 1.0 - r && q <= 1.0 / (1.0 - r);
}

}  // namespace

std::string CorrespondenceOptions::Check() const {
  if (!(max_ratio > 0 && max_ratio <= 1.0))
    return StrCat("CorrespondenceOptions.max_ratio: expected in (0, 1], got ", max_ratio);
  return "";
}

std::vector<Correspondence> FilterMatches(const std::vector<eval::NearestPair>& forward,
                                          const std::vector<eval::NearestPair>& backward,
                                          const CorrespondenceOptions& options) {
  const std::string err = options.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  std::vector<Correspondence> out;
  for (size_t j = 0; j < forward.size(); ++j) {
    const eval::NearestPair& f = forward[j];
    if (f.best < 0) continue;
    const double ratio = f.ratio();
    if (!(ratio < options.max_ratio)) continue;
    if (options.mutual) {
      if (static_cast<size_t>(f.best) >= backward.size()) continue;
      if (backward[f.best].best != static_cast<int>(j)) continue;
    }
    out.push_back({f.best, static_cast<int>(j), ratio});
  }
  return out;
}

std::string RansacOptions::Check() const {
  if (max_iterations < 1)
    return StrCat("RansacOptions.max_iterations: expected >= 1, got ", max_iterations);
  if (!(inlier_distance > 0))
    return StrCat("RansacOptions.inlier_distance: expected > 0, got ", inlier_distance);
  if (!(edge_similarity >= 0 && edge_similarity < 1))
    return StrCat("RansacOptions.edge_similarity: expected in [0, 1), got ", edge_similarity);
  if (!(min_sample_distance >= 0))
    return StrCat("RansacOptions.min_sample_distance: expected >= 0, got ", min_sample_distance);
  if (!(confidence > 0 && confidence <= 1))
    return StrCat("RansacOptions.confidence: expected in (0, 1], got ", confidence);
  if (min_inliers < 3) return StrCat("RansacOptions.min_inliers: expected >= 3, got ", min_inliers);
  return "";
}

std::string RansacResult::Summary() const {
  if (!ok) return "RANSAC failed: " + message;
  return StrCat("RANSAC: ", inliers.size(), " inliers after ", iterations, " hypotheses (",
                evaluated, " scored)");
}

Rigid3d Umeyama(const std::vector<Vector3f>& src, const std::vector<Vector3f>& dst) {
  HRIBENCH_CHECK(src.size() == dst.size() && src.size() >= 3);
  Eigen::Matrix3Xd a(3, src.size()), b(3, dst.size());
  for (size_t i = 0; i < src.size(); ++i) {
    a.col(static_cast<Eigen::Index>(i)) = src[i].cast<double>();
    b.col(static_cast<Eigen::Index>(i)) = dst[i].cast<double>();
  }
  Rigid3d T = Rigid3d::Identity();
  T.matrix() = Eigen::umeyama(a, b, false);
  return T;
}

RansacResult RansacUmeyama(const std::vector<Vector3f>& model_points,
                           const std::vector<Vector3f>& view_points,
                           const std::vector<Correspondence>& corr, const RansacOptions& o) {
  const std::string err = o.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  RansacResult res;
  const size_t n = corr.size();
  if (n < 3) {
    res.message = StrCat("fewer than 3 correspondences (", n, ")");
    return res;
  }
  for (const Correspondence& c : corr)
    HRIBENCH_CHECK(c.model >= 0 && static_cast<size_t>(c.model) < model_points.size() &&
                   c.view >= 0 && static_cast<size_t>(c.view) < view_points.size());
  const double thr2 = o.inlier_distance * o.inlier_distance;
  auto count_inliers = [&](const Rigid3d& T, std::vector<int>* inl) {
    const Eigen::Matrix3f R = T.linear().cast<float>();
    const Vector3f t = T.translation().cast<float>();
    int k = 0;
    if (inl) inl->clear();
    for (size_t i = 0; i < n; ++i) {
      const Vector3f d = R * model_points[corr[i].model] + t - view_points[corr[i].view];
      if (d.squaredNorm() <= thr2) {
        ++k;
        if (inl) inl->push_back(static_cast<int>(i));
      }
    }
    return k;
  };
  Rng rng(o.seed);
  int best = -1;
  Rigid3d best_T = Rigid3d::Identity();
  double needed = o.max_iterations;
  std::vector<Vector3f> s(3), d(3);
  int it = 0;
  for (; it < o.max_iterations && it < needed; ++it) {
    size_t k[3];
    k[0] = rng.UniformInt(n);
    do k[1] = rng.UniformInt(n); while (k[1] == k[0]);
    do k[2] = rng.UniformInt(n); while (k[2] == k[0] || k[2] == k[1]);
    bool reject = false;
    for (int a = 0; a < 3; ++a) {
      s[a] = model_points[corr[k[a]].model];
      d[a] = view_points[corr[k[a]].view];
    }
    for (int a = 0; a < 3 && !reject; ++a) {
      const int b = (a + 1) % 3;
      const double ls = (s[a] - s[b]).norm(), ld = (d[a] - d[b]).norm();
      if (ls < o.min_sample_distance || !EdgesAgree(ls, ld, o.edge_similarity)) reject = true;
    }
    if (!reject && (s[1] - s[0]).cross(s[2] - s[0]).norm() <= 1e-12f) reject = true;
    if (reject) continue;
    ++res.evaluated;
    const Rigid3d T = Umeyama(s, d);
    const int inl = count_inliers(T, nullptr);
    if (inl > best) {
      best = inl;
      best_T = T;
      const double w = static_cast<double>(inl) / static_cast<double>(n);
      const double p3 = w * w * w;
      if (o.confidence < 1.0 && p3 > 0) {
        needed = p3 >= 1.0 ? 1.0 : std::log(1.0 - o.confidence) / std::log(1.0 - p3);
      }
    }
  }
  res.iterations = it;
  if (best < o.min_inliers) {
    res.message = StrCat("best hypothesis has ", std::max(best, 0), " inliers (< ", o.min_inliers,
                         ") after ", it, " hypotheses");
    return res;
  }
  std::vector<int> inl;
  count_inliers(best_T, &inl);
  // Refit on all inliers, keep the refit if it does not lose inliers.
  std::vector<Vector3f> ms, vs;
  for (int i : inl) {
    ms.push_back(model_points[corr[i].model]);
    vs.push_back(view_points[corr[i].view]);
  }
  const Rigid3d refit = Umeyama(ms, vs);
  std::vector<int> inl2;
  if (count_inliers(refit, &inl2) >= static_cast<int>(inl.size())) {
    best_T = refit;
    inl = std::move(inl2);
  }
  res.ok = true;
  res.T_view_model = best_T;
  res.inliers = std::move(inl);
  return res;
}

std::string IcpOptions::Check() const {
  if (max_iterations < 1)
    return StrCat("IcpOptions.max_iterations: expected >= 1, got ", max_iterations);
  if (!(max_correspondence_distance > 0))
    return StrCat("IcpOptions.max_correspondence_distance: expected > 0, got ",
                  max_correspondence_distance);
  if (max_points < 0) return StrCat("IcpOptions.max_points: expected >= 0, got ", max_points);
  return "";
}

RefineResult PointToPlaneIcp(const std::vector<Vector3f>& model_points,
                             const std::vector<Vector3f>& model_normals,
                             const std::vector<Vector3f>& view_points, const Rigid3d& initial,
                             const IcpOptions& o) {
  const std::string err = o.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  HRIBENCH_CHECK(model_points.size() == model_normals.size());
  RefineResult res;
  res.T_view_model = initial;
  if (model_points.empty() || view_points.empty()) {
    res.report = "ICP: empty cloud";
    return res;
  }
  const cloud::KdTree tree(model_points);
  const std::vector<size_t> idx = Strided(view_points.size(), o.max_points);
  const float max_d2 = static_cast<float>(o.max_correspondence_distance *
                                          o.max_correspondence_distance);
  Rigid3d T_model_view = initial.inverse();
  for (int it = 0; it < o.max_iterations; ++it) {
    Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    double sse = 0;
    int pairs = 0;
    for (size_t i : idx) {
      const Eigen::Vector3d p = T_model_view * view_points[i].cast<double>();
      float d2 = 0;
      const int m = tree.Nearest(p.cast<float>(), &d2);
      if (m < 0 || d2 > max_d2) continue;
      const Eigen::Vector3d nrm = model_normals[m].cast<double>();
      if (!nrm.allFinite() || nrm.squaredNorm() < 0.5) continue;
      const double r = (p - model_points[m].cast<double>()).dot(nrm);
      Eigen::Matrix<double, 6, 1> J;
      J << p.cross(nrm), nrm;
      A += J * J.transpose();
      b -= J * r;
      sse += r * r;
      ++pairs;
    }
    if (pairs < 6) break;
    const double rms = std::sqrt(sse / pairs);
    if (it == 0) res.initial_rms = rms;
    res.final_rms = rms;
    res.correspondences = pairs;
    res.iterations = it + 1;
    const Eigen::Matrix<double, 6, 1> x = A.ldlt().solve(b);
    if (!x.allFinite()) break;
    const double angle = x.head<3>().norm();
    Rigid3d dT = Rigid3d::Identity();
    if (angle > 0) dT.linear() = Eigen::AngleAxisd(angle, x.head<3>() / angle).toRotationMatrix();
    dT.translation() = x.tail<3>();
    T_model_view = dT * T_model_view;
    if (angle < o.rotation_tolerance && x.tail<3>().norm() < o.translation_tolerance) break;
  }
  res.T_view_model = T_model_view.inverse();
  res.report = StrCat("ICP point-to-plane: ", res.iterations, " iterations, ", res.correspondences,
                      " pairs, rms ", res.initial_rms, " -> ", res.final_rms);
  return res;
}

std::string AcceptanceOptions::Check() const {
  if (!(max_mean_residual > 0))
    return StrCat("AcceptanceOptions.max_mean_residual: expected > 0, got ", max_mean_residual);
  if (!(clip_distance >= 0))
    return StrCat("AcceptanceOptions.clip_distance: expected >= 0, got ", clip_distance);
  return "";
}

std::string Acceptance::Summary() const {
  return StrCat(accepted ? "accepted" : "rejected", ": mean residual ", mean_residual);
}

Acceptance Accept(const std::vector<Vector3f>& model_points,
                  const std::vector<Vector3f>& view_points, const Rigid3d& T_view_model,
                  const AcceptanceOptions& o) {
  const std::string err = o.Check();
  HRIBENCH_CHECK_MSG(err.empty(), err);
  Acceptance a;
  if (model_points.empty() || view_points.empty()) {
    a.mean_residual = std::numeric_limits<double>::infinity();
    return a;
  }
  const cloud::KdTree tree(model_points);
  const Rigid3d T_model_view = T_view_model.inverse();
  double sum = 0;
  const std::vector<size_t> idx = Strided(view_points.size(), o.max_points);
  for (size_t i : idx) {
    float d2 = 0;
    tree.Nearest((T_model_view * view_points[i].cast<double>()).cast<float>(), &d2);
    double d = std::sqrt(static_cast<double>(d2));
    if (o.clip_distance > 0) d = std::min(d, o.clip_distance);
    sum += d;
  }
  a.mean_residual = sum / static_cast<double>(idx.size());
  a.accepted = a.mean_residual < o.max_mean_residual;
  return a;
}

double RotationErrorDeg(const Rigid3d& e, const Rigid3d& t) {
  const Eigen::Matrix3d R = e.linear().transpose() * t.linear();
  const double c = std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

double TranslationError(const Rigid3d& e, const Rigid3d& t, const Vector3f& c) {
  const Eigen::Vector3d p = c.cast<double>();
  return (e * p - t * p).norm();
}

}  // namespace hribench::registration
