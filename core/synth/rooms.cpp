#include "core/synth/rooms.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"

namespace hribench::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kLightRadius2 = 36.f;  // m^2: ceiling lights reach 6 m

// A path piece: a polyline inside one room, with a frame budget.
struct Segment {
  int room = 0;
  std::vector<Eigen::Vector2d> pts;
  int frames = 0;
  double length() const {
    double l = 0;
    for (size_t i = 1; i < pts.size(); ++i) l += (pts[i] - pts[i - 1]).norm();
    return l;
  }
};

Eigen::Vector2d PointAt(const std::vector<Eigen::Vector2d>& pts, const std::vector<double>& cum,
                        double s) {
  if (s <= 0) return pts.front();
  if (s >= cum.back()) return pts.back();
  const size_t k = static_cast<size_t>(std::upper_bound(cum.begin(), cum.end(), s) - cum.begin());
  const double seg = cum[k] - cum[k - 1];
  const double t = seg > 0 ? (s - cum[k - 1]) / seg : 0.0;
  return pts[k - 1] + t * (pts[k] - pts[k - 1]);
}

}  // namespace

const char* DatasetLayoutName(DatasetLayout l) {
  return l == DatasetLayout::kImageClef2012 ? "imageclef2012" : "imageclef2013";
}

DatasetLayout DatasetLayoutFromName(const std::string& name) {
  if (name == "imageclef2012") return DatasetLayout::kImageClef2012;
  if (name == "imageclef2013") return DatasetLayout::kImageClef2013;
  throw Error(StrCat("unknown dataset layout '", name,
                     "': expected one of imageclef2012, imageclef2013"));
}

std::vector<CategorySpec> LayoutCategories(DatasetLayout layout) {
  using S = RoomStyle;
  if (layout == DatasetLayout::kImageClef2012) {
    return {{"Corridor", S::kCorridor, 1},          {"ElevatorArea", S::kElevatorArea, 1},
            {"PrinterRoom", S::kPrinterRoom, 1},    {"LoungeArea", S::kLoungeArea, 1},
            {"ProfessorOffice", S::kProfessorOffice, 2}, {"StudentOffice", S::kStudentOffice, 2},
            {"VisioConference", S::kVideoConference, 1}, {"TechnicalRoom", S::kTechnicalRoom, 1},
            {"Toilet", S::kToilet, 1}};
  }
  return {{"Corridor", S::kCorridor, 1},          {"Hall", S::kHall, 1},
          {"ProfessorOffice", S::kProfessorOffice, 1}, {"StudentOffice", S::kStudentOffice, 2},
          {"TechnicalRoom", S::kTechnicalRoom, 1}, {"Toilet", S::kToilet, 1},
          {"Secretary", S::kSecretary, 1},        {"VisioConference", S::kVideoConference, 1},
          {"Warehouse", S::kWarehouse, 1},        {"ElevatorArea", S::kElevatorArea, 1}};
}

std::vector<SequenceCounts> LayoutSequences(DatasetLayout layout) {
  if (layout == DatasetLayout::kImageClef2012) {
    // Table 2.1 (Corridor, Elevator Area, Printer Room, Lounge Area, Professor Office, Student
    // Office, Video Conference, Technical Room, Toilet). The label is the real files' spelling,
    // VisioConference (the thesis prints "Video Conference").
    return {{"training1", {438, 140, 119, 421, 408, 664, 126, 153, 198}},
            {"training2", {498, 152, 80, 452, 336, 599, 79, 96, 240}},
            {"training3", {444, 84, 65, 376, 247, 388, 60, 118, 131}},
            {"test1", {511, 95, 109, 392, 307, 692, 95, 140, 104}},
            {"test2", {319, 147, 229, 442, 942, 1287, 223, 193, 241}}};
  }
  // Table 2.2 (Corridor, Hall, ProfessorOffice, StudentOffice, TechnicalRoom, Toilet, Secretary,
  // VisioConference, Warehouse, ElevatorArea).
  return {{"training1", {891, 103, 124, 155, 136, 121, 98, 149, 70, 100}},
          {"training2", {1262, 228, 192, 276, 281, 242, 195, 300, 166, 174}},
          {"test", {1317, 297, 222, 318, 240, 198, 201, 306, 127, 289}}};
}

BuildingOptions LayoutBuilding(DatasetLayout layout, uint64_t seed) {
  BuildingOptions b;
  b.seed = seed;
  for (const CategorySpec& c : LayoutCategories(layout)) {
    if (c.style == RoomStyle::kCorridor) {
      b.corridor_label = c.label;
      continue;
    }
    for (int k = 0; k < c.rooms; ++k) b.rooms.push_back(RoomRequest{c.label, c.style});
  }
  return b;
}

int ScaleFrames(int count, double scale, int min_frames) {
  if (count <= 0) return 0;
  return std::max(min_frames, static_cast<int>(std::lround(count * scale)));
}

std::string SequenceOptions::Check() const {
  if (name.empty()) return "sequence: name must not be empty";
  for (const auto& [label, n] : frames)
    if (n < 0) return StrCat("sequence ", name, ": negative frame count for ", label);
  if (!(camera_height > 0.3 && camera_height < 2.2)) return "sequence: camera_height must lie in (0.3, 2.2) m";
  if (!(pan_deg >= 0 && pan_deg <= 80)) return "sequence: pan_deg must lie in [0, 80]";
  if (!(pan_period_m > 0.5)) return "sequence: pan_period_m must be > 0.5 m";
  if (!(pitch_deg >= 0 && pitch_deg <= 30)) return "sequence: pitch_deg must lie in [0, 30]";
  if (!(loop_inset >= 0.4 && loop_inset <= 3)) return "sequence: loop_inset must lie in [0.4, 3] m";
  if (batch < 1 || batch > 256) return "sequence: batch must lie in [1, 256]";
  for (const std::string& e : {day.Check(), lighting.Check(), kinect.Check()})
    if (!e.empty()) return StrCat("sequence ", name, ": ", e);
  return "";
}

std::vector<FramePose> PlanTour(const Scene& scene, const SequenceOptions& seq) {
  Rng rng(DeriveSeed(seq.seed, "tour"));
  const Room& corr = scene.rooms[0];
  const Rect2& cr = corr.rect;
  std::map<std::string, int> budget;
  for (const auto& [label, n] : seq.frames) budget[label] += n;
  // Rooms per label, in floor order.
  std::map<std::string, std::vector<int>> by_label;
  for (const Room& r : scene.rooms) by_label[r.label].push_back(r.id);
  for (const auto& [label, n] : budget) {
    if (n > 0 && by_label.find(label) == by_label.end())
      throw Error(StrCat("sequence ", seq.name, ": ", n, " frames requested for '", label,
                         "' but the building has no room with that label"));
  }
  // Frames of each non-corridor room: the label's budget split between its rooms.
  std::vector<int> room_frames(scene.rooms.size(), 0);
  for (const auto& [label, ids] : by_label) {
    if (ids.size() == 1 && ids[0] == 0) continue;
    const int n = budget.count(label) ? budget[label] : 0;
    for (size_t k = 0; k < ids.size(); ++k) {
      room_frames[ids[k]] = n / static_cast<int>(ids.size()) +
                            (static_cast<int>(k) < n % static_cast<int>(ids.size()) ? 1 : 0);
    }
  }
  // Visiting order: along the corridor, by door position.
  std::vector<int> order;
  for (const Room& r : scene.rooms)
    if (r.id != 0 && room_frames[r.id] > 0) order.push_back(r.id);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return seq.reverse ? scene.rooms[a].door.x() > scene.rooms[b].door.x()
                       : scene.rooms[a].door.x() < scene.rooms[b].door.x();
  });
  const double lane = 0.5 * (cr.y0 + cr.y1) + rng.Uniform(-0.25, 0.25);
  const double sgn = seq.reverse ? -1.0 : 1.0;  // travel direction along x
  std::vector<double> door_x;
  for (int id : order) {
    const Room& r = scene.rooms[id];
    door_x.push_back(r.door.x() + rng.Uniform(-0.15, 0.15) * r.door_width);
  }
  // Lane points before and after each door: at most 0.7 m away and never past the neighbouring
  // door's, so the path along the lane never turns back.
  const auto lead = [&](size_t k, bool after) {
    double gap = 0.7;
    if (after && k + 1 < door_x.size()) gap = std::min(gap, 0.5 * std::fabs(door_x[k + 1] - door_x[k]));
    if (!after && k > 0) gap = std::min(gap, 0.5 * std::fabs(door_x[k] - door_x[k - 1]));
    return door_x[k] + (after ? sgn : -sgn) * gap;
  };
  std::vector<Segment> segs;
  Segment cur;
  cur.room = 0;
  cur.pts.emplace_back(seq.reverse ? cr.x1 - 0.6 : cr.x0 + 0.6, lane);
  for (size_t k = 0; k < order.size(); ++k) {
    const int id = order[k];
    const Room& r = scene.rooms[id];
    const double face_y = r.side > 0 ? cr.y1 : cr.y0;  // corridor face of the wall slab
    const double in = r.side > 0 ? 1.0 : -1.0;         // +y into north rooms
    const double dx = door_x[k];
    // Corridor: along the lane to in front of the door, then to the room's wall line.
    cur.pts.emplace_back(lead(k, false), lane);
    cur.pts.emplace_back(dx, face_y - in * 0.5);
    cur.pts.emplace_back(dx, r.door.y());
    segs.push_back(cur);
    // Room: in through the door, one loop around the free middle, out again.
    Segment rs;
    rs.room = id;
    rs.pts.emplace_back(dx, r.door.y());
    const Rect2& q = r.rect;
    const double base = std::clamp(std::min(q.width(), q.depth()) / 2 - 0.5, 0.5, seq.loop_inset) +
                        rng.Uniform(-0.15, 0.15);
    double lx0 = q.x0 + std::max(base, r.clearance[2] + 0.55);
    double lx1 = q.x1 - std::max(base, r.clearance[3] + 0.55);
    double ly0 = q.y0 + std::max(base, r.clearance[0] + 0.55);
    double ly1 = q.y1 - std::max(base, r.clearance[1] + 0.55);
    // Keep at least a small loop (a back-and-forth line would turn the camera by 180 degrees).
    const auto widen = [](double* lo, double* hi, double a, double b) {
      if (*hi - *lo >= 0.6) return;
      const double m = std::clamp(0.5 * (*lo + *hi), a + 0.6, b - 0.6);
      *lo = m - 0.3;
      *hi = m + 0.3;
    };
    widen(&lx0, &lx1, q.x0, q.x1);
    widen(&ly0, &ly1, q.y0, q.y1);
    const double ey = r.side > 0 ? ly0 : ly1, fy = r.side > 0 ? ly1 : ly0;
    const Eigen::Vector2d entry(std::clamp(dx, lx0, lx1), ey);
    rs.pts.emplace_back(dx, r.door.y() + in * 0.5);
    rs.pts.push_back(entry);
    // Entry -> near corner on the door side -> the two far corners -> the other door-side corner
    // -> entry; the sense of the loop is random.
    const bool left = rng.Uniform() < 0.5;
    const double xa = left ? lx0 : lx1, xb = left ? lx1 : lx0;
    rs.pts.emplace_back(xa, ey);
    rs.pts.emplace_back(xa, fy);
    rs.pts.emplace_back(xb, fy);
    rs.pts.emplace_back(xb, ey);
    rs.pts.push_back(entry);
    rs.pts.emplace_back(dx, r.door.y() + in * 0.5);
    rs.pts.emplace_back(dx, r.door.y());
    rs.frames = room_frames[id];
    segs.push_back(rs);
    cur = Segment();
    cur.room = 0;
    cur.pts.emplace_back(dx, r.door.y());
    cur.pts.emplace_back(dx, face_y - in * 0.5);
    cur.pts.emplace_back(lead(k, true), lane);
  }
  cur.pts.emplace_back(seq.reverse ? cr.x0 + 0.6 : cr.x1 - 0.6, lane);
  segs.push_back(cur);
  // Corridor frames over the corridor segments, proportionally to length (largest remainders).
  const int corridor_budget = budget.count(corr.label) ? budget[corr.label] : 0;
  {
    double total = 0;
    for (const Segment& s : segs)
      if (s.room == 0) total += s.length();
    int given = 0;
    std::vector<std::pair<double, size_t>> rem;
    for (size_t k = 0; k < segs.size(); ++k) {
      if (segs[k].room != 0) continue;
      const double share = total > 0 ? corridor_budget * segs[k].length() / total : 0.0;
      segs[k].frames = static_cast<int>(std::floor(share));
      given += segs[k].frames;
      rem.emplace_back(-(share - std::floor(share)), k);
    }
    std::sort(rem.begin(), rem.end());
    for (size_t k = 0; given < corridor_budget && !rem.empty(); k = (k + 1) % rem.size(), ++given)
      ++segs[rem[k].second].frames;
  }
  // The whole tour as one polyline (for headings that look ahead across segment ends).
  std::vector<Eigen::Vector2d> all;
  std::vector<double> seg_start;
  for (const Segment& s : segs) {
    seg_start.push_back(0);
    for (size_t k = 0; k < s.pts.size(); ++k) {
      if (!all.empty() && k == 0 && (all.back() - s.pts[0]).norm() < 1e-9) continue;
      all.push_back(s.pts[k]);
    }
  }
  std::vector<double> cum(all.size(), 0.0);
  for (size_t k = 1; k < all.size(); ++k) cum[k] = cum[k - 1] + (all[k] - all[k - 1]).norm();
  {
    double acc = 0;
    for (size_t k = 0; k < segs.size(); ++k) {
      seg_start[k] = acc;
      acc += segs[k].length();
    }
  }
  const double pan = seq.pan_deg * kPi / 180.0, pitch = seq.pitch_deg * kPi / 180.0;
  const double pan_phase = rng.Uniform(0, 2 * kPi), pitch_phase = rng.Uniform(0, 2 * kPi);
  const double h0 = seq.camera_height;
  std::vector<FramePose> poses;
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const double L = s.length();
    for (int i = 0; i < s.frames; ++i) {
      const double arc = seg_start[k] + L * (i + 0.5) / s.frames;
      const Eigen::Vector2d p = PointAt(all, cum, arc);
      const Eigen::Vector2d ahead = PointAt(all, cum, arc + 0.8), behind = PointAt(all, cum, arc - 0.4);
      Eigen::Vector2d dir = ahead - behind;
      if (dir.norm() < 1e-6) dir = Eigen::Vector2d(1, 0);
      double yaw = std::atan2(dir.y(), dir.x());
      if (s.room != 0) {
        // Inside a room the robot partly looks towards the room's middle (a camera looking along
        // the walls would mostly see a blank wall); the pull ramps in over the first 1.5 m.
        const Rect2& q = scene.rooms[s.room].rect;
        const Eigen::Vector2d to_c = Eigen::Vector2d(0.5 * (q.x0 + q.x1), 0.5 * (q.y0 + q.y1)) - p;
        // The pull fades when the middle is behind the robot or very close (no heading jumps).
        const double into = std::min(arc - seg_start[k], seg_start[k] + L - arc);
        const double diff = std::remainder(std::atan2(to_c.y(), to_c.x()) - yaw, 2 * kPi);
        const double w = 0.6 * std::clamp(into / 1.5, 0.0, 1.0) * std::min(1.0, to_c.norm()) *
                         0.5 * (1.0 + std::cos(diff));
        yaw += w * diff;
      }
      yaw += pan * std::sin(2 * kPi * arc / seq.pan_period_m + pan_phase);
      const double th = pitch * std::sin(2 * kPi * arc / (2.3 * seq.pan_period_m) + pitch_phase) -
                        0.04;
      const Eigen::Vector3d f(std::cos(yaw) * std::cos(th), std::sin(yaw) * std::cos(th), std::sin(th));
      const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
      const Eigen::Vector3d down = f.cross(right);
      Eigen::Matrix3d R;
      R.col(0) = right;
      R.col(1) = down;
      R.col(2) = f;
      FramePose fp;
      fp.T_world_camera = Rigid3d::Identity();
      fp.T_world_camera.linear() = R;
      fp.T_world_camera.translation() =
          Eigen::Vector3d(p.x(), p.y(), h0 + 0.01 * std::sin(arc * 5.0));
      fp.room = s.room;
      fp.label = scene.rooms[s.room].label;
      fp.arc = arc;
      poses.push_back(fp);
    }
  }
  return poses;
}

SequenceGenerator::SequenceGenerator(const BuildingOptions& building, const SequenceOptions& seq)
    : building_(building), seq_(seq) {
  const std::string err = seq.Check();
  if (!err.empty()) throw Error(err);
  scene_ = BuildScene(building_, seq_.day);
  std::vector<int> sides;
  std::vector<bool> windows;
  for (const Room& r : scene_.rooms) {
    sides.push_back(r.side);
    windows.push_back(r.has_windows);
  }
  lighting_ = MakeDayLighting(seq_.lighting, sides, windows);
  room_lights_.resize(scene_.rooms.size());
  for (size_t i = 0; i < scene_.lights.size(); ++i)
    room_lights_[scene_.lights[i].room].push_back(static_cast<int>(i));
  caster_ = std::make_unique<RayCaster>();
  for (const Mesh& m : scene_.meshes) caster_->AddMesh(m);
  caster_->Commit();
  poses_ = PlanTour(scene_, seq_);
}

SequenceGenerator::~SequenceGenerator() = default;

LinearFrame SequenceGenerator::RenderLinear(size_t i, int threads) const {
  LinearFrame out;
  RenderLinearInto(i, threads, &out);
  return out;
}

void SequenceGenerator::RenderLinearInto(size_t i, int threads, LinearFrame* out_ptr) const {
  HRIBENCH_CHECK(i < poses_.size());
  const PinholeCamera& cam = seq_.kinect.camera;
  const Rigid3d& T = poses_[i].T_world_camera;
  LinearFrame& out = *out_ptr;
  out.view = caster_->Render(cam, T, threads);
  const int w = cam.width, h = cam.height;
  const size_t n = static_cast<size_t>(w) * h;
  // Reuse the caller's buffers (same size every frame): no fresh pages to fault in.
  out.radiance.width = w;
  out.radiance.height = h;
  out.radiance.channels = 3;
  out.radiance.data.assign(3 * n, 0.f);
  out.depth_input.view = nullptr;
  out.depth_input.ir_reflectance.assign(n, 0.f);
  out.depth_input.ir_specular.assign(n, 0.f);
  out.depth_input.cos_incidence.assign(n, 0.f);
  const Eigen::Matrix3f R = T.linear().cast<float>();
  const Eigen::Vector3f o = T.translation().cast<float>();
  const float fx = static_cast<float>(cam.fx), fy = static_cast<float>(cam.fy);
  const float cx = static_cast<float>(cam.cx), cy = static_cast<float>(cam.cy);
  ParallelFor(static_cast<size_t>(h), threads, [&](size_t row) {
    const int v = static_cast<int>(row);
    // Ray direction with unit camera z, linear in u: the hit point is o + depth * d_cam.
    const Eigen::Vector3f d_row = R * Eigen::Vector3f(-cx / fx, (static_cast<float>(v) - cy) / fy, 1.f);
    const Eigen::Vector3f d_col = R.col(0) / fx;
    for (int u = 0; u < w; ++u) {
      const size_t idx = static_cast<size_t>(v) * w + u;
      const int g = out.view.geom_id[idx];
      float* rad = &out.radiance.data[3 * idx];
      if (g < 0) continue;
      const Eigen::Vector3f d_cam = d_row + static_cast<float>(u) * d_col;
      const Eigen::Vector3f p = o + out.view.depth[idx] * d_cam;
      const Eigen::Vector3f dir = d_cam * (1.f / std::sqrt(d_cam.squaredNorm()));
      const Eigen::Vector3f& nrm = out.view.normal[idx];
      const Material& m =
          scene_.materials[scene_.triangle_material[g][static_cast<size_t>(out.view.prim_id[idx])]];
      const RoomLighting& rl = lighting_.rooms[static_cast<size_t>(g)];
      const Eigen::Vector3f a = EvaluateAlbedo(m, p, nrm);
      // Hemispherical ambient: surfaces facing up catch more inter-reflected light.
      Eigen::Vector3f irr = rl.ambient * (0.85f + 0.15f * nrm.z());
      Eigen::Vector3f spec = Eigen::Vector3f::Zero();
      if (rl.lights_on) {
        for (int li : room_lights_[static_cast<size_t>(g)]) {
          const PointLight& L = scene_.lights[static_cast<size_t>(li)];
          Eigen::Vector3f l = L.position - p;
          const float d2 = l.squaredNorm();
          // Lights farther than kLightRadius contribute nothing (smooth window below), which keeps
          // the corridor's many lamps cheap.
          if (d2 >= kLightRadius2) continue;
          const float c = nrm.dot(l);
          if (c <= 0.f) continue;
          const float dist = std::sqrt(d2);
          const float win = 1.f - d2 * (1.f / kLightRadius2);
          const float e_over_d = L.power * rl.light_scale * win * win / (dist * (1.f + 0.3f * d2));
          irr += (e_over_d * c) * rl.tint;
          if (m.specular > 0.f) {
            const float e = e_over_d * dist;
            const Eigen::Vector3f hv = (l * (1.f / dist) - dir).normalized();
            const float sh = nrm.dot(hv);
            if (sh > 0.8f) spec += (m.specular * e * std::exp2(m.shininess * std::log2(sh))) * rl.tint;
          }
        }
      }
      Eigen::Vector3f c = a.cwiseProduct(irr) + spec;
      if (m.emission > 0.f) {
        if (m.window) c += (m.emission * rl.window_radiance) * m.albedo;
        else if (m.lamp) {
          if (rl.lights_on) c += (m.emission * rl.light_scale) * m.albedo.cwiseProduct(rl.tint);
        } else {
          c += m.emission * a;
        }
      }
      rad[0] = c.x();
      rad[1] = c.y();
      rad[2] = c.z();
      out.depth_input.ir_reflectance[idx] = m.ir_reflectance;
      out.depth_input.ir_specular[idx] = m.ir_specular;
      out.depth_input.cos_incidence[idx] = std::fabs(nrm.dot(dir));
    }
  });
  out.metered = MeterLuminance(out.radiance);
}

RgbdFrame SequenceGenerator::Finish(size_t i, LinearFrame& linear, double gain) const {
  RgbdFrame f;
  f.index = i;
  f.label = poses_[i].label;
  f.room = poses_[i].room;
  f.T_world_camera = poses_[i].T_world_camera;
  f.exposure_gain = gain;
  const uint64_t fs = DeriveSeed(seq_.seed, StrCat("frame", i));
  f.rgb = SimulateKinectRgb(linear.radiance, gain, seq_.kinect, DeriveSeed(fs, "rgb"));
  linear.depth_input.view = &linear.view;
  f.depth_mm = SimulateKinectDepth(linear.depth_input, seq_.kinect, DeriveSeed(fs, "depth"));
  return f;
}

void SequenceGenerator::Run(int threads, const std::function<void(const RgbdFrame&)>& sink) const {
  const size_t n = poses_.size();
  const size_t batch = static_cast<size_t>(std::max(1, seq_.batch));
  double gain = 0.0;
  std::vector<LinearFrame> lin;
  std::vector<double> gains;
  for (size_t b0 = 0; b0 < n; b0 += batch) {
    const size_t b1 = std::min(n, b0 + batch);
    if (lin.size() < b1 - b0) lin.resize(b1 - b0);
    ParallelFor(b1 - b0, threads, [&](size_t k) { RenderLinearInto(b0 + k, 1, &lin[k]); });
    gains.resize(b1 - b0);
    for (size_t k = 0; k < b1 - b0; ++k) {
      gain = NextExposureGain(gain, lin[k].metered, seq_.kinect);
      gains[k] = gain;
    }
    ParallelFor(b1 - b0, threads, [&](size_t k) {
      RgbdFrame f = Finish(b0 + k, lin[k], gains[k]);
      sink(f);
    });
  }
}

}  // namespace hribench::synth
