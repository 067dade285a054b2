#include "experiments/chapter5/stages.h"

#include "core/features3d/sbp.h"
#include "core/features3d/voxel_index.h"
#include "core/keypoints3d/pcl_detectors.h"
#include "core/util/hash.h"
#include "core/util/timer.h"

namespace hribench::exp::ch5 {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kCandidatesStage{"sbp_candidates", "1"};
const StageVersion kIssStage{"iss3d_keypoints", "1"};
const StageVersion kHarrisStage{"harris3d_keypoints", "1"};
const StageVersion kDescriptorsStage{"descriptors", "1"};
}  // namespace

namespace f3 = hribench::features3d;
namespace k3 = hribench::keypoints3d;
using Eigen::Vector3f;

std::string CloudHash(const std::vector<Vector3f>& pts) {
  Sha256 h;
  h.Update(pts.data(), pts.size() * sizeof(Vector3f));
  return h.HexDigest();
}
std::string IndicesHash(const std::vector<int>& idx) {
  Sha256 h;
  h.Update(idx.data(), idx.size() * sizeof(int));
  return h.HexDigest();
}

Cloud SceneCloud(const cloud::BenchmarkScene& s, const std::string& hash) {
  return {&s.cloud.points, &s.faces, hash, s.viewpoint, &s.cloud.normals};
}
Cloud ModelCloud(const cloud::BenchmarkModel& m, const std::string& hash) {
  return {&m.mesh.vertices, &m.mesh.faces, hash, m.viewpoint, &m.normals};
}

std::vector<Vector3f> Gather(const std::vector<Vector3f>& pts, const std::vector<int>& idx) {
  std::vector<Vector3f> out;
  out.reserve(idx.size());
  for (int i : idx) out.push_back(pts[i]);
  return out;
}

// U_T candidates of an SBP detector variant on one cloud.
k3::SbpCandidates StageCandidates(JobContext& ctx, const Cloud& c, k3::SbpDetectorVariant v,
                                  double R, int min_nb, double* seconds) {
  StageSpec spec{kCandidatesStage.name,
                 {{"variant", Value(k3::SbpDetectorVariantName(v))},
                  {"radius", Value(R)},
                  {"min_neighbours", Value(min_nb)}},
                 {c.hash},
                 kCandidatesStage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    k3::SbpDetectorOptions o;
    o.variant = v;
    o.radius = R;
    o.min_neighbours = min_nb;
    o.threads = 1;  // timing per point is reported; jobs run in parallel instead
    Timer t;
    const k3::SbpCandidates cand = k3::ComputeSbpCandidates(*c.points, o);
    Writer w;
    w.Pod<double>(t.Seconds());
    w.Vec(cand.point);
    w.Vec(cand.u);
    return std::move(w).str();
  });
  Reader r(a.data);
  *seconds = r.Pod<double>();
  k3::SbpCandidates cand;
  cand.point = r.Vec<int>();
  cand.u = r.Vec<uint8_t>();
  return cand;
}

// Keypoints (sorted cloud indices) of ISS3D or Harris3D on one cloud.
std::vector<int> StagePclKeypoints(JobContext& ctx, const Chapter5Options& o, const Cloud& c,
                                   double mr, double* seconds) {
  const std::string& method = o.method;
  const double scale = o.scale;
  ParamMap p;
  k3::IssOptions iss;
  k3::Harris3dOptions harris;
  if (method == "det_iss") {
    const bool follow = o.iss.follow_scale;
    iss.salient_radius = (follow ? scale : o.iss.salient_mr) * mr;
    iss.non_max_radius = (follow ? scale * 2.0 / 3.0 : o.iss.nonmax_mr) * mr;
    iss.gamma_21 = o.iss.gamma_21;
    iss.gamma_32 = o.iss.gamma_32;
    iss.min_neighbours = o.iss.min_neighbours;
    p = {{"salient", Value(iss.salient_radius)},
         {"nonmax", Value(iss.non_max_radius)},
         {"g21", Value(iss.gamma_21)},
         {"g32", Value(iss.gamma_32)},
         {"min_nb", Value(iss.min_neighbours)}};
  } else {
    const bool follow = o.harris.follow_scale;
    harris.radius = (follow ? scale : o.harris.radius_mr) * mr;
    harris.threshold = o.harris.threshold;
    p = {{"radius", Value(harris.radius)}, {"threshold", Value(harris.threshold)}};
  }
  const StageVersion& stage = method == "det_iss" ? kIssStage : kHarrisStage;
  StageSpec spec{stage.name, p, {c.hash}, stage.version};
  const Artifact a = ctx.Stage(spec, [&] {
    Timer t;
    const std::vector<int> kp = method == "det_iss" ? k3::DetectIss3d(*c.points, iss)
                                                    : k3::DetectHarris3d(*c.points, harris);
    Writer w;
    w.Pod<double>(t.Seconds());
    w.Vec(kp);
    return std::move(w).str();
  });
  Reader r(a.data);
  *seconds = r.Pod<double>();
  return r.Vec<int>();
}

std::vector<Vector3f> StageNormals(JobContext& ctx, const Cloud& c, double radius) {
  const bool faces = c.faces && !c.faces->empty();
  // Not a StageVersion: "normals" is at version 1 for meshes and 2 otherwise (a declaration is
  // one version per name), so reruns of jobs after a change here need --force.
  StageSpec spec{"normals", {{"radius", Value(radius)}}, {c.hash}, "1"};
  const bool by_file = !faces && c.file_normals && !c.file_normals->empty();
  if (faces) {
    spec.input_hashes.push_back(StrCat("faces", c.faces->size()));
  } else if (by_file) {
    Sha256 h;
    h.Update(c.file_normals->data(), c.file_normals->size() * sizeof(Vector3f));
    spec.input_hashes.push_back("file_normals:" + h.HexDigest());
    spec.code_version = "2";
  } else {  // the viewpoint is part of the key (a cloud re-oriented is another artifact)
    spec.params["viewpoint"] = Value(Value::List{Value(static_cast<double>(c.viewpoint.x())),
                                                 Value(static_cast<double>(c.viewpoint.y())),
                                                 Value(static_cast<double>(c.viewpoint.z()))});
    spec.code_version = "2";
  }
  const Artifact a = ctx.Stage(spec, [&] {
    const std::vector<Vector3f> n = f3::ComputeOrientedNormals(
        *c.points, c.faces ? *c.faces : std::vector<Eigen::Vector3i>{}, {radius, c.viewpoint},
        by_file ? *c.file_normals : std::vector<Vector3f>{});
    Writer w;
    w.Vec(n);
    return std::move(w).str();
  });
  Reader r(a.data);
  return r.Vec<Vector3f>();
}

Descriptors StageDescriptors(JobContext& ctx, const Cloud& c, const std::vector<int>& idx,
                             const std::string& method, double R, double normal_radius,
                             int min_nb) {
  std::vector<Vector3f> normals;  // PCL descriptors only; a stage of its own (not nested)
  if (method != "desc_sbp") normals = StageNormals(ctx, c, normal_radius);
  StageSpec spec{kDescriptorsStage.name,
                 {{"method", Value(method)}, {"radius", Value(R)}, {"min_nb", Value(min_nb)}},
                 {c.hash, IndicesHash(idx)},
                 kDescriptorsStage.version};
  if (method != "desc_sbp") spec.params["normal_radius"] = Value(normal_radius);
  const Artifact a = ctx.Stage(spec, [&] {
    Writer w;
    if (method == "desc_sbp") {
      Timer t;
      const f3::VoxelIndex index(*c.points, {R});
      std::vector<Vector3f> q;
      q.reserve(idx.size());
      for (int i : idx) q.push_back((*c.points)[i]);
      f3::SbpOptions o;
      o.radius = R;
      o.min_neighbours = min_nb;
      const auto res = f3::ComputeSbpBatch(*c.points, index, q, o, 1);
      const double secs = t.Seconds();
      std::vector<uint64_t> bits;
      std::vector<uint8_t> valid;
      for (const auto& code : res.codes) {
        bits.push_back(code.bits);
        valid.push_back(code.valid);
      }
      w.Pod<double>(secs);
      w.Vec(bits);
      w.Vec(valid);
    } else {
      f3::PclDescriptorOptions o;
      o.type = f3::ParsePclDescriptorType(method.substr(5));
      o.radius = R;
      Timer t;
      const f3::RealDescriptors d = f3::ComputePclDescriptors(*c.points, normals, idx, o);
      w.Pod<double>(t.Seconds());
      w.Pod<int32_t>(d.length);
      w.Vec(d.data);
      w.Vec(d.valid);
    }
    return std::move(w).str();
  });
  Reader r(a.data);
  Descriptors d;
  d.seconds = r.Pod<double>();
  if (method == "desc_sbp") {
    d.codes = r.Vec<uint64_t>();
    d.valid = r.Vec<uint8_t>();
  } else {
    d.real.length = r.Pod<int32_t>();
    d.real.data = r.Vec<float>();
    d.real.valid = r.Vec<uint8_t>();
    d.valid = d.real.valid;
  }
  return d;
}

}  // namespace hribench::exp::ch5
