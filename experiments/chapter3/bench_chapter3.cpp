// `hribench bench chapter3`: per-frame generate + classify time of the largest DLC descriptor of
// the thesis (Table 3.2: visual |D|=100 L=2 Y + depth |D|=100 L=2 Y, |x| = 800) at 1 and 2 threads,
// per-phase times (Table 3.1), and the same pipeline built from OpenCV parts (cv::SIFT +
// cv::BOWImgDescriptorExtractor + cv::ml::SVM, core/image/dsift_opencv_baseline.h), all measured in
// one run on the same procedurally generated 640x480 visual + depth frames (9 classes).
// Targets (issue 6): < 50 ms per frame on one thread; >= 3x faster than the OpenCV pipeline at no
// lower accuracy.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <vector>

#include "core/image/dictionary.h"
#include "core/image/dsift.h"
#include "core/image/dsift_opencv_baseline.h"
#include "core/image/pyramid.h"
#include "core/learn/chi2.h"
#include "core/learn/pca.h"
#include "core/learn/svm.h"
#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {

using hribench::ImageF;
constexpr int kW = 640, kH = 480, kClasses = 9;

// Texture of a horizontal strip: 0 flat, 1 vertical stripes, 2 horizontal stripes, 3 checker,
// 4 diagonal stripes. Each class is a stack of 4 strips; classes share strips so that a single
// strip never identifies a class.
constexpr int kStrips[kClasses][4] = {{0, 1, 1, 2}, {1, 0, 1, 2}, {3, 1, 0, 2},
                                      {0, 3, 3, 4}, {4, 4, 1, 0}, {2, 1, 4, 3},
                                      {1, 1, 2, 2}, {3, 0, 4, 1}, {0, 2, 3, 1}};

float Texture(int t, int x, int y, double period, double phase) {
  const double k = 2.0 * M_PI / period;
  switch (t) {
    case 1:
      return static_cast<float>(0.5 + 0.5 * std::sin(k * x + phase));
    case 2:
      return static_cast<float>(0.5 + 0.5 * std::sin(k * y + phase));
    case 3:
      return ((static_cast<int>((x + phase * 10) / period) + static_cast<int>(y / period)) & 1)
                 ? 1.f
                 : 0.f;
    case 4:
      return static_cast<float>(0.5 + 0.5 * std::sin(k * (x + y) * 0.7071 + phase));
    default:
      return 0.5f;
  }
}

void Scene(int cls, Rng& rng, ImageF* visual, ImageF* depth) {
  *visual = ImageF(kW, kH, 1);
  *depth = ImageF(kW, kH, 1);
  int bounds[5] = {0, 0, 0, 0, kH};
  for (int s = 1; s < 4; ++s) bounds[s] = s * kH / 4 + static_cast<int>(rng.UniformInt(-30, 30));
  const double bright = rng.Uniform(0.3, 0.6), contrast = rng.Uniform(0.2, 0.4);
  const double shift = rng.Uniform(-40, 40);
  const double wall = 2.0 + 0.45 * cls + rng.Uniform(-0.3, 0.3);  // metres
  for (int s = 0; s < 4; ++s) {
    const double period = rng.Uniform(8, 24), phase = rng.Uniform(0, 6.28);
    for (int y = bounds[s]; y < bounds[s + 1]; ++y)
      for (int x = 0; x < kW; ++x)
        visual->at(x, y) = static_cast<float>(
            bright +
            contrast *
                (Texture(kStrips[cls][s], static_cast<int>(x + shift), y, period, phase) - 0.5));
  }
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      // Back wall, floor below the horizon (closer towards the bottom), a class-dependent side
      // wall.
      double d = wall;
      if (y > kH / 2) d = std::min(d, 1.5 * (kH / 2.0) / (y - kH / 2.0 + 1e-3));
      if ((cls % 3) == 0 && x < kW / 5) d = std::min(d, 1.0 + x * 0.01);
      depth->at(x, y) = static_cast<float>(std::min(1.0, d / 10.0));
    }
  // Class-independent clutter: boxes in both images.
  for (int b = 0; b < 3; ++b) {
    const int x0 = static_cast<int>(rng.UniformInt(0, kW - 120)),
              y0 = static_cast<int>(rng.UniformInt(0, kH - 90));
    const int w = static_cast<int>(rng.UniformInt(40, 120)),
              h = static_cast<int>(rng.UniformInt(30, 90));
    const int t = static_cast<int>(rng.UniformInt(0, 4));
    const double per = rng.Uniform(6, 20), dz = rng.Uniform(0.8, 3.0) / 10.0;
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x) {
        visual->at(x, y) = 0.2f + 0.6f * Texture(t, x, y, per, 0);
        depth->at(x, y) = std::min(depth->at(x, y), static_cast<float>(dz));
      }
  }
  for (float& v : visual->data)
    v = std::clamp(v + static_cast<float>(rng.Normal(0, 0.03)), 0.f, 1.f);
  for (float& v : depth->data)
    v = std::clamp(v + static_cast<float>(rng.Normal(0, 0.005)), 0.f, 1.f);
}

// CPU time of the calling thread, ms: robust to other processes sharing the cores.
double ThreadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Branch {
  image::Dictionary dict;
};

// Our pipeline for one frame: dense SIFT, words, level-2 Y histograms for visual and depth (the
// two branches in parallel when threads > 1), DLC chi2 against the support vectors, margins.
struct Ours {
  image::DsiftOptions dsift;
  image::PyramidOptions pyr{2, image::Division::kY};
  Branch branch[2];
  learn::FeatureMatrix train;  // training DLC descriptors
  learn::OneVsAllSvm svm;
  std::vector<int> svs;
  double a = 1.0;

  std::vector<float> Histogram(int b, const ImageF& im) const {
    const image::DenseSift ds = image::ComputeDenseSift(im, dsift);
    const std::vector<int> w = branch[b].dict.Assign(ds.descriptors);
    return image::PyramidHistogram(w, ds.x, ds.y, ds.width, ds.height, branch[b].dict.size(), pyr);
  }
  std::vector<float> Descriptor(const ImageF& v, const ImageF& d, int threads) const {
    std::vector<float> h[2];
    ParallelFor(2, threads,
                [&](size_t b) { h[b] = Histogram(static_cast<int>(b), b == 0 ? v : d); });
    h[0].insert(h[0].end(), h[1].begin(), h[1].end());
    return h[0];
  }
  int Classify(const std::vector<float>& x, int threads) const {
    std::vector<double> k(svm.num_train(), 0.0);
    ParallelFor(svs.size(), threads, [&](size_t i) {
      k[svs[i]] = std::exp(
          -learn::Chi2Distance(x.data(), train.row(svs[i]).data(), static_cast<int>(x.size())) / a);
    });
    std::vector<double> m(kClasses);
    svm.Margins(k.data(), m.data());
    return static_cast<int>(std::max_element(m.begin(), m.end()) - m.begin());
  }
};

void Chapter3Bench(BenchContext& ctx) {
  const int per_class_train = ctx.quick ? 4 : 12, per_class_test = ctx.quick ? 2 : 6;
  Rng rng(20120);
  std::vector<ImageF> tv, td, sv, sd;
  std::vector<int> ty, sy;
  for (int i = 0; i < per_class_train * kClasses; ++i) {
    tv.emplace_back(), td.emplace_back();
    Scene(i % kClasses, rng, &tv.back(), &td.back());
    ty.push_back(i % kClasses);
  }
  for (int i = 0; i < per_class_test * kClasses; ++i) {
    sv.emplace_back(), sd.emplace_back();
    Scene(i % kClasses, rng, &sv.back(), &sd.back());
    sy.push_back(i % kClasses);
  }

  // ---- train ours (offline; not timed per frame) ----
  Ours ours;
  ours.dsift.step = 8;
  ours.dsift.bin_size = 8;
  Timer t;
  for (int b = 0; b < 2; ++b) {
    std::vector<image::DenseSift> ds(tv.size());
    ParallelFor(tv.size(), ctx.threads, [&](size_t i) {
      ds[i] = image::ComputeDenseSift(b == 0 ? tv[i] : td[i], ours.dsift);
    });
    std::vector<const learn::FeatureMatrix*> p;
    for (const auto& d : ds) p.push_back(&d.descriptors);
    image::DictionaryOptions dopt;
    dopt.size = 100;
    dopt.samples = 20000;
    dopt.seed = 7 + b;
    dopt.threads = ctx.threads;
    ours.branch[b].dict = image::BuildDictionary(p, dopt);
  }
  ours.train.resize(static_cast<Eigen::Index>(tv.size()), 800);
  for (size_t i = 0; i < tv.size(); ++i) {
    const std::vector<float> x = ours.Descriptor(tv[i], td[i], ctx.threads);
    ours.train.row(static_cast<Eigen::Index>(i)) =
        Eigen::Map<const Eigen::RowVectorXf>(x.data(), 800);
  }
  const learn::Matrix dist = learn::Chi2DistanceMatrix(ours.train, ctx.threads);
  ours.a = learn::MeanPairDistance(dist);
  learn::SvmOptions so;
  so.threads = ctx.threads;
  ours.svm = learn::OneVsAllSvm::Train(learn::ExpChi2Kernel(dist, ours.a), ty, kClasses, so);
  ours.svs = ours.svm.SupportVectors();
  ctx.Report("ours_train_total", t.Seconds(), "s");

  // ---- per frame, 1 and 2 threads ----
  auto run_ours = [&](int threads, int* correct) {
    *correct = 0;
    Timer tt;
    for (size_t i = 0; i < sv.size(); ++i)
      *correct += ours.Classify(ours.Descriptor(sv[i], sd[i], threads), threads) == sy[i];
    return tt.Millis() / static_cast<double>(sv.size());
  };
  int ok1 = 0, ok2 = 0;
  const double cpu0 = ThreadCpuMs();
  const double ms1 = run_ours(1, &ok1);
  const double cpu1 = (ThreadCpuMs() - cpu0) / static_cast<double>(sv.size());
  const double ms2 = run_ours(2, &ok2);
  HRIBENCH_CHECK(ok1 == ok2);  // threads never change the result

  // ---- per phase (Table 3.1), one thread, thread CPU time ----
  {
    const int reps = ctx.quick ? 3 : 10;
    image::DenseSift ds;
    double p0 = ThreadCpuMs();
    for (int r = 0; r < reps; ++r) ds = image::ComputeDenseSift(sv[r % sv.size()], ours.dsift);
    ctx.Report("phase_dense_sift_640x480", (ThreadCpuMs() - p0) / reps, "ms");
    for (int dsize : {20, 50, 100}) {
      image::Dictionary d;
      d.words = ours.branch[0].dict.words.topRows(dsize);
      p0 = ThreadCpuMs();
      for (int r = 0; r < reps; ++r) (void)d.Assign(ds.descriptors);
      ctx.Report("phase_map_to_words_D" + std::to_string(dsize), (ThreadCpuMs() - p0) / reps, "ms");
    }
    const std::vector<int> w = ours.branch[0].dict.Assign(ds.descriptors);
    p0 = ThreadCpuMs();
    for (int r = 0; r < reps * 10; ++r)
      (void)image::PyramidHistogram(w, ds.x, ds.y, ds.width, ds.height, 100, ours.pyr);
    ctx.Report("phase_histogram_L2Y", (ThreadCpuMs() - p0) / (reps * 10), "ms");
    const std::vector<float> x = ours.Descriptor(sv[0], sd[0], 1);
    p0 = ThreadCpuMs();
    for (int r = 0; r < reps * 10; ++r) (void)ours.Classify(x, 1);
    ctx.Report("phase_classify_9_classes_x800", (ThreadCpuMs() - p0) / (reps * 10), "ms");
    // PCA projection of the 11,220-value concatenation to k = 800 (the thesis's largest PCA).
    learn::FeatureMatrix big = learn::FeatureMatrix::Random(801, 11220).cwiseAbs();
    learn::PcaOptions po;
    po.components = 800;
    const learn::Pca pca = learn::Pca::Fit(big, po);
    p0 = ThreadCpuMs();
    for (int r = 0; r < reps; ++r) (void)pca.Transform(big.topRows(1));
    ctx.Report("phase_pca_project_11220_to_800", (ThreadCpuMs() - p0) / reps, "ms");
  }

  // ---- OpenCV pipeline ----
  image::OpencvBowOptions oo;
  oo.seed = 7;
  image::OpencvBowPipeline cvp(oo);
  std::vector<const ImageF*> pv, pd;
  for (size_t i = 0; i < tv.size(); ++i) pv.push_back(&tv[i]), pd.push_back(&td[i]);
  t.Restart();
  cvp.Train(pv, pd, ty);
  ctx.Report("opencv_train_total", t.Seconds(), "s");
  int okcv = 0;
  t.Restart();
  const double cvcpu0 = ThreadCpuMs();
  for (size_t i = 0; i < sv.size(); ++i) okcv += cvp.Predict(sv[i], sd[i]) == sy[i];
  const double mscv = t.Millis() / static_cast<double>(sv.size());
  const double cvcpu = (ThreadCpuMs() - cvcpu0) / static_cast<double>(sv.size());

  const double n = static_cast<double>(sv.size());
  ctx.Report("test_frames", n, "frames");
  ctx.Report("support_vectors_union", static_cast<double>(ours.svs.size()), "SVs");
  ctx.Report("ours_frame_1_thread", ms1, "ms");
  ctx.Report("ours_frame_2_threads", ms2, "ms");
  ctx.Report("opencv_frame_1_thread", mscv, "ms");
  ctx.Report("ours_frame_1_thread_cpu", cpu1, "ms");
  ctx.Report("opencv_frame_1_thread_cpu", cvcpu, "ms");
  ctx.Report("speedup_vs_opencv_1_thread", mscv / ms1, "x");
  ctx.Report("speedup_vs_opencv_1_thread_cpu", cvcpu / cpu1, "x");
  ctx.Report("ours_accuracy", 100.0 * ok1 / n, "%");
  ctx.Report("opencv_accuracy", 100.0 * okcv / n, "%");
  ctx.Report("target_frame_ratio", ms1 / 50.0, "x of 50 ms budget");
}

// `hribench bench chi2`: the chi2 distance matrix (the chapter3 "ch3_dist" stage: 7,112 x 13,580
// pairs per descriptor in the full profile) against the per-pair scalar loop it replaced, one
// thread, on histograms with empty bins; the results must be bit-identical.
void Chi2Bench(BenchContext& ctx) {
  Rng rng(3);
  ctx.Report("avx2_path", learn::Chi2UsesAvx2() ? 1.0 : 0.0, "bool");
  for (int dim : {80, 800}) {
    learn::FeatureMatrix x(400, dim), y(1200, dim);
    for (auto* m : {&x, &y})
      for (Eigen::Index i = 0; i < m->rows(); ++i) {
        for (int k = 0; k < dim; ++k)
          (*m)(i, k) = rng.Uniform() < 0.4 ? 0.f : static_cast<float>(rng.Uniform());
        m->row(i) /= m->row(i).sum();
      }
    Timer t;
    const learn::Matrix d = learn::Chi2DistanceMatrix(x, y, 1);
    const double ms_lib = t.Millis();
    t.Restart();
    learn::Matrix ref(x.rows(), y.rows());
    for (Eigen::Index i = 0; i < x.rows(); ++i)
      for (Eigen::Index j = 0; j < y.rows(); ++j)
        ref(i, j) = learn::Chi2Distance(x.row(i).data(), y.row(j).data(), dim);
    const double ms_ref = t.Millis();
    HRIBENCH_CHECK_MSG(d == ref, "chi2 matrix differs from the scalar loop at dim ", dim);
    const double pairs = static_cast<double>(x.rows() * y.rows());
    const std::string tag = "dim" + std::to_string(dim);
    ctx.Report("matrix_ns_per_pair_" + tag, 1e6 * ms_lib / pairs, "ns");
    ctx.Report("scalar_loop_ns_per_pair_" + tag, 1e6 * ms_ref / pairs, "ns");
    ctx.Report("speedup_" + tag, ms_ref / ms_lib, "x");
  }
}

// `hribench bench svm`: the one-vs-all libsvm training of a Chapter 3 full-profile CV fold (9
// classes, n = 6,400 training frames on a precomputed exp-chi2 kernel; --quick: n = 1,600) with
// libsvm's default 100 MB kernel cache and with the cache the harness now gives it (room for the
// whole Q matrix, SvmOptions::cache_mb = 0). Both must give bit-identical models (support
// vectors, coefficients, rho); the bench fails otherwise. The histograms are class prototypes on a
// shared background plus noise, so the classes overlap and most frames are support vectors.
void SvmBench(BenchContext& ctx) {
  const int n = ctx.quick ? 1600 : 6400, bins = 300;
  Rng rng(19);
  std::vector<int> y(n);
  for (int i = 0; i < n; ++i) y[i] = static_cast<int>(rng.UniformInt(0, kClasses - 1));
  learn::FeatureMatrix proto(kClasses + 1, bins), x(n, bins);
  for (Eigen::Index i = 0; i < proto.size(); ++i)
    proto.data()[i] = rng.Uniform() < 0.6 ? 0.f : static_cast<float>(rng.Uniform());
  for (int i = 0; i < n; ++i) {
    for (int b = 0; b < bins; ++b)
      x(i, b) = 0.85f * proto(kClasses, b) + 0.15f * proto(y[i], b) +
                static_cast<float>(0.5 * rng.Uniform());
    x.row(i) /= x.row(i).sum();
  }
  learn::Matrix k = learn::Chi2DistanceMatrix(x, std::max(1, ctx.threads));
  learn::ExpChi2KernelInPlace(&k, learn::MeanPairDistance(k));
  std::vector<double> secs;
  std::string reference;
  for (const double cache_mb : {100.0, 0.0}) {
    learn::SvmOptions o;
    o.threads = std::max(1, ctx.threads);
    o.cache_mb = cache_mb;
    Timer t;
    const learn::OneVsAllSvm m = learn::OneVsAllSvm::Train(k, y, kClasses, o);
    secs.push_back(t.Seconds());
    ctx.Report(cache_mb > 0 ? "train_cache_100mb" : "train_cache_whole_q", secs.back(), "s");
    if (reference.empty()) {
      reference = m.Serialize();
      ctx.Report("support_vectors_union", static_cast<double>(m.SupportVectors().size()),
                 "of " + std::to_string(n));
    } else {
      HRIBENCH_CHECK_MSG(m.Serialize() == reference,
                         "svm bench: the whole-Q cache trained a different model");
    }
  }
  ctx.Report("speedup_whole_q_cache", secs[0] / secs[1], "x");
  ctx.Report("whole_q_cache", n * static_cast<double>(n) * sizeof(float) / 1048576.0, "MB");
}

// `hribench bench pca`: PCA of the 11,220-value concatenation to k = 800 on n = 3,200 samples (half
// a full-profile training fold), full Gram eigendecomposition vs block subspace iteration, in one
// run; reports the captured variance (the data are 9 prototypes + isotropic noise: beyond the
// 9-dimensional signal the spectrum is a flat plateau, where individual components are not
// defined, so spans are compared on the signal only).
void PcaBench(BenchContext& ctx) {
  Rng rng(4);
  const int n = 3200, d = 11220, k = 800;
  // Rows: sparse histogram-like vectors around 9 class prototypes (low-rank structure + noise).
  learn::FeatureMatrix proto(9, d), x(n, d);
  for (Eigen::Index i = 0; i < proto.size(); ++i)
    proto.data()[i] = rng.Uniform() < 0.7 ? 0.f : static_cast<float>(rng.Uniform());
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j)
      x(i, j) = std::max(0.f, proto(i % 9, j) + static_cast<float>(rng.Normal(0, 0.05)));
  learn::PcaOptions o;
  o.components = k;
  o.solver = learn::PcaOptions::Solver::kExact;
  Timer t;
  const learn::Pca ex = learn::Pca::Fit(x, o);
  const double s_exact = t.Seconds();
  o.solver = learn::PcaOptions::Solver::kIterative;  // kAuto would pick exact at n = 3,200
  t.Restart();
  const learn::Pca it = learn::Pca::Fit(x, o);
  const double s_iter = t.Seconds();
  const Eigen::MatrixXd a = ex.components().leftCols(8), b = it.components().leftCols(8);
  ctx.Report("exact_fit", s_exact, "s");
  ctx.Report("iterative_fit", s_iter, "s");
  ctx.Report("speedup", s_exact / s_iter, "x");
  ctx.Report("signal_span_projector_difference", (a * a.transpose() - b * b.transpose()).norm(),
             "");
  ctx.Report("captured_variance_ratio_k800", it.variances().sum() / ex.variances().sum(), "");
}

HRIBENCH_REGISTER(RegisterBench(
    {"pca",
     "PCA 11,220 -> 800 dimensions on 3,200 samples: full Gram eigendecomposition vs block "
     "subspace iteration",
     PcaBench}));

HRIBENCH_REGISTER(RegisterBench(
    {"svm",
     "one-vs-all libsvm on a 9-class exp-chi2 kernel (n = 6,400, a full-profile CV fold): 100 MB "
     "vs whole-Q kernel cache; models bit-identical",
     SvmBench}));

HRIBENCH_REGISTER(RegisterBench(
    {"chi2",
     "chi2 distance matrix (AVX2 lanes) vs the per-pair scalar loop, one thread, bit-identical",
     Chi2Bench}));

HRIBENCH_REGISTER(RegisterBench(
    {"chapter3",
     "per-frame generate+classify of the |x|=800 DLC descriptor (Table 3.2) at 1 and 2 threads, "
     "per-phase times (Table 3.1), vs cv::SIFT + BOWImgDescriptorExtractor + cv::ml::SVM",
     Chapter3Bench}));

}  // namespace
}  // namespace hribench::exp
