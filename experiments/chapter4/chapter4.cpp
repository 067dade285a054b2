// "chapter4": 3D semantic maps and lifelong object localisation (thesis Chapter 4, issue 18) on
// the SYNTHETIC home of core/synth/home.h (the thesis's recorded environment is not available).
//
// One job = one (segmenter, labeller). The job renders the 531-frame tour (living room, kitchen,
// living room, dining room), segments every processed frame (sliding window, PCL region growing,
// PCL CPC, or the detector STAND-IN for YOLO), labels every sub-image (the dense SIFT + pyramid +
// exp-chi2 SVM trained on rendered crops of other homes, or the ORACLE upper bound), and feeds the
// same observations to the three voxel-map update rules (Eq. 4.3, log-odds, counting) and to the
// lifelong lists (Eqs. 4.4-4.8, passive search). It then runs seeded active-search trials
// (static / moved / removed object) and, optionally, a second tour of a changed home (objects
// moved or removed between visits) that updates the same map and lists. Maps, lists and searches
// are evaluated against the ground truth; times and memory are measured. The trained labeller is
// a cached stage shared by every job.
#include <algorithm>
#include <cmath>

#include "core/semantic/classes.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/chapter4/options.h"
#include "experiments/chapter4/pipeline.h"
#include "experiments/chapter4/tables.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kBowLabellerStage{"ch4_bow_labeller", "2"};
}  // namespace
namespace {

namespace sem = hribench::semantic;
using json = nlohmann::json;
using ch4::Setup;

// The labeller trained on crops of other homes (seeds params.train.homes), a cached stage.
sem::BowSvmLabeller TrainedLabeller(JobContext& ctx, const ch4::Chapter4Options& o) {
  const Setup& setup = o.setup;
  const sem::BowLabellerOptions& bo = o.bow;
  StageSpec spec;
  spec.name = kBowLabellerStage.name;
  // Segment-like crops depend on the segmenter and the tour as well.
  const auto segment_key = [&](const std::string& key) {
    if (o.train_segment_frames == 0) return false;
    for (const char* p : {"params.segmenter", "params.sliding.", "params.region.", "params.cpc.",
                          "params.subimage.", "params.detector.", "dataset.frames", "dataset.fps"})
      if (key.rfind(p, 0) == 0) return true;
    return false;
  };
  for (const auto& [key, v] : ctx.params())
    if (key.rfind("params.bow.", 0) == 0 || key.rfind("params.train.", 0) == 0 ||
        key == "dataset.image_scale" ||  // the crops are rendered with the tour's camera
        segment_key(key))
      spec.params[key] = v;
  spec.code_version = kBowLabellerStage.version;  // 2: balanced training views
  const Artifact art = ctx.Stage(spec, [&]() -> std::string {
    std::vector<ImageU8> crops;
    std::vector<int> labels;
    synth::ViewOptions vo = o.views;
    for (int64_t seed : o.train_homes) {
      if (static_cast<uint64_t>(seed) == setup.home.seed)
        throw ConfigError("params.train.homes: must not contain the test home's dataset.seed");
      synth::HomeOptions ho;
      ho.seed = static_cast<uint64_t>(seed);
      const synth::HomeScene S = synth::BuildHomeScene(
          synth::MakeHomeLayout(ho), DeriveSeed(static_cast<uint64_t>(seed), "look"));
      if (o.train_segment_frames > 0) {
        Setup train = setup;
        train.tour.seed = static_cast<uint64_t>(seed);
        ch4::SegmentCrops(S, train, o.train_segment_frames,
                          DeriveSeed(static_cast<uint64_t>(seed), "train_tour"), ctx.threads(),
                          &crops, &labels);
        continue;
      }
      const synth::HomeRenderer R(S);
      vo.seed = static_cast<uint64_t>(seed);
      for (auto& v : synth::RenderObjectViews(R, vo, setup.tour.kinect, setup.tour.exposure_gain,
                                              ctx.threads())) {
        crops.push_back(std::move(v.rgb));
        labels.push_back(v.cls);
      }
    }
    const auto L = sem::BowSvmLabeller::Train(crops, labels, sem::kNumClasses, bo);
    ctx.Log(StrCat("labeller trained on ", crops.size(), " crops: ", L.Summary()));
    return L.Serialize();
  });
  return sem::BowSvmLabeller::Deserialize(art.data, bo);
}

json QualityJson(const ch4::MapQuality& q, const char* rule, const char* phase) {
  return {{"rule", rule},
          {"phase", phase},
          {"tp", q.tp},
          {"fp", q.fp},
          {"fn", q.fn},
          {"gt", q.gt},
          {"predicted", q.predicted},
          {"false_object_voxels", q.false_object_voxels},
          {"observed", q.observed},
          {"confusion", q.confusion}};
}

json ListJson(const sem::LifelongLocaliser& loc, const synth::HomeScene& scene,
              const std::vector<int>& last_visit, double radius, const char* phase) {
  json out = json::array();
  for (int cls : loc.objects()) {
    const ch4::LocalisationQuality q =
        ch4::EvaluateLocalisation(loc.List(cls), cls, scene, last_visit, radius);
    json pos = json::array();
    for (const auto& e : loc.List(cls).entries())
      pos.push_back({e.position.x(), e.position.y(), e.position.z(), e.probability});
    out.push_back({{"phase", phase},
                   {"cls", cls},
                   {"entries", q.entries},
                   {"instances", q.instances},
                   {"top1_error", q.top1_error},
                   {"mean_rank", q.mean_rank},
                   {"not_in_list", q.not_in_list},
                   {"later_higher", q.later_higher},
                   {"later_lower", q.later_lower},
                   {"positions", pos}});
  }
  return out;
}

class Chapter4 : public Experiment {
 public:
  std::string name() const override { return "chapter4"; }
  std::string description() const override {
    return "3D semantic maps (Eq. 4.3 vs log-odds and counting), segmentation times (Table 4.2) "
           "and lifelong object localisation (Eqs. 4.4-4.8) on a SYNTHETIC home";
  }
  std::vector<ParamSpec> params() const override { return ch4::ParamSpecs(); }
  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    return ch4::Aggregate(jobs);
  }
};

json Chapter4::RunJob(JobContext& ctx) const {
  const ch4::Chapter4Options options =
      ch4::Chapter4FromParams(ctx.params(), ctx.seed(), ctx.threads());
  const Setup& setup = options.setup;
  const synth::HomeLayout layout = synth::MakeHomeLayout(setup.home);
  const synth::HomeScene scene = synth::BuildHomeScene(layout, setup.appearance_seed);
  sem::VoxelMapOptions mo = setup.map;
  mo.min_corner = Eigen::Vector3d(-0.2, -0.2, 0.0);
  mo.max_corner = Eigen::Vector3d(layout.room_rects.back()[2] + 0.2, layout.room_rects[0][3] + 0.2,
                                  layout.ceiling);
  std::vector<sem::SemanticVoxelMap> maps;
  for (int r = 0; r < ch4::kRules; ++r) {
    mo.rule = static_cast<sem::UpdateRule>(r);
    maps.emplace_back(mo);
  }
  std::vector<int> tracked;
  for (auto c : sem::LifelongClasses()) tracked.push_back(static_cast<int>(c));
  sem::LifelongLocaliser loc(setup.lifelong, tracked);
  std::unique_ptr<sem::BowSvmLabeller> bow;
  if (setup.labeller == sem::LabellerKind::kBowSvm)
    bow = std::make_unique<sem::BowSvmLabeller>(TrainedLabeller(ctx, options));
  std::vector<int> last_visit(3, -1);
  for (size_t v = 0; v < setup.tour.room_order.size(); ++v)
    last_visit[static_cast<size_t>(setup.tour.room_order[v])] = static_cast<int>(v);

  double update_s[ch4::kRules] = {0, 0, 0}, lifelong_s = 0;
  int64_t observations = 0, validations = 0;
  json topdown = json::array();
  const auto sink = [&](const std::vector<ch4::Observation>& obs) {
    for (const auto& o : obs) {
      for (int r = 0; r < ch4::kRules; ++r) {
        Timer t;
        maps[static_cast<size_t>(r)].Integrate(o.bins, o.probs);
        update_s[r] += t.Seconds();
      }
      Timer t;
      validations += loc.ObserveSegment(o.probs, o.centroid, o.time);
      lifelong_s += t.Seconds();
      ++observations;
    }
  };
  ch4::TourStats tour1;
  ctx.Log(StrCat("tour 1: ", setup.tour.frames, " frames (step ", setup.frame_step, "), segmenter ",
                 sem::SegmenterName(setup.segmenter), ", labeller ",
                 sem::LabellerName(setup.labeller)));
  ch4::RunTour(scene, setup, bow.get(), maps[0], 0.0, DeriveSeed(setup.seed, "tour1"),
               ctx.threads(), &tour1, sink);
  ctx.Log(StrCat("tour 1 done: ", tour1.subimages, " sub-images, ", validations, " validations"));
  json maps_json = json::array(), lists_json = json::array();
  {
    const std::vector<int8_t> truth = ch4::TruthBins(scene, maps[0]);
    for (int r = 0; r < ch4::kRules; ++r)
      maps_json.push_back(QualityJson(ch4::EvaluateMap(maps[static_cast<size_t>(r)], truth),
                                      sem::UpdateRuleName(static_cast<sem::UpdateRule>(r)),
                                      "tour"));
    // Top-down class map of the thesis's rule (Fig. 4.8): highest labelled object bin per column.
    const sem::SemanticVoxelMap& m = maps[0];
    for (int y = 0; y < m.ny(); ++y)
      for (int x = 0; x < m.nx(); ++x)
        for (int z = m.nz() - 1; z >= 0; --z) {
          const int64_t b = (static_cast<int64_t>(z) * m.ny() + y) * m.nx() + x;
          const int l = m.Label(b);
          if (l < 0 || l == static_cast<int>(sem::SemanticClass::kOther)) continue;
          const Eigen::Vector3f c = m.BinCentre(b);
          topdown.push_back({c.x(), c.y(), l});
          break;
        }
  }
  for (auto& j : ListJson(loc, scene, last_visit, setup.found_radius, "tour"))
    lists_json.push_back(j);
  json trials = json::array();
  for (const auto& t : ch4::RunSearchTrials(loc, layout, setup))
    trials.push_back({t.kind, t.cls, t.found, t.places_visited, t.list_size});
  const size_t map_bytes = maps[0].MemoryBytes(), list_bytes = loc.MemoryBytes();
  json changes = json::array();
  ch4::TourStats tour2;
  if (setup.revisit) {
    std::vector<synth::HomeChange> ch;
    const synth::HomeLayout changed = synth::ApplyVariant(layout, setup.revisit_variant, &ch);
    for (const auto& c : ch) changes.push_back({c.object, c.removed});
    const synth::HomeScene scene2 = synth::BuildHomeScene(changed, setup.appearance_seed);
    const double offset = setup.tour.frames / setup.tour.fps + 60.0;
    ch4::RunTour(scene2, setup, bow.get(), maps[0], offset, DeriveSeed(setup.seed, "tour2"),
                 ctx.threads(), &tour2, sink);
    const std::vector<int8_t> truth = ch4::TruthBins(scene2, maps[0]);
    for (int r = 0; r < ch4::kRules; ++r)
      maps_json.push_back(QualityJson(ch4::EvaluateMap(maps[static_cast<size_t>(r)], truth),
                                      sem::UpdateRuleName(static_cast<sem::UpdateRule>(r)),
                                      "revisit"));
    for (auto& j : ListJson(loc, scene2, last_visit, setup.found_radius, "revisit"))
      lists_json.push_back(j);
  }
  json truth_objects = json::array();
  for (const auto& t : scene.truth)
    truth_objects.push_back(
        {static_cast<int>(t.cls), t.centroid.x(), t.centroid.y(), t.centroid.z()});
  const double n1 = std::max(1, tour1.frames);
  const double nobs = static_cast<double>(std::max<int64_t>(1, observations));
  const int n_frames_all = tour1.frames + tour2.frames;
  json timing = {
      {"render_s", tour1.render_s / n1},
      {"segment_s", tour1.segment_s / n1},
      {"predict_s", tour1.predict_s / n1},
      {"predict_per_subimage_ms", tour1.subimages ? 1e3 * tour1.predict_s / tour1.subimages : 0.0},
      {"lifelong_ms_per_frame", 1e3 * lifelong_s / std::max(1, n_frames_all)},
      {"lifelong_us_per_obs", 1e6 * lifelong_s / nobs}};
  for (int r = 0; r < ch4::kRules; ++r)
    timing[StrCat("map_ms_per_frame_", sem::UpdateRuleName(static_cast<sem::UpdateRule>(r)))] =
        1e3 * update_s[r] / std::max(1, n_frames_all);
  return {
      {"segmenter", sem::SegmenterName(setup.segmenter)},
      {"labeller", sem::LabellerName(setup.labeller)},
      {"frames", tour1.frames},
      {"subimages", tour1.subimages},
      {"subimages_per_frame", static_cast<double>(tour1.subimages) / n1},
      {"revisit_frames", tour2.frames},
      {"observations", observations},
      {"validations", validations},
      {"changes", changes},
      {"maps", maps_json},
      {"lists", lists_json},
      {"trials", trials},
      {"memory",
       {{"bins", maps[0].num_bins()},
        {"map_bytes", map_bytes},
        {"map_bytes_1000_labels", maps[0].num_bins() * (1000 * sizeof(float) + sizeof(uint32_t))},
        {"lifelong_bytes", list_bytes}}},
      {"topdown", topdown},
      {"truth_objects", truth_objects},
      {"timing", timing}};
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter4);

}  // namespace
}  // namespace hribench::exp
