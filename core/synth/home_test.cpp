#include "core/synth/home.h"

#include <catch.hpp>
#include <map>

#include "core/util/error.h"

using namespace hribench;
using namespace hribench::synth;

TEST_CASE("home layout holds the thesis's objects on furniture") {
  const HomeLayout L = MakeHomeLayout(HomeOptions{});
  std::map<HomeClass, int> count;
  for (const auto& o : L.objects) {
    ++count[o.cls];
    if (IsSmallObject(o.cls)) {
      REQUIRE(o.surface >= 0);
      const HomeSurface& s = L.surfaces[static_cast<size_t>(o.surface)];
      CHECK(o.z0 == s.height);
      CHECK(std::abs(o.position.x() - s.centre.x()) <= s.half_extent.x());
      CHECK(std::abs(o.position.y() - s.centre.y()) <= s.half_extent.y());
      CHECK(L.RoomAt(o.position.x(), o.position.y()) == o.room);
    }
  }
  // Thesis 4.2.1: laptop x2, coffee mug x3, water bottle x2, table x1, chair x4, couch x1.
  CHECK(count[HomeClass::kLaptop] == 2);
  CHECK(count[HomeClass::kCoffeeMug] == 3);
  CHECK(count[HomeClass::kWaterBottle] == 2);
  CHECK(count[HomeClass::kTable] == 1);
  CHECK(count[HomeClass::kChair] == 4);
  CHECK(count[HomeClass::kCouch] == 1);
  CHECK(count[HomeClass::kEspressoMaker] == 1);
  HomeOptions bad;
  bad.room_depth = 1;
  CHECK_THROWS_WITH(MakeHomeLayout(bad), Catch::Contains("room_depth"));
}

TEST_CASE("variants move objects to other surfaces or remove them, deterministically") {
  const HomeLayout L = MakeHomeLayout(HomeOptions{});
  HomeVariant v;
  v.seed = 7;
  v.move_prob = 0.4;
  v.remove_prob = 0.2;
  v.min_changes = 2;
  std::vector<HomeChange> ch, ch2;
  const HomeLayout A = ApplyVariant(L, v, &ch);
  const HomeLayout B = ApplyVariant(L, v, &ch2);
  REQUIRE(ch.size() >= 2);
  REQUIRE(ch.size() == ch2.size());
  for (size_t i = 0; i < ch.size(); ++i) {
    const HomeObject& o = A.objects[static_cast<size_t>(ch[i].object)];
    CHECK(B.objects[static_cast<size_t>(ch[i].object)].position == o.position);
    if (ch[i].removed) {
      CHECK_FALSE(o.present);
    } else {
      CHECK(o.present);
      CHECK(o.surface == ch[i].to_surface);
      CHECK(ch[i].to_surface != ch[i].from_surface);
    }
  }
  HomeVariant one;
  one.object = ch[0].object;
  one.remove_prob = 1.0;
  std::vector<HomeChange> only;
  const HomeLayout C = ApplyVariant(L, one, &only);
  REQUIRE(only.size() == 1);
  CHECK(only[0].removed);
  CHECK_FALSE(C.objects[static_cast<size_t>(one.object)].present);
  one.object = 0;  // the counter: not a small object
  CHECK_THROWS_WITH(ApplyVariant(L, one), Catch::Contains("small object"));
  const HomeScene S = BuildHomeScene(A, 1);
  for (const auto& c : ch)
    if (c.removed) CHECK(S.meshes[static_cast<size_t>(c.object) + 1].faces.empty());
}

TEST_CASE("tour of 531 frames visits living room, kitchen, living room, dining room") {
  const HomeLayout L = MakeHomeLayout(HomeOptions{});
  const TourOptions t;
  const auto poses = PlanHomeTour(L, t);
  REQUIRE(poses.size() == 531);
  std::vector<int> order;
  int run_room = -1, run = 0;
  for (const auto& p : poses) {
    run = p.room == run_room ? run + 1 : 1;
    run_room = p.room;
    // A room counts as visited after 20 consecutive frames in it (door passages are shorter).
    if (run == 20 && (order.empty() || order.back() != p.room)) order.push_back(p.room);
  }
  CHECK(order == std::vector<int>{1, 0, 1, 2});
  CHECK(poses[30].time == Approx(10.0));  // 3 fps
}

TEST_CASE("ground-truth masks agree with the rendered depth") {
  const HomeLayout L = MakeHomeLayout(HomeOptions{});
  const HomeScene S = BuildHomeScene(L, 1);
  const HomeRenderer R(S);
  TourOptions t;
  t.frames = 60;
  const auto poses = PlanHomeTour(L, t);
  const HomeFrame f = R.Render(poses[5].T_world_camera, t.kinect, t.exposure_gain, 3);
  const HomeFrame g = R.Render(poses[5].T_world_camera, t.kinect, t.exposure_gain, 3);
  CHECK(f.rgb.data == g.rgb.data);
  CHECK(f.depth_mm.data == g.depth_mm.data);
  const PinholeCamera& cam = t.kinect.camera;
  size_t object_px = 0, inside = 0;
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      const int id = f.instance[i];
      const uint16_t d = f.depth_mm.data[i];
      if (id < 0 || d == 0) continue;
      const double z = d * 1e-3;
      const Eigen::Vector3d pc((u - cam.cx) / cam.fx * z, (v - cam.cy) / cam.fy * z, z);
      const Eigen::Vector3f pw = (f.T_world_camera * pc).cast<float>();
      const HomeObjectTruth& tr = S.truth[static_cast<size_t>(id)];
      const float m = static_cast<float>(0.03 + 0.02 * z * z);  // Kinect noise margin
      ++object_px;
      if ((pw.array() >= tr.bb_min.array() - m).all() &&
          (pw.array() <= tr.bb_max.array() + m).all())
        ++inside;
    }
  REQUIRE(object_px > 5000);
  CHECK(static_cast<double>(inside) / object_px > 0.98);
}

TEST_CASE("training views are labelled crops of the objects") {
  const HomeLayout L = MakeHomeLayout(HomeOptions{});
  const HomeScene S = BuildHomeScene(L, 2);
  const HomeRenderer R(S);
  ViewOptions vo;
  vo.per_object = 1;
  vo.background = 2;
  const auto views = RenderObjectViews(R, vo, KinectOptions{}, 1.0, 2);
  const auto again = RenderObjectViews(R, vo, KinectOptions{}, 1.0, 1);
  REQUIRE(views.size() == again.size());
  REQUIRE(views.size() > 15);
  int background = 0;
  for (size_t i = 0; i < views.size(); ++i) {
    CHECK(views[i].rgb.data == again[i].rgb.data);
    CHECK(views[i].rgb.width >= 10);
    if (views[i].object < 0)
      ++background;
    else
      CHECK(views[i].cls == static_cast<int>(S.truth[static_cast<size_t>(views[i].object)].cls));
  }
  CHECK(background > 0);
}
