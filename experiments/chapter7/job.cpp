// One job of the chapter7 experiment (job.h).
#include "experiments/chapter7/job.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "core/cloud/io.h"
#include "core/synth/inlida.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/timer.h"
#include "experiments/chapter7/options.h"

namespace hribench::exp::ch7 {

// Stages of this file and their code versions (StageVersion: a bump also reruns the jobs that
// used the stage).
namespace {
const StageVersion kDetectionsStage{"ch7_detections", "1"};
const StageVersion kFigureFramesStage{"ch7_figure_frames", "1"};
// The jobs' own code (JobVersion). 2: results carry multi_person_frames and the Fig. 7.2 frames
// (session 7); records of version 1 lack them, and the group-IDF1 table and Fig. 7.2 need them.
const JobVersion kChapter7Jobs{"chapter7", "2"};
}  // namespace
namespace {

namespace fs = std::filesystem;
namespace pp = hribench::people;
using json = nlohmann::json;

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

// The stage key of the sequence's detections: the detector's parameters and the sequence.
StageSpec DetectionsSpec(const JobContext& ctx, const synth::InlidaSequence& seq) {
  StageSpec spec;
  spec.name = kDetectionsStage.name;
  for (const auto& [key, v] : ctx.params())
    if (key.rfind("params.detector.", 0) == 0 || key == "params.clustering" ||
        key == "params.background_frames")
      spec.params[key] = v;
  spec.input_hashes = {SequenceHash(seq)};
  spec.code_version = kDetectionsStage.version;
  return spec;
}

// The background model of the sequence's first `frames` agent-free scans.
pp::BackgroundModel BuildBackground(const synth::InlidaSequence& seq,
                                    const pp::DetectorOptions& det, int frames) {
  pp::BackgroundModel bg(det.background);
  for (int k = 0; k < frames; ++k)
    bg.AddFrame(ToWorld(cloud::ReadPcd(seq.BackgroundPath(k)).cloud, seq.T_world_sensor));
  bg.Build();
  return bg;
}

// The stage: detections of every frame (shared by the trackers). Its data is
// {"frames": [[[x, y, points], ...] or null (unreadable), ...], "failed": [...],
// "background_voxels": n}; its timings (ms) are the background build and the sums over frames
// of read, background, outliers and clustering.
Artifact DetectionsStage(JobContext& ctx, const Chapter7Options& o,
                         const synth::InlidaSequence& seq, int bg_frames) {
  const pp::DetectorOptions& det = o.detector;
  return ctx.Stage(DetectionsSpec(ctx, seq), [&] {
    Timer total;
    const pp::BackgroundModel bg = BuildBackground(seq, det, bg_frames);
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
}

// The frames of the Fig. 7.2-like figure: in each third of the sequence, the frame with the most
// people that have lidar returns (the earliest on ties).
std::vector<int> FigureFrames(const synth::InlidaSequence& seq) {
  std::vector<int> out;
  for (int part = 0; part < 3; ++part) {
    int best = -1, best_n = -1;
    for (int f = seq.frames * part / 3; f < seq.frames * (part + 1) / 3; ++f) {
      int n = 0;
      for (const auto& o : seq.gt[f]) n += o.id > 0 && o.num_points > 0;
      if (n > best_n) best = f, best_n = n;
    }
    if (best >= 0) out.push_back(best);
  }
  return out;
}

double Mm(double v) { return std::round(v * 1000.0) / 1000.0; }  // JSON size: millimetres

// One figure frame: what the detector did to each foreground return (DetectionTrace), the
// detections and the ground-truth agents (id 0 = the robot) at their true ground positions.
json FigureFrame(const synth::InlidaSequence& seq, const pp::BackgroundModel& bg,
                 const pp::DetectorOptions& det, int f) {
  PointCloud c;
  try {
    c = cloud::ReadPcd(seq.FramePath(f)).cloud;
  } catch (const Error& e) {
    return {{"frame", f}, {"error", e.what()}};
  }
  Eigen::Vector2d robot;
  pp::DetectionTrace tr;
  const pp::DetectionResult r =
      pp::DetectPeople(ToWorld(c, seq.T_world_sensor), bg, det, RobotPose(seq, f, &robot), &tr);
  json points = json::array(), clusters = json::array(), dets = json::array(), gt = json::array();
  for (size_t i = 0; i < tr.foreground.size(); ++i)
    points.push_back({Mm(tr.foreground[i].x()), Mm(tr.foreground[i].y()), tr.cluster_of[i]});
  for (size_t k = 0; k < tr.clusters.size(); ++k)
    clusters.push_back({pp::ClusterFateName(tr.clusters[k]), tr.detection_of[k]});
  for (const auto& d : r.detections) dets.push_back({Mm(d.position.x()), Mm(d.position.y())});
  for (const auto& o : seq.gt[f])
    gt.push_back({o.id, Mm(o.ground.x()), Mm(o.ground.y()), o.num_points});
  return {
      {"frame", f}, {"points", points}, {"clusters", clusters}, {"detections", dets}, {"gt", gt}};
}

// The stage: the figure frames of the sequence under the job's detector (keyed like the
// detections; computed once per sequence and clustering). Data: a JSON array of FigureFrame.
Artifact FigureFramesStage(JobContext& ctx, const Chapter7Options& o,
                           const synth::InlidaSequence& seq, int bg_frames) {
  StageSpec spec = DetectionsSpec(ctx, seq);
  spec.name = kFigureFramesStage.name;
  spec.code_version = kFigureFramesStage.version;
  return ctx.Stage(spec, [&] {
    const pp::BackgroundModel bg = BuildBackground(seq, o.detector, bg_frames);
    json frames = json::array();
    for (int f : FigureFrames(seq)) frames.push_back(FigureFrame(seq, bg, o.detector, f));
    return frames.dump();
  });
}

// What tracking and scoring a sequence's detections gives.
struct TrackScore {
  pp::MotSummary tracks, detections;
  double track_ms = 0;  // summed over the evaluated frames
  int evaluated = 0;    // frames read and evaluated
  long det_count = 0;
  json bev = json::array();  // [frame, track id, x, y] of the first 400 frames (the figure)
};

// The evaluated ground truth of frame f: people (not the robot) with at least min_pts returns,
// at the centroid of their returns (their true ground position without returns).
void GroundTruth(const synth::InlidaSequence& seq, int f, int min_pts, std::vector<int>* ids,
                 std::vector<Eigen::Vector2d>* pos) {
  for (const auto& o : seq.gt[f]) {
    if (o.id == 0 || o.num_points < min_pts) continue;
    ids->push_back(o.id);
    pos->push_back(o.num_points > 0 ? Eigen::Vector2d(o.centroid.head<2>()) : o.ground);
  }
}

// Runs the job's tracker on the detections of every readable frame and scores the tracks and
// the detections themselves against the ground truth.
TrackScore TrackAndScore(const Chapter7Options& o, const synth::InlidaSequence& seq,
                         const json& dj) {
  const double dt = seq.elapsed_s / seq.frames;
  const pp::TrackerKind kind = pp::ParseTrackerKind(o.tracker);
  pp::NearestNeighbourTracker nn(o.nn);
  pp::KalmanTracker kf(o.kalman);
  pp::MotAccumulator tracks(o.eval), detections(o.eval);
  TrackScore ts;
  for (int f = 0; f < seq.frames; ++f) {
    const json& fr = dj.at("frames").at(f);
    if (fr.is_null()) continue;  // unreadable frame: not evaluated
    std::vector<Eigen::Vector2d> dets;
    for (const auto& d : fr) dets.emplace_back(d.at(0).get<double>(), d.at(1).get<double>());
    ts.det_count += static_cast<long>(dets.size());
    Timer t;
    const std::vector<pp::TrackOutput> out =
        kind == pp::TrackerKind::kKalman ? kf.Step(dets, dt) : nn.Step(dets);
    ts.track_ms += t.Millis();
    std::vector<int> gt_ids;
    std::vector<Eigen::Vector2d> gt_pos;
    GroundTruth(seq, f, o.min_gt_points, &gt_ids, &gt_pos);
    const auto dist = [&](const std::vector<Eigen::Vector2d>& hyp) {
      std::vector<std::vector<double>> d(gt_pos.size(), std::vector<double>(hyp.size()));
      for (size_t i = 0; i < gt_pos.size(); ++i)
        for (size_t j = 0; j < hyp.size(); ++j) d[i][j] = (gt_pos[i] - hyp[j]).norm();
      return d;
    };
    std::vector<int> hyp_ids, det_ids;
    std::vector<Eigen::Vector2d> hyp_pos;
    for (const auto& t : out) {
      hyp_ids.push_back(t.id);
      hyp_pos.push_back(t.position);
      if (f < 400) ts.bev.push_back({f, t.id, t.position.x(), t.position.y()});
    }
    // Detections as hypotheses with fresh ids every frame: detection precision / recall.
    for (size_t j = 0; j < dets.size(); ++j) det_ids.push_back(static_cast<int>(f * 10000 + j));
    std::string err = tracks.Update(gt_ids, hyp_ids, dist(hyp_pos));
    if (err.empty()) err = detections.Update(gt_ids, det_ids, dist(dets));
    HRIBENCH_CHECK_MSG(err.empty(), err);
    ++ts.evaluated;
  }
  ts.tracks = tracks.Compute();
  ts.detections = detections.Compute();
  return ts;
}

// The job's result (job.h) from the sequence, its detection stage and the tracking scores.
json ResultJson(int seq_id, const synth::InlidaSequence& seq, const Artifact& art, const json& dj,
                const TrackScore& ts) {
  // Table 7.1 statistics measured on the ground truth.
  long present = 0, visible = 0, multi = 0;
  std::set<int> people;
  for (const auto& fr : seq.gt) {
    int here = 0;
    for (const auto& o : fr)
      if (o.id > 0) {
        ++present;
        ++here;
        visible += o.num_points > 0;
        people.insert(o.id);
      }
    multi += here >= 2;
  }
  const pp::MotSummary& s = ts.tracks;
  const pp::MotSummary& ds = ts.detections;
  const auto& tm = art.timings;
  const double n_ok = std::max(1, ts.evaluated);
  return {{"sequence", seq_id},
          {"location", seq.location},
          {"paths", seq.paths},
          {"frames", seq.frames},
          {"frames_evaluated", ts.evaluated},
          {"corrupt_frames", dj.at("failed").size()},
          {"people", people.size()},
          {"robot", seq.robot},
          {"elapsed_s", seq.elapsed_s},
          {"avg_people_per_frame", static_cast<double>(present) / seq.frames},
          {"avg_people_visible", static_cast<double>(visible) / seq.frames},
          {"multi_person_frames", static_cast<double>(multi) / seq.frames},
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
          {"det_per_frame", ts.det_count / n_ok},
          {"bev", ts.bev},
          {"timing_ms",
           {{"background_build", tm.size() > 0 ? tm[0] : 0.0},
            {"read", tm.size() > 1 ? tm[1] / n_ok : 0.0},
            {"background", tm.size() > 2 ? tm[2] / n_ok : 0.0},
            {"outliers", tm.size() > 3 ? tm[3] / n_ok : 0.0},
            {"clustering", tm.size() > 4 ? tm[4] / n_ok : 0.0},
            {"tracking", ts.track_ms / n_ok}}}};
}

}  // namespace

json RunChapter7Job(JobContext& ctx) {
  const Chapter7Options o = Chapter7FromParams(ctx.params());
  const std::string dir = (fs::path(o.root) / StrCat("sequence_", o.sequence)).string();
  const synth::InlidaSequence seq = synth::ReadInlidaSequence(dir);
  const int bg_frames = std::min(o.background_frames, seq.background_frames);
  if (bg_frames < 1) throw Error(StrCat(dir, "/background: no background scans"));
  const Artifact art = DetectionsStage(ctx, o, seq, bg_frames);
  const json dj = json::parse(art.data);
  for (const auto& f : dj.at("failed"))
    ctx.Log(
        StrCat("frame ", f.at("frame").get<int>(), " skipped: ", f.at("error").get<std::string>()));
  const TrackScore ts = TrackAndScore(o, seq, dj);
  ctx.Log(StrCat("tracks: ", ts.tracks.ToString()));
  ctx.Log(
      StrCat("detections: precision ", ts.detections.precision, " recall ", ts.detections.recall));
  json result = ResultJson(o.sequence, seq, art, dj, ts);
  // The figure frames come with the thesis's tracker's jobs only (one per sequence and
  // clustering: the detector does not depend on the tracker).
  if (o.tracker == "nn")
    result["figure_frames"] = json::parse(FigureFramesStage(ctx, o, seq, bg_frames).data);
  return result;
}

}  // namespace hribench::exp::ch7
