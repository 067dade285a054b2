// Real RobotVision@ImageCLEF data from the command line (issue 19): `hribench data imageclef-score`
// on a run file and a ground truth in the real formats (score computed by hand below), bad input
// named by file and line, `hribench data imageclef-inspect` on copies in a non-default layout
// (dataset.layout.*), and the chapter3 layout keys leaving the default job hashes alone.
#include "experiments/chapter3/imageclef_data.h"

#include <catch.hpp>
#include <filesystem>
#include <map>

#include "core/util/fs.h"
#include "experiments/chapter3/options.h"
#include "experiments/harness/outputs.h"
#include "experiments/harness/runner.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;
using Catch::Contains;
using hribench::testing::RunHribench;
using hribench::testing::TempDir;

namespace {

// Ground truth of 8 frames in the real list format, and a participant's run in the real run-file
// format. By hand (ImageCLEF 2012 rules, +1 / -0.5 / 0):
//   frame 1 Corridor        run Corridor         correct   +1
//   frame 2 Corridor        run Corridor         correct   +1
//   frame 3 PrinterRoom     run Toilet           wrong     -0.5
//   frame 4 VisioConference run VisioConference  correct   +1
//   frame 5 ElevatorArea    run (number alone)   not classified 0
//   frame 6 LoungeArea      run LoungeArea       correct   +1
//   frame 7 ProfessorOffice run StudentOffice    wrong     -0.5
//   frame 8 TechnicalRoom   (not in the run)     not classified 0
//   4 correct, 2 wrong, 2 not classified: 4 - 1 = 3 points (with -1 per wrong frame: 2).
const char* kTruth =
    "rgb_00001.jpg: Corridor\nrgb_00002.jpg: Corridor\nrgb_00003.jpg: PrinterRoom\n"
    "rgb_00004.jpg: VisioConference\nrgb_00005.jpg: ElevatorArea\nrgb_00006.jpg: LoungeArea\n"
    "rgb_00007.jpg: ProfessorOffice\nrgb_00008.jpg: TechnicalRoom\n";
const char* kRun =
    "00001 Corridor\n00002 Corridor\n00003 Toilet\n00004 VisioConference\n00005\n\n"
    "00006 LoungeArea\n00007 StudentOffice\n";

}  // namespace

TEST_CASE("data imageclef-score: a run file in the real format, scored by the 2012 rules") {
  TempDir d("ch3-score");
  WriteFileAtomic(d.path + "/gt.txt", kTruth);
  WriteFileAtomic(d.path + "/run.txt", kRun);
  const auto r = RunHribench("data imageclef-score " + d.path + "/run.txt " + d.path + "/gt.txt");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("(8 frames)"));
  CHECK_THAT(r.out, Contains("correct 4, wrong 2, not classified 2"));
  CHECK_THAT(r.out, Contains("score 3 (+1 correct, -0.5 wrong, 0 not classified)"));
  const auto thesis =
      RunHribench("data imageclef-score " + d.path + "/run.txt " + d.path + "/gt.txt wrong=-1");
  CHECK_THAT(thesis.out, Contains("score 2 (+1 correct, -1 wrong"));

  // The same through the function, frame by frame.
  const auto truth = imageclef::ParseGroundTruth(kTruth, "gt", imageclef::Edition::k2012);
  const auto run = imageclef::ParseRunFile(kRun, "run", imageclef::Edition::k2012);
  const ch3::RunScore s = ch3::ScoreRun(run, ch3::NonBlankLines(kRun), truth,
                                        imageclef::Edition::k2012, -0.5, "run", "gt");
  CHECK(s.frames == 8);
  CHECK(s.counts.correct == 4);
  CHECK(s.counts.wrong == 2);
  CHECK(s.counts.unclassified == 2);
  CHECK(s.points == 3.0);
}

TEST_CASE("data imageclef-score: bad input names the file, the line and what was expected") {
  TempDir d("ch3-score-bad");
  WriteFileAtomic(d.path + "/gt.txt", kTruth);
  auto score = [&](const std::string& run_text) {
    WriteFileAtomic(d.path + "/run.txt", run_text);
    return RunHribench("data imageclef-score " + d.path + "/run.txt " + d.path + "/gt.txt");
  };
  const std::string run = d.path + "/run.txt";
  auto r = score("00001 Corridor\n\n00002Corridor\n");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(run + ":3: malformed run line '00002Corridor': expected '<frame "
                                   "number> [<Room>]'"));
  r = score("00001 Corridor\n00002 VideoConf\n");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(run + ":2: unknown room 'VideoConf': expected one of"));
  r = score("00001 Corridor\n00001 Toilet\n");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(run + ":2: frame 1 already listed on line 1"));
  r = score("00001 Corridor\n\n00099 Toilet\n");
  CHECK(r.code != 0);
  CHECK_THAT(r.out,
             Contains(run + ":3: frame 99 is not in the ground truth " + d.path + "/gt.txt"));
  WriteFileAtomic(d.path + "/bad_gt.txt", "rgb_00001.jpg: Corridor\nrgb_00002.jpg Corridor\n");
  r = RunHribench("data imageclef-score " + run + " " + d.path + "/bad_gt.txt");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(d.path + "/bad_gt.txt:2: malformed ground-truth line"));
  r = RunHribench("data imageclef-score " + d.path + "/nothere.txt " + d.path + "/gt.txt");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(d.path + "/nothere.txt: run file does not exist"));
  r = RunHribench("data imageclef-score " + run);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Contains("score.ground_truth"));
}

TEST_CASE("data imageclef-inspect: counts per sequence and room beside Tables 2.1 / 2.2") {
  TempDir d("ch3-inspect");
  // A 2012 copy with the thesis's counts (Table 2.1) in a non-default layout: list files and
  // image names of our choosing, given by dataset.layout.*; no image files (check_files=false).
  const Table t21 = ReadCsvTable(std::string(HRIBENCH_SOURCE_DIR) +
                                 "/results/reference/thesis/table_2_1_imageclef2012_frames.csv");
  const std::map<std::string, std::string> real_name = {{"Video Conference", "VisioConference"}};
  for (const char* seq : {"training1", "training2", "training3", "test1", "test2"}) {
    const int col = t21.ColumnIndex(seq);
    REQUIRE(col > 0);
    std::string list;
    int n = 0;
    for (size_t r = 0; r < t21.rows.size(); ++r) {
      std::string room = t21.Format(r, 0);
      if (real_name.count(room)) room = real_name.at(room);
      room.erase(std::remove(room.begin(), room.end(), ' '), room.end());
      for (int64_t k = 0; k < t21.rows[r][static_cast<size_t>(col)].integer; ++k)
        list += StrCat("img", ++n, ".png: ", room, "\n");
    }
    WriteFileAtomic(StrCat(d.path, "/lists/", seq, "_gt.txt"), list);
  }
  const std::string keys =
      " dataset.check_files=false 'dataset.layout.labels=lists/{seq}_gt.txt'"
      " 'dataset.layout.visual={seq}/img{n}.png' dataset.layout.digits=1";
  auto r = RunHribench("data imageclef-inspect " + d.path + keys);
  INFO(r.out);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Contains("45 of 45 counts equal the thesis's Table 2.1"));
  CHECK_THAT(r.out, Contains("training1: 2667 frames"));
  CHECK_THAT(r.out, Contains("test2: 4023 frames"));
  CHECK_THAT(r.out, Contains("VisioConference          126 / 126"));

  // One frame moved to another room: exit 1, the two cells named.
  std::string t1 = ReadFile(d.path + "/lists/test1_gt.txt");
  t1.replace(t1.find("img1.png: Corridor"), 18, "img1.png: Toilet  ");
  WriteFileAtomic(d.path + "/lists/test1_gt.txt", t1);
  r = RunHribench("data imageclef-inspect " + d.path + keys);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Contains("43 of 45 counts equal"));
  CHECK_THAT(r.out, Contains("differs: test1 Corridor: 510 (thesis 511)"));
  CHECK_THAT(r.out, Contains("differs: test1 Toilet: 105 (thesis 104)"));

  // With file checks: a 2013 copy (default 2013 layout) whose list names a missing image.
  TempDir e("ch3-inspect13");
  WriteFileAtomic(e.path + "/training1/training1.txt",
                  "rgb_00001.jpg: Hall\nrgb_00002.jpg: Secretary\n");
  WriteFileAtomic(e.path + "/training1/rgb/rgb_00001.jpg", "x");
  WriteFileAtomic(e.path + "/training1/pcd/cloud_00001.pcd", "x");
  WriteFileAtomic(e.path + "/training1/pcd/cloud_00002.pcd", "x");
  r = RunHribench("data imageclef-inspect " + e.path +
                  " dataset.edition=2013 dataset.training=training1 'dataset.tests=[]'");
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains(e.path + "/training1/training1.txt:2: missing visual image " + e.path +
                             "/training1/rgb/rgb_00002.jpg"));
  WriteFileAtomic(e.path + "/training1/rgb/rgb_00002.jpg", "x");
  r = RunHribench("data imageclef-inspect " + e.path +
                  " dataset.edition=2013 dataset.training=training1 'dataset.tests=[]'");
  CHECK(r.code == 1);  // 2 frames: not the thesis's 891 + ... of Table 2.2
  CHECK_THAT(r.out, Contains("training1: 2 frames"));
  CHECK_THAT(r.out, Contains("Hall" + std::string(23, ' ') + "1 / 103"));
  r = RunHribench("data imageclef-inspect " + e.path + "/nothere");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Contains("dataset.root: '" + e.path + "/nothere' is not a folder"));
}

TEST_CASE("chapter3 dataset.layout.*: reach the options, and leave default job hashes alone") {
  ParamMap p;
  for (const auto& s : ch3::Chapter3Schema()) {
    p[s.key] = s.default_value;
    if (s.key.rfind("dataset.layout.", 0) == 0) CHECK(s.hash_only_when_set);
  }
  p["dataset.layout.visual"] = Value("{seq}/Visual/{n}.jpg");
  p["dataset.layout.digits"] = Value(4);
  const ch3::Chapter3Options o = ch3::Chapter3FromParams(p, 1);
  CHECK(o.layout.visual == "{seq}/Visual/{n}.jpg");
  CHECK(o.layout.digits == 4);
  CHECK(o.layout.depth == "{seq}/depth/depth_{n}.png");
  p["dataset.layout.visual"] = Value("{seq}/Visual/rgb.jpg");
  CHECK_THROWS_WITH(ch3::Chapter3FromParams(p, 1),
                    Contains("dataset.layout: pattern '{seq}/Visual/rgb.jpg' must contain {n}"));
  // The job hashes main had before these keys existed (hribench run ... --dry-run).
  const std::string src = HRIBENCH_SOURCE_DIR;
  CHECK(MakePlan(src + "/configs/chapter3-small.yaml", {}).jobs.at(0).hash.substr(0, 12) ==
        "883d243d9e62");
  CHECK(MakePlan(src + "/configs/chapter3.yaml", {}).jobs.at(0).hash.substr(0, 12) ==
        "75246ff9cfcd");
  CHECK(MakePlan(src + "/configs/chapter3-small.yaml", {"dataset.layout.digits=4"})
            .jobs.at(0)
            .hash.substr(0, 12) != "883d243d9e62");
}
