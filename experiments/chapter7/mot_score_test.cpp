// `hribench data mot-score` on the vendored TUD-Campus files (third_party/py-motmetrics-tud):
// the published py-motmetrics values, and bad input named.
#include <catch.hpp>
#include <string>

#include "core/util/fs.h"
#include "tests/test_util.h"

using Catch::Contains;
using hribench::testing::RunHribench;
using hribench::testing::TempDir;

TEST_CASE("data mot-score: TUD-Campus gives py-motmetrics' published numbers") {
  const std::string dir = std::string(HRIBENCH_SOURCE_DIR) + "/third_party/py-motmetrics-tud/";
  const auto r =
      RunHribench("data mot-score " + dir + "TUD-Campus/gt.txt " + dir + "TUD-Campus/test.txt");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("71 frames, 359 ground-truth boxes, 222 tracker boxes"));
  CHECK_THAT(r.out, Contains("MOTA 0.5265  MOTP 0.2772 (mean 1 - IoU)  FP 13  FN 150  IDSW 7"));
  CHECK_THAT(r.out, Contains("IDF1 0.5577"));
  CHECK_THAT(r.out, Contains("HOTA 0.3914"));
}

TEST_CASE("data mot-score: bad input is named and exits non-zero") {
  TempDir d("ch7-mot-score");
  hribench::WriteFileAtomic(d.path + "/gt.txt", "1,1,0,0,10,10,1\n");
  hribench::WriteFileAtomic(d.path + "/bad.txt", "1,1,0,0,ten,10,1\n");
  const auto bad = RunHribench("data mot-score " + d.path + "/gt.txt " + d.path + "/bad.txt");
  CHECK(bad.code != 0);
  CHECK_THAT(bad.out, Contains(d.path + "/bad.txt:1: field 5 is 'ten', expected a finite number"));
  const auto one = RunHribench("data mot-score " + d.path + "/gt.txt");
  CHECK(one.code != 0);
  CHECK_THAT(one.out, Contains("1 files given: expected GROUND_TRUTH TRACKER"));
  const auto opt =
      RunHribench("data mot-score " + d.path + "/gt.txt " + d.path + "/gt.txt max_distance=2");
  CHECK(opt.code != 0);
  CHECK_THAT(opt.out, Contains("max_distance: expected (0, 1]"));
  const auto same = RunHribench("data mot-score " + d.path + "/gt.txt " + d.path + "/gt.txt");
  CHECK(same.code == 0);
  CHECK_THAT(same.out, Contains("MOTA 1.0000"));
}
