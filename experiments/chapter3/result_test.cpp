// Chapter3Options bound to the config keys (defaults, derived fields, bad values) and the typed
// Chapter3Result's JSON converters (the job record's keys and JSON types, and a lossless round
// trip, which is what lets aggregation read cached job results of either version).
#include "experiments/chapter3/result.h"

#include <catch.hpp>
#include <nlohmann/json.hpp>

#include "core/util/error.h"
#include "core/util/rng.h"
#include "experiments/chapter3/options.h"
#include "experiments/chapter3/tables.h"

using namespace hribench;
using namespace hribench::exp;
using namespace hribench::exp::ch3;
using nlohmann::json;

namespace {

ParamMap Defaults() {
  ParamMap p;
  for (const auto& s : Chapter3Schema()) p[s.key] = s.default_value;
  return p;
}

Chapter3Result Example() {
  Chapter3Result r;
  r.categories = {"Corridor", "Kitchen"};
  r.tests = {"test1", "test2"};
  r.train_frames = 12;
  r.test_frames = 7;
  DescriptorResult d;
  d.name = "visual |D|=20 L=1 S=X";
  d.modality = "visual";
  d.dictionary_size = 20;
  d.level = 1;
  d.division = "X";
  d.size = 40;
  d.cv_mean = 61.25;
  d.cv_std = 3.5;
  d.cv_folds = {60.0, 62.5};
  d.test = {{55.5, {3, 2, 1}}, {70.125, {-1, 0, 4}}};
  r.descriptors = {d, d};
  r.descriptors[1].modality = "depth";
  r.selected = {{"V1", 0, 1, 0.25}, {"D1", 1, 2, 0.125}};
  CombinationResult c;
  c.kind = "depth_visual";
  c.a = "D1";
  c.b = "V1";
  c.size_a = c.size_b = 40;
  c.test = {{1, 2, 3, 4, {5, 6, 7}}, {8, 9, 10, 11, {12, 13, 14}}};
  r.combinations = {c};
  r.pca = {{20, 50.5, 1.5, {40.0, 41.0}}};
  r.fold_class_counts = {{1, 2}, {3, 4}};
  FrameTimings& ft = r.frame_timings;
  ft.measured = true;
  ft.phases = {{"compute_local_features", "image_160x120", 0.01, 0.009}};
  ft.classify_support_vectors["x=40"] = {"visual |D|=20 L=1 S=X", 9};
  ft.dlc_frame = DlcFrameTiming{"a + b", 80, 11, {{1, 0.5}, {2, 0.25}}, {33.0, 44.0}};
  ft.machine = "cpu, 2 logical cores";
  ft.frames = 7;
  ft.load_before = 1.5;
  ft.load_after = 2.0;
  r.classifier = "libsvm C-SVC (C 10)";
  r.timing_s = {1, 2, 3, 4, 5, 6, 7, 28};
  return r;
}

}  // namespace

TEST_CASE("Chapter3Options: the struct's initialisers are the schema's defaults") {
  const Chapter3Options o = Chapter3FromParams(Defaults(), 3);
  const Chapter3Options d;
  CHECK(o.root == "data/imageclef2012-synth");
  CHECK(o.dict_sizes == d.dict_sizes);
  CHECK(o.divisions == d.divisions);
  CHECK(o.depth_source == DepthSource::kCoded);
  CHECK(o.score.min_margin == -0.5);
  CHECK(o.selection.boundaries == std::vector<double>{150.0, 350.0});
  // Derived fields.
  CHECK(o.classifier.svm.threads == 3);
  CHECK(o.classifier.oisvm_options.c == o.classifier.svm.c);
  CHECK(o.folds.seed == DeriveSeed(1, "folds"));
  // 2 image types x 3 |D| x (L0 + L1, L2 x 3 divisions) = 42.
  CHECK(MakeDescSpecs(o).size() == 42);
  CHECK(MakeDescSpecs(o)[1].Name() == "visual |D|=20 L=1 S=X");
}

TEST_CASE("Chapter3Options: a job's parameters reach the nested fields") {
  ParamMap p = Defaults();
  p["params.classifier"] = Value("oisvm");
  p["params.svm.c"] = Value(2.5);
  p["params.depth_source"] = Value("raw");
  p["params.dsift.backend"] = Value("opencv");
  p["params.pyramid.divisions"] = Value(Value::List{"XY"});
  p["params.seed"] = Value(7);
  const Chapter3Options o = Chapter3FromParams(p, 1);
  CHECK(o.classifier.oisvm());
  CHECK(!o.classifier.online());
  CHECK(std::string(o.classifier.Name()) == "oisvm");
  CHECK(o.classifier.oisvm_options.c == 2.5);
  CHECK(o.depth_source == DepthSource::kRaw);
  CHECK(o.dsift.backend == image::DsiftBackend::kOpencv);
  CHECK(o.divisions == std::vector<image::Division>{image::Division::kXY});
  CHECK(o.folds.seed == DeriveSeed(7, "folds"));
  CHECK(MakeDescSpecs(o).size() == 2 * 3 * 3);
}

TEST_CASE("Chapter3Options: bad values name the key") {
  ParamMap p = Defaults();
  p["params.classifier"] = Value("rbf");
  CHECK_THROWS_WITH(Chapter3FromParams(p, 1),
                    "params.classifier: expected one of libsvm, oisvm, oisvm_online; got 'rbf'");
  p = Defaults();
  p["params.dictionary.sizes"] = Value(Value::List{});
  CHECK_THROWS_WITH(Chapter3FromParams(p, 1),
                    "chapter3: params.dictionary.sizes: no dictionary size");
}

TEST_CASE("Chapter3Result: the job record's keys and JSON types") {
  const json j = ToJson(Example());
  for (const char* k :
       {"categories", "tests", "train_frames", "test_frames", "descriptors", "selected",
        "combinations", "pca", "fold_class_counts", "frame_timings", "classifier", "timing_s"})
    CHECK(j.contains(k));
  CHECK(j.size() == 12);
  CHECK(j["train_frames"].is_number_unsigned());
  const json& d = j["descriptors"][0];
  CHECK(d["dictionary_size"].is_number_integer());
  CHECK(d["cv_mean"].is_number_float());
  CHECK(d["test"]["test2"].get<double>() == 70.125);
  CHECK(d["test"]["test2_imageclef"] ==
        json{{"score", -1}, {"score_thresholded", 0}, {"unclassified", 4}});
  CHECK(j["selected"][1] ==
        json{{"id", "D1"}, {"descriptor", 1}, {"interval", 2}, {"weight", 0.125}});
  CHECK(j["combinations"][0]["test1"]["dlc_imageclef"]["unclassified"] == 7);
  CHECK(j["pca"][0] ==
        json{{"k", 20}, {"cv_mean", 50.5}, {"cv_std", 1.5}, {"test1", 40.0}, {"test2", 41.0}});
  CHECK(j["frame_timings"]["load_average"] == json{1.5, 2.0});
  CHECK(j["frame_timings"]["dlc_frame"]["per_threads"][1] ==
        json{{"threads", 2}, {"wall_s", 0.25}});
  CHECK(j["frame_timings"]["dlc_frame"]["accuracy"]["test2"] == 44.0);
  CHECK(j["timing_s"]["total"] == 28.0);
}

TEST_CASE("Chapter3Result: JSON -> struct -> JSON is lossless, also through text") {
  const json j = ToJson(Example());
  CHECK(ToJson(Chapter3ResultFromJson(j)) == j);
  CHECK(ToJson(Chapter3ResultFromJson(json::parse(j.dump()))).dump() == j.dump());
  // Without the optional parts (no Table 3.2 descriptor, no phases, no classifier).
  Chapter3Result r = Example();
  r.frame_timings.dlc_frame.reset();
  r.classifier.clear();
  const json j2 = ToJson(r);
  CHECK_FALSE(j2.contains("classifier"));
  CHECK_FALSE(j2["frame_timings"].contains("dlc_frame"));
  CHECK(ToJson(Chapter3ResultFromJson(j2)) == j2);
  r.frame_timings = FrameTimings();
  const Chapter3Result back = Chapter3ResultFromJson(ToJson(r));
  CHECK_FALSE(back.frame_timings.measured);
}

TEST_CASE("Chapter3Result: the continual-learning steps (oisvm_online) round-trip") {
  Chapter3Result r = Example();
  CHECK_FALSE(ToJson(r).contains("continual"));  // absent at the defaults
  ContinualResult c;
  c.descriptor = "visual |D|=50 L=1 S=Y";
  c.steps.push_back(
      {"training1", 29, 29, 29, 0.001, 0.0, 0.0, {58.5, 12.25}, {58.5, 12.5}, {58.5, 12.5}});
  c.steps.push_back(
      {"training2", 58, 40, 40, 0.005, 0.25, 0.002, {65.5, 61.5}, {66.0, 61.5}, {66.0, 61.5}});
  r.continual = c;
  const json j = ToJson(r);
  CHECK(j["continual"]["steps"][1]["test1"] ==
        json{{"online", 65.5}, {"refit", 66.0}, {"batch", 66.0}});
  CHECK(j["continual"]["steps"][1]["batch_basis"] == 40);
  const Chapter3Result back = Chapter3ResultFromJson(json::parse(j.dump()));
  REQUIRE(back.continual);
  CHECK(back.continual->steps.size() == 2);
  CHECK(back.continual->steps[0].online == std::vector<double>{58.5, 12.25});
  CHECK(ToJson(back) == j);
}

TEST_CASE("Chapter3Result: a record missing a key is an error, not a default") {
  json j = ToJson(Example());
  j["descriptors"][0].erase("cv_mean");
  CHECK_THROWS(Chapter3ResultFromJson(j));
}

TEST_CASE("SweepTable: one row per job, maxima over descriptors and pairs, basis when online") {
  Chapter3Result a = Example();
  a.descriptors[1].name = "depth |D|=20 L=1 S=X";
  a.descriptors[1].cv_mean = 70.5;
  a.descriptors[1].test[1].accuracy = 80.25;
  Chapter3Result b = Example();
  b.classifier = "online OISVM (eta 0.5, C 10)";
  ContinualResult c;
  c.descriptor = b.descriptors[0].name;
  c.steps.push_back({"training1", 5, 4, 4, 0, 0, 0, {1, 2}, {1, 2}, {1, 2}});
  c.steps.push_back({"training2", 12, 9, 9, 0, 0, 0, {1, 2}, {1, 2}, {1, 2}});
  b.continual = c;
  const Table t = SweepTable({{"oisvm.eta=0.1", a}, {"oisvm.eta=0.5", b}});
  REQUIRE(t.rows.size() == 2);
  const auto cell = [&](size_t r, const char* col) {
    const int i = t.ColumnIndex(col);
    REQUIRE(i >= 0);
    return t.Format(r, static_cast<size_t>(i));
  };
  CHECK(cell(0, "swept") == "oisvm.eta=0.1");
  CHECK(cell(0, "best_descriptor") == "depth |D|=20 L=1 S=X");
  CHECK(cell(0, "best_cv") == "70.50");
  CHECK(cell(0, "mean_cv") == "65.88");  // (61.25 + 70.5) / 2
  CHECK(cell(0, "best_single_test1") == "55.50");
  CHECK(cell(0, "best_single_test2") == "80.25");
  CHECK(cell(0, "best_dlc_test1") == "4.00");
  CHECK(cell(0, "best_dlc_test2") == "11.00");
  CHECK(cell(0, "selected") == "2");
  CHECK(cell(0, "basis").empty());  // libsvm: no continual table
  CHECK(cell(1, "best_descriptor") == "visual |D|=20 L=1 S=X");
  CHECK(cell(1, "basis") == "9");  // after the last training sequence
  CHECK(cell(1, "training_frames") == "12");
}
