#include "core/synth/rooms.h"

#include <catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "core/util/hash.h"

using namespace hribench;
using namespace hribench::synth;

namespace {

SequenceOptions SmallSequence(DatasetLayout layout, size_t which, double scale, int min_frames) {
  SequenceOptions s;
  const auto cats = LayoutCategories(layout);
  const auto seq = LayoutSequences(layout)[which];
  s.name = seq.name;
  for (size_t c = 0; c < cats.size(); ++c)
    s.frames.emplace_back(cats[c].label, ScaleFrames(seq.frames[c], scale, min_frames));
  return s;
}

std::string FrameBytes(const RgbdFrame& f) {
  std::string s(reinterpret_cast<const char*>(f.rgb.data.data()), f.rgb.data.size());
  s.append(reinterpret_cast<const char*>(f.depth_mm.data.data()), 2 * f.depth_mm.data.size());
  return s + f.label;
}

std::vector<std::string> ReadCsvColumn0(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) rows.push_back(line);
  return rows;
}

}  // namespace

TEST_CASE("frame counts of Tables 2.1 and 2.2 match the thesis reference CSVs") {
  for (const auto& [layout, csv] :
       {std::pair{DatasetLayout::kImageClef2012, "table_2_1_imageclef2012_frames.csv"},
        std::pair{DatasetLayout::kImageClef2013, "table_2_2_imageclef2013_frames.csv"}}) {
    const auto rows = ReadCsvColumn0(std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis/" + csv);
    REQUIRE(rows.size() >= 2);
    const auto cats = LayoutCategories(layout);
    const auto seqs = LayoutSequences(layout);
    REQUIRE(rows.size() == cats.size() + 1);
    // Header: category, then sequence columns (2012 also has all_training).
    std::vector<std::string> header;
    {
      std::stringstream ss(rows[0]);
      std::string cell;
      while (std::getline(ss, cell, ',')) header.push_back(cell);
    }
    for (size_t r = 1; r < rows.size(); ++r) {
      std::vector<std::string> cells;
      std::stringstream ss(rows[r]);
      std::string cell;
      while (std::getline(ss, cell, ',')) cells.push_back(cell);
      std::string name = cells[0];
      name.erase(std::remove(name.begin(), name.end(), ' '), name.end());
      if (name == "VideoConference") name = "VisioConference";  // thesis vs real files' spelling
      REQUIRE(name == cats[r - 1].label);
      for (const auto& s : seqs) {
        const size_t col = std::find(header.begin(), header.end(), s.name) - header.begin();
        REQUIRE(col < header.size());
        REQUIRE(std::stoi(cells[col]) == s.frames[r - 1]);
      }
    }
  }
}

TEST_CASE("generated labels are the real datasets' category names (2012: VisioConference)") {
  for (const auto& [layout, names] :
       {std::pair{DatasetLayout::kImageClef2012,
                  std::vector<std::string>{"Corridor", "ElevatorArea", "PrinterRoom", "LoungeArea",
                                           "ProfessorOffice", "StudentOffice", "VisioConference",
                                           "TechnicalRoom", "Toilet"}},
        std::pair{DatasetLayout::kImageClef2013,
                  std::vector<std::string>{"Corridor", "Hall", "ProfessorOffice", "StudentOffice",
                                           "TechnicalRoom", "Toilet", "Secretary",
                                           "VisioConference", "Warehouse", "ElevatorArea"}}}) {
    const auto cats = LayoutCategories(layout);
    REQUIRE(cats.size() == names.size());
    for (size_t c = 0; c < cats.size(); ++c) REQUIRE(cats[c].label == names[c]);
  }
}

TEST_CASE("floor plan: every category has a room, rooms do not overlap, doors on the corridor") {
  for (auto layout : {DatasetLayout::kImageClef2012, DatasetLayout::kImageClef2013}) {
    const BuildingOptions b = LayoutBuilding(layout, 3);
    const std::vector<Room> rooms = PlanFloor(b);
    std::map<std::string, int> count;
    for (const Room& r : rooms) ++count[r.label];
    for (const auto& c : LayoutCategories(layout)) REQUIRE(count[c.label] == c.rooms);
    for (size_t i = 0; i < rooms.size(); ++i) {
      for (size_t j = i + 1; j < rooms.size(); ++j) {
        const Rect2 &a = rooms[i].rect, &c = rooms[j].rect;
        const bool overlap = a.x0 < c.x1 && c.x0 < a.x1 && a.y0 < c.y1 && c.y0 < a.y1;
        REQUIRE_FALSE(overlap);
      }
      if (i == 0) continue;
      const Room& r = rooms[i];
      REQUIRE(r.door.x() - r.door_width / 2 >= r.rect.x0);
      REQUIRE(r.door.x() + r.door_width / 2 <= r.rect.x1);
      REQUIRE(r.door.y() == Approx(r.side > 0 ? r.rect.y0 : r.rect.y1));
    }
    // Same seed, same plan; another seed, another plan.
    REQUIRE(PlanFloor(b)[1].rect.x1 == rooms[1].rect.x1);
    BuildingOptions b2 = b;
    b2.seed = 4;
    REQUIRE(PlanFloor(b2)[1].rect.x1 != rooms[1].rect.x1);
  }
}

TEST_CASE("tour: exact per-category counts, labels are the room the camera is in, smooth motion") {
  const DatasetLayout layout = DatasetLayout::kImageClef2012;
  const BuildingOptions b = LayoutBuilding(layout, 1);
  // The full Table 2.1 counts of test2 (4023 frames): only planned, not rendered.
  SequenceOptions s = SmallSequence(layout, 4, 1.0, 1);
  const Scene scene = BuildScene(b, s.day);
  const std::vector<FramePose> poses = PlanTour(scene, s);
  std::map<std::string, int> got;
  for (const FramePose& p : poses) ++got[p.label];
  for (const auto& [label, n] : s.frames) REQUIRE(got[label] == n);
  REQUIRE(poses.size() == 4023u);
  size_t changes = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d t = poses[i].T_world_camera.translation();
    REQUIRE(scene.RoomAt(t.x(), t.y()) == poses[i].room);
    REQUIRE(scene.rooms[poses[i].room].label == poses[i].label);
    REQUIRE(t.z() == Approx(s.camera_height).margin(0.02));
    // Camera frame is a rotation with z forward nearly horizontal (robot-mounted).
    const Eigen::Matrix3d R = poses[i].T_world_camera.linear();
    REQUIRE((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9);
    REQUIRE(std::fabs(R.col(2).z()) < 0.15);
    if (i > 0) {
      const Eigen::Vector3d d = t - poses[i - 1].T_world_camera.translation();
      REQUIRE(d.norm() < 0.6);  // temporal continuity: no jumps
      const double turn = std::acos(std::clamp(R.col(2).dot(poses[i - 1].T_world_camera.linear().col(2)), -1.0, 1.0));
      REQUIRE(turn < 0.6);
      changes += poses[i].room != poses[i - 1].room;
    }
  }
  // Every room is entered and left once: 2 label changes per visited room.
  REQUIRE(changes == 2 * (scene.rooms.size() - 1));
  // Reversed tour starts at the other end.
  s.reverse = true;
  const auto rev = PlanTour(scene, s);
  REQUIRE(rev.front().T_world_camera.translation().x() > poses.front().T_world_camera.translation().x() + 10);
}

TEST_CASE("full profile: every sequence of both layouts gets exactly the Table 2.1/2.2 counts") {
  for (auto layout : {DatasetLayout::kImageClef2012, DatasetLayout::kImageClef2013}) {
    const BuildingOptions b = LayoutBuilding(layout, 2);
    const auto seqs = LayoutSequences(layout);
    for (size_t k = 0; k < seqs.size(); ++k) {
      SequenceOptions s = SmallSequence(layout, k, 1.0, 1);
      s.seed = 10 + k;
      const Scene scene = BuildScene(b, s.day);
      std::map<std::string, int> got;
      for (const FramePose& p : PlanTour(scene, s)) ++got[p.label];
      for (size_t c = 0; c < s.frames.size(); ++c) REQUIRE(got[s.frames[c].first] == seqs[k].frames[c]);
    }
  }
}

TEST_CASE("generator: same seed byte-identical for any thread count, seeds and days change output") {
  const DatasetLayout layout = DatasetLayout::kImageClef2012;
  BuildingOptions b = LayoutBuilding(layout, 1);
  SequenceOptions s = SmallSequence(layout, 0, 0.0, 1);  // 1 frame per category: 9 frames
  s.batch = 4;
  const auto run = [&](const SequenceOptions& so, int threads) {
    SequenceGenerator g(b, so);
    std::vector<std::string> frames(g.size());
    std::mutex mu;
    g.Run(threads, [&](const RgbdFrame& f) {
      std::lock_guard<std::mutex> lock(mu);
      REQUIRE(frames[f.index].empty());
      frames[f.index] = FrameBytes(f);
    });
    return frames;
  };
  const auto a = run(s, 1);
  REQUIRE(a.size() == 9u);
  REQUIRE(run(s, 2) == a);
  SequenceOptions s2 = s;
  s2.seed = 2;
  const auto c = run(s2, 2);
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += a[i] != c[i];
  REQUIRE(differ == a.size());
}

TEST_CASE("generated frames look like Kinect frames and lighting conditions matter") {
  const DatasetLayout layout = DatasetLayout::kImageClef2012;
  const BuildingOptions b = LayoutBuilding(layout, 1);
  SequenceOptions day = SmallSequence(layout, 0, 0.0, 1);
  SequenceGenerator g(b, day);
  std::map<std::string, double> valid_depth;
  std::vector<double> day_radiance;
  for (size_t i = 0; i < g.size(); ++i) {
    LinearFrame lin = g.RenderLinear(i, 2);
    day_radiance.push_back(lin.metered);
    const RgbdFrame f = g.Finish(i, lin, NextExposureGain(0.0, lin.metered, day.kinect));
    REQUIRE(f.rgb.width == 640);
    REQUIRE(f.rgb.height == 480);
    REQUIRE(f.depth_mm.width == 640);
    size_t valid = 0, minmax_ok = 0;
    for (uint16_t d : f.depth_mm.data) {
      valid += d > 0;
      minmax_ok += d == 0 || (d >= 500 && d <= 10000);
    }
    REQUIRE(minmax_ok == f.depth_mm.data.size());
    const double frac = static_cast<double>(valid) / f.depth_mm.data.size();
    valid_depth[f.label] = frac;
    // Some readings are missing (edges, shadows, left band), most are present.
    REQUIRE(frac > 0.35);
    REQUIRE(frac < 0.99);
    // Not a blank image: a range of grey levels.
    int lo = 255, hi = 0;
    for (uint8_t x : f.rgb.data) lo = std::min<int>(lo, x), hi = std::max<int>(hi, x);
    REQUIRE(hi - lo > 60);
  }
  REQUIRE(valid_depth.size() == 9u);
  // Night with every room's lights off: far less light than the day (before auto-exposure).
  SequenceOptions night = day;
  night.lighting.condition = LightingCondition::kNight;
  night.lighting.lights_off_fraction = 1.0;
  SequenceGenerator gn(b, night);
  size_t darker = 0;
  for (size_t i = 0; i < gn.size(); ++i) {
    if (gn.poses()[i].room == 0) continue;  // the corridor keeps its lights
    darker += gn.RenderLinear(i, 2).metered < 0.5 * day_radiance[i];
  }
  REQUIRE(darker == gn.size() - 1);
}

TEST_CASE("option checks name the problem") {
  SequenceOptions s;
  REQUIRE(s.Check().empty());
  s.camera_height = 5;
  REQUIRE(s.Check().find("camera_height") != std::string::npos);
  BuildingOptions b;
  REQUIRE_FALSE(b.Check().empty());  // no rooms
  REQUIRE_THROWS_WITH(RoomStyleFromName("Kitchen"), Catch::Contains("StudentOffice"));
  REQUIRE_THROWS_WITH(DatasetLayoutFromName("imageclef2014"), Catch::Contains("imageclef2013"));
  REQUIRE_THROWS_WITH(LightingConditionFromName("dusk"), Catch::Contains("evening"));
  // A label with frames but no room.
  const BuildingOptions lb = LayoutBuilding(DatasetLayout::kImageClef2012, 1);
  SequenceOptions bad;
  bad.frames = {{"Kitchen", 3}};
  const Scene scene = BuildScene(lb, bad.day);
  REQUIRE_THROWS_WITH(PlanTour(scene, bad), Catch::Contains("Kitchen"));
}
