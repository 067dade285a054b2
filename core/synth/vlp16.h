// A Velodyne VLP-16 simulator on Embree (thesis 7.2.1: the InLiDa sensor). The scene is two-level:
// static geometry (room, furniture) in one instanced sub-scene, and moving agents (people, the
// robot) as instances of shared prototype meshes whose transforms change per frame. A frame only
// updates instance transforms and re-commits the top level (a handful of instances), never the
// triangles (measured beforehand: one scan ~7 ms, a full rebuild per frame ~110 ms).
//
// Sensor frame (Velodyne convention): x forward, y left, z up; ring r has elevation
// min_elevation + r * (max - min) / (rings - 1) (VLP-16: -15..+15 degrees in 2 degree steps);
// azimuth steps of azimuth_step_deg (0.2 degrees at 10 Hz: 1800 firings per revolution, VLP-16
// user manual, rev. E, table 9-1).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/types.h"
#include "core/util/rng.h"

namespace hribench::synth {

struct Vlp16Options {
  int rings = 16;                    // laser channels (VLP-16: 16)
  double min_elevation_deg = -15.0;  // lowest ring, degrees (VLP-16: -15)
  double max_elevation_deg = 15.0;   // highest ring, degrees (VLP-16: +15)
  double azimuth_step_deg = 0.2;     // horizontal resolution, degrees (VLP-16 at 10 Hz: 0.2)
  double rate_hz = 10.0;             // rotation rate, Hz (VLP-16 default 10)
  double min_range = 0.5;            // m, returns closer are dropped (VLP-16 blind zone)
  double max_range = 100.0;          // m (VLP-16: 100 m)
  double range_noise_sigma = 0.03;   // m, Gaussian range noise (VLP-16 datasheet: +-3 cm typical)
  double dropout = 0.01;             // probability that a return is missing (dark/specular spots)
  std::string Check() const;         // "" if valid, else the first problem
  int azimuth_steps() const;         // firings per revolution (360 / azimuth_step_deg, rounded)
};

// One revolution. Points are in the sensor frame, ordered by azimuth then ring (like the packets).
struct LidarScan {
  std::vector<Eigen::Vector3f> points;
  std::vector<uint8_t> ring;   // ring index per point
  std::vector<int32_t> label;  // instance index of the agent hit, -1 for static geometry
  std::vector<float> azimuth_deg;
};

class LidarScene {
 public:
  LidarScene();
  ~LidarScene();
  LidarScene(const LidarScene&) = delete;
  LidarScene& operator=(const LidarScene&) = delete;

  // Static world geometry (world coordinates). Call before Commit.
  void AddStaticMesh(const Mesh& mesh);
  // A mesh shared by instances (its own coordinates); returns the prototype id. Before Commit.
  int AddPrototype(const Mesh& mesh);
  // An instance of a prototype, initially hidden; returns the instance index (0, 1, ...). Before
  // Commit.
  int AddInstance(int prototype);
  // Builds the static and prototype BVHs once.
  void Commit();
  // Moves / shows / hides an instance (any affine map: people are scaled meshes); takes effect at
  // the next Update.
  void SetInstance(int instance, const Eigen::Affine3f& T_world_object, bool visible);
  // Re-commits the top level (instance transforms only).
  void Update();
  int num_instances() const;

  // One revolution from T_world_sensor; noise and dropout drawn from `rng` in a fixed order.
  LidarScan Scan(const Vlp16Options& options, const Rigid3d& T_world_sensor, Rng* rng) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// An axis-aligned box as 12 triangles (outward faces).
Mesh MakeBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max);
// A closed vertical cylinder (z from 0 to height) with `segments` sides.
Mesh MakeCylinder(float radius, float height, int segments = 24);

}  // namespace hribench::synth
