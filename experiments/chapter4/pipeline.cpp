#include "experiments/chapter4/pipeline.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/synth/kinect.h"
#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "core/util/timer.h"

namespace hribench::exp::ch4 {
namespace {

namespace sem = hribench::semantic;

struct FrameOut {
  std::vector<Observation> obs;
  size_t subimages = 0;
  double render_s = 0, segment_s = 0, predict_s = 0;
};

FrameOut ProcessFrame(const synth::HomeRenderer& renderer, const Setup& setup,
                      const sem::BowSvmLabeller* bow, const sem::SemanticVoxelMap& grid,
                      const std::vector<bool>& detectable, const synth::HomePose& pose, int f,
                      double time_offset, uint64_t tour_seed) {
  FrameOut out;
  const synth::HomeScene& scene = renderer.scene();
  Timer t;
  const synth::HomeFrame fr = renderer.Render(pose.T_world_camera, setup.tour.kinect,
                                              setup.tour.exposure_gain, DeriveSeed(tour_seed, f));
  const PointCloud cloud =
      synth::DepthToOrganisedCloud(fr.depth_mm, fr.rgb, setup.tour.kinect.camera);
  out.render_s = t.Seconds();
  t.Restart();
  const std::vector<sem::Segment> segs =
      SegmentFrame(cloud, fr.instance, setup, detectable, DeriveSeed(tour_seed, StrCat("det", f)));
  out.segment_s = t.Seconds();
  out.subimages = segs.size();
  // Ground truth of each segment (not timed: not part of the system).
  std::vector<sem::SegmentTruth> truth;
  for (const auto& s : segs) truth.push_back(sem::TruthOfSegment(s, fr.instance));
  const auto cls_of = [&](int inst) {
    return inst < 0 ? static_cast<int>(sem::SemanticClass::kOther)
                    : static_cast<int>(scene.truth[static_cast<size_t>(inst)].cls);
  };
  t.Restart();
  std::vector<std::vector<float>> probs(segs.size());
  for (size_t k = 0; k < segs.size(); ++k) {
    const sem::Segment& s = segs[k];
    if (setup.labeller == sem::LabellerKind::kBowSvm) {
      probs[k] = bow->Predict(sem::Subimage{&fr.rgb, s.x0, s.y0, s.x1, s.y1});
    } else {
      probs[k] = sem::OracleLabel(cls_of(truth[k].instance), sem::kNumClasses, setup.oracle,
                                  DeriveSeed(DeriveSeed(tour_seed, f), k));
    }
  }
  out.predict_s = t.Seconds();
  const Eigen::Isometry3f T = pose.T_world_camera.cast<float>();
  const bool points_update = setup.segmenter == sem::SegmenterKind::kRegionGrowing ||
                             setup.segmenter == sem::SegmenterKind::kCpc;
  for (size_t k = 0; k < segs.size(); ++k) {
    const sem::Segment& s = segs[k];
    Observation o;
    o.frame = f;
    o.time = pose.time + time_offset;
    o.centroid = T * s.centroid;
    o.probs = probs[k];
    o.truth_instance = truth[k].instance;
    o.truth_class = cls_of(truth[k].instance);
    std::vector<Eigen::Vector3f> pts;
    pts.reserve(s.pixels.size());
    for (int i : s.pixels) pts.push_back(T * cloud.points[static_cast<size_t>(i)]);
    if (points_update) {
      // 3D clusters update only the bins of the subcloud (4.2.1).
      o.bins = grid.BinsOfPoints(pts);
    } else {
      // 2D sub-images update the bins of the subcloud's bounding cube (4.2).
      Eigen::Vector3f lo = pts[0], hi = pts[0];
      for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      o.bins = grid.BinsOfBox(lo, hi);
    }
    out.obs.push_back(std::move(o));
  }
  return out;
}

}  // namespace

std::vector<sem::Segment> SegmentFrame(const PointCloud& cloud,
                                       const std::vector<int16_t>& instance, const Setup& setup,
                                       const std::vector<bool>& detectable, uint64_t seed) {
  switch (setup.segmenter) {
    case sem::SegmenterKind::kSlidingWindow:
      return sem::SlidingWindowSegments(cloud, setup.sliding);
    case sem::SegmenterKind::kRegionGrowing:
      return sem::ClustersToSegments(cloud, sem::RegionGrowingClusters(cloud, setup.region),
                                     setup.subimage);
    case sem::SegmenterKind::kCpc:
      return sem::ClustersToSegments(cloud, sem::CpcClusters(cloud, setup.cpc), setup.subimage);
    case sem::SegmenterKind::kDetector:
      return sem::DetectorStandInSegments(cloud, instance, detectable, setup.detector, seed);
  }
  return {};
}

void SegmentCrops(const synth::HomeScene& scene, const Setup& setup, int frames, uint64_t seed,
                  int threads, std::vector<ImageU8>* crops, std::vector<int>* labels) {
  const synth::HomeRenderer renderer(scene);
  const std::vector<synth::HomePose> poses = synth::PlanHomeTour(scene.layout, setup.tour);
  std::vector<bool> detectable;
  for (const auto& t : scene.truth) detectable.push_back(t.cls != synth::HomeClass::kOther);
  const int n = std::max(1, std::min(frames, static_cast<int>(poses.size())));
  std::vector<std::vector<std::pair<ImageU8, int>>> per(static_cast<size_t>(n));
  ParallelFor(static_cast<size_t>(n), threads, [&](size_t k) {
    const size_t f = k * poses.size() / static_cast<size_t>(n);
    const synth::HomeFrame fr = renderer.Render(poses[f].T_world_camera, setup.tour.kinect,
                                                setup.tour.exposure_gain, DeriveSeed(seed, f));
    const PointCloud cloud =
        synth::DepthToOrganisedCloud(fr.depth_mm, fr.rgb, setup.tour.kinect.camera);
    for (const sem::Segment& s :
         SegmentFrame(cloud, fr.instance, setup, detectable, DeriveSeed(seed, StrCat("det", f)))) {
      const sem::SegmentTruth t = sem::TruthOfSegment(s, fr.instance);
      const int cls = t.instance < 0
                          ? static_cast<int>(sem::SemanticClass::kOther)
                          : static_cast<int>(scene.truth[static_cast<size_t>(t.instance)].cls);
      ImageU8 crop(s.x1 - s.x0 + 1, s.y1 - s.y0 + 1, 3);
      for (int v = s.y0; v <= s.y1; ++v)
        for (int u = s.x0; u <= s.x1; ++u)
          for (int c = 0; c < 3; ++c) crop.at(u - s.x0, v - s.y0, c) = fr.rgb.at(u, v, c);
      per[k].emplace_back(std::move(crop), cls);
    }
  });
  const int other = static_cast<int>(sem::SemanticClass::kOther);
  size_t objects = 0, others = 0;
  for (const auto& v : per)
    for (const auto& [img, cls] : v) (cls == other ? others : objects) += 1;
  const size_t keep_every = objects > 0 && others > objects ? (others + objects - 1) / objects : 1;
  size_t i = 0;
  for (auto& v : per)
    for (auto& [img, cls] : v) {
      if (cls == other && (i++ % keep_every) != 0) continue;
      crops->push_back(std::move(img));
      labels->push_back(cls);
    }
}

void RunTour(const synth::HomeScene& scene, const Setup& setup, const sem::BowSvmLabeller* bow,
             const sem::SemanticVoxelMap& grid, double time_offset, uint64_t tour_seed, int threads,
             TourStats* stats, const std::function<void(const std::vector<Observation>&)>& sink) {
  HRIBENCH_CHECK(setup.labeller != sem::LabellerKind::kBowSvm || bow != nullptr);
  const synth::HomeRenderer renderer(scene);
  const std::vector<synth::HomePose> poses = synth::PlanHomeTour(scene.layout, setup.tour);
  std::vector<bool> detectable;
  for (const auto& t : scene.truth) detectable.push_back(t.cls != synth::HomeClass::kOther);
  std::vector<int> frames;
  for (int f = 0; f < static_cast<int>(poses.size()); f += std::max(1, setup.frame_step))
    frames.push_back(f);
  const size_t batch = static_cast<size_t>(std::max(1, threads)) * 2;
  std::vector<FrameOut> outs;
  for (size_t b0 = 0; b0 < frames.size(); b0 += batch) {
    const size_t b1 = std::min(frames.size(), b0 + batch);
    outs.assign(b1 - b0, FrameOut{});
    ParallelFor(b1 - b0, threads, [&](size_t k) {
      const int f = frames[b0 + k];
      outs[k] = ProcessFrame(renderer, setup, bow, grid, detectable, poses[static_cast<size_t>(f)],
                             f, time_offset, tour_seed);
    });
    for (const FrameOut& o : outs) {
      stats->frames += 1;
      stats->subimages += o.subimages;
      stats->render_s += o.render_s;
      stats->segment_s += o.segment_s;
      stats->predict_s += o.predict_s;
      sink(o.obs);
    }
  }
}

std::vector<int8_t> TruthBins(const synth::HomeScene& scene, const sem::SemanticVoxelMap& m) {
  const synth::LabelledPoints pts = synth::SampleHomeObjects(scene, 0.015, /*shell=*/true);
  std::vector<std::array<int32_t, sem::kNumClasses>> count(m.num_bins());
  for (auto& c : count) c.fill(0);
  for (size_t k = 0; k < pts.points.size(); ++k) {
    const int64_t b = m.BinOf(pts.points[k]);
    if (b < 0) continue;
    const int inst = pts.instance[k];
    if (inst >= 0 && !scene.truth[static_cast<size_t>(inst)].present) continue;
    const int c = inst < 0 ? static_cast<int>(sem::SemanticClass::kOther)
                           : static_cast<int>(scene.truth[static_cast<size_t>(inst)].cls);
    ++count[static_cast<size_t>(b)][static_cast<size_t>(c)];
  }
  std::vector<int8_t> truth(m.num_bins(), -1);
  for (size_t b = 0; b < count.size(); ++b) {
    int best = -1, n = 0;
    for (int c = 0; c < sem::kNumClasses; ++c)
      if (count[b][static_cast<size_t>(c)] > n) n = count[b][static_cast<size_t>(c)], best = c;
    truth[b] = static_cast<int8_t>(best);
  }
  return truth;
}

MapQuality EvaluateMap(const sem::SemanticVoxelMap& map, const std::vector<int8_t>& truth) {
  MapQuality q;
  const int N = sem::kNumClasses;
  const int other = static_cast<int>(sem::SemanticClass::kOther);
  q.confusion.assign(static_cast<size_t>(N + 1),
                     std::vector<int64_t>(static_cast<size_t>(N + 1), 0));
  for (size_t b = 0; b < truth.size(); ++b) {
    const int g = truth[b];
    const int p = map.Label(static_cast<int64_t>(b));
    q.observed += p >= 0;
    ++q.confusion[static_cast<size_t>(g < 0 ? N : g)][static_cast<size_t>(p < 0 ? N : p)];
    for (int c = 0; c < N; ++c) {
      const bool is_g = g == c, is_p = p == c;
      q.tp[static_cast<size_t>(c)] += is_g && is_p;
      q.fp[static_cast<size_t>(c)] += is_p && !is_g;
      q.fn[static_cast<size_t>(c)] += is_g && !is_p;
      q.gt[static_cast<size_t>(c)] += is_g;
      q.predicted[static_cast<size_t>(c)] += is_p;
    }
    if (p >= 0 && p != other && (g < 0 || g == other)) ++q.false_object_voxels;
  }
  return q;
}

LocalisationQuality EvaluateLocalisation(const sem::PositionList& list, int cls,
                                         const synth::HomeScene& scene,
                                         const std::vector<int>& room_last_visit,
                                         double found_radius) {
  LocalisationQuality q;
  q.cls = cls;
  const auto& e = list.entries();
  q.entries = static_cast<int>(e.size());
  std::vector<int> order(e.size());
  for (size_t i = 0; i < e.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return e[static_cast<size_t>(a)].probability > e[static_cast<size_t>(b)].probability;
  });
  struct Inst {
    Eigen::Vector3f c;
    int room;
    int entry;  // matched entry, -1 none
  };
  std::vector<Inst> inst;
  for (const auto& t : scene.truth)
    if (t.present && static_cast<int>(t.cls) == cls) inst.push_back({t.centroid, t.room, -1});
  q.instances = static_cast<int>(inst.size());
  const int best = list.Best();
  if (best >= 0 && !inst.empty()) {
    double d = 1e9;
    for (const auto& i : inst)
      d = std::min(d, static_cast<double>((e[static_cast<size_t>(best)].position - i.c).norm()));
    q.top1_error = d;
  }
  double rank_sum = 0;
  int ranked = 0;
  for (auto& i : inst) {
    for (size_t r = 0; r < order.size(); ++r) {
      if ((e[static_cast<size_t>(order[r])].position - i.c).norm() <= found_radius) {
        i.entry = order[r];
        rank_sum += static_cast<double>(r + 1);
        ++ranked;
        break;
      }
    }
    if (i.entry < 0) ++q.not_in_list;
  }
  q.mean_rank = ranked ? rank_sum / ranked : 0.0;
  for (const auto& a : inst)
    for (const auto& b : inst) {
      if (a.entry < 0 || b.entry < 0 || a.entry == b.entry) continue;
      if (room_last_visit[static_cast<size_t>(a.room)] <=
          room_last_visit[static_cast<size_t>(b.room)])
        continue;  // a must be in the later-visited room
      const float pa = e[static_cast<size_t>(a.entry)].probability;
      const float pb = e[static_cast<size_t>(b.entry)].probability;
      q.later_higher += pa > pb;
      q.later_lower += pa < pb;
    }
  return q;
}

std::vector<SearchTrial> RunSearchTrials(const sem::LifelongLocaliser& loc,
                                         const synth::HomeLayout& layout, const Setup& setup) {
  std::vector<int> candidates;
  for (const auto& o : layout.objects)
    if (o.present &&
        std::count(loc.objects().begin(), loc.objects().end(), static_cast<int>(o.cls)))
      candidates.push_back(o.id);
  std::vector<SearchTrial> out;
  if (candidates.empty()) return out;
  for (int t = 0; t < setup.trials; ++t) {
    Rng rng(DeriveSeed(setup.seed, StrCat("search_trial", t)));
    SearchTrial tr;
    tr.object = candidates[rng.UniformInt(candidates.size())];
    tr.cls = static_cast<int>(layout.objects[static_cast<size_t>(tr.object)].cls);
    synth::HomeLayout changed = layout;
    if (t % 3 != 0) {
      synth::HomeVariant v;
      v.seed = rng.Next();
      v.object = tr.object;
      (t % 3 == 1 ? v.move_prob : v.remove_prob) = 1.0;
      std::vector<synth::HomeChange> ch;
      changed = synth::ApplyVariant(layout, v, &ch);
      tr.kind = ch.empty() ? 0 : (ch[0].removed ? 2 : 1);
    }
    const synth::HomeScene truth = synth::BuildHomeScene(changed, setup.appearance_seed);
    sem::PositionList list = loc.List(tr.cls);
    tr.list_size = static_cast<int>(list.entries().size());
    const auto r = sem::ActiveSearch(&list, [&](const Eigen::Vector3f& p) {
      for (const auto& o : truth.truth)
        if (o.present && static_cast<int>(o.cls) == tr.cls &&
            (o.centroid - p).norm() <= setup.found_radius)
          return true;
      return false;
    });
    tr.found = r.found;
    tr.places_visited = r.places_visited;
    out.push_back(tr);
  }
  return out;
}

}  // namespace hribench::exp::ch4
