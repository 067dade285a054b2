#include "core/synth/vlp16.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

#include "core/util/error.h"

namespace hribench::synth {

std::string Vlp16Options::Check() const {
  if (rings < 1 || rings > 255) return "rings: expected 1..255";
  if (!(max_elevation_deg >= min_elevation_deg) || std::abs(min_elevation_deg) >= 90 ||
      std::abs(max_elevation_deg) >= 90)
    return "elevations: expected -90 < min_elevation_deg <= max_elevation_deg < 90";
  if (!(azimuth_step_deg > 0 && azimuth_step_deg <= 360))
    return "azimuth_step_deg: expected (0, 360]";
  if (!(rate_hz > 0)) return "rate_hz: expected > 0";
  if (!(min_range >= 0 && max_range > min_range))
    return "ranges: expected 0 <= min_range < max_range";
  if (!(range_noise_sigma >= 0)) return "range_noise_sigma: expected >= 0";
  if (!(dropout >= 0 && dropout < 1)) return "dropout: expected in [0, 1)";
  return "";
}

int Vlp16Options::azimuth_steps() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / azimuth_step_deg)));
}

namespace {
RTCScene NewMeshScene(RTCDevice device, const Mesh& mesh) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertices.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vb[3 * i + k] = mesh.vertices[i][k];
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.faces.size()));
  const int nv = static_cast<int>(mesh.vertices.size());
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (mesh.faces[f][k] < 0 || mesh.faces[f][k] >= nv)
        throw Error(StrCat("LidarScene: mesh '", mesh.name, "' face ", f, " vertex index ",
                           mesh.faces[f][k], " out of range [0, ", nv, ")"));
      ib[3 * f + k] = static_cast<unsigned>(mesh.faces[f][k]);
    }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return scene;
}

void SetTransform(RTCGeometry g, const Eigen::Affine3f& T) {
  float xfm[12];  // 3x4 column major
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) xfm[3 * c + r] = T.matrix()(r, c);
  rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
  rtcCommitGeometry(g);
}
}  // namespace

struct LidarScene::Impl {
  RTCDevice device = nullptr;
  RTCScene top = nullptr;
  Mesh static_mesh;
  std::vector<Mesh> prototypes;
  std::vector<int> instance_proto;
  std::vector<RTCScene> proto_scenes;
  RTCScene static_scene = nullptr;
  std::vector<RTCGeometry> instances;  // instance geometries (ids 1.. in top; 0 = static)
  std::vector<char> visible;
  bool committed = false;

  Impl() {
    device = rtcNewDevice("threads=1,set_affinity=0");
    HRIBENCH_CHECK_MSG(device != nullptr, "rtcNewDevice failed");
  }
  ~Impl() {
    for (RTCGeometry g : instances) rtcReleaseGeometry(g);
    if (top) rtcReleaseScene(top);
    for (RTCScene s : proto_scenes) rtcReleaseScene(s);
    if (static_scene) rtcReleaseScene(static_scene);
    if (device) rtcReleaseDevice(device);
  }
};

LidarScene::LidarScene() : impl_(std::make_unique<Impl>()) {}
LidarScene::~LidarScene() = default;

void LidarScene::AddStaticMesh(const Mesh& mesh) {
  HRIBENCH_CHECK_MSG(!impl_->committed, "AddStaticMesh after Commit");
  Mesh& s = impl_->static_mesh;
  const int base = static_cast<int>(s.vertices.size());
  s.vertices.insert(s.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
  for (const auto& f : mesh.faces) s.faces.push_back(f + Eigen::Vector3i::Constant(base));
}

int LidarScene::AddPrototype(const Mesh& mesh) {
  HRIBENCH_CHECK_MSG(!impl_->committed, "AddPrototype after Commit");
  impl_->prototypes.push_back(mesh);
  return static_cast<int>(impl_->prototypes.size()) - 1;
}

int LidarScene::AddInstance(int prototype) {
  HRIBENCH_CHECK_MSG(!impl_->committed, "AddInstance after Commit");
  HRIBENCH_CHECK(prototype >= 0 && prototype < static_cast<int>(impl_->prototypes.size()));
  impl_->instance_proto.push_back(prototype);
  return static_cast<int>(impl_->instance_proto.size()) - 1;
}

int LidarScene::num_instances() const { return static_cast<int>(impl_->instance_proto.size()); }

void LidarScene::Commit() {
  Impl& m = *impl_;
  HRIBENCH_CHECK_MSG(!m.committed, "LidarScene::Commit twice");
  m.top = rtcNewScene(m.device);
  // The top level holds only instances: a rebuild is over a few bounding boxes.
  rtcSetSceneFlags(m.top, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(m.top, RTC_BUILD_QUALITY_LOW);
  m.static_scene = NewMeshScene(m.device, m.static_mesh);
  rtcCommitScene(m.static_scene);
  RTCGeometry sg = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(sg, m.static_scene);
  SetTransform(sg, Eigen::Affine3f::Identity());
  rtcAttachGeometryByID(m.top, sg, 0);
  rtcReleaseGeometry(sg);
  for (const Mesh& p : m.prototypes) {
    m.proto_scenes.push_back(NewMeshScene(m.device, p));
    rtcCommitScene(m.proto_scenes.back());
  }
  for (size_t i = 0; i < m.instance_proto.size(); ++i) {
    RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, m.proto_scenes[m.instance_proto[i]]);
    SetTransform(g, Eigen::Affine3f::Identity());
    rtcAttachGeometryByID(m.top, g, static_cast<unsigned>(i + 1));
    rtcDisableGeometry(g);
    m.instances.push_back(g);  // keeps a reference for per-frame updates
  }
  m.visible.assign(m.instances.size(), 0);
  rtcCommitScene(m.top);
  const RTCError err = rtcGetDeviceError(m.device);
  HRIBENCH_CHECK_MSG(err == RTC_ERROR_NONE, "Embree error ", static_cast<int>(err));
  m.committed = true;
}

void LidarScene::SetInstance(int instance, const Eigen::Affine3f& T_world_object, bool visible) {
  Impl& m = *impl_;
  HRIBENCH_CHECK(m.committed && instance >= 0 && instance < static_cast<int>(m.instances.size()));
  RTCGeometry g = m.instances[instance];
  SetTransform(g, T_world_object);
  if (visible && !m.visible[instance]) rtcEnableGeometry(g);
  if (!visible && m.visible[instance]) rtcDisableGeometry(g);
  m.visible[instance] = visible ? 1 : 0;
}

void LidarScene::Update() {
  HRIBENCH_CHECK(impl_->committed);
  rtcCommitScene(impl_->top);
}

LidarScan LidarScene::Scan(const Vlp16Options& o, const Rigid3d& T_world_sensor, Rng* rng) const {
  HRIBENCH_CHECK_MSG(impl_->committed, "LidarScene::Scan before Commit");
  HRIBENCH_CHECK_MSG(o.Check().empty(), o.Check());
  const int steps = o.azimuth_steps();
  const double deg = M_PI / 180.0;
  std::vector<Eigen::Vector3d> ring_dirs(o.rings);
  std::vector<double> cos_e(o.rings), sin_e(o.rings);
  for (int r = 0; r < o.rings; ++r) {
    const double e =
        o.rings == 1
            ? o.min_elevation_deg
            : o.min_elevation_deg + r * (o.max_elevation_deg - o.min_elevation_deg) / (o.rings - 1);
    cos_e[r] = std::cos(e * deg);
    sin_e[r] = std::sin(e * deg);
  }
  const Eigen::Matrix3d R = T_world_sensor.linear();
  const Eigen::Vector3f origin = T_world_sensor.translation().cast<float>();
  LidarScan scan;
  scan.points.reserve(static_cast<size_t>(steps) * o.rings);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int a = 0; a < steps; ++a) {
    const double az = a * 360.0 / steps;
    const double ca = std::cos(az * deg), sa = std::sin(az * deg);
    for (int r = 0; r < o.rings; ++r) {
      const Eigen::Vector3d d_s(cos_e[r] * ca, cos_e[r] * sa, sin_e[r]);
      const Eigen::Vector3f d = (R * d_s).cast<float>();
      RTCRayHit rh;
      rh.ray.org_x = origin.x();
      rh.ray.org_y = origin.y();
      rh.ray.org_z = origin.z();
      rh.ray.dir_x = d.x();
      rh.ray.dir_y = d.y();
      rh.ray.dir_z = d.z();
      rh.ray.tnear = static_cast<float>(o.min_range);
      rh.ray.tfar = static_cast<float>(o.max_range);
      rh.ray.time = 0.f;
      rh.ray.mask = ~0u;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->top, &ctx, &rh);
      if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
      // Always two draws per return, so the noise of a ray does not depend on earlier dropouts.
      const double u = rng->Uniform();
      const double n = rng->Normal();
      if (u < o.dropout) continue;
      const double range = rh.ray.tfar + o.range_noise_sigma * n;
      if (range < o.min_range || range > o.max_range) continue;
      scan.points.push_back((d_s * range).cast<float>());
      scan.ring.push_back(static_cast<uint8_t>(r));
      const unsigned inst = rh.hit.instID[0];
      scan.label.push_back(
          inst == RTC_INVALID_GEOMETRY_ID || inst == 0 ? -1 : static_cast<int32_t>(inst) - 1);
      scan.azimuth_deg.push_back(static_cast<float>(az));
    }
  }
  return scan;
}

Mesh MakeBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  Mesh m;
  m.name = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                            i & 4 ? hi.z() : lo.z());
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    m.faces.emplace_back(f[0], f[1], f[2]);
    m.faces.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

Mesh MakeCylinder(float radius, float height, int segments) {
  Mesh m;
  m.name = "cylinder";
  for (int i = 0; i < segments; ++i) {
    const float a = 2.f * static_cast<float>(M_PI) * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.f);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), height);
  }
  const int c0 = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.f, 0.f, 0.f);
  m.vertices.emplace_back(0.f, 0.f, height);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    m.faces.emplace_back(2 * i, 2 * j, 2 * j + 1);
    m.faces.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
    m.faces.emplace_back(c0, 2 * j, 2 * i);
    m.faces.emplace_back(c0 + 1, 2 * i + 1, 2 * j + 1);
  }
  return m;
}

}  // namespace hribench::synth
