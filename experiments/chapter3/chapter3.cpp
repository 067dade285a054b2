// Experiment "chapter3": thesis section 3.1 on RobotVision@ImageCLEF-2012-layout data (synthetic by
// default, the real dataset when dataset.root points at it).
//
// One job runs the whole section for one setting of the SIFT/dictionary/SVM parameters:
//  1. dense SIFT of every visual and depth frame (core/image/dsift.h) -> visual words for each
//     dictionary |D| (k-means on descriptors sampled from the training frames); stages "ch3_dict"
//     (one per |D| and image type) and "ch3_words" (per frame and image type) are cached;
//  2. the 21 spatial-pyramid descriptors per image type (|D| x L x S, only level-L grids, Eq. 3.3);
//  3. chi2 distance matrices per descriptor (stage "ch3_dist": training x training and
//     test x training, float), exp-chi2 kernel with A = mean training chi2. Streamed: one
//     descriptor's matrices at a time (steps 4 and 6 read them from the stage), so memory does not
//     grow with the 42 descriptors (full profile: 368 MiB each as float);
//  4. 10-fold block cross-validation over training1-3 (same folds for all descriptors): Table 3.3;
//  5. selection rule (Eq. 3.4, Algorithm 1 in the prose's reading): Table 3.4;
//  6. every pair of selected descriptors, same source and across sources, DLC (summed chi2 =
//     chi2 of the concatenation, one SVM) and CLC (sum of the parents' one-vs-all margins), trained
//     on training1-3 and tested on test1 and test2: Tables 3.5, 3.6, 3.7, 3.8;
//  7. PCA of the 42 descriptors concatenated, k in params.pca.dims, fitted on training data; PCA
//     features can be negative, so they are classified with the Gaussian kernel
//     exp(-||x-y||^2 / A) (A = mean training squared distance) instead of exp-chi2: Figs. 3.5, 3.6;
//  8. ImageCLEF score on test1 (all frames classified, and with a margin threshold): Fig. 3.8;
//  9. per-frame phase times and the |x| = 800 DLC frame time on this machine: Tables 3.1, 3.2.
// Every SVM evaluation is a stage too ("ch3_single" per descriptor: fold accuracies, test margins
// and model; "ch3_dlc" per pair; "ch3_pca_fold" per fold and "ch3_pca_test"), so a killed run
// resumes after the last finished evaluation; the job log (flushed per line, with elapsed seconds)
// shows "descriptor i/42", "combination i/N" and "PCA fold i/10" as they finish.
// The thesis used online independent SVMs; libsvm's C-SVC is the default classifier and
// params.classifier = oisvm selects core/learn/oisvm.h (issue 6).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <tuple>

#include "core/eval/accuracy.h"
#include "core/eval/folds.h"
#include "core/eval/imageclef_score.h"
#include "core/eval/selection.h"
#include "core/image/dictionary.h"
#include "core/image/dsift.h"
#include "core/image/imageclef.h"
#include "core/image/pyramid.h"
#include "core/learn/chi2.h"
#include "core/learn/combination.h"
#include "core/learn/oisvm.h"
#include "core/learn/pca.h"
#include "core/learn/serialize.h"
#include "core/learn/svm.h"
#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"
#include "core/util/timer.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/outputs.h"
#include "experiments/chapter3/figures.h"
#include "experiments/chapter3/select_command.h"

namespace hribench::exp {
namespace {

using learn::FeatureMatrix;
using learn::Matrix;
using nlohmann::json;

constexpr const char* kTypes[2] = {"visual", "depth"};

struct FrameRef {
  std::string seq;
  int seq_index = 0;  // index of the sequence in the training or test list
  int category = 0;
  std::string path[2];  // visual, depth image
};

// Descriptor identity: image type, |D|, L, S.
struct DescSpec {
  int type = 0;
  int dict = 0;
  image::PyramidOptions pyr;
  int size() const { return image::PyramidSize(dict, pyr); }
  std::string Name() const {
    return StrCat(kTypes[type], " |D|=", dict, " L=", pyr.level, " S=",
                  pyr.level == 0 ? std::string("none") : image::DivisionToString(pyr.division));
  }
  std::string Division() const {
    return pyr.level == 0 ? "none" : image::DivisionToString(pyr.division);
  }
};

// Words of one frame for each dictionary + keypoint positions, packed for the stage cache.
struct FrameWords {
  int width = 0, height = 0;
  std::vector<float> x, y;
  std::vector<std::vector<int>> words;  // per dictionary
};
std::string PackWords(const FrameWords& f) {
  FeatureMatrix m(static_cast<Eigen::Index>(f.x.size()), 2 + f.words.size());
  for (size_t i = 0; i < f.x.size(); ++i) {
    m(i, 0) = f.x[i];
    m(i, 1) = f.y[i];
    for (size_t d = 0; d < f.words.size(); ++d) m(i, 2 + d) = static_cast<float>(f.words[d][i]);
  }
  return StrCat(f.width, " ", f.height, "\n") + learn::SerializeMatrix(m);
}
FrameWords UnpackWords(const std::string& s) {
  FrameWords f;
  const size_t nl = s.find('\n');
  if (nl == std::string::npos) throw Error("ch3_words artifact: malformed");
  if (std::sscanf(s.c_str(), "%d %d", &f.width, &f.height) != 2)
    throw Error("ch3_words artifact: bad header");
  const FeatureMatrix m = learn::DeserializeFeatureMatrix(s.substr(nl + 1));
  f.x.resize(m.rows());
  f.y.resize(m.rows());
  f.words.assign(m.cols() - 2, std::vector<int>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    f.x[i] = m(i, 0);
    f.y[i] = m(i, 1);
    for (Eigen::Index d = 0; d + 2 < m.cols(); ++d) f.words[d][i] = static_cast<int>(m(i, 2 + d));
  }
  return f;
}

// Float storage for distance matrices (halves the cache; chi2 sums need no more precision here).
std::string PackDist(const Matrix& a, const Matrix& b) {
  const FeatureMatrix fa = a.cast<float>(), fb = b.cast<float>();
  const std::string sa = learn::SerializeMatrix(fa);
  return std::to_string(sa.size()) + "\n" + sa + learn::SerializeMatrix(fb);
}
// The two matrices of a "ch3_dist" artifact, kept in float as stored: the pipeline holds one
// descriptor's matrices at a time (the full profile has 7,112 x 13,580 per descriptor: 386 MB as
// float, twice that as double) and converts to double only where it trains.
struct DistPair {
  FeatureMatrix train;  // training x training
  FeatureMatrix test;   // (all tests) x training
  size_t bytes() const { return sizeof(float) * static_cast<size_t>(train.size() + test.size()); }
};
DistPair UnpackDist(const std::string& s) {
  const size_t nl = s.find('\n');
  const size_t n = std::stoull(s.substr(0, nl));
  DistPair d;
  d.train = learn::DeserializeFeatureMatrix(s.data() + nl + 1, n);
  d.test = learn::DeserializeFeatureMatrix(s.data() + nl + 1 + n, s.size() - nl - 1 - n);
  return d;
}

struct Evaluation {
  double accuracy = 0;  // percent
  Matrix margins;       // test x classes
  std::vector<int> predicted;
};

// Which classifier the job trains (params.classifier): libsvm's C-SVC or the OISVM.
struct ClassifierOptions {
  bool oisvm = false;
  learn::SvmOptions svm;
  learn::OisvmOptions oisvm_options;
};

// A trained model with its kernel normaliser (also used for the per-frame timings of Tables 3.1,
// 3.2).
struct TrainedModel {
  bool is_oisvm = false;
  learn::OneVsAllSvm svm;
  learn::OneVsAllOisvm oisvm;
  double a = 1.0;  // K = exp(-chi2 / a)
  static TrainedModel Train(const Matrix& k_train, const std::vector<int>& y, int classes,
                            const ClassifierOptions& co, double a) {
    TrainedModel m;
    m.is_oisvm = co.oisvm;
    m.a = a;
    if (co.oisvm)
      m.oisvm = learn::OneVsAllOisvm::Train(k_train, y, classes, co.oisvm_options);
    else
      m.svm = learn::OneVsAllSvm::Train(k_train, y, classes, co.svm);
    return m;
  }
  Matrix Margins(const Matrix& k_test) const {
    return is_oisvm ? oisvm.Margins(k_test) : svm.Margins(k_test);
  }
  void Margins(const double* k_row, double* margins) const {
    if (is_oisvm)
      oisvm.Margins(k_row, margins);
    else
      svm.Margins(k_row, margins);
  }
  // Training samples a test sample is compared with: support vectors (union) or the basis.
  std::vector<int> Vectors() const {
    if (!is_oisvm) return svm.SupportVectors();
    std::vector<int> b = oisvm.basis();
    std::sort(b.begin(), b.end());
    return b;
  }
};

// Trains on the training block of a distance matrix and evaluates on the test rows. Takes the
// matrices by value and turns them into kernels in place (callers move them in).
Evaluation TrainTest(Matrix d_train, Matrix d_test, const std::vector<int>& y_train,
                     const std::vector<int>& y_test, int classes, const ClassifierOptions& so) {
  const double a = learn::MeanPairDistance(d_train);
  const double aa = a > 0 ? a : 1.0;
  learn::ExpChi2KernelInPlace(&d_train, aa);
  const TrainedModel svm = TrainedModel::Train(d_train, y_train, classes, so, aa);
  d_train = Matrix();
  learn::ExpChi2KernelInPlace(&d_test, aa);
  Evaluation e;
  e.margins = svm.Margins(d_test);
  e.predicted = learn::ArgMaxRows(e.margins);
  e.accuracy = 100.0 * eval::Accuracy(e.predicted, y_test);
  return e;
}

// Trains once and evaluates on the test sequences, whose rows are stacked in order in d_test.
// `model`, when given, receives the trained classifier.
std::vector<Evaluation> TrainTestBlocks(Matrix d_train, Matrix d_test,
                                        const std::vector<int>& y_train,
                                        const std::vector<std::vector<int>>& y_tests, int classes,
                                        const ClassifierOptions& so,
                                        TrainedModel* model = nullptr) {
  const double a = learn::MeanPairDistance(d_train);
  const double aa = a > 0 ? a : 1.0;
  learn::ExpChi2KernelInPlace(&d_train, aa);
  const TrainedModel svm = TrainedModel::Train(d_train, y_train, classes, so, aa);
  if (model) *model = svm;
  d_train = Matrix();
  learn::ExpChi2KernelInPlace(&d_test, aa);
  const Matrix m = svm.Margins(d_test);
  std::vector<Evaluation> out;
  Eigen::Index off = 0;
  for (const auto& y : y_tests) {
    Evaluation e;
    e.margins = m.middleRows(off, static_cast<Eigen::Index>(y.size()));
    off += static_cast<Eigen::Index>(y.size());
    e.predicted = learn::ArgMaxRows(e.margins);
    e.accuracy = 100.0 * eval::Accuracy(e.predicted, y);
    out.push_back(std::move(e));
  }
  HRIBENCH_CHECK(off == d_test.rows());
  return out;
}

// Evaluations and models packed for the stage cache (stages "ch3_single", "ch3_dlc", "ch3_pca"),
// so a killed run resumes after the last finished descriptor, pair or PCA fold instead of
// retraining every SVM. Margins are stored as double, bit for bit; predictions and accuracies
// are recomputed from them on load, so a reused stage gives exactly the tables of a fresh one.
std::string PackModel(const TrainedModel& m) {
  Matrix head(1, 2);
  head << (m.is_oisvm ? 1.0 : 0.0), m.a;
  return learn::PackParts(
      {learn::SerializeMatrix(head), m.is_oisvm ? m.oisvm.Serialize() : m.svm.Serialize()});
}
TrainedModel UnpackModel(const std::string& bytes) {
  const auto parts = learn::UnpackParts(bytes, "chapter3 model", 2);
  const Matrix head = learn::DeserializeMatrix(parts[0]);
  if (head.rows() != 1 || head.cols() != 2) throw Error("chapter3 model: bad header");
  TrainedModel m;
  m.is_oisvm = head(0, 0) != 0.0;
  m.a = head(0, 1);
  if (m.is_oisvm)
    m.oisvm = learn::OneVsAllOisvm::Deserialize(parts[1]);
  else
    m.svm = learn::OneVsAllSvm::Deserialize(parts[1]);
  return m;
}
// Parts: the per-test margins, then `extra`.
std::string PackEvaluations(const std::vector<Evaluation>& evals,
                            const std::vector<std::string>& extra) {
  std::vector<std::string> parts;
  for (const auto& e : evals) parts.push_back(learn::SerializeMatrix(e.margins));
  parts.insert(parts.end(), extra.begin(), extra.end());
  return learn::PackParts(parts);
}
// Inverse of PackEvaluations for the test label lists `y_tests`; `extra` receives the rest.
std::vector<Evaluation> UnpackEvaluations(const std::string& bytes,
                                          const std::vector<std::vector<int>>& y_tests,
                                          size_t num_extra, std::vector<std::string>* extra) {
  auto parts = learn::UnpackParts(bytes, "chapter3 evaluation", y_tests.size() + num_extra);
  std::vector<Evaluation> out;
  for (size_t t = 0; t < y_tests.size(); ++t) {
    Evaluation e;
    e.margins = learn::DeserializeMatrix(parts[t]);
    if (e.margins.rows() != static_cast<Eigen::Index>(y_tests[t].size()))
      throw Error("chapter3 evaluation: margins do not match the test sequence");
    e.predicted = learn::ArgMaxRows(e.margins);
    e.accuracy = 100.0 * eval::Accuracy(e.predicted, y_tests[t]);
    out.push_back(std::move(e));
  }
  if (extra) extra->assign(parts.begin() + y_tests.size(), parts.end());
  return out;
}
std::string PackDoubles(const std::vector<double>& v) {
  Matrix m(1, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) m(0, static_cast<Eigen::Index>(i)) = v[i];
  return learn::SerializeMatrix(m);
}
std::vector<double> UnpackDoubles(const std::string& bytes, size_t expected) {
  const Matrix m = learn::DeserializeMatrix(bytes);
  if (m.rows() != 1 || m.cols() != static_cast<Eigen::Index>(expected))
    throw Error(StrCat("chapter3: expected ", expected, " values in a cached vector"));
  return std::vector<double>(m.data(), m.data() + m.size());
}

// Rows/columns of a float distance matrix, as double (learn::Slice on the float original: the
// values are the same, without a double copy of the whole matrix).
Matrix SliceAsDouble(const FeatureMatrix& m, const std::vector<int>& rows,
                     const std::vector<int>& cols) {
  Matrix out(rows.size(), cols.size());
  for (size_t j = 0; j < cols.size(); ++j)
    for (size_t i = 0; i < rows.size(); ++i) out(i, j) = m(rows[i], cols[j]);
  return out;
}

// Accuracy of each fold of the block cross-validation on one training distance matrix.
std::vector<double> CrossValidate(const FeatureMatrix& d, const std::vector<int>& y,
                                  const std::vector<int>& folds, int num_folds, int classes,
                                  const ClassifierOptions& so, int threads) {
  std::vector<double> acc(num_folds, 0.0);
  ParallelFor(static_cast<size_t>(num_folds), threads, [&](size_t f) {
    const std::vector<int> tr = eval::FoldTrain(folds, static_cast<int>(f));
    const std::vector<int> te = eval::FoldTest(folds, static_cast<int>(f));
    std::vector<int> ytr, yte;
    for (int i : tr) ytr.push_back(y[i]);
    for (int i : te) yte.push_back(y[i]);
    ClassifierOptions one = so;
    one.svm.threads = 1;
    acc[f] = TrainTest(SliceAsDouble(d, tr, tr), SliceAsDouble(d, te, tr), ytr, yte, classes, one)
                 .accuracy;
  });
  return acc;
}

Matrix SquaredEuclidean(const FeatureMatrix& x, const FeatureMatrix& y) {
  const Eigen::MatrixXd a = x.cast<double>(), b = y.cast<double>();
  Matrix d = (-2.0 * a * b.transpose()).colwise() + a.rowwise().squaredNorm();
  d.rowwise() += b.rowwise().squaredNorm().transpose();
  return d.cwiseMax(0.0);
}

// Machine label of the timing tables (Tables 3.1, 3.2): CPU model and logical cores.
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
};

class Chapter3Experiment : public Experiment {
 public:
  std::string name() const override { return "chapter3"; }
  std::string description() const override {
    return "Thesis 3.1: spatial-pyramid descriptors, 10-fold block CV, selection, DLC/CLC, PCA, "
           "ImageCLEF score (Tables 3.3-3.8)";
  }
  std::vector<ParamSpec> params() const override {
    using L = Value::List;
    return {
        {"dataset.root",
         ParamType::kString,
         Value("data/imageclef2012-synth"),
         {},
         {},
         {},
         "ImageCLEF 2012 layout root (hribench data rooms, or the real dataset)",
         /*is_path=*/true},
        {"dataset.training",
         ParamType::kStringList,
         Value(L{"training1", "training2", "training3"}),
         {},
         {},
         {},
         "training sequences (merged, thesis 3.1.4.2)"},
        {"dataset.tests",
         ParamType::kStringList,
         Value(L{"test1", "test2"}),
         {},
         {},
         {},
         "test sequences (Tables 3.5, 3.6)"},
        {"dataset.max_frames",
         ParamType::kInt,
         Value(0),
         0,
         {},
         {},
         "use at most this many frames per sequence, evenly spaced (0 = all)"},
        {"params.depth_source",
         ParamType::kEnum,
         Value("coded"),
         {},
         {},
         {"coded", "raw"},
         "coded: SIFT on the colour-coded depth image as the thesis (grey of the PNG); raw: 16-bit "
         "mm / 10 m"},
        {"params.dsift.backend",
         ParamType::kEnum,
         Value("vlfeat"),
         {},
         {},
         {"vlfeat", "opencv"},
         "dense SIFT backend"},
        {"params.dsift.step", ParamType::kInt, Value(8), 1, 64, {}, "grid step, pixels"},
        {"params.dsift.bin_size", ParamType::kInt, Value(8), 1, 64, {}, "SIFT bin width, pixels"},
        {"params.dictionary.sizes",
         ParamType::kIntList,
         Value(L{20, 50, 100}),
         2,
         10000,
         {},
         "|D| (thesis 3.1.4.1)"},
        {"params.dictionary.samples",
         ParamType::kInt,
         Value(50000),
         100,
         {},
         {},
         "descriptors sampled from the training frames for k-means"},
        {"params.pyramid.levels",
         ParamType::kIntList,
         Value(L{0, 1, 2}),
         0,
         4,
         {},
         "pyramid levels L"},
        {"params.pyramid.divisions",
         ParamType::kStringList,
         Value(L{"X", "Y", "XY"}),
         {},
         {},
         {"X", "Y", "XY"},
         "divisions S"},
        {"params.classifier",
         ParamType::kEnum,
         Value("libsvm"),
         {},
         {},
         {"libsvm", "oisvm"},
         "libsvm: C-SVC on the precomputed kernel; oisvm: online independent SVM (thesis 3.1, "
         "core/learn/oisvm.h)"},
        {"params.svm.c",
         ParamType::kReal,
         Value(10.0),
         1e-6,
         1e9,
         {},
         "C-SVC cost (also the OISVM's C)"},
        {"params.oisvm.eta",
         ParamType::kReal,
         Value(0.1),
         1e-9,
         1,
         {},
         "OISVM independence threshold (kernel units; larger = smaller basis)"},
        {"params.folds.block_size",
         ParamType::kInt,
         Value(30),
         1,
         {},
         {},
         "consecutive frames per block"},
        {"params.folds.num_folds",
         ParamType::kInt,
         Value(10),
         2,
         100,
         {},
         "cross-validation folds"},
        {"params.selection.intervals",
         ParamType::kRealList,
         Value(L{150.0, 350.0}),
         1,
         {},
         {},
         "interior size-interval boundaries (Sect. 3.1.4.3)"},
        {"params.selection.ratio", ParamType::kReal, Value(0.95), 0.01, 1, {}, "Algorithm 1 ratio"},
        {"params.pca.dims",
         ParamType::kIntList,
         Value(L{20, 50, 100, 200, 400, 800}),
         1,
         100000,
         {},
         "PCA output dimensions (k larger than training frames - 1 is skipped)"},
        {"params.seed",
         ParamType::kInt,
         Value(1),
         0,
         {},
         {},
         "seed of the dictionary sampling, k-means++ and the fold assignment"},
        {"params.score.min_margin",
         ParamType::kReal,
         Value(-0.5),
         {},
         {},
         {},
         "ImageCLEF score: frames whose best margin is below this stay unclassified"},
    };
  }

  json RunJob(JobContext& ctx) const override;
  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override;
};

json Chapter3Experiment::RunJob(JobContext& ctx) const {
  Timer total;
  const int threads = std::max(1, ctx.threads());
  // One seed for dictionaries and folds, independent of the other parameters, so that a sweep over
  // e.g. svm.c reuses every cached stage and sees the same folds.
  const uint64_t seed = static_cast<uint64_t>(ctx.Int("params.seed"));
  const std::string root = ctx.Str("dataset.root");
  const auto edition = imageclef::Edition::k2012;
  const int classes = static_cast<int>(imageclef::Categories(edition).size());
  const int max_frames = static_cast<int>(ctx.Int("dataset.max_frames"));
  const bool raw_depth = ctx.Str("params.depth_source") == "raw";
  imageclef::LayoutPatterns patterns = imageclef::DefaultPatterns(edition);
  // Only the depth images used must exist (the real 2012 release has no raw depth).
  (raw_depth ? patterns.depth : patterns.raw_depth) = "";

  // ---- frames ----
  auto load = [&](const std::vector<std::string>& names) {
    std::vector<FrameRef> out;
    for (size_t s = 0; s < names.size(); ++s) {
      const imageclef::Sequence seq =
          imageclef::LoadSequence(root, names[s], edition, patterns, true);
      const size_t n = seq.frames.size();
      const size_t take = max_frames > 0 ? std::min<size_t>(n, max_frames) : n;
      for (size_t k = 0; k < take; ++k) {
        const auto& f = seq.frames[take == n ? k : k * n / take];
        FrameRef r;
        r.seq = names[s];
        r.seq_index = static_cast<int>(s);
        r.category = f.category;
        // LoadSequence already resolved the paths against the dataset root.
        r.path[0] = f.visual_path;
        r.path[1] = raw_depth ? f.raw_depth_path : f.depth_path;
        if (r.path[1].empty())
          throw Error(
              StrCat(seq.list_path, ": no ", raw_depth ? "raw " : "", "depth image pattern"));
        out.push_back(std::move(r));
      }
    }
    return out;
  };
  const std::vector<FrameRef> train = load(ctx.StrList("dataset.training"));
  const std::vector<std::string> test_names = ctx.StrList("dataset.tests");
  std::vector<std::vector<FrameRef>> tests;
  for (const auto& t : test_names) tests.push_back(load({t}));
  std::vector<const FrameRef*> all;
  for (const auto& f : train) all.push_back(&f);
  for (const auto& t : tests)
    for (const auto& f : t) all.push_back(&f);
  const size_t ntr = train.size();
  ctx.Log(StrCat("chapter3: ", ntr, " training frames, ", all.size() - ntr, " test frames"));

  image::DsiftOptions dso;
  dso.backend = image::DsiftBackendFromString(ctx.Str("params.dsift.backend"));
  dso.step = static_cast<int>(ctx.Int("params.dsift.step"));
  dso.bin_size = static_cast<int>(ctx.Int("params.dsift.bin_size"));
  const ParamMap dsift_params = {{"backend", Value(ctx.Str("params.dsift.backend"))},
                                 {"step", Value(dso.step)},
                                 {"bin_size", Value(dso.bin_size)},
                                 {"magnification", Value(dso.magnification)},
                                 {"depth_source", Value(ctx.Str("params.depth_source"))}};
  std::vector<int> dict_sizes;
  for (int64_t d : ctx.IntList("params.dictionary.sizes"))
    dict_sizes.push_back(static_cast<int>(d));

  // File content hashes identify the frames in stage keys (from the runner's hash cache: a stat
  // per unchanged file, not a read).
  std::vector<std::array<std::string, 2>> file_hash(all.size());
  ParallelFor(all.size(), threads, [&](size_t i) {
    for (int t = 0; t < 2; ++t) file_hash[i][t] = ctx.InputHash(all[i]->path[t]);
  });
  auto read_grey = [&](const FrameRef& f, int t) {
    if (t == 1 && raw_depth) return image::DepthToGrey(imageclef::ReadDepth16(f.path[1]));
    return image::ToGrey(imageclef::ReadRgb(f.path[t]));
  };

  // ---- dictionaries (per image type and |D|), from descriptors sampled on training frames ----
  const int samples = static_cast<int>(ctx.Int("params.dictionary.samples"));
  std::vector<std::vector<image::Dictionary>> dicts(2);
  std::string dict_keys[2];
  Timer phase;
  for (int t = 0; t < 2; ++t) {
    StageSpec base{"ch3_dict_samples", dsift_params, {}, "1"};
    base.params["type"] = Value(kTypes[t]);
    base.params["samples"] = Value(samples);
    base.params["seed"] = Value(static_cast<int64_t>(seed));
    for (size_t i = 0; i < ntr; ++i) base.input_hashes.push_back(file_hash[i][t]);
    const Artifact sample = ctx.Stage(base, [&] {
      const int per = std::max(1, static_cast<int>((samples + ntr - 1) / ntr));
      std::vector<FeatureMatrix> picked(ntr);
      ParallelFor(ntr, threads, [&](size_t i) {
        const image::DenseSift ds = image::ComputeDenseSift(read_grey(train[i], t), dso);
        Rng rng(DeriveSeed(seed, StrCat("dict-sample-", t, "-", i)));
        std::vector<int> idx(ds.size());
        for (size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int>(k);
        rng.Shuffle(idx);
        const int m = std::min<int>(per, static_cast<int>(idx.size()));
        picked[i].resize(m, ds.descriptors.cols());
        for (int k = 0; k < m; ++k) picked[i].row(k) = ds.descriptors.row(idx[k]);
      });
      Eigen::Index rows = 0;
      for (const auto& m : picked) rows += m.rows();
      FeatureMatrix stacked(rows, 128);
      Eigen::Index r = 0;
      for (const auto& m : picked) {
        if (m.rows() == 0) continue;
        stacked.middleRows(r, m.rows()) = m;
        r += m.rows();
      }
      return learn::SerializeMatrix(stacked);
    });
    const FeatureMatrix pool = learn::DeserializeFeatureMatrix(sample.data);
    for (int d : dict_sizes) {
      StageSpec spec{"ch3_dict", {{"size", Value(d)}}, {sample.content_hash}, "1"};
      const Artifact a = ctx.Stage(spec, [&] {
        image::DictionaryOptions o;
        o.size = d;
        o.samples = static_cast<int>(pool.rows());
        o.seed = DeriveSeed(seed, StrCat("dict-", t, "-", d));
        o.threads = threads;
        return image::BuildDictionary({&pool}, o).Serialize();
      });
      dicts[t].push_back(image::Dictionary::Deserialize(a.data));
      dict_keys[t] += a.content_hash;
    }
  }
  const double t_dict = phase.Seconds();

  // ---- the descriptors ----
  std::vector<DescSpec> specs;
  const auto levels = ctx.IntList("params.pyramid.levels");
  const auto divisions = ctx.StrList("params.pyramid.divisions");
  for (int t = 0; t < 2; ++t)
    for (size_t di = 0; di < dict_sizes.size(); ++di)
      for (int64_t l : levels) {
        for (const auto& s : divisions) {
          DescSpec d;
          d.type = t;
          d.dict = dict_sizes[di];
          d.pyr.level = static_cast<int>(l);
          d.pyr.division = image::DivisionFromString(s);
          specs.push_back(d);
          if (l == 0) break;  // level 0 once per |D|
        }
      }
  auto dict_index = [&](int d) {
    return static_cast<int>(std::find(dict_sizes.begin(), dict_sizes.end(), d) -
                            dict_sizes.begin());
  };
  // All descriptors of all frames, concatenated in spec order (rows: training frames, then the
  // test frames in order): 11,220 floats per frame at full size. Descriptor s is the column block
  // [col_off[s], col_off[s] + size). This is also the PCA input.
  std::vector<Eigen::Index> col_off(specs.size() + 1, 0);
  for (size_t s = 0; s < specs.size(); ++s) col_off[s + 1] = col_off[s] + specs[s].size();
  FeatureMatrix cat(static_cast<Eigen::Index>(all.size()), col_off.back());

  // ---- words per frame and image type -> every histogram of the frame ----
  // The words are turned into histograms right away and dropped: holding them for all frames
  // (~90 KB per frame and image type) would cost more than the histograms.
  phase.Restart();
  ParallelFor(all.size(), threads, [&](size_t i) {
    for (int t = 0; t < 2; ++t) {
      StageSpec spec{"ch3_words", dsift_params, {file_hash[i][t], Sha256Hex(dict_keys[t])}, "1"};
      spec.params["type"] = Value(kTypes[t]);
      const Artifact a = ctx.Stage(spec, [&] {
        const image::DenseSift ds = image::ComputeDenseSift(read_grey(*all[i], t), dso);
        FrameWords fw;
        fw.width = ds.width;
        fw.height = ds.height;
        fw.x = ds.x;
        fw.y = ds.y;
        for (const auto& d : dicts[t]) fw.words.push_back(d.Assign(ds.descriptors));
        return PackWords(fw);
      });
      const FrameWords fw = UnpackWords(a.data);
      for (size_t s = 0; s < specs.size(); ++s) {
        const DescSpec& d = specs[s];
        if (d.type != t) continue;
        const std::vector<float> v = image::PyramidHistogram(
            fw.words[dict_index(d.dict)], fw.x, fw.y, fw.width, fw.height, d.dict, d.pyr);
        HRIBENCH_CHECK(static_cast<Eigen::Index>(v.size()) == d.size());
        std::memcpy(cat.row(static_cast<Eigen::Index>(i)).data() + col_off[s], v.data(),
                    sizeof(float) * v.size());
      }
    }
  });
  const double t_words = phase.Seconds();

  std::vector<int> y_train, y_all;
  std::vector<int> seq_ids;
  for (const auto* f : all) y_all.push_back(f->category);
  for (const auto& f : train) y_train.push_back(f.category), seq_ids.push_back(f.seq_index);
  eval::BlockFoldOptions fo;
  fo.block_size = static_cast<int>(ctx.Int("params.folds.block_size"));
  fo.num_folds = static_cast<int>(ctx.Int("params.folds.num_folds"));
  fo.seed = DeriveSeed(seed, "folds");
  const std::vector<int> folds = eval::BlockFolds(ntr, fo, seq_ids);
  ClassifierOptions so;
  so.oisvm = ctx.Str("params.classifier") == "oisvm";
  so.svm.c = ctx.Real("params.svm.c");
  so.svm.threads = threads;
  so.oisvm_options.c = so.svm.c;
  so.oisvm_options.eta = ctx.Real("params.oisvm.eta");
  std::vector<std::vector<int>> test_rows(tests.size());
  std::vector<std::vector<int>> y_test(tests.size());
  {
    size_t off = ntr;
    for (size_t t = 0; t < tests.size(); ++t) {
      for (size_t k = 0; k < tests[t].size(); ++k) {
        test_rows[t].push_back(static_cast<int>(off + k));
        y_test[t].push_back(tests[t][k].category);
      }
      off += tests[t].size();
    }
  }
  std::vector<int> test_all;
  for (const auto& r : test_rows) test_all.insert(test_all.end(), r.begin(), r.end());
  // The test rows of `cat` are exactly the rows after the training ones, in order.
  for (size_t i = 0; i < test_all.size(); ++i)
    HRIBENCH_CHECK(test_all[i] == static_cast<int>(ntr + i));

  // Distances of one descriptor: training x training and (all tests) x training, stage "ch3_dist".
  // The pipeline streams them: each descriptor's matrices are computed (or read), used for its
  // evaluation and dropped; the combinations read the selected ones again from the stage cache.
  // Peak memory is then a few descriptors' matrices, not all 42 (issue 6: ~32 GB as double for
  // the full profile).
  size_t dist_bytes = 0;  // one descriptor's float matrices (for the memory estimate in the log)
  // Content hash of each descriptor's histograms (all frames): the input of its distance stage
  // and of every evaluation stage built on it.
  std::vector<std::string> hist_hash(specs.size());
  ParallelFor(specs.size(), threads, [&](size_t s) {
    hist_hash[s] = Sha256Hex(
        learn::SerializeMatrix(FeatureMatrix(cat.middleCols(col_off[s], specs[s].size()))));
  });
  auto distances = [&](size_t s) {
    const FeatureMatrix h = cat.middleCols(col_off[s], specs[s].size());
    // The histogram rows are training frames then test frames; ntr fixes the split.
    StageSpec spec{"ch3_dist",
                   {{"descriptor", Value(specs[s].Name())},
                    {"train_frames", Value(static_cast<int64_t>(ntr))}},
                   {},
                   "1"};
    spec.input_hashes.push_back(hist_hash[s]);
    const Artifact a = ctx.Stage(spec, [&] {
      const FeatureMatrix htr = h.topRows(ntr), hte = h.bottomRows(h.rows() - ntr);
      return PackDist(learn::Chi2DistanceMatrix(htr, threads),
                      learn::Chi2DistanceMatrix(hte, htr, threads));
    });
    DistPair d = UnpackDist(a.data);
    dist_bytes = d.bytes();
    return d;
  };

  // What every evaluation stage depends on besides its histograms: labels, folds, the test split
  // and the classifier with its parameters.
  std::string eval_inputs;
  {
    std::string b = StrCat("folds ", fo.num_folds, "\n");
    for (size_t i = 0; i < ntr; ++i) b += StrCat(y_train[i], ":", folds[i], " ");
    for (const auto& y : y_test) {
      b += "\ntest";
      for (int v : y) b += StrCat(" ", v);
    }
    b += StrCat("\nclasses ", classes);
    eval_inputs = Sha256Hex(b);
  }
  auto eval_spec = [&](const std::string& name, std::vector<std::string> inputs) {
    StageSpec spec{name,
                   {{"classifier", Value(so.oisvm ? "oisvm" : "libsvm")},
                    {"c", Value(so.svm.c)},
                    {"epsilon", Value(so.svm.epsilon)},
                    {"shrinking", Value(so.svm.shrinking)},
                    {"eta", Value(so.oisvm ? so.oisvm_options.eta : 0.0)},
                    {"max_newton", Value(static_cast<int64_t>(so.oisvm_options.max_newton))}},
                   std::move(inputs),
                   "1"};
    spec.input_hashes.push_back(eval_inputs);
    return spec;
  };

  eval::MarginThresholdOptions mto;
  mto.min_margin = ctx.Real("params.score.min_margin");
  auto score_json = [&](const Evaluation& e, size_t t) {
    std::vector<double> m(e.margins.data(), e.margins.data() + e.margins.size());
    // margins is column-major; PredictWithThreshold wants row-major.
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = e.margins;
    m.assign(r.data(), r.data() + r.size());
    const auto all_cls = eval::ComputeImageClefScore(e.predicted, y_test[t]);
    const auto thr =
        eval::ComputeImageClefScore(eval::PredictWithThreshold(m, classes, mto), y_test[t]);
    return json{{"score", all_cls.score},
                {"score_thresholded", thr.score},
                {"unclassified", thr.unclassified}};
  };

  // ---- single descriptors: CV (Table 3.3) and train/test ----
  // Streamed: distances of descriptor s are computed or read, evaluated and dropped.
  double t_dist = 0, t_single = 0;
  json jdesc = json::array();
  std::vector<std::vector<Evaluation>> single(specs.size());
  std::vector<TrainedModel> models(specs.size());  // for the per-frame timings
  std::vector<eval::SelectionCandidate> cands;
  for (size_t s = 0; s < specs.size(); ++s) {
    phase.Restart();
    // Stage "ch3_single": fold accuracies, test margins and the model trained on training1-3.
    StageSpec spec = eval_spec("ch3_single", {hist_hash[s]});
    spec.params["descriptor"] = Value(specs[s].Name());
    double secs_dist = 0;
    const Artifact art = ctx.Stage(spec, [&] {
      DistPair d = distances(s);
      secs_dist = phase.Seconds();
      const std::vector<double> cv =
          CrossValidate(d.train, y_train, folds, fo.num_folds, classes, so, threads);
      Matrix dtr = d.train.cast<double>();
      d.train = FeatureMatrix();
      Matrix dte = d.test.cast<double>();
      d.test = FeatureMatrix();
      TrainedModel m;
      const std::vector<Evaluation> ev =
          TrainTestBlocks(std::move(dtr), std::move(dte), y_train, y_test, classes, so, &m);
      return PackEvaluations(ev, {PackDoubles(cv), PackModel(m)});
    });
    std::vector<std::string> extra;
    single[s] = UnpackEvaluations(art.data, y_test, 2, &extra);
    const std::vector<double> acc = UnpackDoubles(extra[0], static_cast<size_t>(fo.num_folds));
    models[s] = UnpackModel(extra[1]);
    t_dist += secs_dist;
    const eval::MeanStd ms = eval::ComputeMeanStd(acc);
    json jt = json::object();
    for (size_t t = 0; t < tests.size(); ++t) {
      jt[test_names[t]] = single[s][t].accuracy;
      jt[test_names[t] + "_imageclef"] = score_json(single[s][t], t);
    }
    jdesc.push_back({{"name", specs[s].Name()},
                     {"modality", kTypes[specs[s].type]},
                     {"dictionary_size", specs[s].dict},
                     {"level", specs[s].pyr.level},
                     {"division", specs[s].Division()},
                     {"size", specs[s].size()},
                     {"cv_mean", ms.mean},
                     {"cv_std", ms.std},
                     {"cv_folds", acc},
                     {"test", jt}});
    cands.push_back(
        {specs[s].Name(), kTypes[specs[s].type], static_cast<double>(specs[s].size()), ms.mean});
    ctx.Log(StrCat("descriptor ", s + 1, "/", specs.size(), " ", specs[s].Name(), ": cv ", ms.mean,
                   " +- ", ms.std,
                   art.reused ? " (cached)"
                              : StrCat(" (", secs_dist, " s distances, ",
                                       phase.Seconds() - secs_dist, " s SVMs)")));
    t_single += phase.Seconds() - secs_dist;
  }
  ctx.Log(StrCat("chapter3: one descriptor's distance matrices take ", dist_bytes / 1048576.0,
                 " MiB as float (", 2 * dist_bytes / 1048576.0, " MiB as double); ", specs.size(),
                 " descriptors are streamed one at a time instead of held together"));

  // ---- selection (Table 3.4) ----
  eval::SelectionOptions selo;
  selo.boundaries = ctx.RealList("params.selection.intervals");
  selo.ratio = ctx.Real("params.selection.ratio");
  const auto selected = eval::SelectDescriptors(cands, selo);
  std::vector<size_t> sel_v, sel_d;
  json jsel = json::array();
  for (const auto& s : selected) {
    auto& list = specs[s.index].type == 0 ? sel_v : sel_d;
    list.push_back(s.index);
    const std::string id = StrCat(specs[s.index].type == 0 ? "V" : "D", list.size());
    jsel.push_back(
        {{"id", id}, {"descriptor", s.index}, {"interval", s.interval}, {"weight", s.weight}});
  }
  auto id_of = [&](size_t desc) {
    for (const auto& j : jsel)
      if (j["descriptor"].get<size_t>() == desc) return j["id"].get<std::string>();
    return std::string();
  };

  // ---- combinations (Tables 3.5, 3.6) ----
  phase.Restart();
  std::vector<std::pair<size_t, size_t>> pairs;
  std::vector<std::string> kinds;
  for (size_t i = 0; i < sel_v.size(); ++i)
    for (size_t j = i + 1; j < sel_v.size(); ++j)
      pairs.push_back({sel_v[i], sel_v[j]}), kinds.push_back("visual_visual");
  for (size_t i = 0; i < sel_d.size(); ++i)
    for (size_t j = i + 1; j < sel_d.size(); ++j)
      pairs.push_back({sel_d[i], sel_d[j]}), kinds.push_back("depth_depth");
  for (size_t dd : sel_d)
    for (size_t vv : sel_v) pairs.push_back({dd, vv}), kinds.push_back("depth_visual");
  std::vector<json> jcomb(pairs.size());
  // DLC distance = sum of the parents' chi2 distances (chi2 is additive over dimensions). The
  // parents' matrices are read back from the stage cache; consecutive pairs share parent a, which
  // is read once for the run of pairs.
  // Stage "ch3_dlc" per pair: the DLC's test margins and model. Consecutive pairs share parent a,
  // whose matrices are kept (`parent`) while its pairs are computed; drop_parent frees them.
  size_t held = specs.size();
  DistPair da;
  auto parent = [&](size_t a) -> const DistPair& {
    if (held != a) da = distances(a), held = a;
    return da;
  };
  auto drop_parent = [&] { da = DistPair(), held = specs.size(); };
  auto dlc_eval = [&](size_t a, size_t b, TrainedModel* model) {
    StageSpec spec = eval_spec("ch3_dlc", {hist_hash[a], hist_hash[b]});
    spec.params["a"] = Value(specs[a].Name());
    spec.params["b"] = Value(specs[b].Name());
    const Artifact art = ctx.Stage(spec, [&] {
      const DistPair& pa = parent(a);
      Matrix dtr, dte;
      {
        const DistPair db = distances(b);
        dtr = pa.train.cast<double>() + db.train.cast<double>();
        dte = pa.test.cast<double>() + db.test.cast<double>();
      }
      TrainedModel m;
      const std::vector<Evaluation> ev =
          TrainTestBlocks(std::move(dtr), std::move(dte), y_train, y_test, classes, so, &m);
      return PackEvaluations(ev, {PackModel(m)});
    });
    std::vector<std::string> extra;
    std::vector<Evaluation> ev = UnpackEvaluations(art.data, y_test, 1, &extra);
    if (model) *model = UnpackModel(extra[0]);
    return ev;
  };
  for (size_t p = 0; p < pairs.size(); ++p) {
    const auto [a, b] = pairs[p];
    json j = {{"kind", kinds[p]},
              {"a", id_of(a)},
              {"b", id_of(b)},
              {"size_a", specs[a].size()},
              {"size_b", specs[b].size()}};
    const std::vector<Evaluation> dlcs = dlc_eval(a, b, nullptr);
    for (size_t t = 0; t < tests.size(); ++t) {
      const Evaluation& dlc = dlcs[t];
      const Matrix clc_m = learn::ClcMargins({&single[a][t].margins, &single[b][t].margins});
      const double clc = 100.0 * eval::Accuracy(learn::ArgMaxRows(clc_m), y_test[t]);
      j[test_names[t]] = {{"a", single[a][t].accuracy},
                          {"b", single[b][t].accuracy},
                          {"clc", clc},
                          {"dlc", dlc.accuracy},
                          {"dlc_imageclef", score_json(dlc, t)}};
    }
    jcomb[p] = j;
    ctx.Log(StrCat("combination ", p + 1, "/", pairs.size(), " ", id_of(a), "+", id_of(b), " (",
                   kinds[p], ")"));
  }
  drop_parent();
  const double t_comb = phase.Seconds();

  // ---- per-frame timings on this machine (Tables 3.1, 3.2) ----
  // The online phases of the thesis (3.1.3) on real frames of the data set, one thread, with the
  // dictionaries and SVMs trained above: dense SIFT, word assignment per |D|, histograms per
  // sub-image size, PCA projection per k, classification per class and |x|; then the whole
  // per-frame pipeline of the largest DLC descriptor (Table 3.2) at 1 and 2 threads. Image
  // decoding is not timed (the thesis's phases start from the image).
  phase.Restart();
  json jtime = json::object();
  {
    const double load0 = LoadAverage();
    const size_t pool = test_all.empty() ? ntr : test_all.size();
    const size_t base = test_all.empty() ? 0 : ntr;
    const size_t nt = std::min<size_t>(8, pool);
    std::vector<size_t> rows_t;  // rows of `cat` (and `all`) of the timed frames
    for (size_t k = 0; k < nt; ++k) rows_t.push_back(base + k * pool / nt);
    std::vector<std::array<ImageF, 2>> img(nt);
    for (size_t k = 0; k < nt; ++k)
      for (int t = 0; t < 2; ++t) img[k][t] = read_grey(*all[rows_t[k]], t);
    json phases = json::array();
    auto add = [&](const std::string& ph, const std::string& param, const PhaseTime& pt) {
      phases.push_back({{"phase", ph},
                        {"parameter", param},
                        {"wall_s", Median(pt.wall)},
                        {"cpu_s", Median(pt.cpu)}});
    };
    std::vector<image::DenseSift> ds(nt);
    PhaseTime sift;
    for (size_t k = 0; k < nt; ++k)
      sift.Measure(1, [&] { ds[k] = image::ComputeDenseSift(img[k][0], dso); });
    const int w = img[0][0].width, h = img[0][0].height;
    add("compute_local_features", StrCat("image_", w, "x", h), sift);
    for (size_t di = 0; di < dict_sizes.size(); ++di) {
      PhaseTime pt;
      for (size_t k = 0; k < nt; ++k)
        pt.Measure(3, [&] { (void)dicts[0][di].Assign(ds[k].descriptors); });
      add("map_to_visual_words", StrCat("D=", dict_sizes[di]), pt);
    }
    // Histograms: our PyramidHistogram fills every cell in one pass over the points; the time per
    // sub-image is that pass divided by the cells (thesis rows: sub-images of 1, 2, 4, 16 cells).
    {
      const size_t di = dict_sizes.size() - 1;
      std::vector<std::vector<int>> wd(nt);
      for (size_t k = 0; k < nt; ++k) wd[k] = dicts[0][di].Assign(ds[k].descriptors);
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
                                          dict_sizes[di], pyr);
          });
        for (auto* v : {&pt.wall, &pt.cpu})
          for (double& x : *v) x /= nx * ny;
        add("compute_histogram", label, pt);
      }
    }
    // PCA projection of the concatenated descriptors (all of them: 11,220 values at full size) to k
    // dimensions. Projection cost does not depend on the data, so each k is fitted on k + 1 of
    // the training rows (cheap) and Pca::Transform is timed on the frames' concatenations.
    for (int k : {20, 50, 100, 200, 400, 800}) {
      if (k + 1 > static_cast<int>(ntr) || k > cat.cols()) continue;
      learn::PcaOptions po;
      po.components = k;
      const learn::Pca pca = learn::Pca::Fit(cat.topRows(k + 1), po);
      PhaseTime pt;
      for (size_t f = 0; f < nt; ++f) {
        const FeatureMatrix x = cat.row(static_cast<Eigen::Index>(rows_t[f]));
        pt.Measure(3, [&] { (void)pca.Transform(x); });
      }
      add("pca_reduction", StrCat("k=", k), pt);
    }
    // Classification per class: exp-chi2 kernel against the support vectors (union over the
    // classes, as the one-vs-all SVM evaluates it) and the margins, divided by the classes.
    auto classify = [&](const std::vector<float>& x, const FeatureMatrix& sv_rows,
                        const std::vector<int>& svs, const TrainedModel& m, int th,
                        std::vector<double>* krow) {
      ParallelFor(svs.size(), th, [&](size_t i) {
        (*krow)[svs[i]] = std::exp(
            -learn::Chi2Distance(x.data(), sv_rows.row(static_cast<Eigen::Index>(i)).data(),
                                 static_cast<int>(x.size())) /
            m.a);
      });
      std::vector<double> margins(classes);
      m.Margins(krow->data(), margins.data());
      return static_cast<int>(std::max_element(margins.begin(), margins.end()) - margins.begin());
    };
    json sv_counts = json::object();
    for (int size : {20, 50, 100, 200, 400, 800}) {
      size_t s = specs.size();
      for (size_t q = 0; q < specs.size() && s == specs.size(); ++q)
        if (specs[q].size() == size) s = q;
      if (s == specs.size()) continue;
      const std::vector<int> svs = models[s].Vectors();
      FeatureMatrix sv_rows(static_cast<Eigen::Index>(svs.size()), size);
      for (size_t i = 0; i < svs.size(); ++i)
        sv_rows.row(i) = cat.row(svs[i]).segment(col_off[s], size);
      std::vector<double> krow(ntr, 0.0);
      PhaseTime pt;
      for (size_t f = 0; f < nt; ++f) {
        const Eigen::RowVectorXf xr =
            cat.row(static_cast<Eigen::Index>(rows_t[f])).segment(col_off[s], size);
        const std::vector<float> x(xr.data(), xr.data() + size);
        pt.Measure(5, [&] { (void)classify(x, sv_rows, svs, models[s], 1, &krow); });
      }
      for (auto* v : {&pt.wall, &pt.cpu})
        for (double& x : *v) x /= classes;
      add("classify_single_class", StrCat("x=", size), pt);
      sv_counts[StrCat("x=", size)] = {{"descriptor", specs[s].Name()},
                                       {"support_vectors", svs.size()}};
    }
    jtime["phases"] = phases;
    jtime["classify_support_vectors"] = sv_counts;

    // Table 3.2: the largest DLC descriptor of the thesis, visual |D|=100 L=2 Y + depth |D|=100
    // L=2 Y (|x| = 800), trained here on training1-3, generated and classified per frame.
    auto find_spec = [&](int type) {
      for (size_t q = 0; q < specs.size(); ++q)
        if (specs[q].type == type && specs[q].dict == 100 && specs[q].pyr.level == 2 &&
            specs[q].pyr.division == image::Division::kY)
          return q;
      return specs.size();
    };
    const size_t sa = find_spec(0), sb = find_spec(1);
    if (sa < specs.size() && sb < specs.size()) {
      TrainedModel m;
      const std::vector<Evaluation> ev = dlc_eval(sa, sb, &m);
      drop_parent();
      const std::vector<int> svs = m.Vectors();
      const int sz = specs[sa].size() + specs[sb].size();
      FeatureMatrix sv_rows(static_cast<Eigen::Index>(svs.size()), sz);
      for (size_t i = 0; i < svs.size(); ++i) {
        sv_rows.row(i).head(specs[sa].size()) =
            cat.row(svs[i]).segment(col_off[sa], specs[sa].size());
        sv_rows.row(i).tail(specs[sb].size()) =
            cat.row(svs[i]).segment(col_off[sb], specs[sb].size());
      }
      const int di = dict_index(100);
      auto frame = [&](size_t f, int th, std::vector<double>* krow) {
        std::vector<float> hb[2];
        ParallelFor(2, th, [&](size_t b) {
          const image::DenseSift d = image::ComputeDenseSift(img[f][b], dso);
          const std::vector<int> wv = dicts[b][di].Assign(d.descriptors);
          hb[b] = image::PyramidHistogram(wv, d.x, d.y, d.width, d.height, 100,
                                          specs[b == 0 ? sa : sb].pyr);
        });
        hb[0].insert(hb[0].end(), hb[1].begin(), hb[1].end());
        return classify(hb[0], sv_rows, svs, m, th, krow);
      };
      json per_threads = json::array();
      std::vector<int> pred1;
      for (int th : {1, 2}) {
        std::vector<double> krow(ntr, 0.0), wall;
        std::vector<int> pred;
        for (size_t f = 0; f < nt; ++f) {
          Timer t;
          pred.push_back(frame(f, th, &krow));
          wall.push_back(t.Seconds());
        }
        if (th == 1) pred1 = pred;
        HRIBENCH_CHECK(pred == pred1);  // threads never change the result
        per_threads.push_back({{"threads", th}, {"wall_s", Median(wall)}});
      }
      json acc = json::object();
      for (size_t t = 0; t < tests.size(); ++t) acc[test_names[t]] = ev[t].accuracy;
      jtime["dlc_frame"] = {{"descriptor", specs[sa].Name() + " + " + specs[sb].Name()},
                            {"size", sz},
                            {"support_vectors", svs.size()},
                            {"per_threads", per_threads},
                            {"accuracy", acc}};
    }
    jtime["machine"] = MachineLabel();
    jtime["frames"] = nt;
    jtime["load_average"] = {load0, LoadAverage()};
  }
  const double t_timing = phase.Seconds();

  // ---- PCA of the concatenated descriptors (Figs. 3.5, 3.6) ----
  phase.Restart();
  json jpca = json::array();
  {
    // The test rows of `cat` follow the training ones (checked above); cat is not needed after.
    const FeatureMatrix ctr = cat.topRows(ntr);
    const FeatureMatrix cte = cat.bottomRows(cat.rows() - ntr);
    cat = FeatureMatrix();
    std::vector<int> dims;
    for (int64_t k : ctx.IntList("params.pca.dims"))
      if (k < static_cast<int64_t>(ntr) * (fo.num_folds - 1) / fo.num_folds && k < ctr.cols())
        dims.push_back(static_cast<int>(k));
    if (!dims.empty()) {
      const int kmax = *std::max_element(dims.begin(), dims.end());
      auto eval_k = [&](const FeatureMatrix& ptr, const FeatureMatrix& pte, int k,
                        const std::vector<int>& ytr, const std::vector<std::vector<int>>& yte_rows,
                        const std::vector<std::vector<int>>& yte) {
        const FeatureMatrix a = ptr.leftCols(k), b = pte.leftCols(k);
        Matrix dtr = SquaredEuclidean(a, a);
        Matrix dte = SquaredEuclidean(b, a);
        // Test rows are the stacked test sequences in order (yte_rows[t] contiguous).
        (void)yte_rows;
        ClassifierOptions one = so;
        one.svm.threads = 1;
        std::vector<double> accs;
        for (const auto& e :
             TrainTestBlocks(std::move(dtr), std::move(dte), ytr, yte, classes, one))
          accs.push_back(e.accuracy);
        return accs;
      };
      // Stages "ch3_pca_fold" (one per CV fold) and "ch3_pca_test": accuracies per k, on the
      // histograms of all 42 descriptors.
      std::string all_hist;
      for (const auto& h : hist_hash) all_hist += h;
      all_hist = Sha256Hex(all_hist);
      auto pca_spec = [&](const std::string& name) {
        StageSpec spec = eval_spec(name, {all_hist});
        std::string dv;
        for (int k : dims) dv += StrCat(dv.empty() ? "" : ",", k);
        spec.params["dims"] = Value(dv);
        return spec;
      };
      // Cross-validation: PCA fitted on the training folds only.
      std::vector<std::vector<double>> cv(dims.size(), std::vector<double>(fo.num_folds));
      ParallelFor(static_cast<size_t>(fo.num_folds), threads, [&](size_t f) {
        StageSpec spec = pca_spec("ch3_pca_fold");
        spec.params["fold"] = Value(static_cast<int64_t>(f));
        const Artifact art = ctx.Stage(spec, [&] {
          const auto tr = eval::FoldTrain(folds, static_cast<int>(f));
          const auto te = eval::FoldTest(folds, static_cast<int>(f));
          FeatureMatrix xtr(tr.size(), ctr.cols()), xte(te.size(), ctr.cols());
          std::vector<int> ytr, yte;
          for (size_t i = 0; i < tr.size(); ++i)
            xtr.row(i) = ctr.row(tr[i]), ytr.push_back(y_train[tr[i]]);
          for (size_t i = 0; i < te.size(); ++i)
            xte.row(i) = ctr.row(te[i]), yte.push_back(y_train[te[i]]);
          learn::PcaOptions po;
          po.components = kmax;
          const learn::Pca pca = learn::Pca::Fit(xtr, po);
          const FeatureMatrix ptr = pca.Transform(xtr), pte = pca.Transform(xte);
          std::vector<int> rows(te.size());
          for (size_t i = 0; i < te.size(); ++i) rows[i] = static_cast<int>(i);
          std::vector<double> accs;
          for (size_t k = 0; k < dims.size(); ++k)
            accs.push_back(eval_k(ptr, pte, dims[k], ytr, {rows}, {yte})[0]);
          return PackDoubles(accs);
        });
        const std::vector<double> accs = UnpackDoubles(art.data, dims.size());
        for (size_t k = 0; k < dims.size(); ++k) cv[k][f] = accs[k];
        ctx.Log(StrCat("PCA fold ", f + 1, "/", fo.num_folds, art.reused ? " (cached)" : ""));
      });
      const Artifact test_art = ctx.Stage(pca_spec("ch3_pca_test"), [&] {
        learn::PcaOptions po;
        po.components = kmax;
        const learn::Pca pca = learn::Pca::Fit(ctr, po);
        const FeatureMatrix ptr = pca.Transform(ctr), pte = pca.Transform(cte);
        std::vector<std::vector<int>> rows(tests.size());
        size_t off = 0;
        for (size_t t = 0; t < tests.size(); ++t) {
          for (size_t k = 0; k < tests[t].size(); ++k) rows[t].push_back(static_cast<int>(off + k));
          off += tests[t].size();
        }
        std::vector<double> accs;  // k-major: dims x tests
        for (size_t k = 0; k < dims.size(); ++k)
          for (double a : eval_k(ptr, pte, dims[k], y_train, rows, y_test)) accs.push_back(a);
        return PackDoubles(accs);
      });
      const std::vector<double> test_acc = UnpackDoubles(test_art.data, dims.size() * tests.size());
      for (size_t k = 0; k < dims.size(); ++k) {
        const std::vector<double> acc(test_acc.begin() + k * tests.size(),
                                      test_acc.begin() + (k + 1) * tests.size());
        const eval::MeanStd ms = eval::ComputeMeanStd(cv[k]);
        json j = {{"k", dims[k]}, {"cv_mean", ms.mean}, {"cv_std", ms.std}};
        for (size_t t = 0; t < tests.size(); ++t) j[test_names[t]] = acc[t];
        jpca.push_back(j);
      }
    }
  }
  const double t_pca = phase.Seconds();

  // Fig. 3.3: class distribution per fold.
  std::vector<std::vector<int>> fold_counts(fo.num_folds, std::vector<int>(classes, 0));
  for (size_t i = 0; i < ntr; ++i) ++fold_counts[folds[i]][y_train[i]];

  return {
      {"categories", imageclef::Categories(edition)},
      {"tests", test_names},
      {"train_frames", ntr},
      {"test_frames", test_all.size()},
      {"descriptors", jdesc},
      {"selected", jsel},
      {"combinations", jcomb},
      {"pca", jpca},
      {"fold_class_counts", fold_counts},
      {"frame_timings", jtime},
      {"classifier", so.oisvm ? StrCat("OISVM (eta ", so.oisvm_options.eta, ", C ", so.svm.c, ")")
                              : StrCat("libsvm C-SVC (C ", so.svm.c, ")")},
      {"timing_s",
       {{"dictionaries", t_dict},
        {"words", t_words},
        {"distances", t_dist},
        {"single", t_single},
        {"combinations", t_comb},
        {"frame_timings", t_timing},
        {"pca", t_pca},
        {"total", total.Seconds()}}}};
}

AggregateOutput Chapter3Experiment::Aggregate(const std::vector<JobOutcome>& jobs) const {
  AggregateOutput out;
  const JobOutcome* job = nullptr;
  for (const auto& j : jobs)
    if (j.ok) {
      job = &j;
      break;
    }
  if (!job) {
    out.findings.push_back("chapter3: no job finished; no tables.");
    return out;
  }
  if (jobs.size() > 1)
    out.findings.push_back(StrCat("chapter3: the sweep has ", jobs.size(),
                                  " jobs; tables show the first finished one (",
                                  job->hash.substr(0, 12), ")."));
  const json& r = job->result;
  const std::vector<std::string> tn = r["tests"].get<std::vector<std::string>>();
  const json& desc = r["descriptors"];
  auto col = [](const std::string& n, int prec = 2, const std::string& unit = "") {
    return Column{n, "", prec, unit};
  };

  // Table 3.3.
  Table t33;
  t33.name = "table_3_3_descriptor_cv_accuracy";
  t33.title = "Table 3.3: 10-fold block cross-validation accuracy (%) of the 42 descriptors";
  t33.thesis_reference = "table_3_3_descriptor_cv_accuracy";
  t33.columns = {col("division", 0),        col("level", 0),    col("dictionary_size", 0),
                 col("descriptor_size", 0), col("visual_mean"), col("visual_std"),
                 col("depth_mean"),         col("depth_std")};
  auto find = [&](const std::string& mod, int dsz, int lev, const std::string& div) -> const json* {
    for (const auto& d : desc)
      if (d["modality"] == mod && d["dictionary_size"] == dsz && d["level"] == lev &&
          d["division"] == div)
        return &d;
    return nullptr;
  };
  for (const std::string div : {"X", "Y", "none", "XY"})
    for (int lev : {0, 1, 2})
      for (const auto& d : desc) {
        if (d["modality"] != "visual" || d["division"] != div || d["level"] != lev) continue;
        const json* dd = find("depth", d["dictionary_size"], lev, div);
        t33.AddRow({div, lev, d["dictionary_size"].get<int>(), d["size"].get<int>(),
                    d["cv_mean"].get<double>(), d["cv_std"].get<double>(),
                    dd ? Cell((*dd)["cv_mean"].get<double>()) : Cell::Empty(),
                    dd ? Cell((*dd)["cv_std"].get<double>()) : Cell::Empty()});
      }
  out.tables.push_back(t33);

  // Table 3.4.
  Table t34;
  t34.name = "table_3_4_selected_descriptors";
  t34.title =
      "Table 3.4: descriptors kept by the selection rule (Eq. 3.4, Algorithm 1, prose reading)";
  t34.thesis_reference = "table_3_4_selected_descriptors";
  t34.columns = {col("id", 0),       col("modality", 0),      col("dictionary_size", 0),
                 col("level", 0),    col("division", 0),      col("descriptor_size", 0),
                 col("interval", 0), col("cv_accuracy_mean"), col("cv_accuracy_std"),
                 col("weight", 4)};
  std::map<std::string, const json*> by_id;
  for (const auto& s : r["selected"]) {
    const json& d = desc[s["descriptor"].get<size_t>()];
    by_id[s["id"]] = &d;
    t34.AddRow({s["id"].get<std::string>(), d["modality"].get<std::string>(),
                d["dictionary_size"].get<int>(), d["level"].get<int>(),
                d["division"].get<std::string>(), d["size"].get<int>(), s["interval"].get<int>(),
                d["cv_mean"].get<double>(), d["cv_std"].get<double>(), s["weight"].get<double>()});
  }
  out.tables.push_back(t34);

  // Tables 3.5 and 3.6.
  int beats[2][2] = {{0, 0}, {0, 0}}, total = 0;  // [clc/dlc][same/diff]
  int beats_any[2] = {0, 0};
  auto combo_table = [&](const std::string& name, const std::string& ref, const std::string& title,
                         bool same) {
    Table t;
    t.name = name;
    t.thesis_reference = ref;
    t.title = title;
    t.columns = {col("parent_a", 0), col("parent_b", 0), col("size_a", 0), col("size_b", 0)};
    for (const auto& n : tn)
      for (const std::string c : {"a", "b", "clc", "dlc"}) t.columns.push_back(col(n + "_" + c));
    for (const auto& n : tn) {
      t.columns.push_back(col(n + "_clc_beats_both", 0));
      t.columns.push_back(col(n + "_dlc_beats_both", 0));
    }
    for (const auto& c : r["combinations"]) {
      if ((c["kind"] != "depth_visual") != same) continue;
      std::vector<Cell> row = {c["a"].get<std::string>(), c["b"].get<std::string>(),
                               c["size_a"].get<int>(), c["size_b"].get<int>()};
      std::vector<Cell> marks;
      for (const auto& n : tn) {
        const json& e = c[n];
        for (const std::string k : {"a", "b", "clc", "dlc"}) row.push_back(e[k].get<double>());
        const double best = std::max(e["a"].get<double>(), e["b"].get<double>());
        const bool bc = e["clc"].get<double>() > best, bd = e["dlc"].get<double>() > best;
        marks.push_back(bc ? 1 : 0);
        marks.push_back(bd ? 1 : 0);
        beats[0][same ? 0 : 1] += bc;
        beats[1][same ? 0 : 1] += bd;
        beats_any[0] += bc;
        beats_any[1] += bd;
        ++total;
      }
      row.insert(row.end(), marks.begin(), marks.end());
      t.AddRow(row);
    }
    return t;
  };
  out.tables.push_back(
      combo_table("table_3_5_same_source_combinations", "table_3_5_same_source_combinations",
                  "Table 3.5: same-source combinations, accuracy (%) on the test sequences", true));
  out.tables.push_back(combo_table(
      "table_3_6_different_source_combinations", "table_3_6_different_source_combinations",
      "Table 3.6: depth + visual combinations, accuracy (%) on the test sequences", false));
  out.findings.push_back(StrCat("DLC beats both parents in ", beats_any[1], " of ", total,
                                " (combination, test sequence) cases (thesis: 107 of 110); CLC in ",
                                beats_any[0], " of ", total, ". Same source: DLC ", beats[1][0],
                                ", CLC ", beats[0][0], "; different sources: DLC ", beats[1][1],
                                ", CLC ", beats[0][1], "."));

  // Tables 3.7 / 3.8.
  Table t37;
  t37.name = "table_3_7_3_8_best_results";
  t37.thesis_reference = "table_3_7_3_8_best_results";
  t37.title =
      "Tables 3.7 and 3.8: best single descriptors and best combinations per kind and test "
      "sequence";
  t37.columns = {col("kind", 0),     col("test", 0),     col("combination", 0),
                 col("parent_a", 0), col("parent_b", 0), col("accuracy")};
  for (const std::string mod : {"visual", "depth"})
    for (const auto& n : tn) {
      std::string best_id;
      double best = -1;
      for (const auto& [id, d] : by_id)
        if ((*d)["modality"] == mod && (*d)["test"][n].get<double>() > best)
          best = (*d)["test"][n], best_id = id;
      if (!best_id.empty()) t37.AddRow({"single_" + mod, n, "none", best_id, "", best});
    }
  for (const std::string kind : {"visual_visual", "depth_depth", "depth_visual"})
    for (const auto& n : tn)
      for (const std::string comb : {"clc", "dlc"}) {
        const json* bestc = nullptr;
        for (const auto& c : r["combinations"])
          if (c["kind"] == kind &&
              (!bestc || c[n][comb].get<double>() > (*bestc)[n][comb].get<double>()))
            bestc = &c;
        if (bestc)
          t37.AddRow({kind, n, comb == "clc" ? "CLC" : "DLC", (*bestc)["a"].get<std::string>(),
                      (*bestc)["b"].get<std::string>(), (*bestc)[n][comb].get<double>()});
      }
  out.tables.push_back(t37);

  // PCA (Figs. 3.5, 3.6) as a table too.
  Table tp;
  tp.name = "figure_3_5_pca_accuracy";
  tp.title = "PCA of the 42 concatenated descriptors: CV and test accuracy (%) by output dimension";
  tp.columns = {col("k", 0), col("cv_mean"), col("cv_std")};
  for (const auto& n : tn) tp.columns.push_back(col(n));
  for (const auto& p : r["pca"]) {
    std::vector<Cell> row = {p["k"].get<int>(), p["cv_mean"].get<double>(),
                             p["cv_std"].get<double>()};
    for (const auto& n : tn) row.push_back(p[n].get<double>());
    tp.AddRow(row);
  }
  out.tables.push_back(tp);

  // Fig. 3.8 data: ImageCLEF score on the first test sequence.
  Table ts;
  ts.name = "figure_3_8_imageclef_scores";
  ts.title = StrCat("ImageCLEF score on ", tn.empty() ? "" : tn[0],
                    " (+1 correct, -1 wrong, 0 unclassified): best per kind");
  ts.columns = {col("kind", 0),  col("descriptor", 0),        col("size", 0),
                col("score", 0), col("score_thresholded", 0), col("unclassified", 0)};
  if (!tn.empty()) {
    for (const std::string mod : {"visual", "depth"}) {
      const json* best = nullptr;
      for (const auto& d : desc)
        if (d["modality"] == mod &&
            (!best || d["test"][tn[0] + "_imageclef"]["score"].get<int>() >
                          (*best)["test"][tn[0] + "_imageclef"]["score"].get<int>()))
          best = &d;
      if (best) {
        const json& sc = (*best)["test"][tn[0] + "_imageclef"];
        ts.AddRow({"single_" + mod, (*best)["name"].get<std::string>(), (*best)["size"].get<int>(),
                   sc["score"].get<int>(), sc["score_thresholded"].get<int>(),
                   sc["unclassified"].get<int>()});
      }
    }
    for (const std::string kind : {"visual_visual", "depth_depth", "depth_visual"}) {
      const json* best = nullptr;
      for (const auto& c : r["combinations"])
        if (c["kind"] == kind && (!best || c[tn[0]]["dlc_imageclef"]["score"].get<int>() >
                                               (*best)[tn[0]]["dlc_imageclef"]["score"].get<int>()))
          best = &c;
      if (best) {
        const json& sc = (*best)[tn[0]]["dlc_imageclef"];
        ts.AddRow(
            {"dlc_" + kind, (*best)["a"].get<std::string>() + "+" + (*best)["b"].get<std::string>(),
             (*best)["size_a"].get<int>() + (*best)["size_b"].get<int>(), sc["score"].get<int>(),
             sc["score_thresholded"].get<int>(), sc["unclassified"].get<int>()});
      }
    }
  }
  ts.notes =
      "Thesis 3.1.7 compares the DLC descriptors with the top 4 submissions of task 1 of the Robot "
      "Vision "
      "challenge at ImageCLEF 2012 (test1, no temporal continuity): it would have ranked third "
      "with "
      "descriptors of size 110-800. The text names the four (CIII UTN FRC, 163,840-dimensional "
      "descriptors; "
      "NUDT, 3,584; UAIC 2012, 100 plus an ASIFT matching step; USUroom409, 1,800) but states none "
      "of their "
      "scores, which are only drawn in Fig. 3.8; the reference table beside this one "
      "(figure_3_8_imageclef2012_top4) lists what the text states, without scores. Our scores are "
      "on the synthetic test1, not the challenge's, so they are "
      "not comparable in absolute terms either.";
  ts.thesis_reference = "figure_3_8_imageclef2012_top4";
  out.tables.push_back(ts);

  // Tables 3.1 and 3.2: per-frame timings measured by this job on this machine.
  if (r.contains("frame_timings") && r["frame_timings"].contains("phases")) {
    const json& ft = r["frame_timings"];
    const std::string machine =
        StrCat(ft["machine"].get<std::string>(), "; 1-minute load average ",
               FormatReal(ft["load_average"][0].get<double>(), 2), " before, ",
               FormatReal(ft["load_average"][1].get<double>(), 2), " after");
    std::map<std::pair<std::string, std::string>, double> thesis31;
    std::map<int, double> thesis32;
    const std::string ref = std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis/";
    try {
      const Table a = ReadCsvTable(ref + "table_3_1_phase_times.csv");
      for (size_t i = 0; i < a.rows.size(); ++i)
        thesis31[{a.Format(i, a.ColumnIndex("phase")), a.Format(i, a.ColumnIndex("parameter"))}] =
            a.rows[i][a.ColumnIndex("seconds")].real;
      const Table b = ReadCsvTable(ref + "table_3_2_frame_times.csv");
      for (size_t i = 0; i < b.rows.size(); ++i)
        thesis32[static_cast<int>(b.rows[i][b.ColumnIndex("processors")].integer)] =
            b.rows[i][b.ColumnIndex("seconds_per_frame")].real;
    } catch (const Error& e) {
      out.findings.push_back(StrCat("Tables 3.1/3.2: thesis reference not read: ", e.what()));
    }
    Table t31;
    t31.timing = true;
    t31.name = "table_3_1_phase_times";
    t31.title = StrCat("Table 3.1: per-frame phase times (ms), one thread, measured on ", machine);
    t31.thesis_reference = "table_3_1_phase_times";
    t31.notes =
        StrCat("Ours: median over ", ft["frames"].get<int>(), " ", tn.empty() ? "training" : "test",
               " frames of this data set, wall and thread-CPU milliseconds (CPU is the robust "
               "figure on a shared "
               "machine); the thesis's seconds converted to ms. "
               "Thesis: a 2.66 GHz dual-core with 4 GB (3.1.3), OISVM. Histogram rows: our "
               "PyramidHistogram fills all "
               "cells in one pass, divided here by the cells (1, 2, 4, 16 sub-images; |D| = "
               "largest). PCA rows: "
               "Pca::Transform of one frame's concatenated descriptors to k. Classification rows: "
               "exp-chi2 kernel "
               "against the union of support vectors plus the margins, divided by the classes; "
               "support vectors "
               "depend on the data and C (libsvm C-SVC, not OISVM).");
    t31.columns = {col("phase", 0),        col("parameter", 0),   col("thesis_ms", 1),
                   col("ours_wall_ms", 4), col("ours_cpu_ms", 4), col("thesis_over_ours_cpu", 1)};
    std::map<std::pair<std::string, std::string>, double> ours_cpu;
    for (const auto& p : ft["phases"]) {
      const auto key =
          std::make_pair(p["phase"].get<std::string>(), p["parameter"].get<std::string>());
      const double cpu = p["cpu_s"].get<double>();
      ours_cpu[key] = cpu;
      const auto th = thesis31.find(key);
      t31.AddRow({key.first, key.second,
                  th == thesis31.end() ? Cell::Empty() : Cell(1e3 * th->second),
                  1e3 * p["wall_s"].get<double>(), 1e3 * cpu,
                  th == thesis31.end() || cpu <= 0 ? Cell::Empty() : Cell(th->second / cpu)});
    }
    out.tables.push_back(t31);

    // Table 3.2, composed from the phases as the thesis does (2 SIFT, 2 word maps, 8 histograms of
    // 4-strip sub-images, 9 one-class classifications, spread over 1, 2, 4 processors) and
    // measured.
    Table t32;
    t32.timing = true;
    t32.name = "table_3_2_frame_times";
    t32.title = StrCat(
        "Table 3.2: generate + classify one frame, DLC visual |D|=100 L=2 Y + depth |D|=100 L=2 Y "
        "(|x| = 800), ms per frame, measured on ",
        machine);
    t32.thesis_reference = "table_3_2_frame_times";
    t32.columns = {col("processors", 0), col("thesis_ms", 1), col("ours_composed_cpu_ms", 2),
                   col("ours_measured_wall_ms", 2)};
    auto phase_cpu = [&](const std::string& ph, const std::string& param) {
      for (const auto& [k, v] : ours_cpu)
        if (k.first == ph && (param.empty() || k.second == param)) return v;
      return -1.0;
    };
    const std::string w4 = [&] {
      for (const auto& [k, v] : ours_cpu)
        if (k.first == "compute_histogram" && k.second.find("_or_") != std::string::npos &&
            k.second.find("_or_", k.second.find("_or_") + 4) != std::string::npos)
          return k.second;
      return std::string();
    }();
    const double c_sift = phase_cpu("compute_local_features", ""),
                 c_words = phase_cpu("map_to_visual_words", "D=100"),
                 c_hist = w4.empty() ? -1 : phase_cpu("compute_histogram", w4),
                 c_cls = phase_cpu("classify_single_class", "x=800");
    const int ncls = static_cast<int>(r["categories"].size());
    std::map<int, double> measured;
    if (ft.contains("dlc_frame"))
      for (const auto& p : ft["dlc_frame"]["per_threads"])
        measured[p["threads"].get<int>()] = p["wall_s"].get<double>();
    for (int procs : {1, 2, 4}) {
      // Processor p runs one of the p parallel lanes: SIFT + words of one image when p > 1.
      const int images = procs == 1 ? 2 : 1;
      const int hists = 8 / procs, cls = (ncls + procs - 1) / procs;
      const bool have = c_sift >= 0 && c_words >= 0 && c_hist >= 0 && c_cls >= 0;
      const auto th = thesis32.find(procs);
      const auto me = measured.find(procs);
      t32.AddRow({procs, th == thesis32.end() ? Cell::Empty() : Cell(1e3 * th->second),
                  have ? Cell(1e3 * (images * (c_sift + c_words) + hists * c_hist + cls * c_cls))
                       : Cell::Empty(),
                  me == measured.end() ? Cell::Empty() : Cell(1e3 * me->second)});
    }
    t32.notes = StrCat(
        "Composed: our Table 3.1 CPU times summed on the thesis's schedule (per lane: SIFT and "
        "word map of ",
        "one image when more than one processor, 8/p histograms, ceil(", ncls,
        "/p) one-class classifications). ", "Measured: the whole pipeline on ",
        ft["frames"].get<int>(), " frames (median wall time), the two image ",
        "branches and the kernel rows in parallel at 2 threads; no 4-thread measurement (the "
        "figure would ",
        "need 4 free cores). ",
        ft.contains("dlc_frame")
            ? StrCat("The DLC model was trained here on the training sequences: ",
                     ft["dlc_frame"]["support_vectors"].get<int>(), " support vectors (union).")
            : std::string(
                  "The |D|=100 L=2 Y descriptors are not in this configuration: not measured."));
    out.tables.push_back(t32);
    if (measured.count(1))
      out.findings.push_back(StrCat(
          "Per-frame generate + classify of the |x| = 800 DLC descriptor: ",
          FormatReal(measured[1] * 1e3, 1), " ms wall on 1 thread",
          measured.count(2) ? StrCat(", ", FormatReal(measured[2] * 1e3, 1), " ms on 2")
                            : std::string(),
          " (thesis Table 3.2: 475 ms on one core, 252 ms on two); measured on ", machine, "."));
  }

  // Fig. 3.3: class distribution per fold.
  Plot f33;
  f33.name = "figure_3_3_fold_class_distribution";
  f33.title = "Training frames per category in each cross-validation fold";
  f33.xlabel = "fold";
  f33.ylabel = "frames";
  const auto cats = r["categories"].get<std::vector<std::string>>();
  const auto counts = r["fold_class_counts"].get<std::vector<std::vector<int>>>();
  for (size_t c = 0; c < cats.size(); ++c) {
    PlotSeries s;
    s.label = cats[c];
    for (size_t f = 0; f < counts.size(); ++f)
      s.x.push_back(static_cast<double>(f + 1)), s.y.push_back(counts[f][c]);
    f33.series.push_back(s);
  }
  out.plots.push_back(f33);

  // Fig. 3.4: CV accuracy vs size, selected marked.
  Plot f34;
  f34.name = "figure_3_4_accuracy_vs_size";
  f34.title = "CV accuracy vs descriptor size (selected descriptors as separate series)";
  f34.xlabel = "descriptor size |x|";
  f34.ylabel = "accuracy (%)";
  f34.logx = true;
  std::set<size_t> sel;
  for (const auto& s : r["selected"]) sel.insert(s["descriptor"].get<size_t>());
  for (const std::string mod : {"visual", "depth"})
    for (bool chosen : {false, true}) {
      PlotSeries s;
      s.label = mod + (chosen ? " selected" : "");
      s.style = "points";
      for (size_t i = 0; i < desc.size(); ++i)
        if (desc[i]["modality"] == mod && sel.count(i) == (chosen ? 1u : 0u))
          s.x.push_back(desc[i]["size"].get<double>()),
              s.y.push_back(desc[i]["cv_mean"].get<double>());
      f34.series.push_back(s);
    }
  out.plots.push_back(f34);

  // Fig. 3.6: best accuracy per size (single or DLC/CLC), PCA beside.
  for (const auto& n : tn) {
    Plot f;
    f.name = "figure_3_6_best_per_size_" + n;
    f.title = "Best accuracy per descriptor size on " + n + " (single or combination) and PCA";
    f.xlabel = "descriptor size |x|";
    f.ylabel = "accuracy (%)";
    f.logx = true;
    std::map<int, double> best;
    for (const auto& d : desc)
      best[d["size"]] = std::max(best[d["size"]], d["test"][n].get<double>());
    for (const auto& c : r["combinations"]) {
      const int sz = c["size_a"].get<int>() + c["size_b"].get<int>();
      best[sz] = std::max({best[sz], c[n]["dlc"].get<double>(), c[n]["clc"].get<double>()});
    }
    PlotSeries s{"descriptors and combinations", {}, {}, {}, "linespoints"};
    for (const auto& [sz, a] : best) s.x.push_back(sz), s.y.push_back(a);
    PlotSeries p{"PCA", {}, {}, {}, "linespoints"};
    for (const auto& q : r["pca"])
      p.x.push_back(q["k"].get<double>()), p.y.push_back(q[n].get<double>());
    f.series = {s, p};
    out.plots.push_back(f);
  }
  // Fig. 3.5: PCA CV vs single-descriptor CV.
  Plot f35;
  f35.name = "figure_3_5_pca_vs_cv";
  f35.title = "10-fold CV accuracy: PCA of the 42 descriptors vs single descriptors";
  f35.xlabel = "descriptor size |x|";
  f35.ylabel = "accuracy (%)";
  f35.logx = true;
  PlotSeries pcv{"PCA", {}, {}, {}, "yerrorbars"};
  for (const auto& q : r["pca"])
    pcv.x.push_back(q["k"].get<double>()), pcv.y.push_back(q["cv_mean"].get<double>()),
        pcv.y_err.push_back(q["cv_std"].get<double>());
  PlotSeries scv{"single descriptors", {}, {}, {}, "points"};
  for (const auto& d : desc)
    scv.x.push_back(d["size"].get<double>()), scv.y.push_back(d["cv_mean"].get<double>());
  f35.series = {pcv, scv};
  out.plots.push_back(f35);

  // Fig. 3.7: DLC accuracy on the first test sequence by the parents' |D|, L and S (each parent
  // contributes its value), split by same-source and depth+visual combinations.
  if (!tn.empty()) {
    Table t7;
    t7.name = "figure_3_7_dlc_by_parameter";
    t7.title =
        StrCat("Mean DLC accuracy (%) on ", tn[0], " by the parents' |D|, L and S (Fig. 3.7)");
    t7.columns = {col("sources", 0), col("parameter", 0), col("value", 0), col("mean_accuracy"),
                  col("count", 0)};
    std::map<std::tuple<std::string, std::string, std::string>, std::pair<double, int>> acc;
    for (const auto& c : r["combinations"]) {
      const std::string src = c["kind"] == "depth_visual" ? "depth_visual" : "same_source";
      for (const std::string parent : {"a", "b"}) {
        const json& d = *by_id.at(c[parent].get<std::string>());
        const double a = c[tn[0]]["dlc"].get<double>();
        for (const auto& [param, value] : std::vector<std::pair<std::string, std::string>>{
                 {"dictionary_size", std::to_string(d["dictionary_size"].get<int>())},
                 {"level", std::to_string(d["level"].get<int>())},
                 {"division", d["division"].get<std::string>()}}) {
          auto& e = acc[{src, param, value}];
          e.first += a;
          e.second += 1;
        }
      }
    }
    for (const auto& [k, v] : acc)
      t7.AddRow({std::get<0>(k), std::get<1>(k), std::get<2>(k), v.first / v.second, v.second});
    out.tables.push_back(t7);
  }

  // The selection rule on the thesis's own Table 3.3, compared with its Table 3.4.
  try {
    const std::string ref = std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis/";
    const Table t33ref = ReadCsvTable(ref + "table_3_3_descriptor_cv_accuracy.csv");
    const Table t34ref = ReadCsvTable(ref + "table_3_4_selected_descriptors.csv");
    eval::SelectionOptions so;
    std::vector<double> bounds;
    for (const auto& v : job->params.at("params.selection.intervals").as_list())
      bounds.push_back(v.as_real());
    so.boundaries = bounds;
    so.ratio = job->params.at("params.selection.ratio").as_real();
    const auto cands =
        ReadSelectionCandidates(t33ref, ref + "table_3_3_descriptor_cv_accuracy.csv");
    std::set<std::string> ours, theirs;
    for (const auto& s : eval::SelectDescriptors(cands, so)) ours.insert(cands[s.index].name);
    for (size_t i = 0; i < t34ref.rows.size(); ++i) {
      const std::string div = t34ref.Format(i, t34ref.ColumnIndex("division"));
      theirs.insert(StrCat(t34ref.Format(i, t34ref.ColumnIndex("modality")),
                           " |D|=", t34ref.Format(i, t34ref.ColumnIndex("dictionary_size")),
                           " L=", t34ref.Format(i, t34ref.ColumnIndex("level")), " S=", div));
    }
    std::string extra, missing;
    for (const auto& n : ours)
      if (!theirs.count(n)) extra += (extra.empty() ? "" : "; ") + n;
    for (const auto& n : theirs)
      if (!ours.count(n)) missing += (missing.empty() ? "" : "; ") + n;
    out.findings.push_back(
        StrCat("Selection rule on the thesis's own Table 3.3: ", ours.size(),
               " descriptors kept vs the ", theirs.size(), " of its Table 3.4. ",
               extra.empty() ? "" : "Kept by the rule but not in Table 3.4: " + extra + ". ",
               missing.empty() ? "Every Table 3.4 descriptor is kept by the rule."
                               : "In Table 3.4 but not kept: " + missing + "."));
  } catch (const Error& e) {
    out.findings.push_back(
        StrCat("Selection rule on the thesis Table 3.3 not checked: ", e.what()));
  }

  out.findings.push_back(StrCat("Selection kept ", r["selected"].size(), " of ", desc.size(),
                                " descriptors (thesis: 11 of 42: 4 visual, 7 depth)."));
  if (r.contains("classifier"))
    out.findings.push_back(StrCat("Classifier: ", r["classifier"].get<std::string>(),
                                  "; the thesis used OISVMs (3.1). In Tables 3.1 and 3.2 the "
                                  "\"support vectors\" are the OISVM's basis when it is used."));
  out.findings.push_back(StrCat(r["train_frames"].get<int>(), " training frames, ",
                                r["test_frames"].get<int>(), " test frames; job time ",
                                r["timing_s"]["total"].get<double>(), " s."));
  AddChapter3Figures(&out, std::string(HRIBENCH_SOURCE_DIR) + "/results/reference/thesis");
  return out;
}

HRIBENCH_REGISTER_EXPERIMENT(Chapter3Experiment);

}  // namespace
}  // namespace hribench::exp
