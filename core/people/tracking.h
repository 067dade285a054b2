// Trackers on ground-plane detections (thesis 7.2.1 step 3, and the baseline of issue 17).
//  - NearestNeighbourTracker: the thesis's "simple model based on the distance between consecutive
//    frames": a detection whose centroid is closer than `gate` to a tracked person's previous
//    position updates that person; pairs are taken in increasing distance (greedy), unmatched
//    detections start new tracks, a track not updated for more than `max_missed` frames ends.
//  - KalmanTracker: constant-velocity Kalman filter per track (state x, y, vx, vy; white-noise
//    acceleration), Hungarian assignment of detections to predicted positions within `gate`,
//    birth after `min_hits` consecutive hits, death after `max_missed` missed frames.
// Both report, per frame, the tracks that were updated by a detection in that frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hribench::people {

struct TrackOutput {
  int id = 0;
  Eigen::Vector2d position;  // m, ground plane
};

enum class TrackerKind { kNearestNeighbour, kKalman };
const char* TrackerKindName(TrackerKind k);             // "nn", "kalman"
TrackerKind ParseTrackerKind(const std::string& name);  // throws listing valid names
std::vector<std::string> TrackerKindNames();

struct NearestNeighbourOptions {
  double gate = 0.7;   // m, largest centroid displacement between consecutive frames
  int max_missed = 3;  // frames a track survives without a detection
  std::string Check() const;
};

class NearestNeighbourTracker {
 public:
  explicit NearestNeighbourTracker(NearestNeighbourOptions options = {});
  std::vector<TrackOutput> Step(const std::vector<Eigen::Vector2d>& detections);

 private:
  struct Track {
    int id;
    Eigen::Vector2d position;
    int missed = 0;
  };
  NearestNeighbourOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

struct KalmanOptions {
  double accel_sigma = 1.5;          // m/s^2, white-noise acceleration of the CV model
  double measurement_sigma = 0.1;    // m, centroid noise (std. dev. per axis)
  double initial_speed_sigma = 1.0;  // m/s, prior on the velocity of a new track
  double gate = 1.0;                 // m, largest predicted-to-detection distance
  int min_hits = 3;                  // consecutive hits that confirm a track (birth)
  int max_missed = 5;                // missed frames that end a confirmed track (death)
  std::string Check() const;
};

class KalmanTracker {
 public:
  explicit KalmanTracker(KalmanOptions options = {});
  // `dt`: seconds since the previous frame.
  std::vector<TrackOutput> Step(const std::vector<Eigen::Vector2d>& detections, double dt);

 private:
  struct Track {
    int id;
    Eigen::Vector4d x;
    Eigen::Matrix4d P;
    int hits = 1, missed = 0;
    bool confirmed = false;
  };
  KalmanOptions options_;
  std::vector<Track> tracks_;
  int next_id_ = 1;
};

}  // namespace hribench::people
