#include "core/synth/inlida.h"

#include <catch.hpp>
#include <filesystem>
#include <set>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::synth;
namespace fs = std::filesystem;

namespace {
InlidaOptions Small() {
  InlidaOptions o;
  o.person_mesh_path = std::string(HRIBENCH_SOURCE_DIR) + "/data/meshes/man.off";
  o.sequences = {InlidaTable71()[5]};  // hall, groups, robot, 7 people, 3.09 per frame
  o.max_frames = 25;
  o.background_seconds = 0.3;
  return o;
}
}  // namespace

TEST_CASE("inlida: Table 7.1 counts, exact person-frames, ground truth read back", "[synth]") {
  if (!fs::exists(Small().person_mesh_path))
    FAIL("data/meshes/man.off missing: run scripts/fetch-meshes.sh");
  testing::TempDir tmp("hribench-inlida-test");
  const InlidaSummary s = GenerateInlida(Small(), tmp.path);
  REQUIRE(s.sequences.size() == 1);
  CHECK(s.sequences[0].frames == 25);
  CHECK(s.sequences[0].avg_people_present == Approx(77.0 / 25));  // round(3.09 * 25) = 77
  const InlidaSequence q = ReadInlidaSequence(tmp.path + "/sequence_6");
  CHECK(q.frames == 25);
  CHECK(q.people == 7);
  CHECK(q.robot);
  CHECK(q.background_frames == 3);  // 0.3 s at 113.23 / 1081 s per frame
  CHECK(q.rate_hz == Approx(1081 / 113.23));
  std::set<int> ids;
  long person_frames = 0;
  for (int f = 0; f < q.frames; ++f) {
    int robots = 0;
    for (const auto& o : q.gt[f]) {
      CHECK(o.frame == f);
      if (o.id == 0) {
        ++robots;
        continue;
      }
      ++person_frames;
      ids.insert(o.id);
      // The returns of a person are around its ground position (within its body).
      if (o.num_points > 0) CHECK((o.centroid.head<2>() - o.ground).norm() < 0.6);
    }
    CHECK(robots == 1);
    CHECK(fs::exists(q.FramePath(f)));
  }
  CHECK(person_frames == 77);
  CHECK(ids.size() <= 7);
  CHECK(fs::exists(q.BackgroundPath(2)));
  // Same seed, same bytes; another seed, other paths.
  testing::TempDir tmp2("hribench-inlida-test");
  GenerateInlida(Small(), tmp2.path);
  CHECK(ReadFile(tmp.path + "/sequence_6/groundtruth.csv") ==
        ReadFile(tmp2.path + "/sequence_6/groundtruth.csv"));
  InlidaOptions other = Small();
  other.seed = 2;
  testing::TempDir tmp3("hribench-inlida-test");
  GenerateInlida(other, tmp3.path);
  CHECK(ReadFile(tmp.path + "/sequence_6/groundtruth.csv") !=
        ReadFile(tmp3.path + "/sequence_6/groundtruth.csv"));
}

TEST_CASE("inlida: bad sequence files name the file and the field", "[synth]") {
  testing::TempDir tmp("hribench-inlida-bad");
  CHECK_THROWS_WITH(ReadInlidaSequence(tmp.path), Catch::Contains("sequence.json: missing"));
  WriteFileAtomic(tmp.path + "/sequence.json", R"({"sequence": 1, "frames": "many"})");
  CHECK_THROWS_WITH(ReadInlidaSequence(tmp.path),
                    Catch::Contains("field 'frames' has the wrong type"));
  WriteFileAtomic(tmp.path + "/sequence.json",
                  R"({"sequence": 1, "frames": 2, "people": 1, "robot": false, "elapsed_s": 1,
                      "rate_hz": 2, "avg_people_per_frame": 1, "location": "hall",
                      "paths": "simple", "background_frames": 0,
                      "T_world_sensor": [1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,0,1]})");
  WriteFileAtomic(tmp.path + "/groundtruth.csv", "header\n0,0,1,0,0,0,0,0,0,0,0,0,0,0,5\n7,0,1\n");
  CHECK_THROWS_WITH(ReadInlidaSequence(tmp.path),
                    Catch::Contains("groundtruth.csv:3: expected 15 comma-separated fields"));
  InlidaOptions o;
  CHECK(o.Check().find("person_mesh_path") != std::string::npos);
}
