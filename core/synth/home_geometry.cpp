// Geometry and materials of the synthetic home (home.h): shell mesh, one mesh per object.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>

#include "core/synth/home.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
using V3 = Eigen::Vector3f;

V3 C(double r, double g, double b) {
  return V3(static_cast<float>(r), static_cast<float>(g), static_cast<float>(b));
}

// Triangles into one mesh; local frames are Affine3f (local -> world).
class Geo {
 public:
  Geo(Mesh* m, std::vector<uint16_t>* mats) : m_(m), mats_(mats) {}
  void Quad(const V3& a, const V3& b, const V3& c, const V3& d, int mat) {
    const int base = static_cast<int>(m_->vertices.size());
    for (const V3* v : {&a, &b, &c, &d}) m_->vertices.push_back(*v);
    m_->faces.emplace_back(base, base + 1, base + 2);
    m_->faces.emplace_back(base, base + 2, base + 3);
    mats_->push_back(static_cast<uint16_t>(mat));
    mats_->push_back(static_cast<uint16_t>(mat));
  }
  // Box [c - h, c + h] in frame T.
  void Box(const Eigen::Affine3f& T, const V3& c, const V3& h, int mat) {
    V3 p[8];
    for (int i = 0; i < 8; ++i)
      p[i] = T *
             (c + V3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
    Quad(p[4], p[5], p[7], p[6], mat);
    Quad(p[0], p[2], p[3], p[1], mat);
    Quad(p[0], p[1], p[5], p[4], mat);
    Quad(p[2], p[6], p[7], p[3], mat);
    Quad(p[0], p[4], p[6], p[2], mat);
    Quad(p[1], p[3], p[7], p[5], mat);
  }
  // Vertical cylinder (radius r0 at z0, r1 at z1) around local (cx, cy).
  void Cylinder(const Eigen::Affine3f& T, float cx, float cy, float r0, float r1, float z0,
                float z1, int mat, int seg = 16, bool cap = true) {
    for (int i = 0; i < seg; ++i) {
      const float a0 = static_cast<float>(2 * kPi * i / seg),
                  a1 = static_cast<float>(2 * kPi * (i + 1) / seg);
      const V3 b0 = T * V3(cx + r0 * std::cos(a0), cy + r0 * std::sin(a0), z0);
      const V3 b1 = T * V3(cx + r0 * std::cos(a1), cy + r0 * std::sin(a1), z0);
      const V3 t0 = T * V3(cx + r1 * std::cos(a0), cy + r1 * std::sin(a0), z1);
      const V3 t1 = T * V3(cx + r1 * std::cos(a1), cy + r1 * std::sin(a1), z1);
      Quad(b0, b1, t1, t0, mat);
      if (cap) {
        const V3 c = T * V3(cx, cy, z1);
        Quad(c, t0, t1, t1, mat);
      }
    }
  }
  void Sphere(const Eigen::Affine3f& T, const V3& c, float r, float squash, int mat) {
    const int nl = 6, ns = 10;
    auto P = [&](int i, int j) {
      const double th = kPi * i / nl, ph = 2 * kPi * j / ns;
      return V3(T * (c + V3(static_cast<float>(r * std::sin(th) * std::cos(ph)),
                            static_cast<float>(r * std::sin(th) * std::sin(ph)),
                            static_cast<float>(squash * r * std::cos(th)))));
    };
    for (int i = 0; i < nl; ++i)
      for (int j = 0; j < ns; ++j) Quad(P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1), mat);
  }

 private:
  Mesh* m_;
  std::vector<uint16_t>* mats_;
};

struct Palette {
  std::vector<Material>* mats;
  int Add(Material m) {
    mats->push_back(m);
    return static_cast<int>(mats->size() - 1);
  }
  int Flat(V3 a, float spec = 0, float ir = 0.8f) {
    Material m;
    m.albedo = a;
    m.specular = spec;
    m.shininess = 40;
    m.ir_reflectance = ir;
    return Add(m);
  }
  int Pat(V3 a, V3 a2, Pattern p, float scale, float contrast = 0.15f) {
    Material m;
    m.albedo = a;
    m.albedo2 = a2;
    m.pattern = p;
    m.scale = scale;
    m.contrast = contrast;
    return Add(m);
  }
};

V3 Jitter(Rng& rng, V3 c, double amount) {
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<float>(std::clamp(c[k] * (1.0 + rng.Uniform(-amount, amount)), 0.02, 0.95));
  return c;
}

void EmitShell(const HomeLayout& L, Geo& g, Palette& P, Rng& rng, std::vector<PointLight>* lights) {
  const float D = static_cast<float>(L.room_rects[0][3]), H = static_cast<float>(L.ceiling);
  const float X = static_cast<float>(L.room_rects.back()[2]);
  const Eigen::Affine3f I = Eigen::Affine3f::Identity();
  const int tiles = P.Pat(C(0.7, 0.68, 0.62), C(0.35, 0.33, 0.3), Pattern::kTiles, 0.4f);
  const int planks =
      P.Pat(Jitter(rng, C(0.45, 0.3, 0.18), 0.2), C(0.3, 0.2, 0.12), Pattern::kPlanks, 0.18f);
  const int ceiling = P.Flat(C(0.85, 0.85, 0.83));
  for (size_t r = 0; r < L.room_rects.size(); ++r) {
    const Eigen::Vector4f R = L.room_rects[r].cast<float>();
    const int floor = r == 0 ? tiles : planks;
    g.Quad(V3(R[0], R[1], 0), V3(R[2], R[1], 0), V3(R[2], R[3], 0), V3(R[0], R[3], 0), floor);
    g.Quad(V3(R[0], R[1], H), V3(R[0], R[3], H), V3(R[2], R[3], H), V3(R[2], R[1], H), ceiling);
    const int paint =
        P.Pat(Jitter(rng, C(0.75, 0.72, 0.65), 0.15), C(0, 0, 0), Pattern::kNoise, 0.5f, 0.1f);
    // South and north walls of this room (thin boxes), the outer east/west walls.
    g.Box(I, V3(0.5f * (R[0] + R[2]), -0.05f, 0.5f * H), V3(0.5f * (R[2] - R[0]), 0.05f, 0.5f * H),
          paint);
    g.Box(I, V3(0.5f * (R[0] + R[2]), D + 0.05f, 0.5f * H),
          V3(0.5f * (R[2] - R[0]), 0.05f, 0.5f * H), paint);
    if (r == 0) g.Box(I, V3(-0.05f, 0.5f * D, 0.5f * H), V3(0.05f, 0.5f * D, 0.5f * H), paint);
    if (r + 1 == L.room_rects.size())
      g.Box(I, V3(X + 0.05f, 0.5f * D, 0.5f * H), V3(0.05f, 0.5f * D, 0.5f * H), paint);
    // Interior wall on the east side with an opening y in [0.9, 2.6] (door height 2.1).
    if (r + 1 < L.room_rects.size()) {
      const float x = R[2], o0 = 0.9f, o1 = 2.6f;
      g.Box(I, V3(x, 0.5f * o0, 0.5f * H), V3(0.05f, 0.5f * o0, 0.5f * H), paint);
      g.Box(I, V3(x, 0.5f * (o1 + D), 0.5f * H), V3(0.05f, 0.5f * (D - o1), 0.5f * H), paint);
      g.Box(I, V3(x, 0.5f * (o0 + o1), 0.5f * (2.1f + H)),
            V3(0.05f, 0.5f * (o1 - o0), 0.5f * (H - 2.1f)), paint);
    }
    for (int k = 0; k < 2; ++k) {
      PointLight l;
      l.position = V3(R[0] + (R[2] - R[0]) * (k ? 0.7f : 0.3f), 0.5f * D, H - 0.2f);
      l.power = 1.4f;
      l.room = static_cast<int>(r);
      lights->push_back(l);
    }
  }
}

void EmitTable(Geo& g, const Eigen::Affine3f& T, float w, float d, float h, int top) {
  g.Box(T, V3(0, 0, h - 0.02f), V3(0.5f * w, 0.5f * d, 0.02f), top);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      g.Box(T, V3(sx * (0.5f * w - 0.06f), sy * (0.5f * d - 0.06f), 0.5f * (h - 0.04f)),
            V3(0.025f, 0.025f, 0.5f * (h - 0.04f)), top);
}

// Counters, shelves, stands, sideboards: a carcass with doors or books; the top is a surface.
void EmitCarcass(const HomeObject& o, Geo& g, Palette& P, Rng& rng, const Eigen::Affine3f& T,
                 float w, float d, float h, const std::function<int()>& wood) {
  const int body = o.name == "counter" ? P.Flat(Jitter(rng, C(0.8, 0.8, 0.78), 0.1)) : wood();
  const int top = o.name == "counter"
                      ? P.Pat(C(0.3, 0.3, 0.32), C(0.5, 0.5, 0.5), Pattern::kCarpet, 0.2f)
                      : body;
  g.Box(T, V3(0, 0, 0.5f * (h - 0.03f)), V3(0.5f * w, 0.5f * d, 0.5f * (h - 0.03f)), body);
  g.Box(T, V3(0, 0, h - 0.015f), V3(0.5f * w + 0.01f, 0.5f * d + 0.01f, 0.015f), top);
  const bool shelf = o.name.find("shelf") != std::string::npos;
  if (shelf) {  // book backs on the open front
    const int books = P.Pat(Jitter(rng, C(0.6, 0.2, 0.15), 0.4),
                            Jitter(rng, C(0.15, 0.3, 0.5), 0.4), Pattern::kStripes, 0.04f);
    for (int s = 0; s < 2; ++s)
      g.Box(T, V3(0, 0.5f * d + 0.005f, h * (0.25f + 0.45f * s)), V3(0.45f * w, 0.004f, 0.15f * h),
            books);
  } else {
    const int handle = P.Flat(C(0.6, 0.6, 0.6), 0.6f);
    const int doors = std::max(1, static_cast<int>(w / 0.5f));
    for (int k = 0; k < doors; ++k) {
      const float x = -0.5f * w + (k + 0.5f) * w / doors;
      g.Box(T, V3(x, 0.5f * d + 0.004f, 0.5f * h), V3(0.5f * w / doors - 0.01f, 0.003f, 0.45f * h),
            body);
      g.Box(T, V3(x + 0.3f * w / doors, 0.5f * d + 0.012f, 0.75f * h), V3(0.01f, 0.008f, 0.05f),
            handle);
    }
    if (o.name == "tv_stand") {
      Material tv;
      tv.albedo = C(0.04, 0.04, 0.05);
      tv.specular = 0.5f;
      const int tvm = P.Add(tv);
      g.Box(T, V3(-0.35f * w, 0, h + 0.35f), V3(0.3f * w, 0.03f, 0.3f), tvm);
      g.Box(T, V3(-0.35f * w, 0, h + 0.025f), V3(0.08f, 0.08f, 0.025f), tvm);
    }
  }
}

void EmitObject(const HomeObject& o, Geo& g, Palette& P) {
  Rng rng(o.style);
  const Eigen::Affine3f T =
      Eigen::Translation3f(static_cast<float>(o.position.x()), static_cast<float>(o.position.y()),
                           static_cast<float>(o.z0)) *
      Eigen::AngleAxisf(static_cast<float>(o.yaw), V3::UnitZ());
  const float w = static_cast<float>(o.size.x()), d = static_cast<float>(o.size.y()),
              h = static_cast<float>(o.size.z());
  const std::function<int()> wood = [&]() {
    return P.Pat(Jitter(rng, C(0.5, 0.33, 0.2), 0.3), C(0.32, 0.2, 0.12), Pattern::kPlanks, 0.12f);
  };
  switch (o.cls) {
    case HomeClass::kCoffeeMug: {
      const V3 cols[] = {C(0.75, 0.1, 0.1), C(0.85, 0.85, 0.82), C(0.1, 0.25, 0.6),
                         C(0.85, 0.7, 0.1)};
      const int m = P.Flat(Jitter(rng, cols[rng.UniformInt(4)], 0.1), 0.3f);
      const float r = 0.5f * w;
      g.Cylinder(T, 0, 0, r, r, 0, h, m, 16, false);
      g.Cylinder(T, 0, 0, 0.9f * r, 0.9f * r, 0.008f, h, P.Flat(C(0.2, 0.12, 0.08)), 12, true);
      g.Box(T, V3(r + 0.015f, 0, 0.55f * h), V3(0.015f, 0.006f, 0.3f * h), m);
      break;
    }
    case HomeClass::kWaterBottle: {
      const int body = P.Flat(Jitter(rng, C(0.45, 0.65, 0.85), 0.1), 0.6f, 0.6f);
      const int label =
          P.Pat(C(0.9, 0.9, 0.9), Jitter(rng, C(0.1, 0.3, 0.7), 0.2), Pattern::kStripes, 0.02f);
      const float r = 0.5f * w;
      g.Cylinder(T, 0, 0, r, r, 0, 0.35f * h, body, 16, false);
      g.Cylinder(T, 0, 0, 1.01f * r, 1.01f * r, 0.35f * h, 0.6f * h, label, 16, false);
      g.Cylinder(T, 0, 0, r, r, 0.6f * h, 0.78f * h, body, 16, false);
      g.Cylinder(T, 0, 0, r, 0.35f * r, 0.78f * h, 0.92f * h, body, 16, false);
      g.Cylinder(T, 0, 0, 0.35f * r, 0.35f * r, 0.92f * h, h, P.Flat(C(0.1, 0.3, 0.8)), 10, true);
      break;
    }
    case HomeClass::kEspressoMaker: {
      const int metal = P.Flat(C(0.55, 0.55, 0.58), 0.7f, 0.5f),
                black = P.Flat(C(0.06, 0.06, 0.07), 0.2f, 0.3f);
      g.Box(T, V3(0, 0, 0.02f), V3(0.5f * w, 0.5f * d, 0.02f), black);
      g.Box(T, V3(0, 0.5f * d - 0.07f, 0.5f * h), V3(0.5f * w, 0.07f, 0.5f * h), metal);
      g.Box(T, V3(0, 0.02f, h - 0.04f), V3(0.5f * w, 0.5f * d - 0.02f, 0.04f), metal);
      g.Cylinder(T, 0, 0.02f, 0.035f, 0.035f, h - 0.14f, h - 0.08f, black, 10, true);
      g.Box(T, V3(0, -0.1f, h - 0.11f), V3(0.015f, 0.07f, 0.012f), black);
      g.Cylinder(T, 0, 0, 0.03f, 0.03f, 0.04f, 0.1f, P.Flat(C(0.85, 0.85, 0.82), 0.3f), 10, true);
      break;
    }
    case HomeClass::kLaptop: {
      const int body =
          P.Flat(rng.Uniform() < 0.5 ? C(0.7, 0.7, 0.72) : C(0.12, 0.12, 0.13), 0.4f, 0.5f);
      Material scr;
      scr.albedo = Jitter(rng, C(0.35, 0.5, 0.75), 0.3);
      scr.albedo2 = C(0.9, 0.9, 0.9);
      scr.pattern = Pattern::kStripes;
      scr.scale = 0.015f;
      scr.emission = 0.8f;
      scr.ir_reflectance = 0.5f;
      const int screen = P.Add(scr);
      const int keys = P.Pat(C(0.05, 0.05, 0.05), C(0.3, 0.3, 0.3), Pattern::kTiles, 0.018f);
      g.Box(T, V3(0, 0, 0.01f), V3(0.5f * w, 0.5f * d, 0.01f), body);
      g.Box(T, V3(0, 0.02f, 0.0205f), V3(0.42f * w, 0.25f * d, 0.0006f), keys);
      // Lid hinged at the back edge, opened ~105 degrees.
      const Eigen::Affine3f lid = T * Eigen::Translation3f(0, 0.5f * d, 0.02f) *
                                  Eigen::AngleAxisf(static_cast<float>(-0.08 * kPi), V3::UnitX());
      g.Box(lid, V3(0, -0.006f, 0.5f * d), V3(0.5f * w, 0.006f, 0.5f * d), body);
      g.Box(lid, V3(0, -0.0125f, 0.5f * d), V3(0.45f * w, 0.0006f, 0.44f * d), screen);
      break;
    }
    case HomeClass::kTable:
      EmitTable(g, T, w, d, h, wood());
      break;
    case HomeClass::kChair: {
      const int frame = wood(), seat = P.Pat(Jitter(rng, C(0.55, 0.2, 0.15), 0.3),
                                             C(0.3, 0.1, 0.08), Pattern::kCarpet, 0.3f);
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          g.Box(T, V3(sx * 0.19f, sy * 0.19f, 0.225f), V3(0.015f, 0.015f, 0.225f), frame);
      g.Box(T, V3(0, 0, 0.47f), V3(0.22f, 0.22f, 0.025f), seat);
      g.Box(T, V3(0, 0.2f, 0.5f * (0.5f + h)), V3(0.21f, 0.02f, 0.5f * (h - 0.5f)), frame);
      break;
    }
    case HomeClass::kCouch: {
      const int fab =
          P.Pat(Jitter(rng, C(0.25, 0.35, 0.45), 0.3), C(0.15, 0.2, 0.3), Pattern::kCarpet, 0.3f);
      g.Box(T, V3(0, 0, 0.26f), V3(0.5f * w, 0.5f * d, 0.16f), fab);
      g.Box(T, V3(0, 0.5f * d - 0.1f, 0.5f * (0.42f + h)), V3(0.5f * w, 0.1f, 0.5f * (h - 0.42f)),
            fab);
      for (int sx : {-1, 1})
        g.Box(T, V3(sx * (0.5f * w - 0.09f), 0, 0.53f), V3(0.09f, 0.5f * d, 0.11f), fab);
      for (int k = -1; k <= 1; k += 2)
        g.Box(T, V3(k * 0.25f * w, -0.05f, 0.46f), V3(0.24f * w, 0.4f * d, 0.05f), fab);
      for (int sx : {-1, 1})
        g.Box(T, V3(sx * (0.5f * w - 0.1f), 0, 0.05f), V3(0.03f, 0.4f * d, 0.05f),
              P.Flat(C(0.05, 0.05, 0.05)));
      break;
    }
    case HomeClass::kOther: {
      if (o.name.rfind("plant", 0) == 0) {
        g.Cylinder(T, 0, 0, 0.16f, 0.2f, 0, 0.35f, P.Flat(C(0.55, 0.3, 0.2)), 12, true);
        const int leaf = P.Pat(C(0.12, 0.4, 0.1), C(0.05, 0.25, 0.05), Pattern::kNoise, 0.1f, 0.4f);
        for (int k = 0; k < 3; ++k)
          g.Sphere(T,
                   V3(static_cast<float>(rng.Uniform(-0.1, 0.1)),
                      static_cast<float>(rng.Uniform(-0.1, 0.1)),
                      static_cast<float>(h * rng.Uniform(0.55, 0.85))),
                   static_cast<float>(rng.Uniform(0.16, 0.26)), 1.3f, leaf);
        break;
      }
      if (o.name == "coffee_table") {
        EmitTable(g, T, w, d, h, wood());
        break;
      }
      if (o.name == "fridge") {
        const int white = P.Flat(C(0.88, 0.88, 0.86), 0.3f);
        g.Box(T, V3(0, 0, 0.5f * h), V3(0.5f * w, 0.5f * d, 0.5f * h), white);
        g.Box(T, V3(0.5f * w - 0.08f, -0.5f * d - 0.02f, 0.6f * h), V3(0.015f, 0.02f, 0.15f),
              P.Flat(C(0.6, 0.6, 0.6), 0.6f));
        g.Box(T, V3(0, -0.5f * d - 0.003f, 0.62f * h), V3(0.5f * w - 0.01f, 0.004f, 0.004f),
              P.Flat(C(0.3, 0.3, 0.3)));
        break;
      }
      EmitCarcass(o, g, P, rng, T, w, d, h, wood);
      break;
    }
  }
}

}  // namespace

HomeScene BuildHomeScene(const HomeLayout& layout, uint64_t appearance_seed) {
  HomeScene S;
  S.layout = layout;
  Palette P{&S.materials};
  Rng rng(DeriveSeed(appearance_seed, "home_shell"));
  S.meshes.resize(1 + layout.objects.size());
  S.triangle_material.resize(S.meshes.size());
  {
    Geo g(&S.meshes[0], &S.triangle_material[0]);
    EmitShell(layout, g, P, rng, &S.lights);
  }
  S.meshes[0].name = "shell";
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    const HomeObject& o = layout.objects[i];
    HomeObjectTruth t;
    t.id = o.id;
    t.cls = o.cls;
    t.name = o.name;
    t.room = o.room;
    t.present = o.present;
    S.meshes[1 + i].name = o.name;
    if (o.present) {
      Geo g(&S.meshes[1 + i], &S.triangle_material[1 + i]);
      EmitObject(o, g, P);
      const Mesh& m = S.meshes[1 + i];
      t.bb_min = t.bb_max = m.vertices[0];
      for (const auto& v : m.vertices) {
        t.bb_min = t.bb_min.cwiseMin(v);
        t.bb_max = t.bb_max.cwiseMax(v);
      }
    }
    S.truth.push_back(t);
  }
  // Centroids from surface samples (area-weighted, not vertex means).
  const LabelledPoints pts = SampleHomeObjects(S, 0.01);
  std::vector<Eigen::Vector3d> sum(S.truth.size(), Eigen::Vector3d::Zero());
  std::vector<size_t> cnt(S.truth.size(), 0);
  for (size_t k = 0; k < pts.points.size(); ++k) {
    sum[static_cast<size_t>(pts.instance[k])] += pts.points[k].cast<double>();
    ++cnt[static_cast<size_t>(pts.instance[k])];
  }
  for (size_t i = 0; i < S.truth.size(); ++i)
    S.truth[i].centroid =
        cnt[i] ? Eigen::Vector3f((sum[i] / static_cast<double>(cnt[i])).cast<float>())
               : Eigen::Vector3f(0.5f * (S.truth[i].bb_min + S.truth[i].bb_max));
  return S;
}

LabelledPoints SampleHomeObjects(const HomeScene& scene, double spacing, bool shell) {
  HRIBENCH_CHECK(spacing > 0);
  LabelledPoints out;
  const double per_area = 1.0 / (spacing * spacing);
  for (size_t i = shell ? 0 : 1; i < scene.meshes.size(); ++i) {
    const Mesh& m = scene.meshes[i];
    Rng rng(DeriveSeed(static_cast<uint64_t>(i), "home_sample"));
    for (const auto& f : m.faces) {
      const V3 a = m.vertices[f[0]], b = m.vertices[f[1]], c = m.vertices[f[2]];
      const double area = 0.5 * (b - a).cross(c - a).norm();
      const double expected = area * per_area;
      int n = static_cast<int>(expected);
      if (rng.Uniform() < expected - n) ++n;
      for (int k = 0; k < n; ++k) {
        double u = rng.Uniform(), v = rng.Uniform();
        if (u + v > 1) u = 1 - u, v = 1 - v;
        out.points.push_back(a + static_cast<float>(u) * (b - a) + static_cast<float>(v) * (c - a));
        out.instance.push_back(static_cast<int>(i) - 1);
      }
    }
  }
  return out;
}

}  // namespace hribench::synth
