// Tour, rendering and training views of the synthetic home (home.h).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/synth/home.h"
#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"

namespace hribench::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Camera looking along `yaw` (world, about z), pitched down by `pitch` (rad), at `p`.
Rigid3d CameraPose(const Eigen::Vector3d& p, double yaw, double pitch) {
  const Eigen::Vector3d f(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                          -std::sin(pitch));
  const Eigen::Vector3d r(std::sin(yaw), -std::cos(yaw), 0);
  const Eigen::Vector3d d = f.cross(r);
  Rigid3d T = Rigid3d::Identity();
  T.linear().col(0) = r;
  T.linear().col(1) = d;
  T.linear().col(2) = f;
  T.translation() = p;
  return T;
}

// Camera at `p` looking at `target`.
Rigid3d LookAt(const Eigen::Vector3d& p, const Eigen::Vector3d& target) {
  const Eigen::Vector3d v = target - p;
  return CameraPose(p, std::atan2(v.y(), v.x()), std::atan2(-v.z(), v.head<2>().norm()));
}

struct Waypoint {
  Eigen::Vector2d p;
  Eigen::Vector2d look;  // floor point the camera heads towards
  int room;
};

}  // namespace

std::string TourOptions::Check() const {
  if (frames < 2) return "frames: expected >= 2";
  if (!(fps > 0)) return "fps: expected > 0";
  if (!(camera_height > 0.3 && camera_height < 2.2))
    return "camera_height: expected in (0.3, 2.2) m";
  if (room_order.empty()) return "room_order: expected at least one room";
  for (int r : room_order)
    if (r < 0 || r > 2)
      return "room_order: expected room indices 0 (kitchen), 1 (living), 2 (dining)";
  if (!(exposure_gain > 0)) return "exposure_gain: expected > 0";
  return kinect.Check();
}

std::vector<HomePose> PlanHomeTour(const HomeLayout& L, const TourOptions& opt) {
  const std::string err = opt.Check();
  if (!err.empty()) throw Error("TourOptions: " + err);
  // Per visit: a loop around the room's centre (inset from the walls), the camera looking across
  // the centre, so every wall and the furniture in the middle are seen; between visits the robot
  // passes through the openings (y = 1.75 m) looking ahead.
  std::vector<Waypoint> wps;
  const double door_y = 1.75;
  for (size_t v = 0; v < opt.room_order.size(); ++v) {
    const int r = opt.room_order[v];
    const Eigen::Vector4d& R = L.room_rects[static_cast<size_t>(r)];
    const Eigen::Vector2d c(0.5 * (R[0] + R[2]), 0.5 * (R[1] + R[3]));
    const double hw = 0.5 * (R[2] - R[0]), hd = 0.5 * (R[3] - R[1]);
    // Loop of each room clear of its furniture (home.cpp's layout): the kitchen's counter, fridge
    // and shelf stand on three walls; the living room's couch and coffee table fill the north
    // half, so its loop runs in the south half; the dining room's loop goes round the table.
    Eigen::Vector2d lc = c;
    double rx = hw - 1.15, ry = hd - 1.05;
    if (r == 1) lc.y() = 1.7, rx = hw - 1.15, ry = 0.8;
    if (r == 2) rx = hw - 0.75, ry = hd - 0.65;
    const Eigen::Vector2d entry(
        wps.empty() ? lc.x() : (wps.back().p.x() < c.x() ? R[0] + 0.3 : R[2] - 0.3), door_y);
    if (!wps.empty()) wps.push_back({entry, c, r});
    const double a0 = std::atan2((entry.y() - lc.y()) / ry, (entry.x() - lc.x()) / rx);
    const int n = 28;
    for (int k = 0; k <= n; ++k) {
      const double a = a0 + 2 * kPi * k / n;
      const Eigen::Vector2d p = lc + Eigen::Vector2d(rx * std::cos(a), ry * std::sin(a));
      // Look across the room, slightly ahead of the loop direction.
      const Eigen::Vector2d ahead =
          c + Eigen::Vector2d((hw - 0.6) * std::cos(a + 2.6), (hd - 0.6) * std::sin(a + 2.6));
      wps.push_back({p, ahead, r});
    }
    if (v + 1 < opt.room_order.size()) {
      const int next = opt.room_order[v + 1];
      const Eigen::Vector4d& Rn = L.room_rects[static_cast<size_t>(next)];
      const double door_x = next > r ? R[2] : R[0];
      const Eigen::Vector2d cn(0.5 * (Rn[0] + Rn[2]), door_y);
      wps.push_back({Eigen::Vector2d(door_x + (next > r ? -0.4 : 0.4), door_y), cn, r});
    }
  }
  // Resample by arc length (plus turning, so the camera does not spin within one frame).
  std::vector<double> cum(1, 0.0);
  for (size_t i = 1; i < wps.size(); ++i) {
    const double turn = std::fabs(std::remainder(
        std::atan2((wps[i].look - wps[i].p).y(), (wps[i].look - wps[i].p).x()) -
            std::atan2((wps[i - 1].look - wps[i - 1].p).y(), (wps[i - 1].look - wps[i - 1].p).x()),
        2 * kPi));
    cum.push_back(cum.back() + (wps[i].p - wps[i - 1].p).norm() + 0.5 * turn);
  }
  std::vector<HomePose> poses;
  const double total = cum.back();
  size_t seg = 1;
  for (int f = 0; f < opt.frames; ++f) {
    const double s = total * f / (opt.frames - 1);
    while (seg + 1 < cum.size() && cum[seg] < s) ++seg;
    const double t = cum[seg] > cum[seg - 1] ? (s - cum[seg - 1]) / (cum[seg] - cum[seg - 1]) : 0;
    const Waypoint &a = wps[seg - 1], &b = wps[seg];
    const Eigen::Vector2d p = a.p + t * (b.p - a.p);
    const Eigen::Vector2d da = (a.look - a.p).normalized(), db = (b.look - b.p).normalized();
    const double ya = std::atan2(da.y(), da.x());
    const double yaw = ya + t * std::remainder(std::atan2(db.y(), db.x()) - ya, 2 * kPi);
    HomePose hp;
    hp.T_world_camera = CameraPose(Eigen::Vector3d(p.x(), p.y(), opt.camera_height), yaw,
                                   opt.pitch_deg * kPi / 180);
    hp.room = std::max(0, L.RoomAt(p.x(), p.y()));
    hp.time = f / opt.fps;
    poses.push_back(hp);
  }
  return poses;
}

HomeRenderer::HomeRenderer(const HomeScene& scene) : scene_(scene) {
  caster_ = std::make_unique<RayCaster>();
  for (const Mesh& m : scene.meshes) {
    if (m.faces.empty()) {
      // Absent object: a degenerate triangle keeps geometry ids aligned with instance ids.
      caster_->AddMesh(
          {Eigen::Vector3f(0, 0, -100), Eigen::Vector3f(0, 0, -100), Eigen::Vector3f(0, 0, -100)},
          {Eigen::Vector3i(0, 1, 2)});
    } else {
      caster_->AddMesh(m);
    }
  }
  caster_->Commit();
}

HomeRenderer::~HomeRenderer() = default;

HomeFrame HomeRenderer::Render(const Rigid3d& T, const KinectOptions& kinect, double gain,
                               uint64_t seed) const {
  const PinholeCamera& cam = kinect.camera;
  HomeFrame out;
  out.T_world_camera = T;
  ViewBuffers view = caster_->Render(cam, T, 1);
  const int w = cam.width, h = cam.height;
  const size_t n = static_cast<size_t>(w) * h;
  ImageF rad(w, h, 3, 0.f);
  DepthModelInput din;
  din.view = &view;
  din.ir_reflectance.assign(n, 0.f);
  din.ir_specular.assign(n, 0.f);
  din.cos_incidence.assign(n, 0.f);
  out.instance.assign(n, -1);
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f o = T.translation().cast<float>();
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t idx = static_cast<size_t>(v) * w + u;
      const int g = view.geom_id[idx];
      if (g < 0) continue;
      if (g > 0) out.instance[idx] = static_cast<int16_t>(g - 1);
      const Eigen::Vector3f dc =
          R * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx),
                              static_cast<float>((v - cam.cy) / cam.fy), 1.f);
      const Eigen::Vector3f p = o + view.depth[idx] * dc;
      const Eigen::Vector3f dir = dc.normalized();
      const Eigen::Vector3f& nrm = view.normal[idx];
      const Material& m =
          scene_.materials[scene_.triangle_material[static_cast<size_t>(g)]
                                                   [static_cast<size_t>(view.prim_id[idx])]];
      const Eigen::Vector3f a = EvaluateAlbedo(m, p, nrm);
      float irr = 0.22f * (0.8f + 0.2f * nrm.z());
      float spec = 0.f;
      for (const PointLight& L : scene_.lights) {
        const Eigen::Vector3f l = L.position - p;
        const float d2 = l.squaredNorm(), c = nrm.dot(l);
        if (c <= 0.f) continue;
        const float dist = std::sqrt(d2);
        irr += L.power * c / (dist * (1.f + 0.25f * d2));
        if (m.specular > 0.f) {
          const float sh = nrm.dot((l / dist - dir).normalized());
          if (sh > 0.9f)
            spec += 0.5f * m.specular * std::pow(sh, m.shininess) * L.power / (1.f + 0.25f * d2);
        }
      }
      const Eigen::Vector3f col = a * irr + Eigen::Vector3f::Constant(spec) + m.emission * a;
      for (int k = 0; k < 3; ++k) rad.data[3 * idx + k] = col[k];
      din.ir_reflectance[idx] = m.ir_reflectance;
      din.ir_specular[idx] = m.ir_specular;
      din.cos_incidence[idx] = std::fabs(nrm.dot(dir));
    }
  }
  out.rgb = SimulateKinectRgb(rad, gain, kinect, DeriveSeed(seed, "rgb"));
  out.depth_mm = SimulateKinectDepth(din, kinect, DeriveSeed(seed, "depth"));
  return out;
}

std::vector<LabelledView> RenderObjectViews(const HomeRenderer& renderer, const ViewOptions& opt,
                                            const KinectOptions& kinect, double gain, int threads) {
  const HomeScene& S = renderer.scene();
  const HomeLayout& L = S.layout;
  struct Job {
    Rigid3d T;
    int object;  // -1: background crop
    uint64_t seed;
  };
  std::vector<Job> jobs;
  Rng rng(DeriveSeed(opt.seed, "home_views"));
  std::vector<int> instances(kHomeClasses, 0);
  for (const HomeObjectTruth& t : S.truth) instances[static_cast<size_t>(t.cls)] += t.present;
  for (const HomeObjectTruth& t : S.truth) {
    if (!t.present) continue;
    const int n = instances[static_cast<size_t>(t.cls)];
    const int views = opt.balance ? (opt.per_object * 4 + n - 1) / n : opt.per_object;
    const bool small = IsSmallObject(t.cls);
    const Eigen::Vector4d& R = L.room_rects[static_cast<size_t>(t.room)];
    for (int k = 0, tries = 0; k < views && tries < 50 * views; ++tries) {
      const double dist = small ? rng.Uniform(0.7, 2.2) : rng.Uniform(1.6, 3.2);
      const double az = rng.Uniform(-kPi, kPi);
      const Eigen::Vector3d c = t.centroid.cast<double>();
      const Eigen::Vector3d p(c.x() + dist * std::cos(az), c.y() + dist * std::sin(az),
                              rng.Uniform(0.9, 1.35));
      if (p.x() < R[0] + 0.3 || p.x() > R[2] - 0.3 || p.y() < R[1] + 0.3 || p.y() > R[3] - 0.3)
        continue;
      jobs.push_back({LookAt(p, c), t.id, rng.Next()});
      ++k;
    }
  }
  for (size_t r = 0; r < L.room_rects.size(); ++r) {
    const Eigen::Vector4d& R = L.room_rects[r];
    for (int k = 0; k < opt.background; ++k) {
      const Eigen::Vector3d p(rng.Uniform(R[0] + 0.8, R[2] - 0.8),
                              rng.Uniform(R[1] + 0.8, R[3] - 0.8), rng.Uniform(0.9, 1.35));
      jobs.push_back(
          {CameraPose(p, rng.Uniform(-kPi, kPi), rng.Uniform(0.1, 0.6)), -1, rng.Next()});
    }
  }
  std::vector<std::vector<LabelledView>> out(jobs.size());
  ParallelFor(jobs.size(), threads, [&](size_t j) {
    const Job& job = jobs[j];
    const HomeFrame f = renderer.Render(job.T, kinect, gain, job.seed);
    const int w = f.rgb.width, h = f.rgb.height;
    Rng crng(DeriveSeed(job.seed, "crop"));
    int x0 = w, y0 = h, x1 = -1, y1 = -1, count = 0;
    if (job.object >= 0) {
      for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u)
          if (f.instance[static_cast<size_t>(v) * w + u] == job.object) {
            x0 = std::min(x0, u), x1 = std::max(x1, u), y0 = std::min(y0, v), y1 = std::max(y1, v);
            ++count;
          }
      if (count < opt.min_pixels) return;
    } else {
      const int cw = static_cast<int>(crng.UniformInt(80, 240)),
                ch = static_cast<int>(cw * crng.Uniform(0.6, 1.2));
      x0 = static_cast<int>(crng.UniformInt(0, w - cw - 1));
      y0 = static_cast<int>(crng.UniformInt(0, std::max(1, h - ch - 1)));
      x1 = x0 + cw - 1;
      y1 = std::min(h - 1, y0 + ch - 1);
      // Reject windows showing a small object (they would not be "other").
      int small_px = 0;
      for (int v = y0; v <= y1; ++v)
        for (int u = x0; u <= x1; ++u) {
          const int id = f.instance[static_cast<size_t>(v) * w + u];
          if (id >= 0 && IsSmallObject(S.truth[static_cast<size_t>(id)].cls)) ++small_px;
        }
      if (small_px > 0) return;
    }
    const int pw = static_cast<int>(opt.padding * (x1 - x0 + 1)),
              ph = static_cast<int>(opt.padding * (y1 - y0 + 1));
    x0 = std::max(0, x0 - pw), x1 = std::min(w - 1, x1 + pw);
    y0 = std::max(0, y0 - ph), y1 = std::min(h - 1, y1 + ph);
    LabelledView lv;
    lv.object = job.object;
    lv.cls = job.object >= 0 ? static_cast<int>(S.truth[static_cast<size_t>(job.object)].cls)
                             : static_cast<int>(HomeClass::kOther);
    lv.rgb = ImageU8(x1 - x0 + 1, y1 - y0 + 1, 3);
    for (int v = y0; v <= y1; ++v)
      for (int u = x0; u <= x1; ++u)
        for (int c = 0; c < 3; ++c) lv.rgb.at(u - x0, v - y0, c) = f.rgb.at(u, v, c);
    out[j].push_back(std::move(lv));
  });
  std::vector<LabelledView> views;
  for (auto& v : out)
    for (auto& x : v) views.push_back(std::move(x));
  return views;
}

}  // namespace hribench::synth
