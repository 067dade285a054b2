#include "experiments/chapter3/timing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <fstream>
#include <thread>

#include "core/image/dsift.h"
#include "core/image/pyramid.h"
#include "core/learn/chi2.h"
#include "core/learn/pca.h"
#include "core/util/parallel.h"
#include "core/util/timer.h"

namespace hribench::exp::ch3 {
namespace {

// Machine label of the timing tables: CPU model and logical cores.
std::string MachineLabel() {
  std::string model = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return StrCat(model, ", ", std::thread::hardware_concurrency(), " logical cores");
}
// 1-minute load average (the machine may be shared; timings under load are slower).
double LoadAverage() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}
// CPU time of the calling thread, ms (robust to other processes sharing the cores).
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}
double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
// Wall and thread-CPU seconds of fn(), median over calls, each call timed `inner` times.
struct PhaseTime {
  std::vector<double> wall, cpu;
  template <typename F>
  void Measure(int inner, F&& fn) {
    Timer t;
    const double c0 = ThreadCpuMs();
    for (int r = 0; r < inner; ++r) fn();
    cpu.push_back((ThreadCpuMs() - c0) * 1e-3 / inner);
    wall.push_back(t.Seconds() / inner);
  }
  void DivideBy(double n) {
    for (auto* v : {&wall, &cpu})
      for (double& x : *v) x /= n;
  }
};
void Add(FrameTimings* ft, const std::string& phase, const std::string& param,
         const PhaseTime& pt) {
  ft->phases.push_back({phase, param, Median(pt.wall), Median(pt.cpu)});
}

// Up to 8 frames, evenly spaced over the test frames (the training frames without tests), as
// rows of Histograms::cat and their grey images.
struct TimedFrames {
  std::vector<size_t> rows;
  std::vector<std::array<ImageF, 2>> img;
  size_t size() const { return rows.size(); }
};
TimedFrames PickFrames(const Chapter3Options& o, const FrameSet& frames) {
  const size_t ntr = frames.ntr(), ntest = frames.num_test();
  const size_t pool = ntest == 0 ? ntr : ntest;
  const size_t base = ntest == 0 ? 0 : ntr;
  const size_t nt = std::min<size_t>(8, pool);
  TimedFrames tf;
  for (size_t k = 0; k < nt; ++k) tf.rows.push_back(base + k * pool / nt);
  tf.img.resize(nt);
  for (size_t k = 0; k < nt; ++k)
    for (int t = 0; t < 2; ++t) tf.img[k][t] = ReadGrey(*frames.all[tf.rows[k]], t, o);
  return tf;
}

// Dense SIFT, word maps per |D| and histograms per sub-image size, on the visual images.
void TimeSiftWordsHistograms(const Chapter3Options& o, const Dictionaries& dicts,
                             const TimedFrames& tf, FrameTimings* ft) {
  const size_t nt = tf.size();
  std::vector<image::DenseSift> ds(nt);
  PhaseTime sift;
  for (size_t k = 0; k < nt; ++k)
    sift.Measure(1, [&] { ds[k] = image::ComputeDenseSift(tf.img[k][0], o.dsift); });
  const int w = tf.img[0][0].width, h = tf.img[0][0].height;
  Add(ft, "compute_local_features", StrCat("image_", w, "x", h), sift);
  for (size_t di = 0; di < o.dict_sizes.size(); ++di) {
    PhaseTime pt;
    for (size_t k = 0; k < nt; ++k)
      pt.Measure(3, [&] { (void)dicts.dicts[0][di].Assign(ds[k].descriptors); });
    Add(ft, "map_to_visual_words", StrCat("D=", o.dict_sizes[di]), pt);
  }
  // Histograms: our PyramidHistogram fills every cell in one pass over the points; the time per
  // sub-image is that pass divided by the cells (thesis rows: sub-images of 1, 2, 4, 16 cells).
  const size_t di = o.dict_sizes.size() - 1;
  std::vector<std::vector<int>> wd(nt);
  for (size_t k = 0; k < nt; ++k) wd[k] = dicts.dicts[0][di].Assign(ds[k].descriptors);
  const std::vector<std::pair<image::PyramidOptions, std::string>> grids = {
      {{0, image::Division::kXY}, StrCat("image_", w, "x", h)},
      {{1, image::Division::kY}, StrCat("image_", w / 2, "x", h, "_or_", w, "x", h / 2)},
      {{2, image::Division::kY},
       StrCat("image_", w / 4, "x", h, "_or_", w, "x", h / 4, "_or_", w / 2, "x", h / 2)},
      {{2, image::Division::kXY}, StrCat("image_", w / 4, "x", h / 4)}};
  for (const auto& [pyr, label] : grids) {
    int nx = 1, ny = 1;
    image::PyramidGrid(pyr, &nx, &ny);
    PhaseTime pt;
    for (size_t k = 0; k < nt; ++k)
      pt.Measure(20, [&] {
        (void)image::PyramidHistogram(wd[k], ds[k].x, ds[k].y, ds[k].width, ds[k].height,
                                      o.dict_sizes[di], pyr);
      });
    pt.DivideBy(nx * ny);
    Add(ft, "compute_histogram", label, pt);
  }
}

// PCA projection of the concatenated descriptors (all of them: 11,220 values at full size) to k
// dimensions. Projection cost does not depend on the data, so each k is fitted on k + 1 of the
// training rows (cheap) and Pca::Transform is timed on the frames' concatenations.
void TimePca(const Histograms& hist, size_t ntr, const TimedFrames& tf, FrameTimings* ft) {
  for (int k : kTable31Sizes) {
    if (k + 1 > static_cast<int>(ntr) || k > hist.cat.cols()) continue;
    learn::PcaOptions po;
    po.components = k;
    const learn::Pca pca = learn::Pca::Fit(hist.cat.topRows(k + 1), po);
    PhaseTime pt;
    for (size_t f = 0; f < tf.size(); ++f) {
      const FeatureMatrix x = hist.cat.row(static_cast<Eigen::Index>(tf.rows[f]));
      pt.Measure(3, [&] { (void)pca.Transform(x); });
    }
    Add(ft, "pca_reduction", StrCat("k=", k), pt);
  }
}

// Classification of one frame's descriptor x: exp-chi2 kernel against the support vectors (union
// over the classes, as the one-vs-all SVM evaluates it; rows of sv_rows) and the margins. Returns
// the predicted class; krow (training size) receives the kernel row.
int ClassifyFrame(const std::vector<float>& x, const FeatureMatrix& sv_rows,
                  const std::vector<int>& svs, const TrainedModel& m, int classes, int threads,
                  std::vector<double>* krow) {
  ParallelFor(svs.size(), threads, [&](size_t i) {
    (*krow)[svs[i]] =
        std::exp(-learn::Chi2Distance(x.data(), sv_rows.row(static_cast<Eigen::Index>(i)).data(),
                                      static_cast<int>(x.size())) /
                 m.a);
  });
  std::vector<double> margins(classes);
  m.Margins(krow->data(), margins.data());
  return static_cast<int>(std::max_element(margins.begin(), margins.end()) - margins.begin());
}

// Classification per class, for the first descriptor of each size |x| of Table 3.1: the frame's
// classification divided by the classes.
void TimeClassify(const FrameSet& frames, const Histograms& hist,
                  const std::vector<TrainedModel>& models, const TimedFrames& tf,
                  FrameTimings* ft) {
  const auto& specs = hist.specs;
  for (int size : kTable31Sizes) {
    size_t s = specs.size();
    for (size_t q = 0; q < specs.size() && s == specs.size(); ++q)
      if (specs[q].size() == size) s = q;
    if (s == specs.size()) continue;
    const std::vector<int> svs = models[s].Vectors();
    FeatureMatrix sv_rows(static_cast<Eigen::Index>(svs.size()), size);
    for (size_t i = 0; i < svs.size(); ++i)
      sv_rows.row(i) = hist.cat.row(svs[i]).segment(hist.col_off[s], size);
    std::vector<double> krow(frames.ntr(), 0.0);
    PhaseTime pt;
    for (size_t f = 0; f < tf.size(); ++f) {
      const Eigen::RowVectorXf xr =
          hist.cat.row(static_cast<Eigen::Index>(tf.rows[f])).segment(hist.col_off[s], size);
      const std::vector<float> x(xr.data(), xr.data() + size);
      pt.Measure(
          5, [&] { (void)ClassifyFrame(x, sv_rows, svs, models[s], frames.classes, 1, &krow); });
    }
    pt.DivideBy(frames.classes);
    Add(ft, "classify_single_class", StrCat("x=", size), pt);
    ft->classify_support_vectors[StrCat("x=", size)] = {specs[s].Name(), svs.size()};
  }
}

// Table 3.2's descriptor: |D| = 100, L = 2, S = Y of image type `type` (specs.size() if absent).
size_t FindTable32Spec(const std::vector<DescSpec>& specs, int type) {
  for (size_t q = 0; q < specs.size(); ++q)
    if (specs[q].type == type && specs[q].dict == 100 && specs[q].pyr.level == 2 &&
        specs[q].pyr.division == image::Division::kY)
      return q;
  return specs.size();
}

// Table 3.2: the largest DLC descriptor of the thesis, visual |D|=100 L=2 Y + depth |D|=100 L=2 Y
// (|x| = 800), trained on the training sequences, generated and classified per frame.
void TimeDlcFrame(const Chapter3Options& o, const FrameSet& frames, const Histograms& hist,
                  const Dictionaries& dicts, DlcEvaluator& dlc, const TimedFrames& tf,
                  FrameTimings* ft) {
  const auto& specs = hist.specs;
  const size_t sa = FindTable32Spec(specs, 0), sb = FindTable32Spec(specs, 1);
  if (sa >= specs.size() || sb >= specs.size()) return;
  TrainedModel m;
  const std::vector<Evaluation> ev = dlc.Evaluate(sa, sb, &m);
  dlc.DropParent();
  const std::vector<int> svs = m.Vectors();
  const int sz = specs[sa].size() + specs[sb].size();
  FeatureMatrix sv_rows(static_cast<Eigen::Index>(svs.size()), sz);
  for (size_t i = 0; i < svs.size(); ++i) {
    sv_rows.row(i).head(specs[sa].size()) =
        hist.cat.row(svs[i]).segment(hist.col_off[sa], specs[sa].size());
    sv_rows.row(i).tail(specs[sb].size()) =
        hist.cat.row(svs[i]).segment(hist.col_off[sb], specs[sb].size());
  }
  const int di = Dictionaries::IndexOf(o, 100);
  auto frame = [&](size_t f, int th, std::vector<double>* krow) {
    std::vector<float> hb[2];
    ParallelFor(2, th, [&](size_t b) {
      const image::DenseSift d = image::ComputeDenseSift(tf.img[f][b], o.dsift);
      const std::vector<int> wv = dicts.dicts[b][di].Assign(d.descriptors);
      hb[b] = image::PyramidHistogram(wv, d.x, d.y, d.width, d.height, 100,
                                      specs[b == 0 ? sa : sb].pyr);
    });
    hb[0].insert(hb[0].end(), hb[1].begin(), hb[1].end());
    return ClassifyFrame(hb[0], sv_rows, svs, m, frames.classes, th, krow);
  };
  DlcFrameTiming d;
  d.descriptor = specs[sa].Name() + " + " + specs[sb].Name();
  d.size = sz;
  d.support_vectors = svs.size();
  std::vector<int> pred1;
  for (int th : {1, 2}) {
    std::vector<double> krow(frames.ntr(), 0.0), wall;
    std::vector<int> pred;
    for (size_t f = 0; f < tf.size(); ++f) {
      Timer t;
      pred.push_back(frame(f, th, &krow));
      wall.push_back(t.Seconds());
    }
    if (th == 1) pred1 = pred;
    HRIBENCH_CHECK(pred == pred1);  // threads never change the result
    d.per_threads.emplace_back(th, Median(wall));
  }
  for (size_t t = 0; t < frames.tests.size(); ++t) d.accuracy.push_back(ev[t].accuracy);
  ft->dlc_frame = d;
}

}  // namespace

FrameTimings MeasureFrameTimings(const Chapter3Options& o, const FrameSet& frames,
                                 const Histograms& hist, const Dictionaries& dicts,
                                 const std::vector<TrainedModel>& models, DlcEvaluator& dlc) {
  FrameTimings ft;
  ft.measured = true;
  ft.load_before = LoadAverage();
  const TimedFrames tf = PickFrames(o, frames);
  TimeSiftWordsHistograms(o, dicts, tf, &ft);
  TimePca(hist, frames.ntr(), tf, &ft);
  TimeClassify(frames, hist, models, tf, &ft);
  TimeDlcFrame(o, frames, hist, dicts, dlc, tf, &ft);
  ft.machine = MachineLabel();
  ft.frames = tf.size();
  ft.load_after = LoadAverage();
  return ft;
}

}  // namespace hribench::exp::ch3
