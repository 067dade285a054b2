#include "core/registration/registration.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/eval/matching.h"
#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/registration/ceres_refine.h"
#include "core/registration/pcl_prerejective.h"
#include "core/util/rng.h"

namespace hribench::registration {
namespace {

using Eigen::Vector3f;

// A closed, asymmetric bumpy blob (unit size, ~spacing apart) sampled on a (theta, phi) grid.
std::vector<Vector3f> Blob(double spacing) {
  std::vector<Vector3f> p;
  const int nt = static_cast<int>(M_PI / spacing);
  for (int i = 0; i <= nt; ++i) {
    const double th = M_PI * i / nt;
    const int np = std::max(1, static_cast<int>(2 * M_PI * std::sin(th) / spacing));
    for (int j = 0; j < np; ++j) {
      const double ph = 2 * M_PI * (j + 0.5 * (i % 2)) / np;
      const double r = 1.0 + 0.18 * std::sin(3 * th) * std::cos(2 * ph) +
                       0.10 * std::cos(5 * ph + th) + 0.25 * std::cos(th) * (std::cos(th) > 0);
      p.emplace_back(static_cast<float>(1.3 * r * std::sin(th) * std::cos(ph)),
                     static_cast<float>(0.9 * r * std::sin(th) * std::sin(ph)),
                     static_cast<float>(r * std::cos(th)));
    }
  }
  return p;
}

Rigid3d TruePose() {
  Rigid3d T = Rigid3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.9, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(0.4, -1.2, 2.5);
  return T;
}

// The view: model points with x > -0.3 (a partial view), moved by T, with Gaussian noise.
std::vector<Vector3f> View(const std::vector<Vector3f>& model, const Rigid3d& T, double sigma,
                           uint64_t seed) {
  Rng rng(seed);
  std::vector<Vector3f> v;
  for (const Vector3f& p : model) {
    if (p.x() < -0.3f) continue;
    Eigen::Vector3d q = T * p.cast<double>();
    for (int k = 0; k < 3; ++k) q[k] += rng.Normal(0, sigma);
    v.push_back(q.cast<float>());
  }
  return v;
}

}  // namespace

TEST_CASE("Umeyama recovers a rigid transform exactly", "[registration]") {
  const std::vector<Vector3f> m = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  std::vector<Vector3f> v;
  for (const auto& p : m) v.push_back((TruePose() * p.cast<double>()).cast<float>());
  const Rigid3d T = Umeyama(m, v);
  CHECK(RotationErrorDeg(T, TruePose()) < 1e-3);
  CHECK(TranslationError(T, TruePose(), Vector3f::Zero()) < 1e-5);
}

TEST_CASE("FilterMatches applies the ratio test and the mutual check", "[registration]") {
  // view 0 -> model 1 (ratio 0.5, mutual), view 1 -> model 1 (ratio 0.5, not mutual),
  // view 2 -> model 0 (ratio 0.95), view 3 -> none.
  std::vector<eval::NearestPair> fwd = {{1, 1, 2}, {1, 1, 2}, {0, 0.95, 1}, {-1, 0, 0}};
  std::vector<eval::NearestPair> bwd = {{2, 0.95, 1}, {0, 1, 2}};
  CorrespondenceOptions o;
  o.max_ratio = 0.9;
  o.mutual = true;
  auto c = FilterMatches(fwd, bwd, o);
  REQUIRE(c.size() == 1);
  CHECK(c[0].view == 0);
  CHECK(c[0].model == 1);
  o.mutual = false;
  CHECK(FilterMatches(fwd, bwd, o).size() == 2);
  o.max_ratio = 1.0;
  CHECK(FilterMatches(fwd, bwd, o).size() == 3);
  o.max_ratio = 0;
  CHECK_FALSE(o.Check().empty());
}

TEST_CASE("RANSAC + Umeyama finds the pose among 70% outliers, same seed same result",
          "[registration]") {
  const std::vector<Vector3f> model = Blob(0.05);
  const Rigid3d T = TruePose();
  Rng rng(7);
  std::vector<Vector3f> mp, vp;
  std::vector<Correspondence> corr;
  for (int i = 0; i < 300; ++i) {
    const Vector3f p = model[rng.UniformInt(model.size())];
    mp.push_back(p);
    Eigen::Vector3d q = T * p.cast<double>();
    if (i % 10 >= 3) {  // outlier: a random other point
      q = T * model[rng.UniformInt(model.size())].cast<double>();
    }
    for (int k = 0; k < 3; ++k) q[k] += rng.Normal(0, 0.005);
    vp.push_back(q.cast<float>());
    corr.push_back({i, i, 0.5});
  }
  RansacOptions o;
  o.inlier_distance = 0.03;
  o.seed = 42;
  const RansacResult a = RansacUmeyama(mp, vp, corr, o);
  REQUIRE(a.ok);
  CHECK(RotationErrorDeg(a.T_view_model, T) < 1.0);
  CHECK(TranslationError(a.T_view_model, T, Vector3f::Zero()) < 0.02);
  CHECK(a.inliers.size() >= 85);
  const RansacResult b = RansacUmeyama(mp, vp, corr, o);
  CHECK(b.T_view_model.matrix() == a.T_view_model.matrix());
  CHECK(b.iterations == a.iterations);
  // Too few correspondences: a clear failure, not a crash.
  const RansacResult c = RansacUmeyama(mp, vp, {corr[0], corr[1]}, o);
  CHECK_FALSE(c.ok);
  CHECK(c.message.find("fewer than 3") != std::string::npos);
}

TEST_CASE("point-to-plane ICP and the Ceres robust solve converge from a perturbed pose",
          "[registration]") {
  const std::vector<Vector3f> model = Blob(0.03);
  const auto normals = features3d::ComputePclNormals(model, {0.09, Vector3f::Zero()});
  const Rigid3d T = TruePose();
  std::vector<Vector3f> view = View(model, T, 0.002, 3);
  // Clutter: 20% of the view's size, uniform in a box around it (robust loss territory).
  Rng rng(5);
  const size_t clutter = view.size() / 5;
  for (size_t i = 0; i < clutter; ++i)
    view.push_back((T * Eigen::Vector3d(rng.Uniform(-2, 2), rng.Uniform(-2, 2), rng.Uniform(-2, 2)))
                       .cast<float>());
  Rigid3d init = T;
  init.linear() = init.linear() * Eigen::AngleAxisd(0.08, Eigen::Vector3d(1, 1, 0).normalized())
                                      .toRotationMatrix();
  init.translation() += Eigen::Vector3d(0.04, -0.03, 0.02);
  const Vector3f c = Vector3f::Zero();
  REQUIRE(RotationErrorDeg(init, T) > 4.0);
  REQUIRE(TranslationError(init, T, c) > 0.04);

  IcpOptions io;
  io.max_correspondence_distance = 0.15;
  const RefineResult icp = PointToPlaneIcp(model, normals, view, init, io);
  CHECK(RotationErrorDeg(icp.T_view_model, T) < 0.5);
  CHECK(TranslationError(icp.T_view_model, T, c) < 0.01);
  CHECK(icp.final_rms < icp.initial_rms);

  for (RobustLoss loss : {RobustLoss::kHuber, RobustLoss::kCauchy}) {
    CeresRefineOptions co;
    co.loss = loss;
    co.loss_scale = 0.01;
    co.max_correspondence_distance = 0.15;
    const RefineResult r = CeresPointToPlane(model, normals, view, init, co);
    INFO(r.report);
    CHECK(RotationErrorDeg(r.T_view_model, T) < 0.5);
    CHECK(TranslationError(r.T_view_model, T, c) < 0.01);
    CHECK(r.report.find("Ceres Solver Report") != std::string::npos);
  }
  CHECK(ParseRobustLoss("cauchy") == RobustLoss::kCauchy);
  CHECK_THROWS_WITH(ParseRobustLoss("tukey"), Catch::Contains("huber, cauchy, none"));
}

TEST_CASE("acceptance: the true pose passes, a wrong one fails", "[registration]") {
  const std::vector<Vector3f> model = Blob(0.03);
  const Rigid3d T = TruePose();
  const std::vector<Vector3f> view = View(model, T, 0.002, 4);
  AcceptanceOptions o;
  o.max_mean_residual = 0.02;
  const Acceptance good = Accept(model, view, T, o);
  CHECK(good.accepted);
  CHECK(good.mean_residual < 0.01);
  Rigid3d bad = T;
  bad.linear() = bad.linear() * Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  CHECK_FALSE(Accept(model, view, bad, o).accepted);
}

TEST_CASE("SBP Hamming matches + RANSAC register a partial view", "[registration]") {
  const double spacing = 0.03, R = 10 * spacing;
  const std::vector<Vector3f> model = Blob(spacing);
  const Rigid3d T = TruePose();
  const std::vector<Vector3f> view = View(model, T, 0.1 * spacing, 11);
  keypoints3d::SbpDetectorOptions ko;
  ko.radius = R;
  auto detect = [&](const std::vector<Vector3f>& pts) {
    return keypoints3d::DetectSbpKeypoints(pts, ko, keypoints3d::ParseSelectionRule("N40"))
        .keypoints;
  };
  auto codes = [&](const std::vector<Vector3f>& pts, const std::vector<int>& kp,
                   std::vector<Vector3f>* at) {
    const features3d::VoxelIndex index(pts, {R});
    for (int i : kp) at->push_back(pts[i]);
    features3d::SbpOptions so;
    so.radius = R;
    std::vector<uint64_t> bits;
    for (const auto& c : features3d::ComputeSbpBatch(pts, index, *at, so).codes)
      bits.push_back(c.bits);
    return bits;
  };
  // The model's descriptors are dense (every point; precomputed, as in thesis 8.3), the view's at
  // SBP keypoints: the grid detector is axis-aligned, so its keypoints on the model and on the
  // rotated view are not the same surface points.
  std::vector<int> all(model.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<Vector3f> mk, vk;
  const auto mc = codes(model, all, &mk);
  const auto vc = codes(view, detect(view), &vk);
  REQUIRE(mk.size() > 20);
  REQUIRE(vk.size() > 20);
  CorrespondenceOptions co;
  co.max_ratio = 1.0;
  co.mutual = false;
  const auto corr = FilterMatches(eval::MatchHamming(vc, mc), eval::MatchHamming(mc, vc), co);
  RansacOptions ro;
  ro.inlier_distance = 2 * spacing;
  ro.min_sample_distance = 2 * spacing;
  ro.seed = 9;
  const RansacResult r = RansacUmeyama(mk, vk, corr, ro);
  INFO(r.Summary() << " of " << corr.size() << " correspondences");
  REQUIRE(r.ok);
  CHECK(RotationErrorDeg(r.T_view_model, T) < 5.0);
  CHECK(TranslationError(r.T_view_model, T, Vector3f::Zero()) < 5 * spacing);
}

TEST_CASE("PCL FPFH + SampleConsensusPrerejective registers the same view, reproducibly",
          "[registration]") {
  const double spacing = 0.03, R = 8 * spacing;
  const std::vector<Vector3f> model = Blob(spacing);
  const Rigid3d T = TruePose();
  const std::vector<Vector3f> view = View(model, T, 0.1 * spacing, 11);
  auto fpfh = [&](const std::vector<Vector3f>& pts, Vector3f vp, std::vector<Vector3f>* at) {
    const auto n = features3d::ComputePclNormals(pts, {3 * spacing, vp});
    std::vector<int> kp;
    for (size_t i = 0; i < pts.size(); i += 4) kp.push_back(static_cast<int>(i));
    for (int i : kp) at->push_back(pts[i]);
    features3d::PclDescriptorOptions o;
    o.type = features3d::PclDescriptorType::kFpfh;
    o.radius = R;
    return features3d::ComputePclDescriptors(pts, n, kp, o);
  };
  std::vector<Vector3f> mk, vk;
  // Normals towards the centre of the blob in both frames (consistent orientation).
  const auto md = fpfh(model, Vector3f::Zero(), &mk);
  const auto vd = fpfh(view, (T * Eigen::Vector3d::Zero()).cast<float>(), &vk);
  PrerejectiveOptions o;
  o.inlier_distance = 2 * spacing;
  o.seed = 3;
  const PrerejectiveResult a = FpfhPrerejective(mk, md.data, md.valid, vk, vd.data, vd.valid, o);
  INFO(a.Summary());
  REQUIRE(a.ok);
  CHECK(RotationErrorDeg(a.T_view_model, T) < 5.0);
  const PrerejectiveResult b = FpfhPrerejective(mk, md.data, md.valid, vk, vd.data, vd.valid, o);
  CHECK(b.T_view_model.matrix() == a.T_view_model.matrix());
}

}  // namespace hribench::registration
