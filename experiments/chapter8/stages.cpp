#include "experiments/chapter8/stages.h"

#include <algorithm>
#include <cmath>

#include "core/features3d/pcl_descriptors.h"
#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/sbp_detector.h"
#include "core/util/error.h"
#include "core/util/hash.h"
#include "core/util/timer.h"

namespace hribench::exp::ch8 {

// Stages of this experiment and their code versions (StageVersion: a bump also reruns the jobs
// that used the stage).
namespace {
const StageVersion kKeypointsStage{"ch8_keypoints", "1"};
const StageVersion kNormalsStage{"ch8_normals", "1"};
const StageVersion kDescriptorsStage{"ch8_descriptors", "1"};
const StageVersion kCoarseStage{"ch8_coarse", "1"};

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
using Eigen::Vector3f;
}  // namespace

const StageVersion& CoarseStage() { return kCoarseStage; }

std::string Hash(const void* p, size_t n) {
  Sha256 h;
  h.Update(p, n);
  return h.HexDigest();
}
std::string CloudHash(const std::vector<Vector3f>& v) {
  return Hash(v.data(), v.size() * sizeof(Vector3f));
}

// SBP keypoints (grid variant), at most `max` evenly strided.
std::vector<int> StageKeypoints(JobContext& ctx, const CloudRef& c, double R,
                                const std::string& rule, int max, double* secs) {
  StageSpec spec{kKeypointsStage.name,
                 {{"radius", Value(R)}, {"rule", Value(rule)}, {"max", Value(max)}},
                 {c.hash},
                 kKeypointsStage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    Timer t;
    k3::SbpDetectorOptions o;
    o.radius = R;
    std::vector<int> kp =
        k3::DetectSbpKeypoints(c.points, o, k3::ParseSelectionRule(rule)).keypoints;
    if (static_cast<int>(kp.size()) > max) {
      std::vector<int> sub;
      for (int k = 0; k < max; ++k) sub.push_back(kp[static_cast<size_t>(k) * kp.size() / max]);
      kp = std::move(sub);
    }
    Writer w;
    w.Vec(kp);
    return StageOutput{std::move(w).str(), {t.Seconds()}};
  });
  *secs = a.timings.empty() ? 0 : a.timings[0];
  Reader r(a.data);
  return r.Vec<int>();
}

std::vector<Vector3f> StageNormals(JobContext& ctx, const CloudRef& c, double radius) {
  StageSpec spec{kNormalsStage.name,
                 {{"radius", Value(radius)},
                  {"viewpoint", Value(StrCat(c.viewpoint.transpose()))},
                  {"faces", Value(static_cast<int64_t>(c.faces.size()))}},
                 {c.hash},
                 kNormalsStage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    w.Vec(f3::ComputeOrientedNormals(c.points, c.faces, {radius, c.viewpoint}));
    return std::move(w).str();
  });
  Reader r(a.data);
  return r.Vec<Vector3f>();
}

Desc StageDescriptors(JobContext& ctx, const CloudRef& c, const std::vector<int>& kp,
                      const std::string& type, double R, double normal_radius) {
  StageSpec spec{kDescriptorsStage.name,
                 {{"type", Value(type)}, {"radius", Value(R)}},
                 {c.hash, Hash(kp.data(), kp.size() * sizeof(int))},
                 kDescriptorsStage.version};
  if (type != "sbp") spec.params["normal_radius"] = Value(normal_radius);
  std::vector<Vector3f> normals;
  if (type != "sbp") normals = StageNormals(ctx, c, normal_radius);
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    Timer t;
    if (type == "sbp") {
      const f3::VoxelIndex index(c.points, {R});
      std::vector<Vector3f> q;
      for (int i : kp) q.push_back(c.points[i]);
      f3::SbpOptions o;
      o.radius = R;
      std::vector<uint64_t> bits;
      std::vector<uint8_t> valid;
      for (const auto& code : f3::ComputeSbpBatch(c.points, index, q, o, 1).codes) {
        bits.push_back(code.bits);
        valid.push_back(code.valid);
      }
      w.Pod<int32_t>(0);
      w.Vec(bits);
      w.Vec(valid);
    } else {
      f3::PclDescriptorOptions o;
      o.type = f3::ParsePclDescriptorType(type);
      o.radius = R;
      const f3::RealDescriptors d = f3::ComputePclDescriptors(c.points, normals, kp, o);
      w.Pod<int32_t>(d.length);
      w.Vec(d.data);
      w.Vec(d.valid);
    }
    const double secs = t.Seconds();
    return StageOutput{std::move(w).str(), {secs}};
  });
  Reader r(a.data);
  Desc d;
  d.dim = r.Pod<int32_t>();
  if (d.dim == 0) {
    d.codes = r.Vec<uint64_t>();
  } else {
    d.real = r.Vec<float>();
  }
  d.valid = r.Vec<uint8_t>();
  d.seconds = a.timings.empty() ? 0 : a.timings[0];
  return d;
}

// Nearest-pair matching with invalid descriptors on either side excluded.
std::vector<eval::NearestPair> Match(const Desc& q, const Desc& ref) {
  std::vector<int> qi, ri;
  for (size_t i = 0; i < q.valid.size(); ++i)
    if (q.valid[i]) qi.push_back(static_cast<int>(i));
  for (size_t i = 0; i < ref.valid.size(); ++i)
    if (ref.valid[i]) ri.push_back(static_cast<int>(i));
  std::vector<eval::NearestPair> sub;
  if (q.dim == 0) {
    std::vector<uint64_t> a, b;
    for (int i : qi) a.push_back(q.codes[i]);
    for (int i : ri) b.push_back(ref.codes[i]);
    sub = eval::MatchHamming(a, b);
  } else {
    std::vector<float> a, b;
    for (int i : qi)
      a.insert(a.end(), q.real.begin() + i * q.dim, q.real.begin() + (i + 1) * q.dim);
    for (int i : ri)
      b.insert(b.end(), ref.real.begin() + i * ref.dim, ref.real.begin() + (i + 1) * ref.dim);
    sub = eval::MatchL2(a, b, q.dim);
  }
  std::vector<eval::NearestPair> out(q.valid.size());
  for (size_t k = 0; k < qi.size(); ++k) {
    out[qi[k]] = sub[k];
    out[qi[k]].best = sub[k].best < 0 ? -1 : ri[sub[k].best];
  }
  return out;
}

Rigid3d ReadPose(Reader& r) {
  Rigid3d T = Rigid3d::Identity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) T.matrix()(i, j) = r.Pod<double>();
  return T;
}
void WritePose(Writer& w, const Rigid3d& T) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) w.Pod<double>(T.matrix()(i, j));
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace hribench::exp::ch8
