// Issue 3, the real benchmark's layout: generator output rewritten in that layout (models in
// "3D models/Stanford", "Scene<N>_<noise>.ply", ConfigScene<N>.ini, .xf shared by the noise
// levels; no index.json, no hribench scene configs) is loaded through the shipped dataset YAML
// (configs/datasets/tombari-real.yaml) and must give back the generator's scenes, models,
// transforms and noise levels; chapter5 run through `hribench` on it gives the same detector
// tables as on the generator's own layout.
#include "experiments/chapter5/dataset_layout.h"

#include <catch.hpp>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/cloud/io.h"
#include "core/synth/tombari.h"
#include "core/synth/tombari_test_options.h"
#include "core/util/fs.h"
#include "core/util/timer.h"
#include "experiments/harness/config.h"
#include "tests/test_util.h"

using namespace hribench;
using namespace hribench::exp;
using Catch::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = HRIBENCH_SOURCE_DIR;

// Closed bumpy ellipsoids, deterministic: the test needs no external meshes.
Mesh Shape(int seed, int n = 30) {
  return synth::GridSphereMesh(n, [&](double th, double ph) {
    const double r = 1.0 + 0.2 * std::sin(3 * th + seed) * std::cos((2 + seed) * ph);
    return Eigen::Vector3d(r * std::sin(th) * std::cos(ph),
                           (1.0 + 0.25 * seed) * r * std::sin(th) * std::sin(ph),
                           r * std::cos(th));
  });
}

// A tiny Random Views set from the generator (hribench layout) under `dir`/gen/random_views.
void Generate(const std::string& dir) {
  synth::TombariOptions o = synth::TinyTombariOptions();
  for (int s = 0; s < 4; ++s) {
    const std::string p = dir + "/shape" + std::to_string(s) + ".off";
    cloud::WriteOff(p, Shape(s));
    o.model_paths.push_back(p);
  }
  o.datasets = {synth::TombariDataset::kRandomViews};
  o.previews = 0;
  o.seed = 7;
  synth::GenerateTombari(o, dir + "/gen");
}

std::string SceneNumber(const std::string& name) {  // "scene_003" -> "3"
  return std::to_string(std::stoi(name.substr(name.rfind('_') + 1)));
}

// Rewrites the generator's dataset in the real benchmark's layout (core/cloud/benchmark.h) and
// returns the generator's own load of it: the truth to compare with.
cloud::BenchmarkDataset WriteRealLayout(const std::string& gen, const std::string& real) {
  cloud::BenchmarkLayout L;
  L.root = gen;
  const cloud::BenchmarkDataset truth = cloud::LoadBenchmark(L);
  const std::string views = real + "/3D models/Stanford/RandomViews";
  MakeDirs(views + "/GroundTruth");
  for (const auto& m : truth.models) {
    fs::copy_file(m.path, real + "/3D models/Stanford/" + m.name + ".ply");
  }
  std::map<std::string, std::string> ini;  // scene number -> INI text (same for every level)
  for (const auto& s : truth.scenes) {
    const std::string n = SceneNumber(s.name);
    // The generator's noise folder ("0.1") is the token of the real names.
    const std::string token = fs::path(s.path).parent_path().filename().string();
    fs::copy_file(s.path, views + "/Scene" + n + "_" + token + ".ply");
    std::string text = "[SCENE]\r\npath=\"\\3D models\\Stanford\\RandomViews\\Scene" + n +
                       ".ply\"\r\n[MODELS]\r\nnumber=\"" + std::to_string(s.instances.size()) +
                       "\"\r\n";
    for (size_t i = 0; i < s.instances.size(); ++i) {
      const std::string& model = s.instances[i].model;
      const std::string xf = "GroundTruth/Scene" + n + "_" + model + ".xf";
      if (!FileExists(views + "/" + xf)) fs::copy_file(s.instances[i].xf_path, views + "/" + xf);
      text += "model_" + std::to_string(i) + "=\"\\3D models\\Stanford\\" + model + ".ply\"\r\n";
      text += "model_" + std::to_string(i) + "_groundtruth=\"\\3D models\\Stanford\\RandomViews\\" +
              "GroundTruth\\Scene" + n + "_" + model + ".xf\"\r\n";
    }
    auto [it, inserted] = ini.emplace(n, text);
    REQUIRE(it->second == text);  // the ground truths are shared by the noise levels
  }
  for (const auto& [n, text] : ini) WriteFileAtomic(views + "/ConfigScene" + n + ".ini", text);
  return truth;
}

// The dataset.* part of chapter5's schema.
std::vector<ParamSpec> DatasetSpecs() {
  std::vector<ParamSpec> out;
  for (ParamSpec& p : CreateExperiment("chapter5")->params()) {
    if (p.key.rfind("dataset.", 0) == 0) out.push_back(std::move(p));
  }
  return out;
}

// Loads through a dataset YAML of configs/datasets/, resolved against chapter5's schema.
cloud::BenchmarkDataset LoadThroughYaml(const std::string& yaml, std::vector<std::string> over) {
  const ParamMap p = ResolveFlatConfig(LoadConfigFile(yaml), DatasetSpecs(), over);
  cloud::BenchmarkLayout L;
  L.root = p.at("dataset.root").as_string();
  L.name = p.at("dataset.name").as_string();
  ApplyBenchmarkLayoutParams(p, &L);
  return cloud::LoadBenchmark(L);
}

void CheckSameAsTruth(const cloud::BenchmarkDataset& truth, const cloud::BenchmarkDataset& ds) {
  REQUIRE(ds.models.size() == truth.models.size());
  for (size_t i = 0; i < ds.models.size(); ++i) {
    CHECK(ds.models[i].name == truth.models[i].name);
    CHECK(ds.models[i].mesh.vertices == truth.models[i].mesh.vertices);
    CHECK(ds.models[i].mesh_resolution == truth.models[i].mesh_resolution);
  }
  CHECK(ds.mesh_resolution == truth.mesh_resolution);
  // The generator lists scene_000..N per level, by level: the real names sort the same way.
  REQUIRE(ds.scenes.size() == truth.scenes.size());
  for (size_t i = 0; i < ds.scenes.size(); ++i) {
    const auto& a = truth.scenes[i];
    const auto& b = ds.scenes[i];
    INFO(a.path << " vs " << b.path);
    CHECK(b.name == "Scene" + SceneNumber(a.name));
    CHECK(b.noise_mr == a.noise_mr);
    CHECK(b.cloud.points == a.cloud.points);
    CHECK(b.mesh_resolution == a.mesh_resolution);
    std::map<std::string, Rigid3d> want, got;
    for (const auto& in : a.instances) want[in.model] = in.T_scene_model;
    for (const auto& in : b.instances) {
      got[in.model] = in.T_scene_model;
      CHECK(in.overlap >= 0.02);
    }
    REQUIRE(got.size() == want.size());
    for (const auto& [model, T] : want) {
      REQUIRE(got.count(model));
      CHECK(got.at(model).matrix() == T.matrix());
    }
  }
}

struct Fixture {
  testing::TempDir tmp{"hribench-dataset-layout"};
  std::string gen, real;
  cloud::BenchmarkDataset truth;
  Fixture() {
    Generate(tmp.path);
    gen = tmp.path + "/gen/random_views";
    real = tmp.path + "/real";
    truth = WriteRealLayout(gen, real);
  }
};

}  // namespace

TEST_CASE("Generator output in the real benchmark's layout loads through tombari-real.yaml") {
  Fixture f;
  REQUIRE(!FileExists(f.real + "/index.json"));
  REQUIRE(f.truth.scenes.size() == 8);  // 2 placements x 2 views x 2 levels
  size_t multi = 0;
  for (const auto& s : f.truth.scenes) multi += s.instances.size() > 1;
  CHECK(multi > 0);  // scenes with several models, so membership is really tested

  const std::string yaml = kSrc + "/configs/datasets/tombari-real.yaml";
  Timer t;
  const cloud::BenchmarkDataset ds = LoadThroughYaml(yaml, {"dataset.root=" + f.real});
  WARN("load through the YAML (INI configs): " << t.Seconds() << " s, " << ds.Summary());
  CHECK(ds.name == "Random Views");
  CheckSameAsTruth(f.truth, ds);

  // Listed levels only; a listed level without scenes fails naming the key.
  const auto only =
      LoadThroughYaml(yaml, {"dataset.root=" + f.real, "dataset.layout.noise_levels=[0.5]"});
  REQUIRE(only.scenes.size() == 4);
  for (const auto& s : only.scenes) CHECK(s.noise_mr == 0.5);
  CHECK_THROWS_WITH(
      LoadThroughYaml(yaml, {"dataset.root=" + f.real, "dataset.layout.noise_levels=[0.1,0.3]"}),
      Contains("(noise level 0.3 is listed in dataset.layout.noise_levels)"));

  // The other mode: no configs, a model is in a scene iff its ground truth exists.
  const auto files = LoadThroughYaml(
      yaml, {"dataset.root=" + f.real, "dataset.layout.scene_configs=''",
             "dataset.layout.models=3D models/Stanford/{model}.ply",
             "dataset.layout.scenes=3D models/Stanford/RandomViews/{scene}_{noise}.ply",
             "dataset.layout.ground_truth=3D models/Stanford/RandomViews/GroundTruth/"
             "{scene}_{model}.xf"});
  CheckSameAsTruth(f.truth, files);
}

TEST_CASE("Sanity checks through the dataset YAML name the file and the key") {
  Fixture f;
  const std::string yaml = kSrc + "/configs/datasets/tombari-real.yaml";
  const std::vector<std::string> root = {"dataset.root=" + f.real};
  const std::string views = f.real + "/3D models/Stanford/RandomViews";
  SECTION("the wrong dataset YAML for this copy: the pattern, the folder") {
    CHECK_THROWS_WITH(
        LoadThroughYaml(kSrc + "/configs/datasets/tombari-real-retrieval.yaml", root),
        Contains("dataset.layout.scene_configs: pattern '3D models/Stanford/Retrieval/"
                 "ConfigScene{scene}.ini' matches no file under '" +
                 f.real + "': folder '" + f.real +
                 "/3D models/Stanford' has no folder matching 'Retrieval'"));
  }
  SECTION("a listed file is missing") {
    const cloud::BenchmarkScene& s1 = f.truth.scenes[1];
    REQUIRE(s1.name == "scene_001");
    const std::string xf = views + "/GroundTruth/Scene1_" + s1.instances.back().model + ".xf";
    fs::remove(xf);
    CHECK_THROWS_WITH(
        LoadThroughYaml(yaml, root),
        Contains(views + "/ConfigScene1.ini: listed file '" + xf + "' does not exist"));
  }
  SECTION("a non-rigid ground truth") {
    const std::string xf =
        views + "/GroundTruth/Scene0_" + f.truth.scenes[0].instances[0].model + ".xf";
    WriteFileAtomic(xf, "2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
    CHECK_THROWS_WITH(LoadThroughYaml(yaml, root),
                      Contains(xf + ":1: rotation block is not a rotation"));
  }
  SECTION("a noise version missing for one scene only loads the others") {
    fs::remove(views + "/Scene2_0.5.ply");
    CHECK(LoadThroughYaml(yaml, root).scenes.size() == 7);
  }
}

TEST_CASE(
    "Every tombari-real*.yaml fits chapter5's schema, whose layout keys are the shared ones") {
  for (const char* y : {"tombari-real", "tombari-real-retrieval", "tombari-real-laser-scanner",
                        "tombari-real-space-time", "tombari-real-kinect"}) {
    INFO(y);
    const ParamMap p = ResolveFlatConfig(LoadConfigFile(kSrc + "/configs/datasets/" + y + ".yaml"),
                                         DatasetSpecs(), {"dataset.root=/x"});
    CHECK(p.at("dataset.layout.mode").as_string() == "patterns");
    CHECK(!p.at("dataset.layout.scene_configs").as_string().empty());
  }
  // chapter5's schema carries BenchmarkLayoutParams key by key.
  std::map<std::string, ParamSpec> c5;
  for (ParamSpec& p : DatasetSpecs()) {
    if (p.key.rfind("dataset.layout.", 0) == 0) c5[p.key] = p;
  }
  const std::vector<ParamSpec> shared = BenchmarkLayoutParams();
  CHECK(c5.size() == shared.size());
  for (const ParamSpec& p : shared) {
    INFO(p.key);
    REQUIRE(c5.count(p.key));
    const ParamSpec& q = c5.at(p.key);
    CHECK(q.type == p.type);
    CHECK(q.default_value == p.default_value);
    CHECK(q.choices == p.choices);
    CHECK(q.min == p.min);
    CHECK(q.max == p.max);
    CHECK(q.doc == p.doc);
  }
  // Defaults keep the hribench layout (the generator's output, index.json).
  cloud::BenchmarkLayout L;
  ParamMap d;
  for (const ParamSpec& p : shared) d[p.key] = p.default_value;
  ApplyBenchmarkLayoutParams(d, &L);
  CHECK(!L.use_patterns);
  CHECK(L.min_overlap == cloud::BenchmarkLayout().min_overlap);
  CHECK(L.resolution_method == cloud::MeshResolutionMethod::kMeanEdgeLength);
  d["dataset.layout.scene_config_format"] = Value("ini");
  CHECK_THROWS_WITH(ApplyBenchmarkLayoutParams(d, &L),
                    Contains("dataset.layout.scene_config_format: unknown scene config format"));
}

TEST_CASE("chapter5 end to end on the real layout: same detector tables as on hribench's") {
  Fixture f;
  const std::string d = f.tmp.path;
  // The generator's layout, labelled like the real copy, with the same job settings.
  WriteFileAtomic(d + "/hri.yaml", "experiment: chapter5\ndataset:\n  root: " + f.gen +
                                       "\n  name: Random Views\n  noise_mr: 0.1\n"
                                       "params:\n  scale: 8\n  desc:\n    points: 100\n"
                                       "  sbp:\n    rules: [N20, N30]\n"
                                       "sweep:\n  params.method: [det_sbp, det_iss]\n"
                                       "outputs:\n  plots: false\n  report: false\n");
  // The shipped config, with a tiny job set; plots and report off.
  WriteFileAtomic(d + "/real.yaml", "defaults: [" + kSrc +
                                        "/configs/chapter5-tombari-real.yaml]\n"
                                        "outputs:\n  plots: false\n  report: false\n");
  const std::string common =
      " dataset.noise_mr=0.1 params.scale=8 params.desc.points=100"
      " 'params.sbp.rules=[N20,N30]' --jobs 1 --quiet";
  Timer t;
  testing::RunResult a = testing::RunHribench("run " + d + "/hri.yaml --jobs 1 --quiet --cache " +
                                              d + "/c1 --out " + d + "/r1");
  INFO(a.out);
  REQUIRE(a.code == 0);
  testing::RunResult b = testing::RunHribench("run " + d + "/real.yaml dataset.root=" + f.real +
                                              " params.method=det_sbp,det_iss,desc_sbp" + common +
                                              " --cache " + d + "/c2 --out " + d + "/r2");
  INFO(b.out);
  REQUIRE(b.code == 0);
  WARN("chapter5 on both layouts: " << t.Seconds() << " s");
  // Detector results do not depend on file names: identical tables. (Descriptor point samples
  // are seeded by scene name, which differs: only check that the real layout produced them.)
  const std::string rep1 = ReadFile(d + "/r1/tables/table_5_repeatability.csv");
  const std::string rep2 = ReadFile(d + "/r2/tables/table_5_repeatability.csv");
  CHECK(rep1.find("Random Views,0.10,8.0,SBP") != std::string::npos);
  CHECK(rep1 == rep2);
  CHECK(ReadFile(d + "/r1/tables/table_5_1_all_configurations.csv") ==
        ReadFile(d + "/r2/tables/table_5_1_all_configurations.csv"));
  CHECK(ReadFile(d + "/r2/tables/table_5_matching_auc.csv").find("Random Views,0.10,8.0,SBP") !=
        std::string::npos);
  // A copy without this dataset: non-zero exit, the key and the folder in the message.
  // (Not --quiet: the summary prints the failed job's message.)
  testing::RunResult c =
      testing::RunHribench("run " + d + "/real.yaml dataset.root=" + d +
                           " params.method=det_iss dataset.noise_mr=0.1 --jobs 1 --cache " + d +
                           "/c3 --out " + d + "/r3");
  CHECK(c.code != 0);
  CHECK_THAT(c.out, Contains("dataset.layout.scene_configs: pattern '3D models/Stanford/"
                             "RandomViews/ConfigScene{scene}.ini' matches no file under '" +
                             d + "': folder '" + d + "' has no folder matching '3D models'"));
}
