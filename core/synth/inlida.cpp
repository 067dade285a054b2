#include "core/synth/inlida.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/cloud/io.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "core/util/timer.h"

namespace hribench::synth {

namespace fs = std::filesystem;

const char* InlidaLocationName(InlidaLocation l) {
  return l == InlidaLocation::kCorridor ? "corridor" : "hall";
}
const char* InlidaPathsName(InlidaPaths p) {
  switch (p) {
    case InlidaPaths::kSimple:
      return "simple";
    case InlidaPaths::kComplex:
      return "complex";
    case InlidaPaths::kGroups:
      return "groups";
  }
  return "?";
}

std::string InlidaSequenceSpec::Check() const {
  if (frames < 1) return StrCat("sequence ", id, ": frames: expected >= 1");
  if (people < 1) return StrCat("sequence ", id, ": people: expected >= 1");
  if (!(elapsed_s > 0)) return StrCat("sequence ", id, ": elapsed_s: expected > 0");
  if (!(avg_people_per_frame >= 0 && avg_people_per_frame <= people))
    return StrCat("sequence ", id, ": avg_people_per_frame: expected in [0, people]");
  return "";
}

std::vector<InlidaSequenceSpec> InlidaTable71() {
  using L = InlidaLocation;
  using P = InlidaPaths;
  return {{1, 787, 5, false, 82.41, 1.19, L::kCorridor, P::kSimple},
          {2, 916, 4, true, 95.93, 1.02, L::kCorridor, P::kSimple},
          {3, 781, 5, true, 85.97, 1.09, L::kCorridor, P::kComplex},
          {4, 600, 5, true, 62.80, 3.73, L::kCorridor, P::kGroups},
          {5, 658, 5, false, 68.88, 2.15, L::kHall, P::kSimple},
          {6, 1081, 7, true, 113.23, 3.09, L::kHall, P::kGroups}};
}

std::string InlidaOptions::Check() const {
  if (person_mesh_path.empty()) return "person_mesh_path: expected a mesh file (man.off)";
  if (sequences.empty()) return "sequences: expected at least one";
  for (const auto& s : sequences)
    if (auto e = s.Check(); !e.empty()) return e;
  if (max_frames < 0) return "max_frames: expected >= 0";
  if (!(background_seconds >= 0)) return "background_seconds: expected >= 0";
  if (auto e = lidar.Check(); !e.empty()) return "lidar." + e;
  if (!(sensor_height > 0.1 && sensor_height < 2.5)) return "sensor_height: expected 0.1..2.5 m";
  if (!(person_height_min > 0.5 && person_height_max >= person_height_min))
    return "person_height_min/max: expected 0.5 < min <= max";
  if (!(walk_speed_min > 0 && walk_speed_max >= walk_speed_min))
    return "walk_speed_min/max: expected 0 < min <= max";
  return "";
}

std::string InlidaSummary::ToString() const {
  std::ostringstream os;
  for (const auto& s : sequences) {
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "sequence %d (%s): %d frames at %.2f Hz, %d people, robot %s, %.3f present / "
                  "%.3f visible per frame, %.0f points per frame, %.2f ms per scan\n",
                  s.id, s.location.c_str(), s.frames, s.rate_hz, s.people, s.robot ? "yes" : "no",
                  s.avg_people_present, s.avg_people_visible, s.mean_points, s.scan_ms);
    os << buf;
  }
  return os.str();
}

namespace {

struct Box2 {
  Eigen::Vector2d lo, hi;
  bool Contains(const Eigen::Vector2d& p, double margin) const {
    return p.x() > lo.x() - margin && p.x() < hi.x() + margin && p.y() > lo.y() - margin &&
           p.y() < hi.y() + margin;
  }
};

struct Room {
  Box2 area;  // inside of the walls
  double height = 3.0;
  std::vector<std::pair<Eigen::Vector3f, Eigen::Vector3f>> furniture;  // boxes
  Eigen::Vector2d sensor_xy;
  Eigen::Vector2d robot_a, robot_b;  // robot path ends
};

Room MakeRoom(InlidaLocation loc) {
  Room r;
  using V = Eigen::Vector3f;
  if (loc == InlidaLocation::kCorridor) {
    r.area = {{-15.0, -1.4}, {15.0, 1.4}};
    r.height = 3.0;
    r.furniture = {{V(-8.0f, 1.0f, 0.f), V(-6.5f, 1.4f, 0.45f)},    // bench
                   {V(4.0f, -1.4f, 0.f), V(4.4f, -1.0f, 0.8f)},     // bin
                   {V(8.0f, -1.4f, 0.f), V(10.0f, -1.0f, 1.8f)},    // lockers
                   {V(-12.f, -1.4f, 0.f), V(-11.2f, -0.9f, 1.1f)},  // cabinet
                   {V(12.0f, 1.1f, 0.f), V(12.3f, 1.4f, 2.0f)}};    // door frame
    r.sensor_xy = {0.0, 1.0};
    r.robot_a = {3.0, -0.3};
    r.robot_b = {-4.0, 0.3};
  } else {
    r.area = {{-8.0, -6.0}, {8.0, 6.0}};
    r.height = 4.0;
    r.furniture = {{V(-2.0f, 2.0f, 0.f), V(-0.4f, 2.8f, 0.75f)},   // table
                   {V(1.0f, -3.5f, 0.f), V(2.6f, -2.7f, 0.75f)},   // table
                   {V(3.0f, 2.0f, 0.f), V(3.5f, 2.5f, 4.0f)},      // column
                   {V(-4.0f, -1.0f, 0.f), V(-3.5f, -0.5f, 4.0f)},  // column
                   {V(-8.0f, 3.5f, 0.f), V(-6.8f, 6.0f, 1.1f)}};   // counter
    // Stairs in the corner: five steps of 0.18 m.
    for (int k = 0; k < 5; ++k)
      r.furniture.push_back({V(5.0f + 0.6f * k, -6.0f, 0.f), V(8.0f, -4.5f, 0.18f * (k + 1))});
    r.sensor_xy = {-5.0, -3.0};
    r.robot_a = {0.0, 0.0};
    r.robot_b = {2.5, 1.0};
  }
  return r;
}

bool Walkable(const Room& r, const Eigen::Vector2d& p) {
  if (!r.area.Contains(p, -0.45)) return false;
  for (const auto& f : r.furniture)
    if (Box2{f.first.head<2>().cast<double>(), f.second.head<2>().cast<double>()}.Contains(p, 0.35))
      return false;
  if ((p - r.sensor_xy).norm() < 0.7) return false;
  return true;
}

bool SegmentWalkable(const Room& r, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = std::max(2, static_cast<int>((b - a).norm() / 0.1));
  for (int i = 0; i <= n; ++i)
    if (!Walkable(r, a + (b - a) * (static_cast<double>(i) / n))) return false;
  return true;
}

Eigen::Vector2d RandomWalkable(const Room& r, Rng& rng) {
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Vector2d p(rng.Uniform(r.area.lo.x(), r.area.hi.x()),
                            rng.Uniform(r.area.lo.y(), r.area.hi.y()));
    if (Walkable(r, p)) return p;
  }
  HRIBENCH_CHECK_MSG(false, "no walkable point in the room");
  return {};
}

// A timed polyline: keyframes (t seconds since the agent appeared, position).
struct Path {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> p;
  void Add(double time, const Eigen::Vector2d& q) {
    t.push_back(time);
    p.push_back(q);
  }
  // Position and whether the agent is moving at time `s`.
  Eigen::Vector2d At(double s, Eigen::Vector2d* dir, bool* moving) const {
    if (s <= t.front()) {
      *moving = false;
      *dir = p.size() > 1 ? (p[1] - p[0]) : Eigen::Vector2d(1, 0);
      return p.front();
    }
    for (size_t i = 1; i < t.size(); ++i) {
      if (s <= t[i]) {
        const double w = (s - t[i - 1]) / std::max(1e-9, t[i] - t[i - 1]);
        const Eigen::Vector2d d = p[i] - p[i - 1];
        *moving = d.norm() > 1e-6;
        // Standing: look along the last real motion.
        size_t j = i;
        while (j > 1 && (p[j] - p[j - 1]).norm() < 1e-6) --j;
        *dir = (p[j] - p[j - 1]).norm() > 1e-6 ? Eigen::Vector2d(p[j] - p[j - 1])
                                               : Eigen::Vector2d(1, 0);
        return p[i - 1] + w * d;
      }
    }
    *moving = false;
    *dir = Eigen::Vector2d(1, 0);
    return p.back();
  }
};

// Simple paths: back and forth between two far-apart ends of a straight walkable line.
Path SimplePath(const Room& r, double duration, double speed, Rng& rng) {
  Eigen::Vector2d a, b;
  for (int k = 0;; ++k) {
    if (r.area.hi.y() - r.area.lo.y() < 4.0) {  // corridor: along its length, in a lane
      const double y = rng.Uniform(-0.8, 0.8);
      a = {r.area.lo.x() + 1.0, y};
      b = {r.area.hi.x() - 1.0, y};
    } else {
      a = RandomWalkable(r, rng);
      b = RandomWalkable(r, rng);
    }
    if ((b - a).norm() > 6.0 && SegmentWalkable(r, a, b)) break;
    HRIBENCH_CHECK_MSG(k < 10000, "no straight walkable path");
  }
  if (rng.Uniform() < 0.5) std::swap(a, b);
  // Start somewhere along the line.
  Path path;
  Eigen::Vector2d cur = a + rng.Uniform(0.0, 0.7) * (b - a);
  double t = 0;
  path.Add(t, cur);
  Eigen::Vector2d target = b;
  while (t < duration) {
    t += (target - cur).norm() / speed;
    cur = target;
    path.Add(t, cur);
    target = (target == b) ? a : b;
  }
  return path;
}

// Complex paths (random waypoints, turns and crossings) and groups' leaders (with standing).
Path WaypointPath(const Room& r, double duration, double speed, double stand_prob, double stand_max,
                  const Eigen::Vector2d* attractor, Rng& rng) {
  Path path;
  Eigen::Vector2d cur = RandomWalkable(r, rng);
  double t = 0;
  path.Add(t, cur);
  while (t < duration) {
    Eigen::Vector2d next;
    for (int k = 0;; ++k) {
      if (attractor && rng.Uniform() < 0.3) {
        next = *attractor + Eigen::Vector2d(rng.Uniform(-1.5, 1.5), rng.Uniform(-1.5, 1.5));
      } else {
        next = RandomWalkable(r, rng);
      }
      const double len = (next - cur).norm();
      if (Walkable(r, next) && len > 1.0 && len < 12.0 && SegmentWalkable(r, cur, next)) break;
      if (k > 2000) {  // cornered: stay
        next = cur;
        break;
      }
    }
    t += std::max(0.1, (next - cur).norm() / speed);
    cur = next;
    path.Add(t, cur);
    if (rng.Uniform() < stand_prob) {
      t += rng.Uniform(1.0, stand_max);
      path.Add(t, cur);
    }
  }
  return path;
}

struct Agent {
  int id = 0;      // ground-truth id (0 = robot)
  int start = 0;   // first frame present
  int length = 0;  // frames present
  Path path;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // group member offset (leader frame)
  double height = 1.75;
  double phase = 0;  // gait phase
  int instance = -1;
};

// Splits `total` person-frames over groups: returns frames per member (sum == total exactly).
std::vector<int> PersonFrames(const std::vector<int>& group_of, int groups, int total, int frames,
                              Rng& rng) {
  const int n = static_cast<int>(group_of.size());
  std::vector<double> w(groups);
  std::vector<int> size(groups, 0);
  for (int g : group_of) ++size[g];
  for (auto& x : w) x = rng.Uniform(0.6, 1.4);
  // Group frames d_g proportional to w_g, capped at `frames`, with sum size_g * d_g <= total.
  std::vector<int> d(groups, 0);
  double wsum = 0;
  for (int g = 0; g < groups; ++g) wsum += w[g] * size[g];
  for (int g = 0; g < groups; ++g)
    d[g] = std::min(frames, static_cast<int>(std::floor(total * w[g] / wsum)));
  std::vector<int> out(n);
  for (int i = 0; i < n; ++i) out[i] = d[group_of[i]];
  int sum = 0;
  for (int x : out) sum += x;
  // Hand out the rest one frame at a time, round robin over people with room left.
  for (int i = 0; sum < total; i = (i + 1) % n) {
    if (out[i] < frames) {
      ++out[i];
      ++sum;
    }
  }
  return out;
}

Eigen::Affine3f PersonPose(const Room& room, const Agent& a, const Path& leader, double s,
                           double speed, Eigen::Vector2d* ground) {
  Eigen::Vector2d dir;
  bool moving = false;
  Eigen::Vector2d p = leader.At(s, &dir, &moving);
  dir.normalize();
  const Eigen::Vector2d side(-dir.y(), dir.x());
  p += a.offset.x() * dir + a.offset.y() * side;
  // Group members beside the leader stay inside the walls (clamped: continuous in time).
  p = p.cwiseMax(room.area.lo + Eigen::Vector2d::Constant(0.35))
          .cwiseMin(room.area.hi - Eigen::Vector2d::Constant(0.35));
  *ground = p;
  const double yaw = std::atan2(dir.y(), dir.x());
  // Rigid walking motion: vertical bob at twice the step frequency and a small yaw sway.
  const double f = 0.9 * speed / 1.2;  // strides per second
  const double bob = moving ? 0.025 * 0.5 * (1 - std::cos(4 * M_PI * f * s + a.phase)) : 0.0;
  const double sway = moving ? 0.06 * std::sin(2 * M_PI * f * s + a.phase) : 0.0;
  Eigen::Affine3f T = Eigen::Affine3f::Identity();
  T.translate(Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()),
                              static_cast<float>(bob)));
  // man.off: z up, shoulders along x, facing along -y / +y: turn its front (+y) to the heading.
  T.rotate(Eigen::AngleAxisf(static_cast<float>(yaw + sway - M_PI / 2), Eigen::Vector3f::UnitZ()));
  T.scale(static_cast<float>(a.height));
  T.translate(Eigen::Vector3f(0.f, 0.f, 0.5f));
  return T;
}

InlidaSequenceStats GenerateSequence(const InlidaOptions& o, const InlidaSequenceSpec& spec_in,
                                     const Mesh& man, const std::string& out_dir) {
  InlidaSequenceSpec spec = spec_in;
  const double period = spec_in.elapsed_s / spec_in.frames;
  if (o.max_frames > 0 && spec.frames > o.max_frames) {
    spec.frames = o.max_frames;
    spec.elapsed_s = period * spec.frames;
  }
  const int N = spec.frames;
  const uint64_t seq_seed = DeriveSeed(o.seed, static_cast<uint64_t>(spec.id));
  Rng rng(DeriveSeed(seq_seed, "agents"));
  const Room room = MakeRoom(spec.location);

  // Groups: sequences 4 and 6 walk in groups of 2-3; others alone.
  std::vector<int> group_of(spec.people);
  int groups = 0;
  if (spec.paths == InlidaPaths::kGroups) {
    int i = 0;
    while (i < spec.people) {
      const int left = spec.people - i;
      const int size = left <= 3 ? left : (left == 4 ? 2 : 2 + static_cast<int>(rng.UniformInt(2)));
      for (int k = 0; k < size; ++k) group_of[i++] = groups;
      ++groups;
    }
  } else {
    for (int i = 0; i < spec.people; ++i) group_of[i] = groups++;
  }
  const int total = static_cast<int>(std::lround(spec.avg_people_per_frame * N));
  HRIBENCH_CHECK_MSG(total <= spec.people * N, "avg_people_per_frame too high");
  const std::vector<int> frames_of = PersonFrames(group_of, groups, total, N, rng);

  // One path per group (its leader's); members walk beside it.
  std::vector<Path> group_path(groups);
  std::vector<int> group_start(groups, 0);
  std::vector<double> group_speed(groups, 1.0);
  const Eigen::Vector2d robot_mid = 0.5 * (room.robot_a + room.robot_b);
  for (int g = 0; g < groups; ++g) {
    int longest = 0;
    for (int i = 0; i < spec.people; ++i)
      if (group_of[i] == g) longest = std::max(longest, frames_of[i]);
    group_start[g] = static_cast<int>(rng.UniformInt(static_cast<uint64_t>(N - longest + 1)));
    group_speed[g] = rng.Uniform(o.walk_speed_min, o.walk_speed_max);
    const double dur = longest * period + 1.0;
    switch (spec.paths) {
      case InlidaPaths::kSimple:
        group_path[g] = SimplePath(room, dur, group_speed[g], rng);
        break;
      case InlidaPaths::kComplex:
        group_path[g] = WaypointPath(room, dur, group_speed[g], 0.2, 1.5, nullptr, rng);
        break;
      case InlidaPaths::kGroups:
        group_path[g] = WaypointPath(room, dur, group_speed[g], 0.5, 6.0,
                                     spec.robot ? &robot_mid : nullptr, rng);
        break;
    }
  }
  std::vector<Agent> people(spec.people);
  std::vector<int> member_index(groups, 0);
  for (int i = 0; i < spec.people; ++i) {
    Agent& a = people[i];
    const int g = group_of[i];
    a.id = i + 1;
    a.length = frames_of[i];
    a.start = group_start[g];
    const int m = member_index[g]++;
    // Members side by side, 1.0 m between centres (the scaled man.off is ~0.4 x height wide,
    // so bodies do not overlap), the third 0.9 m behind and to the other side.
    a.offset = m == 0 ? Eigen::Vector2d(0, 0)
                      : (m == 1 ? Eigen::Vector2d(0.0, 1.0) : Eigen::Vector2d(-0.9, -0.6));
    a.height = rng.Uniform(o.person_height_min, o.person_height_max);
    a.phase = rng.Uniform(0, 2 * M_PI);
  }

  LidarScene scene;
  const float H = static_cast<float>(room.height);
  const Eigen::Vector2f lo = room.area.lo.cast<float>(), hi = room.area.hi.cast<float>();
  scene.AddStaticMesh(
      MakeBox({lo.x() - 0.2f, lo.y() - 0.2f, -0.2f}, {hi.x() + 0.2f, hi.y() + 0.2f, 0.f}));
  scene.AddStaticMesh(
      MakeBox({lo.x() - 0.2f, lo.y() - 0.2f, H}, {hi.x() + 0.2f, hi.y() + 0.2f, H + 0.2f}));
  scene.AddStaticMesh(MakeBox({lo.x() - 0.2f, lo.y() - 0.2f, 0.f}, {lo.x(), hi.y() + 0.2f, H}));
  scene.AddStaticMesh(MakeBox({hi.x(), lo.y() - 0.2f, 0.f}, {hi.x() + 0.2f, hi.y() + 0.2f, H}));
  scene.AddStaticMesh(MakeBox({lo.x(), lo.y() - 0.2f, 0.f}, {hi.x(), lo.y(), H}));
  scene.AddStaticMesh(MakeBox({lo.x(), hi.y(), 0.f}, {hi.x(), hi.y() + 0.2f, H}));
  for (const auto& f : room.furniture) scene.AddStaticMesh(MakeBox(f.first, f.second));
  const int man_proto = scene.AddPrototype(man);
  for (auto& a : people) a.instance = scene.AddInstance(man_proto);
  int robot_instance = -1;
  if (spec.robot) robot_instance = scene.AddInstance(scene.AddPrototype(MakeCylinder(0.3f, 1.1f)));
  scene.Commit();

  Rigid3d T_world_sensor = Rigid3d::Identity();
  T_world_sensor.translation() =
      Eigen::Vector3d(room.sensor_xy.x(), room.sensor_xy.y(), o.sensor_height);
  const Rigid3d T_sensor_world = T_world_sensor.inverse();

  const std::string seq_dir = (fs::path(out_dir) / StrCat("sequence_", spec.id)).string();
  MakeDirs(seq_dir + "/frames");
  MakeDirs(seq_dir + "/background");
  const auto write_scan = [&](const LidarScan& scan, const std::string& path) {
    PointCloud c;
    c.points = scan.points;
    cloud::WritePcd(path, c, cloud::PcdFormat::kBinary);
  };
  // Background sub-sequence: no agents.
  const int bg_frames = static_cast<int>(std::lround(o.background_seconds / period));
  for (int k = 0; k < bg_frames; ++k) {
    Rng r(DeriveSeed(seq_seed, StrCat("background/", k)));
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.pcd", k);
    write_scan(scene.Scan(o.lidar, T_world_sensor, &r), seq_dir + "/background/" + name);
  }

  InlidaSequenceStats st;
  st.id = spec.id;
  st.frames = N;
  st.people = spec.people;
  st.robot = spec.robot;
  st.elapsed_s = spec.elapsed_s;
  st.rate_hz = N / spec.elapsed_s;
  st.location = InlidaLocationName(spec.location);
  std::ostringstream gt;
  gt << "frame,time_s,id,ground_x,ground_y,centroid_x,centroid_y,centroid_z,min_x,min_y,min_z,"
        "max_x,max_y,max_z,num_points\n";
  long present = 0, visible = 0;
  double points = 0, scan_ms = 0;
  for (int f = 0; f < N; ++f) {
    const double time = f * period;
    std::vector<Eigen::Vector2d> ground(people.size() + 1);
    std::vector<int> agent_of_instance(scene.num_instances(), -1);
    Timer timer;
    for (size_t i = 0; i < people.size(); ++i) {
      const Agent& a = people[i];
      const bool on = f >= a.start && f < a.start + a.length;
      const int g = group_of[i];
      const double s = (f - group_start[g]) * period;
      scene.SetInstance(
          a.instance,
          PersonPose(room, a, group_path[g], std::max(0.0, s), group_speed[g], &ground[i]), on);
      if (on) agent_of_instance[a.instance] = static_cast<int>(i);
    }
    Eigen::Vector2d robot_xy = room.robot_a;
    if (spec.robot) {
      // Back and forth at 0.3 m/s between robot_a and robot_b with 10 s stops at each end (a
      // static robot in the simple-path sequence 2).
      const double len = (room.robot_b - room.robot_a).norm();
      const double leg = len / 0.3, cycle = 2 * (leg + 10.0);
      const double c = std::fmod(time, cycle);
      double w = 0;
      if (spec.paths != InlidaPaths::kSimple) {
        if (c < 10)
          w = 0;
        else if (c < 10 + leg)
          w = (c - 10) / leg;
        else if (c < 20 + leg)
          w = 1;
        else
          w = 1 - (c - 20 - leg) / leg;
      }
      robot_xy = room.robot_a + w * (room.robot_b - room.robot_a);
      Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
      T.translation() =
          Eigen::Vector3f(static_cast<float>(robot_xy.x()), static_cast<float>(robot_xy.y()), 0.f);
      scene.SetInstance(robot_instance, T, true);
    }
    scene.Update();
    Rng r(DeriveSeed(seq_seed, StrCat("frame/", f)));
    const LidarScan scan = scene.Scan(o.lidar, T_world_sensor, &r);
    scan_ms += timer.Millis();
    points += static_cast<double>(scan.points.size());
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.pcd", f);
    write_scan(scan, seq_dir + "/frames/" + name);
    // Ground truth: every agent present, with the statistics of its returns (world frame).
    const int n_inst = scene.num_instances();
    std::vector<Eigen::Vector3d> sum(n_inst, Eigen::Vector3d::Zero());
    std::vector<Eigen::Vector3d> mn(n_inst, Eigen::Vector3d::Constant(1e300)),
        mx(n_inst, Eigen::Vector3d::Constant(-1e300));
    std::vector<int> cnt(n_inst, 0);
    for (size_t k = 0; k < scan.points.size(); ++k) {
      const int l = scan.label[k];
      if (l < 0) continue;
      const Eigen::Vector3d pw = T_world_sensor * scan.points[k].cast<double>();
      sum[l] += pw;
      mn[l] = mn[l].cwiseMin(pw);
      mx[l] = mx[l].cwiseMax(pw);
      ++cnt[l];
    }
    const auto row = [&](int id, const Eigen::Vector2d& g, int inst) {
      char buf[512];
      if (cnt[inst] > 0) {
        const Eigen::Vector3d c = sum[inst] / cnt[inst];
        std::snprintf(buf, sizeof(buf),
                      "%d,%.4f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d\n", f,
                      time, id, g.x(), g.y(), c.x(), c.y(), c.z(), mn[inst].x(), mn[inst].y(),
                      mn[inst].z(), mx[inst].x(), mx[inst].y(), mx[inst].z(), cnt[inst]);
      } else {
        std::snprintf(buf, sizeof(buf),
                      "%d,%.4f,%d,%.4f,%.4f,nan,nan,nan,nan,nan,nan,nan,nan,nan,0\n", f, time, id,
                      g.x(), g.y());
      }
      gt << buf;
    };
    if (spec.robot) row(0, robot_xy, robot_instance);
    for (size_t i = 0; i < people.size(); ++i) {
      if (agent_of_instance[people[i].instance] < 0) continue;
      ++present;
      if (cnt[people[i].instance] > 0) ++visible;
      row(people[i].id, ground[i], people[i].instance);
    }
  }
  WriteFileAtomic(seq_dir + "/groundtruth.csv", gt.str());
  st.avg_people_present = static_cast<double>(present) / N;
  st.avg_people_visible = static_cast<double>(visible) / N;
  st.mean_points = points / N;
  st.scan_ms = scan_ms / N;
  nlohmann::json j;
  j["simulated"] = true;
  j["generator"] = "hribench synth::GenerateInlida (VLP-16 on Embree; not the real InLiDa)";
  j["sequence"] = spec.id;
  j["frames"] = N;
  j["people"] = spec.people;
  j["robot"] = spec.robot;
  j["elapsed_s"] = spec.elapsed_s;
  j["rate_hz"] = st.rate_hz;
  j["avg_people_per_frame"] = st.avg_people_present;
  j["location"] = InlidaLocationName(spec.location);
  j["paths"] = InlidaPathsName(spec.paths);
  j["background_frames"] = bg_frames;
  j["seed"] = seq_seed;
  std::vector<double> T(16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T[4 * r + c] = T_world_sensor.matrix()(r, c);
  j["T_world_sensor"] = T;
  (void)T_sensor_world;
  WriteFileAtomic(seq_dir + "/sequence.json", j.dump(2) + "\n");
  return st;
}

}  // namespace

InlidaSummary GenerateInlida(const InlidaOptions& o, const std::string& out_dir) {
  if (auto e = o.Check(); !e.empty()) throw Error("inlida: " + e);
  cloud::MeshReadResult mr = cloud::ReadMesh(o.person_mesh_path);
  if (mr.mesh.vertices.empty())
    throw Error(StrCat(o.person_mesh_path, ": person mesh has no vertices"));
  // Normalise: height 1 along z, centred on the origin (man.off already is; other meshes too).
  Eigen::Vector3f lo = mr.mesh.vertices[0], hi = lo;
  for (const auto& v : mr.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3f c = 0.5f * (lo + hi);
  const float h = hi.z() - lo.z();
  if (!(h > 0)) throw Error(StrCat(o.person_mesh_path, ": person mesh is flat along z"));
  for (auto& v : mr.mesh.vertices) v = (v - c) / h;
  MakeDirs(out_dir);
  InlidaSummary summary;
  summary.sequences.resize(o.sequences.size());
  ParallelFor(o.sequences.size(), o.threads, [&](size_t i) {
    summary.sequences[i] = GenerateSequence(o, o.sequences[i], mr.mesh, out_dir);
  });
  std::ostringstream csv;
  csv << "sequence,images,people,robot,elapsed_s,avg_people_per_frame,avg_people_visible,"
         "location\n";
  for (const auto& s : summary.sequences) {
    char buf[256];
    std::snprintf(buf, sizeof(buf), "%d,%d,%d,%s,%.2f,%.4f,%.4f,%s\n", s.id, s.frames, s.people,
                  s.robot ? "yes" : "no", s.elapsed_s, s.avg_people_present, s.avg_people_visible,
                  s.location.c_str());
    csv << buf;
  }
  WriteFileAtomic((fs::path(out_dir) / "statistics.csv").string(), csv.str());
  WriteFileAtomic(
      (fs::path(out_dir) / "README.txt").string(),
      "SIMULATED data in the spirit of InLiDa (thesis 7.2.1.1, Table 7.1); not the real\n"
      "dataset. Velodyne VLP-16 model (16 rings, -15..+15 deg, 0.2 deg azimuth) ray cast\n"
      "with Embree; people are the CGAL man.off mesh scaled and moved along paths with a\n"
      "rigid walking motion; the robot is a cylinder (ground-truth id 0).\n"
      "Generated by `hribench data inlida`; see sequence_*/sequence.json.\n");
  return summary;
}

// ------------------------------------------------------------------------------------ reading

std::string InlidaSequence::FramePath(int frame) const {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.pcd", frame);
  return (fs::path(dir) / "frames" / name).string();
}
std::string InlidaSequence::BackgroundPath(int index) const {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.pcd", index);
  return (fs::path(dir) / "background" / name).string();
}

InlidaSequence ReadInlidaSequence(const std::string& sequence_dir) {
  InlidaSequence s;
  s.dir = sequence_dir;
  const std::string jp = (fs::path(sequence_dir) / "sequence.json").string();
  if (!FileExists(jp))
    throw Error(StrCat(jp, ": missing (expected an InLiDa-layout sequence folder)"));
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(ReadFile(jp));
  } catch (const nlohmann::json::exception& e) {
    throw Error(StrCat(jp, ": not valid JSON: ", e.what()));
  }
  const auto get = [&](const char* key, auto* out) {
    if (!j.contains(key)) throw Error(StrCat(jp, ": field '", key, "' missing"));
    try {
      *out = j.at(key).get<std::decay_t<decltype(*out)>>();
    } catch (const nlohmann::json::exception&) {
      throw Error(StrCat(jp, ": field '", key, "' has the wrong type"));
    }
  };
  get("sequence", &s.id);
  get("frames", &s.frames);
  get("people", &s.people);
  get("robot", &s.robot);
  get("elapsed_s", &s.elapsed_s);
  get("rate_hz", &s.rate_hz);
  get("avg_people_per_frame", &s.avg_people_per_frame);
  get("location", &s.location);
  get("paths", &s.paths);
  get("background_frames", &s.background_frames);
  std::vector<double> T;
  get("T_world_sensor", &T);
  if (T.size() != 16)
    throw Error(StrCat(jp, ": field 'T_world_sensor': expected 16 numbers (4x4 row-major)"));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s.T_world_sensor(r, c) = T[4 * r + c];
  if (s.frames < 1) throw Error(StrCat(jp, ": field 'frames': expected >= 1"));
  s.gt.assign(s.frames, {});
  const std::string gp = (fs::path(sequence_dir) / "groundtruth.csv").string();
  if (!FileExists(gp)) throw Error(StrCat(gp, ": missing"));
  std::istringstream in(ReadFile(gp));
  std::string line;
  int ln = 0;
  while (std::getline(in, line)) {
    ++ln;
    if (ln == 1 || line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream ls(line);
    std::string tok;
    while (std::getline(ls, tok, ',')) f.push_back(tok);
    if (f.size() != 15)
      throw Error(StrCat(gp, ":", ln, ": expected 15 comma-separated fields, got ", f.size()));
    InlidaGtObject o;
    try {
      o.frame = std::stoi(f[0]);
      o.id = std::stoi(f[2]);
      o.ground = {std::stod(f[3]), std::stod(f[4])};
      o.centroid = {std::stod(f[5]), std::stod(f[6]), std::stod(f[7])};
      o.num_points = std::stoi(f[14]);
    } catch (const std::exception&) {
      throw Error(StrCat(gp, ":", ln, ": expected numbers (frame, id, positions, num_points)"));
    }
    if (o.frame < 0 || o.frame >= s.frames)
      throw Error(StrCat(gp, ":", ln, ": frame ", o.frame, " out of range [0, ", s.frames, ")"));
    s.gt[o.frame].push_back(o);
  }
  return s;
}

}  // namespace hribench::synth
