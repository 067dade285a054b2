#include "core/synth/home.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
using V3 = Eigen::Vector3f;

// ---------------------------------------------------------------- layout

HomeObject Piece(HomeClass cls, const std::string& name, int room, double x, double y, double yaw,
                 Eigen::Vector3d size, uint64_t style) {
  HomeObject o;
  o.cls = cls;
  o.name = name;
  o.room = room;
  o.position = Eigen::Vector2d(x, y);
  o.yaw = yaw;
  o.size = size;
  o.style = style;
  return o;
}

// Footprint radius a small object needs on a surface (m).
double Footprint(HomeClass c) {
  switch (c) {
    case HomeClass::kLaptop:
      return 0.24;
    case HomeClass::kEspressoMaker:
      return 0.18;
    default:
      return 0.08;
  }
}

Eigen::Vector3d SmallSize(HomeClass c, Rng& rng) {
  switch (c) {
    case HomeClass::kCoffeeMug:
      return {0.085 * rng.Uniform(0.9, 1.15), 0, 0.1 * rng.Uniform(0.9, 1.2)};
    case HomeClass::kWaterBottle:
      return {0.07 * rng.Uniform(0.9, 1.1), 0, 0.24 * rng.Uniform(0.85, 1.15)};
    case HomeClass::kEspressoMaker:
      return {0.22 * rng.Uniform(0.9, 1.1), 0.28, 0.33 * rng.Uniform(0.9, 1.1)};
    default:
      return {0.34 * rng.Uniform(0.9, 1.1), 0.24 * rng.Uniform(0.9, 1.05), 0.23};  // laptop
  }
}

// Places `o` on surface `s` at a free spot (rejection sampling against `others` on it); false if
// no spot was found.
bool PlaceOnSurface(const HomeLayout& L, int s, const std::vector<HomeObject>& others,
                    HomeObject* o, Rng& rng) {
  const HomeSurface& S = L.surfaces[static_cast<size_t>(s)];
  const double r = Footprint(o->cls);
  for (int attempt = 0; attempt < 60; ++attempt) {
    const double hx = S.half_extent.x() - r, hy = S.half_extent.y() - r;
    if (hx < 0 || hy < 0) return false;
    const Eigen::Vector2d p =
        S.centre + Eigen::Vector2d(rng.Uniform(-hx, hx), rng.Uniform(-hy, hy));
    bool free = true;
    for (const HomeObject& q : others) {
      if (&q == o || !q.present || q.surface != s) continue;
      if ((q.position - p).norm() < r + Footprint(q.cls) + 0.03) free = false;
    }
    if (!free) continue;
    o->position = p;
    o->surface = s;
    o->z0 = S.height;
    o->room = S.room;
    o->yaw = rng.Uniform(-kPi, kPi);
    return true;
  }
  return false;
}

int AddSurface(HomeLayout* L, const HomeObject& base, double inset, const std::string& name) {
  HomeSurface s;
  s.room = base.room;
  s.centre = base.position;
  // Surfaces of wall pieces are axis-aligned in this layout (yaw multiple of pi/2).
  const bool turned = std::fabs(std::sin(base.yaw)) > 0.5;
  const double hx = 0.5 * (turned ? base.size.y() : base.size.x()) - inset;
  const double hy = 0.5 * (turned ? base.size.x() : base.size.y()) - inset;
  s.half_extent = Eigen::Vector2d(hx, hy);
  s.height = base.size.z();
  s.name = name;
  L->surfaces.push_back(s);
  return static_cast<int>(L->surfaces.size() - 1);
}

}  // namespace

bool IsSmallObject(HomeClass c) {
  return c == HomeClass::kCoffeeMug || c == HomeClass::kWaterBottle ||
         c == HomeClass::kEspressoMaker || c == HomeClass::kLaptop;
}

int HomeLayout::RoomAt(double x, double y) const {
  for (size_t i = 0; i < room_rects.size(); ++i) {
    const Eigen::Vector4d& r = room_rects[i];
    if (x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3]) return static_cast<int>(i);
  }
  return -1;
}

std::string HomeOptions::Check() const {
  if (!(room_depth >= 3.5 && room_depth <= 8)) return "room_depth: expected in [3.5, 8] m";
  for (double w : {kitchen_width, living_width, dining_width})
    if (!(w >= 3.2 && w <= 8)) return "room widths: expected in [3.2, 8] m";
  return "";
}

std::string HomeVariant::Check() const {
  if (!(move_prob >= 0 && remove_prob >= 0 && move_prob + remove_prob <= 1))
    return "move_prob, remove_prob: expected >= 0 with a sum <= 1";
  if (min_changes < 0) return "min_changes: expected >= 0";
  return "";
}

HomeLayout MakeHomeLayout(const HomeOptions& opt) {
  const std::string err = opt.Check();
  if (!err.empty()) throw Error("HomeOptions: " + err);
  Rng rng(DeriveSeed(opt.seed, "home_layout"));
  HomeLayout L;
  const double D = opt.room_depth, kw = opt.kitchen_width, lw = opt.living_width;
  const double x1 = kw, x2 = kw + lw, x3 = x2 + opt.dining_width;
  L.room_names = {"kitchen", "living_room", "dining_room"};
  L.room_rects = {{0, 0, x1, D}, {x1, 0, x2, D}, {x2, 0, x3, D}};
  auto& O = L.objects;
  auto style = [&]() { return rng.Next(); };
  using HC = HomeClass;
  // Kitchen: counter along the north wall, fridge on the west wall, shelf on the south wall.
  O.push_back(Piece(HC::kOther, "counter", 0, 0.4 + 0.5 * (kw - 0.6), D - 0.31, kPi,
                    {kw - 0.9, 0.6, 0.9}, style()));
  O.push_back(Piece(HC::kOther, "fridge", 0, 0.36, 1.2, -kPi / 2, {0.7, 0.68, 1.85}, style()));
  O.push_back(
      Piece(HC::kOther, "kitchen_shelf", 0, 0.5 * kw + 0.3, 0.21, 0, {1.2, 0.38, 1.0}, style()));
  // Living room: couch on the north wall, coffee table in front, TV stand and shelf on the south
  // wall, a plant in a corner.
  const double lc = 0.5 * (x1 + x2);
  O.push_back(Piece(HC::kCouch, "couch", 1, lc, D - 0.48, kPi, {2.1, 0.9, 0.85}, style()));
  O.push_back(Piece(HC::kOther, "coffee_table", 1, lc, D - 1.55, 0, {1.1, 0.6, 0.45}, style()));
  O.push_back(Piece(HC::kOther, "tv_stand", 1, lc + 0.9, 0.24, 0, {1.4, 0.45, 0.5}, style()));
  O.push_back(Piece(HC::kOther, "living_shelf", 1, x1 + 0.75, 0.2, 0, {1.0, 0.36, 1.1}, style()));
  O.push_back(Piece(HC::kOther, "plant_living", 1, x2 - 0.4, D - 0.4, 0, {0.5, 0.5, 1.3}, style()));
  // Dining room: table with four chairs, sideboard on the east wall, a plant.
  const double dc = 0.5 * (x2 + x3), dy = 0.5 * D + 0.1;
  O.push_back(Piece(HC::kTable, "dining_table", 2, dc, dy, 0, {1.6, 0.9, 0.75}, style()));
  for (int k = 0; k < 4; ++k) {
    const double cx = dc + (k % 2 ? 0.4 : -0.4), side = k < 2 ? -1 : 1;
    O.push_back(Piece(HC::kChair, StrCat("chair_", k), 2, cx + rng.Uniform(-0.05, 0.05),
                      dy + side * 0.7, side < 0 ? kPi : 0, {0.44, 0.44, 0.9}, style()));
  }
  O.push_back(Piece(HC::kOther, "sideboard", 2, x3 - 0.24, 0.5 * D - 0.6, kPi / 2,
                    {1.5, 0.45, 0.85}, style()));
  O.push_back(Piece(HC::kOther, "plant_dining", 2, x3 - 0.4, D - 0.4, 0, {0.5, 0.5, 1.2}, style()));
  // Surfaces.
  auto find = [&](const std::string& n) -> const HomeObject& {
    for (const auto& o : O)
      if (o.name == n) return o;
    HRIBENCH_CHECK_MSG(false, n);
    return O[0];
  };
  const int s_counter = AddSurface(&L, find("counter"), 0.06, "counter");
  const int s_kshelf = AddSurface(&L, find("kitchen_shelf"), 0.04, "kitchen_shelf");
  const int s_coffee = AddSurface(&L, find("coffee_table"), 0.05, "coffee_table");
  const int s_tv = AddSurface(&L, find("tv_stand"), 0.04, "tv_stand");
  const int s_lshelf = AddSurface(&L, find("living_shelf"), 0.04, "living_shelf");
  const int s_dining = AddSurface(&L, find("dining_table"), 0.08, "dining_table");
  const int s_side = AddSurface(&L, find("sideboard"), 0.05, "sideboard");
  (void)s_tv;
  (void)s_kshelf;
  (void)s_side;
  // Small objects of the thesis's sequence (4.2.1) plus the espresso maker.
  struct Spec {
    HC cls;
    const char* name;
    int surface;
  };
  const Spec small[] = {{HC::kEspressoMaker, "espresso_maker", s_counter},
                        {HC::kCoffeeMug, "coffee_mug_0", s_counter},
                        {HC::kWaterBottle, "water_bottle_0", s_counter},
                        {HC::kLaptop, "laptop_0", s_coffee},
                        {HC::kCoffeeMug, "coffee_mug_1", s_coffee},
                        {HC::kWaterBottle, "water_bottle_1", s_lshelf},
                        {HC::kLaptop, "laptop_1", s_dining},
                        {HC::kCoffeeMug, "coffee_mug_2", s_dining}};
  for (const Spec& sp : small) {
    HomeObject o;
    o.cls = sp.cls;
    o.name = sp.name;
    o.style = style();
    Rng srng(o.style);
    o.size = SmallSize(sp.cls, srng);
    O.push_back(o);
    if (!PlaceOnSurface(L, sp.surface, O, &O.back(), rng))
      throw Error(
          StrCat("home layout: no room for ", sp.name, " on ", L.surfaces[sp.surface].name));
  }
  for (size_t i = 0; i < O.size(); ++i) O[i].id = static_cast<int>(i);
  return L;
}

HomeLayout ApplyVariant(const HomeLayout& base, const HomeVariant& v,
                        std::vector<HomeChange>* changes) {
  const std::string err = v.Check();
  if (!err.empty()) throw Error("HomeVariant: " + err);
  HomeLayout L = base;
  Rng rng(DeriveSeed(v.seed, "home_variant"));
  std::vector<int> small;
  for (const auto& o : L.objects)
    if (IsSmallObject(o.cls) && o.present) small.push_back(o.id);
  std::vector<char> changed(L.objects.size(), 0);
  std::vector<HomeChange> out;
  auto change = [&](int id, bool remove) {
    HomeObject& o = L.objects[static_cast<size_t>(id)];
    HomeChange c;
    c.object = id;
    c.from_surface = o.surface;
    if (remove) {
      o.present = false;
      c.removed = true;
    } else {
      // Another surface, uniformly among those with a free spot.
      std::vector<int> cand;
      for (size_t s = 0; s < L.surfaces.size(); ++s)
        if (static_cast<int>(s) != o.surface) cand.push_back(static_cast<int>(s));
      rng.Shuffle(cand);
      bool placed = false;
      for (int s : cand)
        if ((placed = PlaceOnSurface(L, s, L.objects, &o, rng))) break;
      if (!placed) return false;
      c.to_surface = o.surface;
    }
    changed[static_cast<size_t>(id)] = 1;
    out.push_back(c);
    return true;
  };
  if (v.object >= 0) {
    if (v.object >= static_cast<int>(L.objects.size()) ||
        !IsSmallObject(L.objects[static_cast<size_t>(v.object)].cls) ||
        !L.objects[static_cast<size_t>(v.object)].present)
      throw Error(StrCat("HomeVariant: object ", v.object, " is not a present small object"));
    const double p = v.move_prob + v.remove_prob;
    change(v.object, p > 0 && rng.Uniform() * p >= v.move_prob);
    if (changes) *changes = out;
    return L;
  }
  for (int id : small) {
    const double u = rng.Uniform();
    if (u < v.move_prob)
      change(id, false);
    else if (u < v.move_prob + v.remove_prob)
      change(id, true);
  }
  for (int guard = 0; static_cast<int>(out.size()) < v.min_changes && guard < 100; ++guard) {
    const int id = small[rng.UniformInt(small.size())];
    if (changed[static_cast<size_t>(id)]) continue;
    const double p = v.move_prob + v.remove_prob;
    change(id, p > 0 && rng.Uniform() * p >= v.move_prob);
  }
  if (changes) *changes = out;
  return L;
}

}  // namespace hribench::synth
