// MOTChallenge files and the IoU evaluation against py-motmetrics' published results on the same
// files: third_party/py-motmetrics-tud/ holds TUD-Campus and TUD-Stadtmitte (ground truth and a
// tracker's output) exactly as py-motmetrics ships them, and the expected values are those of its
// test_metrics.py::test_motchallenge_files (compare_to_groundtruth with 'iou', distth 0.5;
// asserted there with atol 1e-3; MOTP there is the mean 1 - IoU of the matches, as ours).
#include "core/people/mot_challenge.h"

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/util/error.h"

using namespace hribench::people;

namespace {
std::string Tud(const std::string& seq, const std::string& file) {
  return std::string(HRIBENCH_SOURCE_DIR) + "/third_party/py-motmetrics-tud/" + seq + "/" + file;
}

struct Expected {
  double idf1, idp, idr, recall, precision;
  long fp, fn, ids;
  double mota, motp;
};

void CheckSequence(const std::string& seq, const Expected& e) {
  const auto gt = ReadMotChallenge(Tud(seq, "gt.txt"));
  const auto hyp = ReadMotChallenge(Tud(seq, "test.txt"));
  const MotSummary s = EvaluateMotChallenge(gt, hyp);
  INFO(seq << ": " << s.ToString());
  CHECK(s.idf1 == Approx(e.idf1).margin(1e-3));
  CHECK(s.idp == Approx(e.idp).margin(1e-3));
  CHECK(s.idr == Approx(e.idr).margin(1e-3));
  CHECK(s.recall == Approx(e.recall).margin(1e-3));
  CHECK(s.precision == Approx(e.precision).margin(1e-3));
  CHECK(s.num_false_positives == e.fp);
  CHECK(s.num_misses == e.fn);
  CHECK(s.num_switches == e.ids);
  CHECK(s.mota == Approx(e.mota).margin(1e-3));
  CHECK(s.motp == Approx(e.motp).margin(1e-3));
  CHECK(s.hota > 0.0);
  CHECK(s.hota < 1.0);
}
}  // namespace

TEST_CASE("MOTChallenge IoU evaluation reproduces py-motmetrics on TUD-Campus", "[people]") {
  const auto gt = ReadMotChallenge(Tud("TUD-Campus", "gt.txt"));
  long boxes = 0;
  for (const auto& [f, b] : gt) boxes += static_cast<long>(b.size());
  CHECK(gt.size() == 71);  // frames 1..71
  CHECK(boxes == 359);     // one line per box
  CheckSequence("TUD-Campus",
                {0.557659, 0.729730, 0.451253, 0.582173, 0.941441, 13, 150, 7, 0.526462, 0.277201});
  // HOTA with IoU similarity: 0.391 is the value issue 17 quotes for TrackEval on these two files
  // (TrackEval itself is not run here; it prints HOTA to three decimals).
  CHECK(EvaluateMotChallenge(gt, ReadMotChallenge(Tud("TUD-Campus", "test.txt"))).hota ==
        Approx(0.391).margin(5e-4));
}

TEST_CASE("MOTChallenge IoU evaluation reproduces py-motmetrics on TUD-Stadtmitte", "[people]") {
  CheckSequence("TUD-Stadtmitte",
                {0.644619, 0.819760, 0.531142, 0.608997, 0.939920, 45, 452, 7, 0.564014, 0.345904});
}

TEST_CASE("IoU distance of boxes", "[people]") {
  const MotBox a{1, 0, 0, 2, 2}, b{2, 1, 1, 2, 2}, c{3, 5, 5, 1, 1}, z{4, 0, 0, 0, 0};
  CHECK(IouDistance(a, a) == Approx(0.0));
  CHECK(IouDistance(a, b) == Approx(1.0 - 1.0 / 7.0));  // overlap 1x1 of union 4 + 4 - 1
  CHECK(IouDistance(a, c) == Approx(1.0));
  CHECK(std::isnan(IouDistance(z, z)));
}

TEST_CASE("MOTChallenge reader: bad lines are named with file, line and what was expected",
          "[people]") {
  const std::string p =
      (std::filesystem::temp_directory_path() / "hribench-motchallenge-test.txt").string();
  auto expect = [&](const std::string& text, const std::string& message) {
    std::ofstream(p) << text;
    try {
      ReadMotChallenge(p);
      FAIL("no error for: " << text);
    } catch (const hribench::Error& e) {
      CHECK_THAT(e.what(), Catch::Contains(message));
    }
  };
  expect("1,1,0,0,10,10,1\n1,2,0,0,x,10,1\n", p + ":2: field 5 is 'x', expected a finite number");
  expect("1,1,0,0,10\n", p + ":1: 5 fields, expected at least 6");
  expect("1.5,1,0,0,10,10\n", p + ":1: field 1 (frame) is '1.5', expected an integer");
  expect("1,1,0,0,10,10\n1,1,5,5,10,10\n", p + ":2: id 1 appears twice in frame 1");
  expect("1,1,0,0,-3,10\n", p + ":1: width -3 and height 10, expected both >= 0");
  // CRLF line ends and blank lines are accepted; low-confidence lines are skipped on request.
  std::ofstream(p) << "1,1,0,0,10,10,1\r\n\r\n2,1,0,0,10,10,0.2\r\n";
  CHECK(ReadMotChallenge(p).size() == 2);
  CHECK(ReadMotChallenge(p, 0.5).size() == 1);
  std::filesystem::remove(p);
  CHECK_THROWS_WITH(ReadMotChallenge(p), Catch::Contains("cannot read the MOTChallenge file"));
}
