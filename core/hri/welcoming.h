// The welcoming-visitors use case (thesis 7.1, 7.3) as a deterministic script on our modules:
//
//  1. a known person enters -> the robot approaches, recognises and welcomes them;
//  2. they ask for an object -> the robot takes them to the room where the object is;
//  3. an unknown person enters -> the robot approaches and greets them;
//  4. they ask for an object -> the robot refuses to let them in;
//  5. they ask to meet a known person at home -> the robot accompanies them to that person's room.
//
// Real parts: VLP-16 scans of an open-plan flat (hall, kitchen, living room; walls and furniture;
// people from a scaled person mesh) ray cast by synth::LidarScene, background removal, ground-plane
// clustering and the Kalman tracker of core/people; the Chapter 4 lifelong lists (Eqs. 4.4-4.8)
// fed with detections of the objects during an earlier tour; the Spanish parser of Tables 7.2/7.3.
// Stand-ins, named in every result: face recognition is an ORACLE (the ground-truth identity of the
// person nearest the approached track; the thesis used the face_recognition toolkit, whose weights
// are not available), the utterances are text (no ASR: the thesis used Google's cloud service),
// the object detections of the tour are ground-truth object positions with seeded noise plus one
// false positive (the thesis's YOLO map, Fig. 7.6, with its false water bottle), and navigation
// (ARNL) is not simulated: the robot's moves are reported as targets.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/people/detection.h"
#include "core/people/tracking.h"
#include "core/synth/vlp16.h"

namespace hribench::hri {

struct WelcomingOptions {
  std::string person_mesh_path;  // e.g. data/meshes/man.off
  // Faces the oracle "knows" (the thesis stored a picture of each known person).
  std::vector<std::string> known_people = {"Juan", "Ismael"};
  // The two visitors (ground truth) and what they say (Table 7.2 sentences).
  std::string known_visitor = "Juan", unknown_visitor = "Pedro", resident = "Ismael";
  std::string known_request = "Quiero una taza de café";
  std::string unknown_request = "Me apetece un poco de agua";
  std::string unknown_meeting = "Vengo a ver a Ismael";
  synth::Vlp16Options lidar;
  people::DetectorOptions detector;
  people::KalmanOptions tracker;
  int background_frames = 20;  // scans of the empty flat for the background model
  double rate_hz = 10.0;
  uint64_t seed = 7;
  std::string Check() const;
};

struct WelcomingStep {
  int step = 0;
  std::string situation;  // the thesis's wording of the situation
  std::string utterance;  // what the visitor says ("" for arrivals)
  std::string cfr;        // the parser's frame (FormatUseCaseCfr) or ""
  std::string expected;   // the behaviour the thesis expects, filled with ground-truth rooms
  std::string observed;   // what our pipeline decided
  bool holds = false;     // observed == expected
};

struct WelcomingResult {
  std::vector<WelcomingStep> steps;
  int frames = 0;                // scans processed (after the background)
  double known_detect_s = -1;    // seconds from the visitor's first lidar return to the robot's
  double unknown_detect_s = -1;  //   reaction (a confirmed track in the hall); -1 if never
  double ms_per_frame = 0;       // detection + tracking wall time per scan (timing, not golden)
  std::vector<std::string> stand_ins;  // what is not a real implementation, one line each
};

// Throws hribench::Error on bad options or an unreadable mesh.
WelcomingResult RunWelcomingVisitors(const WelcomingOptions& options);

}  // namespace hribench::hri
