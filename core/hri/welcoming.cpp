#include "core/hri/welcoming.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "core/cloud/io.h"
#include "core/semantic/lifelong.h"
#include "core/speech/spanish_parser.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"

namespace hribench::hri {

namespace {

struct Room {
  std::string name;
  Eigen::Vector2d lo, hi;
};

// The open-plan flat: a hall with the front door (west wall, y in [1, 2.2]) and, east of it, the
// kitchen (south) and the living room (north).
const std::vector<Room>& Rooms() {
  static const std::vector<Room> r = {
      {"hall", {0, 0}, {3, 8}}, {"kitchen", {3, 0}, {10, 4}}, {"living room", {3, 4}, {10, 8}}};
  return r;
}

std::string RoomOf(const Eigen::Vector2d& p) {
  for (const Room& r : Rooms())
    if (p.x() >= r.lo.x() && p.x() < r.hi.x() && p.y() >= r.lo.y() && p.y() < r.hi.y())
      return r.name;
  return "outside";
}

Mesh Box(float x0, float y0, float z0, float x1, float y1, float z1) {
  return synth::MakeBox({x0, y0, z0}, {x1, y1, z1});
}

// Objects the robot knows (7.2.3) and where they are; index = lifelong list label.
struct ObjectInstance {
  std::string object;
  Eigen::Vector3f position;
  bool real = true;  // false: the tour's false positive (a router seen as a water bottle)
};
const std::vector<std::string>& ObjectNames() {
  static const std::vector<std::string> n = {"water bottle", "coffee mug", "book", "laptop"};
  return n;
}
// The lifelong-list label of an object name; -1 for an object the robot does not know.
int ObjectLabel(const std::string& name) {
  const auto it = std::find(ObjectNames().begin(), ObjectNames().end(), name);
  return it == ObjectNames().end() ? -1 : static_cast<int>(it - ObjectNames().begin());
}
const std::vector<ObjectInstance>& Objects() {
  static const std::vector<ObjectInstance> o = {
      {"coffee mug", {9.2f, 0.8f, 0.95f}, true},   {"water bottle", {5.8f, 2.0f, 0.8f}, true},
      {"book", {9.7f, 6.0f, 1.2f}, true},          {"laptop", {5.5f, 7.4f, 0.85f}, true},
      {"water bottle", {8.0f, 6.6f, 0.5f}, false},
  };
  return o;
}

// A walker on a straight path that stops at its end.
struct Walker {
  int instance = -1;
  std::string name;
  double height = 1.75;
  Eigen::Vector2d from, to;
  double start_s = 0, end_s = 1e9, speed = 1.0;
  bool Present(double t) const { return t >= start_s && t < end_s; }
  Eigen::Vector2d At(double t) const {
    const double len = (to - from).norm();
    const double s = std::min(len, std::max(0.0, (t - start_s) * speed));
    return len > 0 ? from + (to - from) * (s / len) : from;
  }
  Eigen::Affine3f Pose(double t) const {
    const Eigen::Vector2d p = At(t), d = to - from;
    const double yaw = d.norm() > 0 ? std::atan2(d.y(), d.x()) : 0.0;
    Eigen::Affine3f T = Eigen::Affine3f::Identity();
    T.translate(Eigen::Vector3f(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.f));
    T.rotate(Eigen::AngleAxisf(static_cast<float>(yaw - M_PI / 2), Eigen::Vector3f::UnitZ()));
    T.scale(static_cast<float>(height));
    T.translate(Eigen::Vector3f(0.f, 0.f, 0.5f));
    return T;
  }
};

}  // namespace

std::string WelcomingOptions::Check() const {
  if (person_mesh_path.empty()) return "person_mesh_path: empty";
  if (known_visitor.empty() || unknown_visitor.empty() || resident.empty())
    return "visitor and resident names must not be empty";
  if (background_frames < 1) return "background_frames: expected >= 1";
  if (!(rate_hz > 0)) return "rate_hz: expected > 0";
  if (auto e = lidar.Check(); !e.empty()) return "lidar." + e;
  if (auto e = detector.Check(); !e.empty()) return "detector." + e;
  if (auto e = tracker.Check(); !e.empty()) return "tracker." + e;
  return "";
}

WelcomingResult RunWelcomingVisitors(const WelcomingOptions& o) {
  if (auto e = o.Check(); !e.empty()) throw Error("welcoming visitors: " + e);
  cloud::MeshReadResult mr = cloud::ReadMesh(o.person_mesh_path);
  if (mr.mesh.vertices.empty())
    throw Error(StrCat(o.person_mesh_path, ": person mesh has no vertices"));
  Eigen::Vector3f lo = mr.mesh.vertices[0], hi = lo;
  for (const auto& v : mr.mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const float h = hi.z() - lo.z();
  if (!(h > 0)) throw Error(StrCat(o.person_mesh_path, ": person mesh is flat along z"));
  for (auto& v : mr.mesh.vertices) v = (v - 0.5f * (lo + hi)) / h;  // height 1, centred

  // --- the flat --------------------------------------------------------------------------------
  synth::LidarScene scene;
  scene.AddStaticMesh(Box(-3, -3, -0.05f, 13, 11, 0));        // floor, inside and out
  scene.AddStaticMesh(Box(-0.1f, -0.1f, 0, 10.1f, 0, 2.5f));  // south wall
  scene.AddStaticMesh(Box(-0.1f, 8, 0, 10.1f, 8.1f, 2.5f));   // north wall
  scene.AddStaticMesh(Box(10, -0.1f, 0, 10.1f, 8.1f, 2.5f));  // east wall
  scene.AddStaticMesh(Box(-0.1f, -0.1f, 0, 0, 1, 2.5f));      // west wall, door y 1..2.2
  scene.AddStaticMesh(Box(-0.1f, 2.2f, 0, 0, 8.1f, 2.5f));
  scene.AddStaticMesh(Box(8.5f, 0, 0, 10, 1.5f, 0.9f));     // kitchen counter
  scene.AddStaticMesh(Box(5, 1.5f, 0, 6.5f, 2.5f, 0.75f));  // kitchen table
  scene.AddStaticMesh(Box(4, 7, 0, 7, 8, 0.8f));            // sofa
  scene.AddStaticMesh(Box(9.5f, 5, 0, 10, 7, 1.8f));        // bookshelf
  const int proto = scene.AddPrototype(mr.mesh);
  std::vector<Walker> people(3);
  people[0] = {scene.AddInstance(proto), o.resident, 1.75, {7.5, 3.0}, {7.5, 3.0}, 0, 1e9, 1.0};
  people[1] = {
      scene.AddInstance(proto), o.known_visitor, 1.80, {-1.5, 1.6}, {1.5, 1.6}, 0.5, 6.0, 1.0};
  people[2] = {
      scene.AddInstance(proto), o.unknown_visitor, 1.70, {-1.5, 1.6}, {1.5, 1.6}, 6.5, 1e9, 1.0};
  scene.Commit();
  Rigid3d T_world_sensor = Rigid3d::Identity();
  T_world_sensor.translation() = Eigen::Vector3d(2.0, 5.0, 0.9);  // on the robot, in the hall
  Rng rng(DeriveSeed(o.seed, "welcoming-lidar"));
  auto scan_world = [&](std::vector<int32_t>* labels) {
    synth::LidarScan s = scene.Scan(o.lidar, T_world_sensor, &rng);
    std::vector<Eigen::Vector3f> w;
    w.reserve(s.points.size());
    for (const auto& p : s.points) w.push_back((T_world_sensor.cast<float>() * p));
    if (labels) *labels = std::move(s.label);
    return w;
  };

  // --- background: the empty flat ------------------------------------------------------------
  for (auto& p : people) scene.SetInstance(p.instance, p.Pose(0), false);
  scene.Update();
  people::BackgroundModel background(o.detector.background);
  for (int i = 0; i < o.background_frames; ++i) background.AddFrame(scan_world(nullptr));
  background.Build();

  // --- the object map of an earlier tour (lifelong lists, Eqs. 4.4-4.8) ----------------------
  semantic::LifelongOptions lo_opts;
  semantic::LifelongLocaliser map(lo_opts, {0, 1, 2, 3});
  {
    Rng tour(DeriveSeed(o.seed, "welcoming-tour"));
    double t = 0;
    for (const ObjectInstance& obj : Objects()) {
      const int label = ObjectLabel(obj.object);
      for (int k = 0; k < lo_opts.k; ++k) {
        semantic::ObjectDetection d;
        d.label = label;
        d.confidence = obj.real ? 0.8f : 0.5f;
        d.position = obj.position + Eigen::Vector3f(static_cast<float>(tour.Normal(0, 0.05)),
                                                    static_cast<float>(tour.Normal(0, 0.05)), 0.f);
        d.time = t;
        t += 0.4;
        map.Observe(d);
      }
      t += 10;  // the robot moves on
    }
  }

  // --- the two episodes: scans, detection, tracking --------------------------------------------
  people::KalmanTracker tracker(o.tracker);
  WelcomingResult res;
  const double dt = 1.0 / o.rate_hz;
  const int frames = static_cast<int>(std::lround(12.0 * o.rate_hz));
  std::vector<std::vector<people::TrackOutput>> tracks(frames);
  std::vector<std::vector<bool>> returns(frames, std::vector<bool>(people.size(), false));
  double pipeline_s = 0;
  for (int f = 0; f < frames; ++f) {
    const double t = f * dt;
    for (auto& p : people) scene.SetInstance(p.instance, p.Pose(t), p.Present(t));
    scene.Update();
    std::vector<int32_t> labels;
    const std::vector<Eigen::Vector3f> pts = scan_world(&labels);
    for (int32_t l : labels)
      for (size_t k = 0; k < people.size(); ++k)
        if (l == people[k].instance) returns[f][k] = true;
    Timer timer;
    const people::DetectionResult det = people::DetectPeople(pts, background, o.detector, nullptr);
    std::vector<Eigen::Vector2d> xy;
    for (const auto& d : det.detections) xy.push_back(d.position);
    tracks[f] = tracker.Step(xy, dt);
    pipeline_s += timer.Seconds();
  }
  res.frames = frames;
  res.ms_per_frame = 1000.0 * pipeline_s / frames;

  // Face recognition ORACLE: the ground-truth identity of the person nearest `p` (within 0.6 m),
  // "" if nobody is there; "known" when the oracle's gallery holds that name.
  auto oracle = [&](int f, const Eigen::Vector2d& p) {
    std::string best;
    double bd = 0.6;
    for (const auto& w : people)
      if (w.Present(f * dt) && (w.At(f * dt) - p).norm() < bd) {
        bd = (w.At(f * dt) - p).norm();
        best = w.name;
      }
    return best;
  };
  auto known = [&](const std::string& n) {
    return std::find(o.known_people.begin(), o.known_people.end(), n) != o.known_people.end();
  };
  Rng choice(DeriveSeed(o.seed, "welcoming-choice"));

  // The robot's reaction to a visitor: the first confirmed track in the hall after the visitor's
  // first lidar return, approached and recognised.
  struct Arrival {
    bool noticed = false;
    double latency_s = -1;
    std::string name;  // as recognised ("" = nobody at the track)
    int frame = -1;
  };
  auto arrival = [&](size_t v) {
    Arrival a;
    int first = -1;
    for (int f = 0; f < frames && first < 0; ++f)
      if (people[v].Present(f * dt) && returns[f][v]) first = f;
    if (first < 0) return a;
    for (int f = first; f < frames && !a.noticed; ++f)
      for (const auto& tr : tracks[f])
        if (RoomOf(tr.position) == "hall") {
          a.noticed = true;
          a.frame = f;
          a.latency_s = (f - first) * dt;
          a.name = oracle(f, tr.position);
          break;
        }
    return a;
  };
  auto greet = [&](const Arrival& a) {
    if (!a.noticed) return std::string("does not notice the visitor");
    if (a.name.empty()) return std::string("approaches the hall and finds nobody");
    return known(a.name) ? "approaches the visitor in the hall and welcomes " + a.name
                         : std::string(
                               "approaches the visitor in the hall and greets an unknown "
                               "visitor");
  };
  // What the robot does with a request, given who it believes is asking.
  auto respond = [&](const Arrival& a, const speech::Cfr& cfr, int frame) -> std::string {
    if (cfr.empty()) return "asks the visitor to repeat (no interpretation)";
    const speech::CommandFrame& fr = cfr.front();
    const std::string arg = fr.args.empty() ? "" : fr.args.front().text;
    if (fr.action == "LOCATING") {
      if (!known(a.name)) return "refuses to let them in";
      const int label = ObjectLabel(arg);
      if (label < 0) return "says it does not know the " + arg;
      const auto& entries = map.List(label).entries();
      std::vector<size_t> live;
      for (size_t i = 0; i < entries.size(); ++i)
        if (entries[i].probability > 0) live.push_back(i);
      if (live.empty()) return "says it has not seen the " + arg;
      // 7.2.3: with several instances the robot selects one at random.
      const auto& e = entries[live[choice.UniformInt(live.size())]];
      return "takes " + a.name + " to the " + RoomOf(e.position.head<2>().cast<double>()) +
             " (the " + arg + ")";
    }
    if (fr.action == "MEETING") {
      if (!known(arg)) return "says it does not know " + arg;
      for (const auto& tr : tracks[frame])
        if (oracle(frame, tr.position) == arg)
          return "accompanies the visitor to the " + RoomOf(tr.position) + " (" + arg + ")";
      return "says " + arg + " is not at home";
    }
    return "asks the visitor to repeat (" + fr.action + ")";
  };
  auto true_room = [&](const std::string& object) {
    for (const ObjectInstance& obj : Objects())
      if (obj.real && obj.object == object) return RoomOf(obj.position.head<2>().cast<double>());
    return std::string("nowhere");
  };
  auto add = [&](int step, std::string situation, std::string utterance, std::string expected,
                 std::string observed, const speech::Cfr* cfr) {
    WelcomingStep s;
    s.step = step;
    s.situation = std::move(situation);
    s.utterance = std::move(utterance);
    s.cfr = cfr ? speech::FormatUseCaseCfr(*cfr) : "";
    s.expected = std::move(expected);
    s.observed = std::move(observed);
    s.holds = s.expected == s.observed;
    res.steps.push_back(s);
  };

  const Arrival k = arrival(1), u = arrival(2);
  res.known_detect_s = k.latency_s;
  res.unknown_detect_s = u.latency_s;
  const int end_known = static_cast<int>(std::lround(people[1].end_s / dt)) - 1;
  const speech::Cfr kr = speech::ParseSpanishCommand(o.known_request).cfr;
  const speech::Cfr ur = speech::ParseSpanishCommand(o.unknown_request).cfr;
  const speech::Cfr um = speech::ParseSpanishCommand(o.unknown_meeting).cfr;
  add(1, "A known person enters home", "",
      "approaches the visitor in the hall and welcomes " + o.known_visitor, greet(k), nullptr);
  const std::string kr_object = kr.empty() || kr[0].args.empty() ? "" : kr[0].args[0].text;
  add(2, "The person asks for an object", o.known_request,
      "takes " + o.known_visitor + " to the " + true_room(kr_object) + " (the " + kr_object + ")",
      respond(k, kr, end_known), &kr);
  add(3, "An unknown person enters home", "",
      "approaches the visitor in the hall and greets an unknown visitor", greet(u), nullptr);
  add(4, "The visitor asks for an object", o.unknown_request, "refuses to let them in",
      respond(u, ur, frames - 1), &ur);
  const Eigen::Vector2d resident_at = people[0].At((frames - 1) * dt);
  add(5, "The visitor asks to meet a known person (in home)", o.unknown_meeting,
      "accompanies the visitor to the " + RoomOf(resident_at) + " (" + o.resident + ")",
      respond(u, um, frames - 1), &um);
  res.stand_ins = {
      "face recognition: ORACLE (ground-truth identity of the person nearest the approached "
      "track; the thesis used the face_recognition toolkit)",
      "speech recognition: none (the utterances are given as text; the thesis used Google Cloud "
      "Speech-to-Text)",
      "object map: lifelong lists fed with ground-truth object positions plus seeded noise and one "
      "false water bottle (the thesis's YOLO map of Fig. 7.6)",
      "Spanish POS/NER: hand-written lexicon (the thesis used Stanford CoreNLP)",
      "navigation: not simulated (ARNL in the thesis); the robot's moves are reported as targets",
      "the flat, the people and the lidar scans are SYNTHETIC (Embree ray casting of a VLP-16 "
      "model)"};
  return res;
}

}  // namespace hribench::hri
