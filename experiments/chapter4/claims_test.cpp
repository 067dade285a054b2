// Chapter 4's claims computed from crafted job results fed into the real aggregation (each verdict
// flips when the numbers it tests flip, "not checked" when the jobs it needs are missing), and
// Chapter4Options bound to the config keys (defaults, derived fields, a bad value).
#include <catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/semantic/classes.h"
#include "core/util/error.h"
#include "experiments/chapter4/options.h"
#include "experiments/chapter4/tables.h"

using namespace hribench;
using namespace hribench::exp;
using nlohmann::json;
namespace sem = hribench::semantic;

namespace {

constexpr int kN = sem::kNumClasses;
constexpr int kMug = static_cast<int>(sem::SemanticClass::kCoffeeMug);
constexpr int kTable = static_cast<int>(sem::SemanticClass::kTable);
constexpr int kCouch = static_cast<int>(sem::SemanticClass::kCouch);
constexpr int kLaptop = static_cast<int>(sem::SemanticClass::kLaptop);
constexpr int kChair = static_cast<int>(sem::SemanticClass::kChair);

json Zeros(int n) { return json(std::vector<int64_t>(static_cast<size_t>(n), 0)); }

json MapJson(const char* rule, const char* phase) {
  json m = {
      {"rule", rule},           {"phase", phase},   {"tp", Zeros(kN)},
      {"fp", Zeros(kN)},        {"fn", Zeros(kN)},  {"gt", json(std::vector<int64_t>(kN, 100))},
      {"predicted", Zeros(kN)}, {"observed", 1000}, {"false_object_voxels", 50}};
  m["confusion"] = json::array();
  for (int g = 0; g <= kN; ++g) m["confusion"].push_back(Zeros(kN + 1));
  return m;
}

// A job result with every field the aggregation reads; the numbers are then set per test.
json Result(const std::string& seg, const std::string& lab) {
  json r = {{"segmenter", seg},
            {"labeller", lab},
            {"frames", 6},
            {"subimages", 60},
            {"subimages_per_frame", 10.0},
            {"trials", json::array()},
            {"topdown", json::array()},
            {"truth_objects", json::array()},
            {"memory",
             {{"bins", 1000},
              {"map_bytes", 1000000},
              {"map_bytes_1000_labels", 4000000},
              {"lifelong_bytes", 1000}}},
            {"timing",
             {{"render_s", 0.1},
              {"segment_s", 0.01},
              {"predict_s", 0.1},
              {"predict_per_subimage_ms", 10.0},
              {"lifelong_ms_per_frame", 0.01},
              {"lifelong_us_per_obs", 1.0},
              {"map_ms_per_frame_thesis", 0.2},
              {"map_ms_per_frame_log_odds", 0.2},
              {"map_ms_per_frame_counting", 0.2}}}};
  r["maps"] = json::array();
  for (const char* rule : {"thesis", "log_odds", "counting"})
    r["maps"].push_back(MapJson(rule, "tour"));
  r["lists"] = json::array();
  for (int cls : {kLaptop, kMug, static_cast<int>(sem::SemanticClass::kWaterBottle)})
    r["lists"].push_back({{"phase", "tour"},
                          {"cls", cls},
                          {"entries", 2},
                          {"instances", 2},
                          {"top1_error", 0.1},
                          {"mean_rank", 1.0},
                          {"not_in_list", 0},
                          {"later_higher", 1},
                          {"later_lower", 0},
                          {"positions", json::array()}});
  return r;
}

struct Run {
  std::vector<JobOutcome> jobs;
  json& Job(const std::string& seg, const std::string& lab = "bow_svm") {
    for (auto& j : jobs)
      if (j.result.at("segmenter") == seg && j.result.at("labeller") == lab) return j.result;
    JobOutcome o;
    o.ok = true;
    o.result = Result(seg, lab);
    o.params["dataset.frame_step"] = Value(96);
    o.params["params.lifelong.tau"] = Value(100.0);
    o.params["params.lifelong.k"] = Value(2);
    jobs.push_back(o);
    return jobs.back().result;
  }
  json& TourMap(const std::string& seg, const std::string& lab = "bow_svm") {
    return Job(seg, lab)["maps"][0];
  }
  // The claim whose text contains `what`; fails the test when there is none or several.
  Claim Find(const std::string& what) const {
    const AggregateOutput out = ch4::Aggregate(jobs);
    std::vector<Claim> hits;
    for (const Claim& c : out.claims)
      if (c.claim.find(what) != std::string::npos) hits.push_back(c);
    INFO(what);
    REQUIRE(hits.size() == 1);
    return hits.front();
  }
};

Run FourSegmenters() {
  Run r;
  for (const char* s : {"sliding_window", "detector", "cpc", "region_growing"}) r.Job(s);
  return r;
}

}  // namespace

TEST_CASE("chapter4 claims: 3D vs 2D recall of small and large objects") {
  Run r = FourSegmenters();
  for (const char* s : {"cpc", "region_growing"}) {
    r.TourMap(s)["tp"][kMug] = 60;
    r.TourMap(s)["tp"][kTable] = 10;
  }
  for (const char* s : {"sliding_window", "detector"}) {
    r.TourMap(s)["tp"][kMug] = 20;
    r.TourMap(s)["tp"][kTable] = 40;
    r.TourMap(s)["tp"][kCouch] = 40;
  }
  const std::string small = "detect smaller objects", large = "better to identify larger";
  CHECK(r.Find(small).verdict == Verdict::kHolds);
  CHECK(r.Find(small).link == "table_4_map_summary");
  CHECK(r.Find(small).ours.find("CPC 0.300") != std::string::npos);  // (60 + 0) / 200
  CHECK(r.Find(large).verdict == Verdict::kHolds);
  r.TourMap("detector")["tp"][kMug] = 180;  // 2D mean (0.1 + 0.9) / 2 = 0.5 above 3D 0.3
  CHECK(r.Find(small).verdict == Verdict::kDoesNotHold);
  r.TourMap("cpc")["tp"][kTable] = 100;
  r.TourMap("cpc")["tp"][kCouch] = 100;
  CHECK(r.Find(large).verdict == Verdict::kDoesNotHold);
  Run only2d;
  only2d.Job("sliding_window");
  only2d.Job("detector");
  CHECK(only2d.Find(small).verdict == Verdict::kNotChecked);
  CHECK(only2d.Find(small).why.find("needs a 3D") != std::string::npos);
}

TEST_CASE("chapter4 claims: the detector's false positives and the table labelled laptop") {
  Run r = FourSegmenters();
  r.TourMap("detector")["false_object_voxels"] = 10;
  const std::string fp = "fewer false positives";
  CHECK(r.Find(fp).verdict == Verdict::kHolds);
  CHECK(r.Find(fp).why.find("STAND-IN") != std::string::npos);
  r.TourMap("detector")["false_object_voxels"] = 50;  // ties the others: not fewer
  CHECK(r.Find(fp).verdict == Verdict::kDoesNotHold);

  const std::string tl = "imaging a table";
  for (const char* s : {"cpc", "region_growing"}) {
    r.TourMap(s)["confusion"][kTable][kLaptop] = 5;
    r.TourMap(s)["confusion"][kTable][kChair] = 2;
  }
  CHECK(r.Find(tl).verdict == Verdict::kHolds);
  r.TourMap("cpc")["confusion"][kTable][kChair] = 9;
  CHECK(r.Find(tl).verdict == Verdict::kDoesNotHold);
  CHECK(r.Find(tl).ours.find("most: chair") != std::string::npos);
  Run no3d;
  no3d.Job("sliding_window");
  CHECK(no3d.Find(tl).verdict == Verdict::kNotChecked);
}

TEST_CASE("chapter4 claims: Table 4.2 sub-images and times") {
  Run r = FourSegmenters();
  const std::string sub = "# Subimages per frame";
  r.Job("sliding_window")["subimages_per_frame"] = 49.0 * 0.75;  // -25%
  r.Job("detector")["subimages_per_frame"] = 5.8;
  r.Job("region_growing")["subimages_per_frame"] = 14.66 * 1.2;
  r.Job("cpc")["subimages_per_frame"] = 38.79;
  CHECK(r.Find(sub).verdict == Verdict::kHolds);
  CHECK(r.Find(sub).ours.find("sliding window 36.75 (-25%)") != std::string::npos);
  r.Job("cpc")["subimages_per_frame"] = 38.79 * 0.65;  // -35%
  CHECK(r.Find(sub).verdict == Verdict::kDoesNotHold);
  CHECK(r.Find(sub).why.find("3 of 4") != std::string::npos);
  r.Job("region_growing")["timing"]["segment_s"] = 5.0;
  r.Job("cpc")["timing"]["segment_s"] = 1.0;
  r.Job("sliding_window")["timing"]["segment_s"] = 0.01;
  const std::string seg = "too expensive";
  CHECK(r.Find(seg).verdict == Verdict::kHolds);
  CHECK(r.Find(seg).ours.find("(500x)") != std::string::npos);
  r.Job("cpc")["timing"]["segment_s"] = 6.0;
  CHECK(r.Find(seg).verdict == Verdict::kDoesNotHold);
  // Fewer sub-images, less prediction time: sw 36.75, cpc 25.2, rgs 10, det 10 sub-images.
  const std::string pred = "fewer clusters";
  r.Job("sliding_window")["timing"]["predict_s"] = 0.4;
  r.Job("cpc")["timing"]["predict_s"] = 0.3;
  r.Job("region_growing")["timing"]["predict_s"] = 0.1;
  r.Job("detector")["timing"]["predict_s"] = 0.05;
  CHECK(r.Find(pred).verdict == Verdict::kHolds);
  r.Job("cpc")["timing"]["predict_s"] = 0.5;
  CHECK(r.Find(pred).verdict == Verdict::kDoesNotHold);
  Run two;
  two.Job("sliding_window");
  two.Job("cpc");
  CHECK(two.Find(seg).verdict == Verdict::kNotChecked);
  CHECK(two.Find(sub).why.find("not in the run: detector, region_growing") != std::string::npos);
  Run none;  // every job failed
  none.jobs.resize(2);
  CHECK(none.Find(sub).verdict == Verdict::kNotChecked);
  CHECK(none.Find("memory problems").verdict == Verdict::kNotChecked);
}

TEST_CASE("chapter4 claims: memory, small objects in the lists, later rooms") {
  Run r = FourSegmenters();
  const std::string mem = "memory problems";
  CHECK(r.Find(mem).verdict == Verdict::kHolds);  // 1e6 B vs 1000 B
  r.Job("cpc")["memory"]["lifelong_bytes"] = 20000;
  CHECK(r.Find(mem).verdict == Verdict::kDoesNotHold);

  const std::string small = "fails to identify some of the smaller";
  r.Job("sliding_window")["lists"][1]["not_in_list"] = 2;  // mugs
  CHECK(r.Find(small).verdict == Verdict::kHolds);
  CHECK(r.Find(small).ours.find("sliding window 2 of 4, detector stand-in 0 of 4") !=
        std::string::npos);
  CHECK(r.Find(small).why.find("tau 100 s, k 2 (thesis 2 s, 3)") != std::string::npos);
  r.Job("detector")["lists"][2]["not_in_list"] = 2;  // bottles: as many missing
  CHECK(r.Find(small).verdict == Verdict::kDoesNotHold);

  const std::string later = "later rooms";
  CHECK(r.Find(later).verdict == Verdict::kHolds);  // 3 higher, 0 lower for both
  for (auto& e : r.Job("detector")["lists"]) e["later_higher"] = 0;
  CHECK(r.Find(later).verdict == Verdict::kNotChecked);  // no pair in the detector's lists
  r.Job("detector")["lists"][0]["later_lower"] = 1;
  CHECK(r.Find(later).verdict == Verdict::kDoesNotHold);
}

TEST_CASE("chapter4 claims: verdicts on the system's labeller, the oracle named as upper bound") {
  Run r = FourSegmenters();
  for (const char* s : {"sliding_window", "detector", "cpc", "region_growing"}) r.Job(s, "oracle");
  r.TourMap("detector")["false_object_voxels"] = 10;            // bow_svm: holds
  r.TourMap("detector", "oracle")["false_object_voxels"] = 90;  // oracle: does not
  const Claim c = r.Find("fewer false positives");
  CHECK(c.verdict == Verdict::kHolds);
  CHECK(c.why.find("oracle (UPPER BOUND): does not hold") != std::string::npos);
  CHECK(c.ours.find("ORACLE") == std::string::npos);
  Run o;
  for (const char* s : {"sliding_window", "detector"}) o.Job(s, "oracle");
  o.TourMap("detector", "oracle")["false_object_voxels"] = 10;
  CHECK(o.Find("fewer false positives").verdict == Verdict::kHolds);
  CHECK(o.Find("fewer false positives").ours.rfind("ORACLE labeller (UPPER BOUND) only", 0) == 0);
  CHECK(o.Find("fewer clusters").verdict == Verdict::kNotChecked);
  // The SYNTHETIC warning comes first, before any number.
  const AggregateOutput out = ch4::Aggregate(o.jobs);
  REQUIRE(!out.warnings.empty());
  CHECK(out.warnings.front().find("SYNTHETIC") != std::string::npos);
}

TEST_CASE("chapter4 options: defaults, derived fields and a bad value") {
  ParamMap p;
  for (const auto& s : ch4::ParamSpecs()) p[s.key] = s.default_value;
  ch4::Chapter4Options o = ch4::Chapter4FromParams(p, 7, 2);
  CHECK(o.setup.map.voxel_size == 0.1);
  CHECK(o.setup.revisit_variant.move_prob == 0.3);
  CHECK(o.setup.revisit_variant.min_changes == 3);
  CHECK(o.views.per_object == 8);
  CHECK(o.bow.dictionary.seed == 1);
  CHECK(o.bow.threads == 2);
  CHECK(o.setup.seed == 7);
  CHECK(o.setup.tour.kinect.camera.width == 640);
  CHECK(o.train_homes == std::vector<int64_t>{101, 102, 103});
  p["dataset.image_scale"] = Value(0.5);
  p["params.segmenter"] = Value("cpc");
  p["dataset.seed"] = Value(5);
  o = ch4::Chapter4FromParams(p, 7, 1);
  CHECK(o.setup.tour.kinect.camera.width == 320);
  CHECK(o.setup.tour.kinect.camera.height == 240);
  CHECK(o.setup.segmenter == sem::SegmenterKind::kCpc);
  CHECK(o.setup.tour.seed == 5);
  p["params.labeller"] = Value("googlenet");
  try {
    ch4::Chapter4FromParams(p, 7, 1);
    FAIL("expected an error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find("params.labeller") != std::string::npos);
  }
}
