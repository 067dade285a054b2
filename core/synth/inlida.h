// An InLiDa-like dataset generator (thesis 7.2.1.1, Table 7.1): the real InLiDa (Velodyne VLP-16
// scans of a corridor and a hall with people and a robot) is not available, so its six sequences
// are simulated with the VLP-16 model of vlp16.h: a static sensor, people (the scaled CGAL man.off
// with a rigid walking motion: vertical bob and sway) moving on paths of the kind the thesis lists
// for each sequence, the robot (a cylinder, ground-truth id 0) where Table 7.1 has one, furniture.
//
// Each sequence has Table 7.1's frame count, elapsed time (frame period = elapsed / frames, so the
// rate is Table 7.1's, ~9.5 Hz), number of distinct people, and exactly round(avg * frames)
// person-frames (the average number of people present per frame is the table's to 1/frames).
//
// Layout written under the output folder:
//   statistics.csv                         Table 7.1's columns measured on the generated data
//   README.txt                             says the data are simulated and by what
//   sequence_<k>/sequence.json             counts, rate, location, paths, T_world_sensor, seed
//   sequence_<k>/frames/<frame:06d>.pcd    binary PCD, x y z in the sensor frame (m)
//   sequence_<k>/background/<i:06d>.pcd    background_seconds without any agent (thesis: 20 s)
//   sequence_<k>/groundtruth.csv           per frame and agent present: id (0 = robot), ground
//                                          position, centroid / bounding box of its returns (world
//                                          frame, m), number of returns
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/synth/vlp16.h"

namespace hribench::synth {

enum class InlidaLocation { kCorridor, kHall };
enum class InlidaPaths { kSimple, kComplex, kGroups };
const char* InlidaLocationName(InlidaLocation l);  // "corridor", "hall"
const char* InlidaPathsName(InlidaPaths p);        // "simple", "complex", "groups"

struct InlidaSequenceSpec {
  int id = 1;                         // sequence number, 1..6 in Table 7.1
  int frames = 0;                     // "# Images"
  int people = 0;                     // distinct people ("# People")
  bool robot = false;                 // robot present ("Robot")
  double elapsed_s = 0.0;             // "Elapsed time (s)"
  double avg_people_per_frame = 0.0;  // "Avg. people per frame"
  InlidaLocation location = InlidaLocation::kCorridor;
  InlidaPaths paths = InlidaPaths::kSimple;
  std::string Check() const;
};

// The six sequences of Table 7.1 with the path kinds of the thesis's list (7.2.1.1: 1 simple,
// 2 simple + robot, 3 complex + robot, 4 groups + robot, 5 hall simple, 6 hall groups + robot).
std::vector<InlidaSequenceSpec> InlidaTable71();

struct InlidaOptions {
  std::string person_mesh_path;  // man.off (CGAL demo data, data/meshes)
  std::vector<InlidaSequenceSpec> sequences = InlidaTable71();
  // Frames per sequence are capped at this (0 = Table 7.1's); the elapsed time is scaled with the
  // frames so the rate stays Table 7.1's, and person-frames follow the average (small profile).
  int max_frames = 0;
  double background_seconds = 20.0;  // thesis 7.2.1.1: a 20 s sub-sequence without moving agents
  Vlp16Options lidar;
  double sensor_height = 1.0;       // m above the floor (tripod)
  double person_height_min = 1.60;  // m
  double person_height_max = 1.90;  // m
  double walk_speed_min = 0.7;      // m/s
  double walk_speed_max = 1.4;      // m/s
  uint64_t seed = 1;
  int threads = 1;  // sequences generated in parallel; output does not depend on it
  std::string Check() const;
};

struct InlidaSequenceStats {
  int id = 0, frames = 0, people = 0;
  bool robot = false;
  double elapsed_s = 0, rate_hz = 0;
  double avg_people_present = 0;  // people (not the robot) present per frame
  double avg_people_visible = 0;  // of those, with >= 1 lidar return
  double mean_points = 0;         // returns per frame
  double scan_ms = 0;             // mean wall time of instance update + scan per frame
  std::string location;
};
struct InlidaSummary {
  std::vector<InlidaSequenceStats> sequences;
  std::string ToString() const;
};

InlidaSummary GenerateInlida(const InlidaOptions& options, const std::string& out_dir);

// --- reading the layout back (the experiment's loader) ---------------------------------------
struct InlidaGtObject {
  int frame = 0;
  int id = 0;                // 0 = robot, >= 1 people
  Eigen::Vector2d ground;    // true ground position (world, m)
  Eigen::Vector3d centroid;  // centroid of the returns (NaN without returns)
  int num_points = 0;
};
struct InlidaSequence {
  std::string dir;
  int id = 0, frames = 0, people = 0, background_frames = 0;
  bool robot = false;
  double elapsed_s = 0, rate_hz = 0, avg_people_per_frame = 0;
  std::string location, paths;
  Eigen::Matrix4d T_world_sensor = Eigen::Matrix4d::Identity();
  std::vector<std::vector<InlidaGtObject>> gt;  // per frame
  std::string FramePath(int frame) const;
  std::string BackgroundPath(int index) const;
};
// Throws hribench::Error naming the file, the field and what was expected.
InlidaSequence ReadInlidaSequence(const std::string& sequence_dir);

}  // namespace hribench::synth
