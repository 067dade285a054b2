// "chapter7": people detection and tracking with a VLP-16 (thesis 7.2.1, issue 17) on the
// simulated InLiDa-like sequences of `hribench data inlida` (the real InLiDa is not available).
//
// One job = one (sequence, tracker, clustering). The detection stage (background model from the
// sequence's agent-free scans, background removal, outliers, ground-plane or 3D clustering, robot
// exclusion) is cached and shared by both trackers; then the thesis's nearest-neighbour tracker or
// the constant-velocity Kalman + Hungarian baseline; then CLEAR-MOT, IDF1 and HOTA against the
// per-frame ground truth (people with at least eval.min_gt_points returns; the robot, id 0, is not
// a person). A frame that cannot be read (corrupt or truncated PCD) is an error naming the file in
// the job's log and results; the other frames' results are kept. Timings go to the timing table
// only (measured, not byte-identical).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/cloud/io.h"
#include "core/people/detection.h"
#include "core/people/mot_metrics.h"
#include "core/people/tracking.h"
#include "core/synth/inlida.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/params.h"

namespace hribench::exp {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kDetectionsStage{"ch7_detections", "1"};
}  // namespace
namespace {

namespace fs = std::filesystem;
namespace pp = hribench::people;
using json = nlohmann::json;

constexpr const char* kSimulated =
    "SIMULATED data: VLP-16 scans ray cast by `hribench data inlida` (the real InLiDa is not "
    "available).";

// The options of a job, bound once to the config keys (experiments/harness/params.h); the
// defaults are those of core/people's option structs, except where the experiment sets its own.
struct Chapter7Options {
  std::string root;  // required
  int sequence = 1;
  std::string tracker = "nn";
  std::string clustering = "ground2d";  // detector.clustering is set from it
  int background_frames = 10;
  pp::DetectorOptions detector;
  pp::NearestNeighbourOptions nn;
  pp::KalmanOptions kalman;
  pp::MotMetricsOptions eval{0.5, 1.0};  // max_distance, hota_zero_distance
  int min_gt_points = 1;
};

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter7Options(ParamBinder& b, Chapter7Options* o) {
  pp::DetectorOptions& d = o->detector;
  b.RequiredStr("dataset.root", &o->root,
                "folder written by `hribench data inlida` (sequence_<k>/ inside)");
  b.Int("dataset.sequence", &o->sequence, 1, 6, "Table 7.1 sequence (1..6)");
  b.Choice("params.tracker", &o->tracker, pp::TrackerKindNames(),
           "nn: the thesis's nearest-neighbour tracker; kalman: CV Kalman + Hungarian baseline");
  b.Choice("params.clustering", &o->clustering, pp::ClusteringModeNames(),
           "ground2d: the thesis's ground-plane clustering; 3d: the ablation");
  b.Int("params.background_frames", &o->background_frames, 1, 100000,
        "agent-free scans that build the background model (the first N of background/)");
  b.Real("params.detector.voxel_size", &d.background.voxel_size, 0.01, 2.0,
         "m, background voxel edge");
  b.Int("params.detector.min_hits", &d.background.min_hits, 1, 100000,
        "background scans that must hit a voxel");
  b.Int("params.detector.dilation", &d.background.dilation, 0, 5,
        "voxels of margin around the background");
  b.Real("params.detector.outlier_radius", &d.outlier_radius, 0.01, 5.0,
         "m, outlier neighbourhood radius");
  b.Int("params.detector.outlier_min_neighbors", &d.outlier_min_neighbors, 0, 1000,
        "neighbours a foreground return needs to be kept");
  b.Real("params.detector.cluster_tolerance", &d.cluster_tolerance, 0.01, 5.0,
         "m, Euclidean clustering distance (thesis 7.2.1 step 2)");
  b.Int("params.detector.min_cluster_points", &d.min_cluster_points, 1, 1000000,
        "smallest cluster that is a detection");
  b.Int("params.detector.max_cluster_points", &d.max_cluster_points, 1, 10000000,
        "largest cluster that is a detection");
  b.Real("params.detector.robot_radius", &d.robot_radius, 0.0, 5.0,
         "m, clusters this close to the robot pose are the robot (thesis 7.2.1)");
  b.Real("params.nn.gate", &o->nn.gate, 0.01, 10.0,
         "m, nearest-neighbour distance threshold between consecutive frames");
  b.Int("params.nn.max_missed", &o->nn.max_missed, 0, 1000,
        "frames a nearest-neighbour track survives undetected");
  b.Real("params.kalman.accel_sigma", &o->kalman.accel_sigma, 0.001, 100.0,
         "m/s^2, CV model white-noise acceleration");
  b.Real("params.kalman.measurement_sigma", &o->kalman.measurement_sigma, 0.001, 10.0,
         "m, centroid noise");
  b.Real("params.kalman.gate", &o->kalman.gate, 0.01, 10.0, "m, predicted-to-detection gate");
  b.Int("params.kalman.min_hits", &o->kalman.min_hits, 1, 100, "hits for birth");
  b.Int("params.kalman.max_missed", &o->kalman.max_missed, 0, 1000, "misses for death");
  b.Real("params.eval.max_distance", &o->eval.max_distance, 0.01, 10.0,
         "m, a track is a match of a person within this ground-plane distance (CLEAR-MOT, IDF1)");
  b.Real("params.eval.hota_zero_distance", &o->eval.hota_zero_distance, 0.01, 10.0,
         "m, HOTA similarity max(0, 1 - d / this)");
  b.Int("params.eval.min_gt_points", &o->min_gt_points, 0, 100000,
        "people with fewer returns are not in the evaluated ground truth (not perceived)");
}

// The bound values of a job's resolved parameters (what aggregation reads of a job).
Chapter7Options BoundChapter7Options(const ParamMap& params) {
  Chapter7Options o;
  ParamBinder b;
  BindChapter7Options(b, &o);
  b.Apply(params);
  return o;
}

// The options of a job's resolved parameters, checked. Throws ConfigError naming the key.
Chapter7Options Chapter7FromParams(const ParamMap& params) {
  Chapter7Options o = BoundChapter7Options(params);
  o.detector.clustering = pp::ParseClusteringMode(o.clustering);
  if (auto e = o.detector.Check(); !e.empty()) throw ConfigError("params.detector." + e);
  if (auto e = o.nn.Check(); !e.empty()) throw ConfigError("params." + e);
  if (auto e = o.kalman.Check(); !e.empty()) throw ConfigError("params." + e);
  return o;
}

// Input hash of a sequence: its description, ground truth and every frame's size.
std::string SequenceHash(const synth::InlidaSequence& s) {
  Sha256 h;
  h.Update(ReadFile((fs::path(s.dir) / "sequence.json").string()));
  h.Update(ReadFile((fs::path(s.dir) / "groundtruth.csv").string()));
  for (int f = 0; f < s.frames; ++f) {
    std::error_code ec;
    const auto n = fs::file_size(s.FramePath(f), ec);
    h.Update(StrCat(f, ":", ec ? -1 : static_cast<long long>(n), ";"));
  }
  return h.HexDigest();
}

std::vector<Eigen::Vector3f> ToWorld(const PointCloud& c, const Eigen::Matrix4d& T) {
  std::vector<Eigen::Vector3f> out;
  out.reserve(c.points.size());
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  for (const auto& p : c.points) out.push_back(R * p + t);
  return out;
}

const Eigen::Vector2d* RobotPose(const synth::InlidaSequence& s, int f, Eigen::Vector2d* buf) {
  for (const auto& o : s.gt[f])
    if (o.id == 0) {
      *buf = o.ground;
      return buf;
    }
  return nullptr;
}

class Chapter7 : public Experiment {
 public:
  std::string name() const override { return "chapter7"; }
  std::string description() const override {
    return "People detection and tracking on simulated VLP-16 sequences (thesis 7.2.1, Table 7.1)";
  }

  std::vector<ParamSpec> params() const override {
    Chapter7Options o;
    ParamBinder b;
    BindChapter7Options(b, &o);
    return b.Specs();
  }

  json RunJob(JobContext& ctx) const override {
    const Chapter7Options o = Chapter7FromParams(ctx.params());
    const std::string& root = o.root;
    const int seq_id = o.sequence;
    const std::string dir = (fs::path(root) / StrCat("sequence_", seq_id)).string();
    const synth::InlidaSequence seq = synth::ReadInlidaSequence(dir);
    const pp::DetectorOptions& det = o.detector;
    const int bg_frames = std::min(o.background_frames, seq.background_frames);
    if (bg_frames < 1) throw Error(StrCat(dir, "/background: no background scans"));
    const double dt = seq.elapsed_s / seq.frames;

    // --- stage: detections of every frame (shared by the trackers).
    StageSpec spec;
    spec.name = kDetectionsStage.name;
    for (const auto& [key, v] : ctx.params())
      if (key.rfind("params.detector.", 0) == 0 || key == "params.clustering" ||
          key == "params.background_frames")
        spec.params[key] = v;
    spec.input_hashes = {SequenceHash(seq)};
    spec.code_version = kDetectionsStage.version;
    const Artifact art = ctx.Stage(spec, [&] {
      Timer total;
      pp::BackgroundModel bg(det.background);
      for (int k = 0; k < bg_frames; ++k)
        bg.AddFrame(ToWorld(cloud::ReadPcd(seq.BackgroundPath(k)).cloud, seq.T_world_sensor));
      bg.Build();
      const double bg_build_ms = total.Millis();
      double read_ms = 0, bg_ms = 0, out_ms = 0, cl_ms = 0;
      json frames = json::array(), failed = json::array();
      for (int f = 0; f < seq.frames; ++f) {
        Timer t;
        PointCloud c;
        try {
          c = cloud::ReadPcd(seq.FramePath(f)).cloud;
        } catch (const Error& e) {
          failed.push_back({{"frame", f}, {"error", e.what()}});
          frames.push_back(nullptr);
          continue;
        }
        const std::vector<Eigen::Vector3f> pts = ToWorld(c, seq.T_world_sensor);
        read_ms += t.Millis();
        Eigen::Vector2d robot;
        const pp::DetectionResult r = pp::DetectPeople(pts, bg, det, RobotPose(seq, f, &robot));
        bg_ms += r.background_ms;
        out_ms += r.outlier_ms;
        cl_ms += r.clustering_ms;
        json fr = json::array();
        for (const auto& d : r.detections)
          fr.push_back({d.position.x(), d.position.y(), d.num_points});
        frames.push_back(fr);
      }
      json j{{"frames", frames}, {"failed", failed}, {"background_voxels", bg.num_voxels()}};
      return StageOutput{j.dump(), {bg_build_ms, read_ms, bg_ms, out_ms, cl_ms}};
    });
    const json dj = json::parse(art.data);
    for (const auto& f : dj.at("failed"))
      ctx.Log(StrCat("frame ", f.at("frame").get<int>(),
                     " skipped: ", f.at("error").get<std::string>()));

    // --- tracking.
    const pp::TrackerKind kind = pp::ParseTrackerKind(o.tracker);
    pp::NearestNeighbourTracker nn(o.nn);
    pp::KalmanTracker kf(o.kalman);
    pp::MotAccumulator tracks(o.eval), detections(o.eval);
    const int min_pts = o.min_gt_points;
    double track_ms = 0;
    int evaluated = 0;
    long det_count = 0;
    json bev = json::array();  // bird's-eye tracks (first 400 frames) for the figure
    for (int f = 0; f < seq.frames; ++f) {
      const json& fr = dj.at("frames").at(f);
      if (fr.is_null()) continue;  // unreadable frame: not evaluated
      std::vector<Eigen::Vector2d> dets;
      for (const auto& d : fr) dets.emplace_back(d.at(0).get<double>(), d.at(1).get<double>());
      det_count += static_cast<long>(dets.size());
      Timer t;
      const std::vector<pp::TrackOutput> out =
          kind == pp::TrackerKind::kKalman ? kf.Step(dets, dt) : nn.Step(dets);
      track_ms += t.Millis();
      std::vector<int> gt_ids;
      std::vector<Eigen::Vector2d> gt_pos;
      for (const auto& o : seq.gt[f]) {
        if (o.id == 0 || o.num_points < min_pts) continue;
        gt_ids.push_back(o.id);
        gt_pos.push_back(o.num_points > 0 ? Eigen::Vector2d(o.centroid.head<2>()) : o.ground);
      }
      const auto dist = [&](const std::vector<Eigen::Vector2d>& hyp) {
        std::vector<std::vector<double>> d(gt_pos.size(), std::vector<double>(hyp.size()));
        for (size_t i = 0; i < gt_pos.size(); ++i)
          for (size_t j = 0; j < hyp.size(); ++j) d[i][j] = (gt_pos[i] - hyp[j]).norm();
        return d;
      };
      std::vector<int> hyp_ids, det_ids;
      std::vector<Eigen::Vector2d> hyp_pos;
      for (const auto& o : out) {
        hyp_ids.push_back(o.id);
        hyp_pos.push_back(o.position);
        if (f < 400) bev.push_back({f, o.id, o.position.x(), o.position.y()});
      }
      // Detections as hypotheses with fresh ids every frame: detection precision / recall.
      for (size_t j = 0; j < dets.size(); ++j) det_ids.push_back(static_cast<int>(f * 10000 + j));
      std::string err = tracks.Update(gt_ids, hyp_ids, dist(hyp_pos));
      if (err.empty()) err = detections.Update(gt_ids, det_ids, dist(dets));
      HRIBENCH_CHECK_MSG(err.empty(), err);
      ++evaluated;
    }
    const pp::MotSummary s = tracks.Compute();
    const pp::MotSummary ds = detections.Compute();
    ctx.Log(StrCat("tracks: ", s.ToString()));
    ctx.Log(StrCat("detections: precision ", ds.precision, " recall ", ds.recall));
    // Table 7.1 statistics measured on the ground truth.
    long present = 0, visible = 0;
    std::set<int> people;
    for (const auto& fr : seq.gt)
      for (const auto& o : fr)
        if (o.id > 0) {
          ++present;
          visible += o.num_points > 0;
          people.insert(o.id);
        }
    const auto& tm = art.timings;
    const double n_ok = std::max(1, evaluated);
    return {{"sequence", seq_id},
            {"location", seq.location},
            {"paths", seq.paths},
            {"frames", seq.frames},
            {"frames_evaluated", evaluated},
            {"corrupt_frames", dj.at("failed").size()},
            {"people", people.size()},
            {"robot", seq.robot},
            {"elapsed_s", seq.elapsed_s},
            {"avg_people_per_frame", static_cast<double>(present) / seq.frames},
            {"avg_people_visible", static_cast<double>(visible) / seq.frames},
            {"mota", s.mota},
            {"motp", s.motp},
            {"idf1", s.idf1},
            {"hota", s.hota},
            {"deta", s.deta},
            {"assa", s.assa},
            {"precision", s.precision},
            {"recall", s.recall},
            {"fp", s.num_false_positives},
            {"fn", s.num_misses},
            {"idsw", s.num_switches},
            {"gt", s.num_objects},
            {"det_precision", ds.precision},
            {"det_recall", ds.recall},
            {"det_per_frame", det_count / n_ok},
            {"bev", bev},
            {"timing_ms",
             {{"background_build", tm.size() > 0 ? tm[0] : 0.0},
              {"read", tm.size() > 1 ? tm[1] / n_ok : 0.0},
              {"background", tm.size() > 2 ? tm[2] / n_ok : 0.0},
              {"outliers", tm.size() > 3 ? tm[3] / n_ok : 0.0},
              {"clustering", tm.size() > 4 ? tm[4] / n_ok : 0.0},
              {"tracking", track_ms / n_ok}}}};
  }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;
};

// NaN-safe JSON number (nlohmann writes NaN as null).
double Num(const json& j, const char* k) {
  const json& v = j.at(k);
  return v.is_null() ? std::nan("") : v.get<double>();
}

AggregateOutput Chapter7::Aggregate(const std::vector<JobOutcome>& jobs) const {
  AggregateOutput out;
  const auto thesis = synth::InlidaTable71();
  // --- Table 7.1: ours (simulated) beside the thesis's.
  Table t71;
  t71.name = "table_7_1_inlida_statistics";
  t71.title = "Table 7.1: InLiDa statistics, SIMULATED sequences beside the thesis's real ones";
  t71.notes = StrCat(kSimulated,
                     " avg_people: people present per frame in the ground truth (robot "
                     "excluded); visible: of those, with at least one return. Thesis columns from "
                     "Table 7.1.");
  t71.thesis_reference = "table_7_1_inlida_statistics";
  t71.columns = {{"sequence", "Sequence", 0, ""},
                 {"images", "# Images", 0, ""},
                 {"images_thesis", "# Images (thesis)", 0, ""},
                 {"people", "# People", 0, ""},
                 {"people_thesis", "# People (thesis)", 0, ""},
                 {"robot", "Robot", 0, ""},
                 {"elapsed_s", "Elapsed", 2, "s"},
                 {"elapsed_thesis_s", "Elapsed (thesis)", 2, "s"},
                 {"avg_people", "Avg. people per frame", 3, ""},
                 {"avg_people_thesis", "Avg. people (thesis)", 2, ""},
                 {"avg_visible", "Avg. visible per frame", 3, ""},
                 {"location", "Location", 0, ""}};
  std::map<int, json> by_seq;
  for (const auto& j : jobs)
    if (j.ok) by_seq.emplace(j.result.at("sequence").get<int>(), j.result);
  for (const auto& [id, r] : by_seq) {
    const auto& th = thesis.at(static_cast<size_t>(id - 1));
    t71.AddRow({Cell(id), Cell(r.at("frames").get<int64_t>()), Cell(th.frames),
                Cell(r.at("people").get<int64_t>()), Cell(th.people),
                Cell(r.at("robot").get<bool>() ? "yes" : "no"), Cell(Num(r, "elapsed_s")),
                Cell(th.elapsed_s), Cell(Num(r, "avg_people_per_frame")),
                Cell(th.avg_people_per_frame), Cell(Num(r, "avg_people_visible")),
                Cell(r.at("location").get<std::string>())});
  }
  out.tables.push_back(t71);

  // --- tracking accuracy per sequence x tracker x clustering.
  Table acc;
  acc.name = "table_7_tracking_accuracy";
  acc.title = "People tracking accuracy per sequence and method (SIMULATED VLP-16 sequences)";
  acc.notes = StrCat(kSimulated,
                     " MOTA/MOTP (CLEAR-MOT, MOTP in metres, lower is better), IDF1, HOTA "
                     "(similarity 1 - d / hota_zero_distance); matches within "
                     "params.eval.max_distance on the ground plane. The thesis reports no "
                     "tracking metrics for InLiDa.");
  acc.columns = {{"sequence", "Seq.", 0, ""},
                 {"paths", "Paths", 0, ""},
                 {"tracker", "Tracker", 0, ""},
                 {"clustering", "Clustering", 0, ""},
                 {"mota", "MOTA", 4, ""},
                 {"motp_m", "MOTP", 4, "m"},
                 {"idf1", "IDF1", 4, ""},
                 {"hota", "HOTA", 4, ""},
                 {"deta", "DetA", 4, ""},
                 {"assa", "AssA", 4, ""},
                 {"det_precision", "Det. precision", 4, ""},
                 {"det_recall", "Det. recall", 4, ""},
                 {"fp", "FP", 0, ""},
                 {"fn", "FN", 0, ""},
                 {"idsw", "IDSW", 0, ""},
                 {"gt", "GT", 0, ""},
                 {"corrupt_frames", "Corrupt frames", 0, ""},
                 {"status", "Status", 0, ""}};
  Table tim;
  tim.name = "table_7_timing";
  tim.timing = true;
  tim.title =
      "Per-frame time of the pipeline stages (ms) and its ratio to the 100 ms VLP-16 period "
      "(SIMULATED sequences; measured on this machine)";
  tim.notes =
      "read: PCD read + transform (not part of the pipeline); pipeline = background + "
      "outliers + clustering + tracking; realtime_factor = 100 ms / pipeline.";
  tim.columns = {{"sequence", "Seq.", 0, ""},
                 {"tracker", "Tracker", 0, ""},
                 {"clustering", "Clustering", 0, ""},
                 {"read_ms", "Read", 3, "ms"},
                 {"background_ms", "Background", 3, "ms"},
                 {"outliers_ms", "Outliers", 3, "ms"},
                 {"clustering_ms", "Clustering", 3, "ms"},
                 {"tracking_ms", "Tracking", 4, "ms"},
                 {"pipeline_ms", "Pipeline", 3, "ms"},
                 {"realtime_factor", "x real time", 1, ""}};
  // (sequence, clustering) -> tracker -> result
  std::map<std::pair<int, std::string>, std::map<std::string, json>> grid;
  int failed = 0;
  for (const auto& j : jobs) {
    const Chapter7Options o = BoundChapter7Options(j.params);
    const int seq = o.sequence;
    const std::string& tr = o.tracker;
    const std::string& cl = o.clustering;
    if (!j.ok) {
      ++failed;
      std::vector<Cell> row = {Cell(seq), Cell(""), Cell(tr), Cell(cl)};
      while (row.size() + 1 < acc.columns.size()) row.push_back(Cell::Empty());
      row.push_back(Cell("failed"));
      acc.AddRow(row);
      continue;
    }
    const json& r = j.result;
    grid[{seq, cl}][tr] = r;
    acc.AddRow({Cell(seq), Cell(r.at("paths").get<std::string>()), Cell(tr), Cell(cl),
                Cell(Num(r, "mota")), Cell(Num(r, "motp")), Cell(Num(r, "idf1")),
                Cell(Num(r, "hota")), Cell(Num(r, "deta")), Cell(Num(r, "assa")),
                Cell(Num(r, "det_precision")), Cell(Num(r, "det_recall")),
                Cell(r.at("fp").get<int64_t>()), Cell(r.at("fn").get<int64_t>()),
                Cell(r.at("idsw").get<int64_t>()), Cell(r.at("gt").get<int64_t>()),
                Cell(r.at("corrupt_frames").get<int64_t>()), Cell("ok")});
    const json& tm = r.at("timing_ms");
    const double pipe =
        Num(tm, "background") + Num(tm, "outliers") + Num(tm, "clustering") + Num(tm, "tracking");
    tim.AddRow({Cell(seq), Cell(tr), Cell(cl), Cell(Num(tm, "read")), Cell(Num(tm, "background")),
                Cell(Num(tm, "outliers")), Cell(Num(tm, "clustering")), Cell(Num(tm, "tracking")),
                Cell(pipe), Cell(pipe > 0 ? 100.0 / pipe : std::nan(""))});
  }
  out.tables.push_back(acc);
  out.tables.push_back(tim);

  // --- findings (all on simulated data).
  out.warnings.push_back(StrCat("**All Chapter 7 results are on SIMULATED data.** ", kSimulated));
  {
    // Table 7.1 targets.
    int frames_ok = 0, people_ok = 0, n = 0;
    double worst = 0;
    for (const auto& [id, r] : by_seq) {
      const auto& th = thesis.at(static_cast<size_t>(id - 1));
      ++n;
      frames_ok += r.at("frames").get<int>() == th.frames;
      people_ok += r.at("people").get<int>() == th.people;
      worst = std::max(worst, std::abs(Num(r, "avg_people_per_frame") - th.avg_people_per_frame));
    }
    if (n > 0)
      out.findings.push_back(StrCat(
          "Table 7.1: ", frames_ok, " of ", n, " sequences have the thesis's frame count",
          frames_ok < n ? " (a profile that caps the frames, e.g. small, keeps the rate instead)"
                        : "",
          ", ", people_ok, " of ", n,
          " its people count; largest |avg people per frame - thesis| = ", FormatReal(worst, 3),
          " (target <= 0.05)."));
  }
  for (const std::string cl : {"ground2d", "3d"}) {
    for (const std::string tr : {"nn", "kalman"}) {
      std::vector<std::pair<int, double>> m;
      for (const auto& [key, v] : grid)
        if (key.second == cl && v.count(tr)) m.push_back({key.first, Num(v.at(tr), "mota")});
      if (m.size() < 3) continue;
      int concordant = 0, discordant = 0;
      for (size_t a = 0; a < m.size(); ++a)
        for (size_t b = a + 1; b < m.size(); ++b) {
          if (m[a].second > m[b].second) ++concordant;  // earlier sequence easier
          if (m[a].second < m[b].second) ++discordant;
        }
      const double tau =
          static_cast<double>(concordant - discordant) / std::max(1, concordant + discordant);
      Claim c;
      c.section = StrCat("7.2.1.1 (", tr, " tracker, ", cl, " clustering)");
      c.claim = "The six sequences of the dataset were recorded in ascending order of difficulty";
      c.thesis = "sequence order 1-6 = difficulty order";
      c.ours = StrCat("Kendall tau (sequence order vs decreasing MOTA) = ", FormatReal(tau, 3));
      c.verdict = tau > 0.5 ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why =
          "tau > 0.5 (1 = strictly harder with each sequence); on SIMULATED sequences, so it "
          "checks the simulator as much as the trackers (see Warnings)";
      c.link = "table_7_tracking_accuracy";
      out.claims.push_back(c);
    }
  }
  for (const auto& [key, v] : grid) {
    if (!(key.first == 4 || key.first == 6) || key.second != "ground2d") continue;
    if (!v.count("nn") || !v.count("kalman")) continue;
    out.findings.push_back(StrCat("Group sequence ", key.first, " (ground2d): IDF1 Kalman ",
                                  FormatReal(Num(v.at("kalman"), "idf1"), 3),
                                  " vs nearest neighbour ", FormatReal(Num(v.at("nn"), "idf1"), 3),
                                  "; MOTA ", FormatReal(Num(v.at("kalman"), "mota"), 3), " vs ",
                                  FormatReal(Num(v.at("nn"), "mota"), 3), "."));
  }
  {
    double m2 = 0, m3 = 0;
    int n = 0;
    for (const auto& [key, v] : grid) {
      if (key.second != "ground2d" || !v.count("nn")) continue;
      const auto it = grid.find({key.first, "3d"});
      if (it == grid.end() || !it->second.count("nn")) continue;
      m2 += Num(v.at("nn"), "mota");
      m3 += Num(it->second.at("nn"), "mota");
      ++n;
    }
    if (n > 0) {
      Claim c;
      c.section = "7.2.1";
      c.claim =
          "This projection helps to avoid the detection of different clusters based on the "
          "separation of the beams of the lidar";
      c.thesis = "no number given";
      c.ours = StrCat("mean MOTA of the nearest-neighbour tracker over ", n,
                      " sequences: ground-plane clustering ", FormatReal(m2 / n, 3),
                      ", 3D clustering ", FormatReal(m3 / n, 3));
      c.verdict = m2 > m3 ? Verdict::kHolds : Verdict::kDoesNotHold;
      c.why = "ground-plane MOTA above 3D; on the SIMULATED sequences";
      c.link = "table_7_tracking_accuracy";
      out.claims.push_back(c);
    }
  }
  {
    // Timing targets (measured, so like the timing table not byte-identical): the whole pipeline
    // within 10 ms per frame (>= 10x real time at 10 Hz), and Kalman vs nearest-neighbour cost.
    double worst = 0, nn_ms = 0, kf_ms = 0;
    int nn_n = 0, kf_n = 0;
    for (const auto& [key, v] : grid)
      for (const auto& [tr, r] : v) {
        const json& tm = r.at("timing_ms");
        worst = std::max(worst, Num(tm, "background") + Num(tm, "outliers") +
                                    Num(tm, "clustering") + Num(tm, "tracking"));
        (tr == "nn" ? nn_ms : kf_ms) += Num(tm, "tracking");
        ++(tr == "nn" ? nn_n : kf_n);
      }
    if (!grid.empty())
      out.findings.push_back(StrCat(
          "Timing (this machine, one core per job): slowest job's pipeline ", FormatReal(worst, 2),
          " ms per frame = ", FormatReal(worst > 0 ? 100.0 / worst : 0.0, 1),
          "x real time at 10 Hz (target <= 10 ms, >= 10x)",
          nn_n && kf_n && nn_ms > 0
              ? StrCat("; Kalman tracking costs ", FormatReal((kf_ms / kf_n) / (nn_ms / nn_n), 1),
                       "x the nearest-neighbour tracker's (", FormatReal(kf_ms / kf_n * 1000, 1),
                       " vs ", FormatReal(nn_ms / nn_n * 1000, 1), " us per frame)")
              : std::string(),
          "."));
  }
  if (failed) out.findings.push_back(StrCat(failed, " job(s) failed; see the run log."));

  // --- bird's-eye figure of the tracks of the first ground2d Kalman job (like Fig. 7.5).
  for (const auto& [key, v] : grid) {
    if (key.second != "ground2d" || !v.count("kalman")) continue;
    Plot p;
    p.name = StrCat("figure_7_5_tracks_sequence_", key.first);
    p.title = StrCat("Bird's-eye view of the Kalman tracks, simulated sequence ", key.first,
                     " (first 400 frames)");
    p.xlabel = "x (m)";
    p.ylabel = "y (m)";
    std::map<int, PlotSeries> series;
    for (const auto& e : v.at("kalman").at("bev")) {
      PlotSeries& s = series[e.at(1).get<int>()];
      s.label = StrCat("track ", e.at(1).get<int>());
      s.style = "points";
      s.x.push_back(e.at(2).get<double>());
      s.y.push_back(e.at(3).get<double>());
    }
    for (auto& [id, s] : series) p.series.push_back(std::move(s));
    out.plots.push_back(std::move(p));
    break;
  }
  return out;
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter7);

}  // namespace
}  // namespace hribench::exp
