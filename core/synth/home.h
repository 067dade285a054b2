// A synthetic home for the Chapter 4 benchmarks (issue 18; thesis 4.2.1 and Fig. 4.6): three
// "rooms" of one open-plan floor - kitchen (west), living room (middle), dining room (east) -
// joined by wide openings, with the thesis's objects placed on furniture: laptop x2, coffee mug x3,
// water bottle x2, table x1, chair x4, couch x1 (4.2.1), an espresso maker (the remaining class of
// Table 4.1) and "other" furniture and clutter (shelves, counters, fridge, plants, books, ...).
// A robot tour of ~531 frames visits the rooms in the thesis's order (4.3.4: living room, kitchen,
// living room, dining room), rendered with the shared Embree ray caster and the Kinect v1 model.
//
// Every object is one instance with a semantic class and its own mesh, so the ray caster's
// geometry id is the ground-truth instance of each pixel (per-frame masks are exact, before the
// Kinect's depth dropouts). Small objects (laptops, mugs, bottles, espresso maker) stand on
// "surfaces" (table tops, counters, shelves); a HomeVariant moves them to other surfaces or
// removes them between visits (the dynamic variants of the lifelong localisation trials).
//
// World frame: x east, y north, z up, metres, floor z = 0. Deterministic in the seeds, independent
// of the thread count. The home is SYNTHETIC: its appearance, layout and sensor are ours, not the
// thesis's recorded environment (Sect. 1.3.1); tables built on it must say so.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/cloud/types.h"
#include "core/image/image.h"
#include "core/synth/kinect.h"
#include "core/synth/raycaster.h"
#include "core/synth/shading.h"

namespace hribench::synth {

// Semantic classes of Table 4.1 as indices (same order as core/semantic/classes.h, which synth
// cannot include: synth sits below semantic in the module order).
enum class HomeClass {
  kCoffeeMug = 0,
  kWaterBottle,
  kEspressoMaker,
  kLaptop,
  kTable,
  kCouch,
  kChair,
  kOther
};
constexpr int kHomeClasses = 8;

// A flat area small objects can stand on (top of a table, counter or shelf).
struct HomeSurface {
  int room = 0;                 // 0 kitchen, 1 living room, 2 dining room
  Eigen::Vector2d centre;       // m
  Eigen::Vector2d half_extent;  // m, usable half sizes along x, y
  double height = 0.75;         // m, top of the surface
  std::string name;             // "dining_table", "counter", ...
};

// One object instance of the layout.
struct HomeObject {
  int id = 0;  // instance id (index in HomeLayout::objects)
  HomeClass cls = HomeClass::kOther;
  std::string name;  // "laptop_1", "shelf_0", ...
  int room = 0;
  Eigen::Vector2d position;  // m, floor position of the object's origin
  double yaw = 0;            // rad
  double z0 = 0;             // m, base height (surface height for small objects)
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // m, extent along local x, y and height
  int surface = -1;     // index into HomeLayout::surfaces for small objects, else -1
  uint64_t style = 0;   // appearance/size seed
  bool present = true;  // false: removed in this variant
};

struct HomeLayout {
  std::vector<std::string> room_names;      // "kitchen", "living_room", "dining_room"
  std::vector<Eigen::Vector4d> room_rects;  // x0, y0, x1, y1 (m)
  std::vector<HomeSurface> surfaces;
  std::vector<HomeObject> objects;
  double ceiling = 2.6;  // m
  // Room containing a floor point (-1 outside).
  int RoomAt(double x, double y) const;
};

struct HomeOptions {
  uint64_t seed = 1;           // furniture sizes, colours, small-object placement
  double room_depth = 4.5;     // m, north-south size of every room
  double kitchen_width = 3.6;  // m
  double living_width = 5.0;   // m
  double dining_width = 4.2;   // m
  std::string Check() const;
};

// The base layout (every object present).
HomeLayout MakeHomeLayout(const HomeOptions& options);

// Dynamic variant between visits: each small object is independently moved to another surface
// (probability move_prob) or removed (remove_prob); at least `min_changes` changes are made.
struct HomeVariant {
  uint64_t seed = 1;
  double move_prob = 0.0;
  double remove_prob = 0.0;
  int min_changes = 0;
  // >= 0: only this object changes, certainly: moved with probability
  // move_prob / (move_prob + remove_prob), else removed (the seeded trials of active search).
  int object = -1;
  std::string Check() const;
};
struct HomeChange {
  int object = 0;
  bool removed = false;  // else moved
  int from_surface = -1, to_surface = -1;
};
HomeLayout ApplyVariant(const HomeLayout& base, const HomeVariant& variant,
                        std::vector<HomeChange>* changes = nullptr);
bool IsSmallObject(HomeClass c);

// Ground truth of one instance in a built scene (world frame).
struct HomeObjectTruth {
  int id = 0;
  HomeClass cls = HomeClass::kOther;
  std::string name;
  int room = 0;
  bool present = true;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // mean of the mesh's surface samples
  Eigen::Vector3f bb_min = Eigen::Vector3f::Zero(), bb_max = Eigen::Vector3f::Zero();
};

// Built geometry: mesh 0 is the shell (floor, walls, ceiling); mesh 1 + i is object i of the
// layout (empty when the object is absent; geometry ids stay aligned with instance ids).
struct HomeScene {
  HomeLayout layout;
  std::vector<Mesh> meshes;
  std::vector<std::vector<uint16_t>> triangle_material;
  std::vector<Material> materials;
  std::vector<PointLight> lights;
  std::vector<HomeObjectTruth> truth;  // per layout object
};
HomeScene BuildHomeScene(const HomeLayout& layout, uint64_t appearance_seed);

// Surface points of the meshes with their instance, -1 for the shell (for ground-truth voxel
// maps); about one point per spacing^2 square metres of surface. `shell`: include mesh 0.
struct LabelledPoints {
  std::vector<Eigen::Vector3f> points;
  std::vector<int> instance;
};
LabelledPoints SampleHomeObjects(const HomeScene& scene, double spacing, bool shell = false);

// ---------------------------------------------------------------- tour and rendering

struct TourOptions {
  int frames = 531;            // thesis 4.2.1: a sequence of 531 images
  double fps = 3.0;            // timestamps t = index / fps (s); the thesis's rate is not given
  double camera_height = 1.1;  // m
  double pitch_deg = 22.0;     // downward tilt (to see table tops)
  // Room visit order (thesis 4.3.4): living room, kitchen, living room, dining room.
  std::vector<int> room_order = {1, 0, 1, 2};
  KinectOptions kinect;
  double exposure_gain = 1.0;  // fixed RGB gain (no auto-exposure: order independent)
  uint64_t seed = 1;           // sensor noise
  std::string Check() const;
};

struct HomePose {
  Rigid3d T_world_camera = Rigid3d::Identity();
  int room = 0;
  double time = 0;  // s
};
std::vector<HomePose> PlanHomeTour(const HomeLayout& layout, const TourOptions& options);

struct HomeFrame {
  size_t index = 0;
  double time = 0;
  int room = 0;
  Rigid3d T_world_camera = Rigid3d::Identity();
  ImageU8 rgb;                    // 640x480x3
  ImageU16 depth_mm;              // Kinect depth, 0 = missing
  std::vector<int16_t> instance;  // per pixel: object id, -1 shell or nothing (ray-cast truth)
};

class HomeRenderer {
 public:
  explicit HomeRenderer(const HomeScene& scene);
  ~HomeRenderer();
  // Renders one camera pose. Thread-safe; deterministic in `seed`.
  HomeFrame Render(const Rigid3d& T_world_camera, const KinectOptions& kinect, double gain,
                   uint64_t seed) const;
  const HomeScene& scene() const { return scene_; }

 private:
  const HomeScene& scene_;
  std::unique_ptr<RayCaster> caster_;
};

// Crops of the object classes from viewpoints around each present object (training views of
// the labeller, thesis 4.1: the classifier sees sub-images of objects); `per_object` views per
// object and `background` crops of class kOther per room from random windows that hold no small
// object. Crop = instance mask's pixel box plus `padding` (fraction) - the same rule as the 3D
// segmenters' sub-images.
struct ViewOptions {
  int per_object = 6;
  // Balanced classes: a class with n instances gets ceil(per_object * 4 / n) views per instance
  // (4 = the most instances of a class, the chairs), so the couch, table and espresso maker are
  // not outnumbered by the chairs and the 'other' furniture; 'other' pieces count as one class.
  bool balance = true;
  int background = 20;
  double padding = 0.15;
  int min_pixels = 150;  // views whose mask is smaller are skipped
  uint64_t seed = 1;
};
struct LabelledView {
  ImageU8 rgb;
  int cls = 0;
  int object = -1;
};
std::vector<LabelledView> RenderObjectViews(const HomeRenderer& renderer, const ViewOptions& views,
                                            const KinectOptions& kinect, double gain, int threads);

}  // namespace hribench::synth
