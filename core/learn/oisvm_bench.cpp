// oisvm_bench: the online OISVM (core/learn/oisvm_online.h) on the problem of DOGMA's demo of
// k_oisvm_train (core/learn/toy2d.h: 2-D Gaussian points, a random half-plane, 10% of the labels
// flipped; first half training, second half test; Gaussian kernel gamma 1, C 1, eta 0.01), all
// measured in one run:
//  - basis size, test error and online error, beside libsvm's C-SVC on the same draw (SV count,
//    test error) and DOGMA's reported numbers (144 basis vectors, 10.01%);
//  - kernel evaluations per prediction: |B| for all classes together vs libsvm's SV union;
//  - per-sample update cost of the online form vs retraining the batch form (OneVsAllOisvm) on
//    the samples seen so far;
//  - basis size and online error vs samples seen (CSV), and an eta sweep;
//  - a Chapter-3-like problem (exp-chi2 on 9-class histograms, 713 training frames as the default
//    profile): batch training vs online training + Refit, and the per-frame update cost.
// Outputs in --out: oisvm_summary.csv, oisvm_curve.csv, oisvm_eta_sweep.csv,
// oisvm_chi2_9class.csv (byte-identical for a
// seed whatever --threads) and oisvm_timings.csv (wall-clock, machine dependent).
//
// Usage: oisvm_bench [--n 20000] [--seed 2010] [--threads 1] [--out results/bench-oisvm]
//                    [--chi2-frames 713] [--no-libsvm] [--no-batch]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/learn/chi2.h"
#include "core/learn/learn_test_util.h"
#include "core/learn/oisvm.h"
#include "core/learn/oisvm_online.h"
#include "core/learn/svm.h"
#include "core/learn/toy2d.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "core/util/timer.h"

namespace hribench::learn {
namespace {

constexpr double kGamma = 1.0, kC = 1.0, kEta = 0.01, kFlip = 0.1;
// DOGMA's demo output (MATLAB, its own random draw) and libsvm on a comparable draw, as quoted in
// issue 19.
constexpr int kDogmaBasis = 144;
constexpr double kDogmaError = 0.1001, kLibsvmQuotedError = 0.106;
constexpr int kLibsvmQuotedSvs = 3000;

struct Args {
  int n = 20000;
  uint64_t seed = 2010;
  int threads = 1;
  std::string out = "results/bench-oisvm";
  int chi2_frames = 713;  // training histograms of the Chapter-3-like problem
  bool libsvm = true, batch = true;
};

Args Parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(StrCat("oisvm_bench: ", k, " needs a value"));
      return argv[++i];
    };
    if (k == "--n") {
      a.n = std::atoi(value().c_str());
    } else if (k == "--seed") {
      a.seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (k == "--threads") {
      a.threads = std::atoi(value().c_str());
    } else if (k == "--out") {
      a.out = value();
    } else if (k == "--chi2-frames") {
      a.chi2_frames = std::atoi(value().c_str());
    } else if (k == "--no-libsvm") {
      a.libsvm = false;
    } else if (k == "--no-batch") {
      a.batch = false;
    } else {
      throw Error(StrCat("oisvm_bench: unknown argument ", k,
                         " (expected --n, --seed, --threads, --out, --chi2-frames, --no-libsvm, "
                         "--no-batch)"));
    }
  }
  if (a.n < 200) throw Error(StrCat("oisvm_bench: --n must be >= 200, got ", a.n));
  if (a.chi2_frames < 150)
    throw Error(StrCat("oisvm_bench: --chi2-frames must be >= 150, got ", a.chi2_frames));
  return a;
}

// Test error of the model's current coefficients on the test half (|B| kernel evaluations each).
double TestError(const NoisyHalfplane& p, const OnlineOisvm& m) {
  const int ntr = p.num_train(), n = static_cast<int>(p.x.rows());
  const int d = static_cast<int>(m.basis().size());
  std::vector<double> kb(d), mg(m.num_classes());
  int wrong = 0;
  for (int i = ntr; i < n; ++i) {
    for (int j = 0; j < d; ++j) kb[j] = GaussianKernel(p.x, i, p.x, m.basis()[j], kGamma);
    m.MarginsFromBasis(kb.data(), mg.data());
    wrong += (mg[1] > mg[0] ? 1 : 0) != p.label[i];
  }
  return static_cast<double>(wrong) / (n - ntr);
}

struct CurvePoint {
  int seen, basis;
  int64_t mistakes;
  double test_error;  // < 0: not measured at this point
};

struct OnlineRun {
  int basis = 0;
  double test_error_last = 0.0, test_error_refit = 0.0, online_error = 0.0;
  int64_t kernel_evals = 0, refactorisations = 0;
  // Drift of the incrementally updated state after the whole stream (detail runs only):
  // max |K_BB^-1 K_BB - I| and max |H - H_fresh| / max |H_fresh| over the classes.
  double gram_residual = -1.0, hessian_error = -1.0;
  int refit_iterations = 0;
  double seconds = 0.0;
  std::vector<double> add_seconds;  // per sample (only when timed)
  std::vector<CurvePoint> curve;
};

OnlineRun RunOnline(const NoisyHalfplane& p, double eta, int threads, bool detail) {
  OnlineOisvmOptions o;
  o.c = kC;
  o.eta = eta;
  o.threads = threads;
  OnlineOisvm m(2, o);
  const int ntr = p.num_train();
  auto kernel = [&](int i, int j) { return GaussianKernel(p.x, i, p.x, j, kGamma); };
  OnlineRun r;
  Timer total;
  for (int t = 0; t < ntr; ++t) {
    if (detail) {
      Timer one;
      m.Add(p.label[t], kernel);
      r.add_seconds.push_back(one.Seconds());
      const int seen = t + 1;
      if (seen % 100 == 0 || seen == ntr) {
        const bool test = seen % 1000 == 0 || seen == ntr;
        r.curve.push_back({seen, static_cast<int>(m.basis().size()), m.mistakes(),
                           test ? TestError(p, m) : -1.0});
      }
    } else {
      m.Add(p.label[t], kernel);
    }
  }
  r.basis = static_cast<int>(m.basis().size());
  r.online_error = static_cast<double>(m.mistakes()) / ntr;
  r.kernel_evals = m.kernel_evals();
  r.test_error_last = TestError(p, m);
  r.refit_iterations = m.Refit();
  r.seconds = total.Seconds();
  r.test_error_refit = TestError(p, m);
  r.refactorisations = m.refactorisations();
  if (detail) {
    const int d = r.basis;
    Matrix kbb(d, d), zs(ntr, d + 1);
    for (int j = 0; j < d; ++j)
      for (int k = 0; k < d; ++k) kbb(j, k) = kernel(m.basis()[j], m.basis()[k]);
    r.gram_residual = (m.GramInverse() * kbb - Matrix::Identity(d, d)).cwiseAbs().maxCoeff();
    for (int i = 0; i < ntr; ++i) {
      zs(i, 0) = 1.0;
      for (int j = 0; j < d; ++j) zs(i, j + 1) = kernel(i, m.basis()[j]);
    }
    r.hessian_error = 0.0;
    for (int c = 0; c < 2; ++c) {
      const std::vector<int> act = m.ActiveSet(c);
      Matrix za(static_cast<Eigen::Index>(act.size()), d + 1);
      for (size_t a = 0; a < act.size(); ++a) za.row(a) = zs.row(act[a]);
      Matrix h = kC * za.transpose() * za;
      h(0, 0) += m.options().bias_ridge;
      h.bottomRightCorner(d, d) += kbb;
      r.hessian_error = std::max(
          r.hessian_error, (m.Hessian(c) - h).cwiseAbs().maxCoeff() / h.cwiseAbs().maxCoeff());
    }
  }
  return r;
}

std::string Pct(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", 100.0 * v);
  return buf;
}

int Main(int argc, char** argv) {
  const Args args = Parse(argc, argv);
  std::filesystem::create_directories(args.out);
  const NoisyHalfplane p = MakeNoisyHalfplane(args.n, kFlip, args.seed);
  const int ntr = p.num_train(), nte = args.n - ntr;
  std::printf(
      "oisvm_bench n=%d train=%d test=%d seed=%llu flip=%.2f gamma=%.1f C=%.1f eta=%.3f "
      "threads=%d\n",
      args.n, ntr, nte, static_cast<unsigned long long>(args.seed), kFlip, kGamma, kC, kEta,
      args.threads);
  std::printf(
      "data: x ~ N(0, I2), w ~ N(0, I2), y = sign(w.x), %d labels flipped (random "
      "permutation); Bayes test error %.2f%%\n",
      static_cast<int>(std::lround(kFlip * args.n)), 100.0 * p.BayesTestError());
  std::ofstream timings(args.out + "/oisvm_timings.csv");
  timings << "what,samples,seconds\n";

  // 1. The demo run, timed per sample, with the curve.
  const OnlineRun main_run = RunOnline(p, kEta, args.threads, true);
  timings << "online_train_and_refit," << ntr << "," << main_run.seconds << "\n";
  std::printf(
      "\nonline OISVM: basis %d (%.2f%% of %d), test error %s%% (last solution), %s%% after "
      "Refit (%d Newton iterations), online error %s%%, %lld kernel evaluations in "
      "training, %lld refactorisations, %.2f s\n",
      main_run.basis, 100.0 * main_run.basis / ntr, ntr, Pct(main_run.test_error_last).c_str(),
      Pct(main_run.test_error_refit).c_str(), main_run.refit_iterations,
      Pct(main_run.online_error).c_str(), static_cast<long long>(main_run.kernel_evals),
      static_cast<long long>(main_run.refactorisations), main_run.seconds);
  std::printf(
      "drift of the updated state after %d samples: max |Kinv K - I| %.2e, Hessian "
      "relative error %.2e\n",
      ntr, main_run.gram_residual, main_run.hessian_error);
  std::printf("DOGMA demo (MATLAB, its own draw): basis %d, test error %s%%\n", kDogmaBasis,
              Pct(kDogmaError).c_str());
  {
    std::ofstream curve(args.out + "/oisvm_curve.csv");
    curve << "samples_seen,basis_size,online_mistakes,online_error,test_error\n";
    for (const CurvePoint& c : main_run.curve) {
      curve << c.seen << "," << c.basis << "," << c.mistakes << ","
            << static_cast<double>(c.mistakes) / c.seen << ",";
      if (c.test_error >= 0) curve << c.test_error;
      curve << "\n";
    }
  }

  // 2. libsvm on the same draw.
  int svm_svs = -1;
  double svm_error = -1.0;
  if (args.libsvm) {
    SvmOptions so;
    so.c = kC;
    so.threads = args.threads;
    const Matrix xtr = p.x.topRows(ntr);
    const std::vector<int> ytr(p.label.begin(), p.label.begin() + ntr);
    Timer t;
    const OneVsAllSvm svm = OneVsAllSvm::TrainRbf(xtr, ytr, 2, kGamma, so);
    const double train_s = t.Seconds();
    const std::vector<int> svs = svm.SupportVectors();
    svm_svs = static_cast<int>(svs.size());
    std::vector<double> row(ntr, 0.0), mg(2);
    int wrong = 0;
    for (int i = ntr; i < args.n; ++i) {
      for (int s : svs) row[s] = GaussianKernel(p.x, i, p.x, s, kGamma);
      svm.Margins(row.data(), mg.data());
      wrong += (mg[1] > mg[0] ? 1 : 0) != p.label[i];
    }
    svm_error = static_cast<double>(wrong) / nte;
    timings << "libsvm_train_2_binaries," << ntr << "," << train_s << "\n";
    std::printf(
        "libsvm C-SVC (same draw, C %.1f, gamma %.1f): %d SVs (union of the 2 one-vs-all "
        "problems), test error %s%%, %.2f s to train\n",
        kC, kGamma, svm_svs, Pct(svm_error).c_str(), train_s);
    std::printf("libsvm as quoted in issue 19 (comparable draw): ~%d SVs, ~%s%%\n",
                kLibsvmQuotedSvs, Pct(kLibsvmQuotedError).c_str());
    std::printf(
        "kernel evaluations per prediction (all classes): OISVM %d, libsvm %d (%.1fx "
        "fewer)\n",
        main_run.basis, svm_svs, static_cast<double>(svm_svs) / main_run.basis);
  }

  // 3. Per-sample update cost vs retraining the batch form on the samples seen so far.
  std::printf(
      "\nper-sample cost: online Add (mean over the 250 samples before n) vs retraining "
      "the batch OneVsAllOisvm on n samples (kernel matrix excluded, then its cost)\n");
  std::printf("%8s %14s %14s %14s %10s\n", "n", "online_ms", "batch_ms", "kernel_ms", "ratio");
  for (int n : {500, 1000, 2000, 4000, 10000}) {
    if (n > ntr) continue;
    double online = 0.0;
    for (int t = n - 250; t < n; ++t) online += main_run.add_seconds[t];
    online /= 250.0;
    timings << "online_add_mean_250," << n << "," << online << "\n";
    if (!args.batch || n > 4000) {  // the batch form needs the n x n kernel (800 MB at 10,000)
      std::printf("%8d %14.4f %14s %14s %10s\n", n, online * 1e3, "-", "-", "-");
      continue;
    }
    Timer tk;
    Matrix k(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) k(i, j) = GaussianKernel(p.x, i, p.x, j, kGamma);
    const double kernel_s = tk.Seconds();
    OisvmOptions bo;
    bo.c = kC;
    bo.eta = kEta;
    const std::vector<int> y(p.label.begin(), p.label.begin() + n);
    Timer tb;
    const OneVsAllOisvm batch = OneVsAllOisvm::Train(k, y, 2, bo);
    const double batch_s = tb.Seconds();
    timings << "batch_retrain," << n << "," << batch_s << "\n";
    timings << "batch_kernel_matrix," << n << "," << kernel_s << "\n";
    std::printf("%8d %14.4f %14.2f %14.2f %9.0fx\n", n, online * 1e3, batch_s * 1e3, kernel_s * 1e3,
                batch_s / online);
  }

  // 4. eta sweep.
  std::printf(
      "\neta sweep (same draw; online training, test error of the last solution and "
      "after Refit)\n");
  std::printf("%8s %8s %10s %10s %10s %14s %9s\n", "eta", "basis", "test_last", "test_refit",
              "online", "kernel_evals", "seconds");
  std::ofstream sweep(args.out + "/oisvm_eta_sweep.csv");
  sweep << "eta,basis_size,test_error_last,test_error_refit,online_error,train_kernel_evals,"
           "kernel_evals_per_prediction\n";
  for (double eta : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3}) {
    const OnlineRun r = eta == kEta ? main_run : RunOnline(p, eta, args.threads, false);
    sweep << eta << "," << r.basis << "," << r.test_error_last << "," << r.test_error_refit << ","
          << r.online_error << "," << r.kernel_evals << "," << r.basis << "\n";
    timings << "eta_sweep_" << eta << "," << ntr << "," << r.seconds << "\n";
    std::printf("%8.3f %8d %9s%% %9s%% %9s%% %14lld %9.2f\n", eta, r.basis,
                Pct(r.test_error_last).c_str(), Pct(r.test_error_refit).c_str(),
                Pct(r.online_error).c_str(), static_cast<long long>(r.kernel_evals), r.seconds);
  }

  // 5. Chapter-3-like: exp-chi2 kernel on noisy 9-class histograms.
  const int nf = args.chi2_frames;
  std::printf(
      "\nexp-chi2, 9 classes, %d training + 300 test histograms of 100 bins (class c peaks "
      "on bins c and c + 9; A = mean training chi2), C 10\n",
      nf);
  std::printf("%6s %8s %8s %12s %12s %14s %12s %10s\n", "eta", "basis", "same", "batch_s",
              "online_s", "per_frame_ms", "max|dm|", "acc");
  std::ofstream ch3(args.out + "/oisvm_chi2_9class.csv");
  ch3 << "eta,basis_size,same_basis_as_batch,max_abs_margin_difference_below_1e-6,accuracy\n";
  {
    Rng rng(DeriveSeed(args.seed, "chi2"));
    std::vector<int> ytr(nf), yte(300);
    for (int i = 0; i < nf; ++i) ytr[i] = static_cast<int>(rng.UniformInt(uint64_t{9}));
    for (int i = 0; i < 300; ++i) yte[i] = static_cast<int>(rng.UniformInt(uint64_t{9}));
    auto hist = [&](const std::vector<int>& y) {
      FeatureMatrix h(static_cast<Eigen::Index>(y.size()), 100);
      for (size_t i = 0; i < y.size(); ++i) {
        for (int b = 0; b < 100; ++b) h(i, b) = static_cast<float>(rng.Uniform());
        h(i, y[i]) += 0.7f;
        h(i, y[i] + 9) += 0.7f;
        h.row(i) /= h.row(i).sum();
      }
      return h;
    };
    const FeatureMatrix htr = hist(ytr), hte = hist(yte);
    const Matrix dtr = Chi2DistanceMatrix(htr), dte = Chi2DistanceMatrix(hte, htr);
    const double a = MeanPairDistance(dtr);
    const Matrix k = ExpChi2Kernel(dtr, a), kt = ExpChi2Kernel(dte, a);
    for (double eta : {0.1, 0.3, 0.5}) {
      OisvmOptions bo;
      bo.eta = eta;
      Timer tb;
      const OneVsAllOisvm batch = OneVsAllOisvm::Train(k, ytr, 9, bo);
      const double batch_s = tb.Seconds();
      OnlineOisvmOptions o;
      o.eta = eta;
      o.threads = args.threads;
      OnlineOisvm m(9, o);
      Timer to;
      double last100 = 0.0;
      for (int t = 0; t < nf; ++t) {
        Timer one;
        m.Add(ytr[t], [&](int i, int j) { return k(i, j); });
        if (t >= nf - 100) last100 += one.Seconds();
      }
      m.Refit();
      const double online_s = to.Seconds();
      const double diff = (m.Margins(kt) - batch.Margins(kt)).cwiseAbs().maxCoeff();
      const double acc = testing::Accuracy(ArgMaxRows(m.Margins(kt)), yte);
      const bool same = m.basis() == batch.basis();
      ch3 << eta << "," << m.basis().size() << "," << same << "," << (diff < 1e-6) << "," << acc
          << "\n";
      timings << "chi2_9class_batch_train_eta_" << eta << "," << nf << "," << batch_s << "\n";
      timings << "chi2_9class_online_train_refit_eta_" << eta << "," << nf << "," << online_s
              << "\n";
      timings << "chi2_9class_online_add_mean_100_eta_" << eta << "," << nf << "," << last100 / 100
              << "\n";
      std::printf("%6.2f %8zu %8s %12.3f %12.3f %14.3f %12.2e %9s%%\n", eta, m.basis().size(),
                  same ? "yes" : "no", batch_s, online_s, last100 / 100 * 1e3, diff,
                  Pct(acc).c_str());
    }
  }

  std::ofstream summary(args.out + "/oisvm_summary.csv");
  summary << "metric,value\n"
          << "seed," << args.seed << "\nsamples_train," << ntr << "\nsamples_test," << nte
          << "\nbayes_test_error," << p.BayesTestError() << "\noisvm_basis," << main_run.basis
          << "\noisvm_test_error_last," << main_run.test_error_last << "\noisvm_test_error_refit,"
          << main_run.test_error_refit << "\noisvm_online_error," << main_run.online_error
          << "\noisvm_train_kernel_evals," << main_run.kernel_evals << "\noisvm_refactorisations,"
          << main_run.refactorisations << "\noisvm_kernel_evals_per_prediction," << main_run.basis
          << "\noisvm_gram_inverse_residual," << main_run.gram_residual
          << "\noisvm_hessian_relative_error," << main_run.hessian_error;
  if (args.libsvm)
    summary << "\nlibsvm_svs," << svm_svs << "\nlibsvm_test_error," << svm_error
            << "\nlibsvm_kernel_evals_per_prediction," << svm_svs;
  summary << "\ndogma_reported_basis," << kDogmaBasis << "\ndogma_reported_test_error,"
          << kDogmaError << "\n";
  std::printf(
      "\nwrote "
      "%s/{oisvm_summary,oisvm_curve,oisvm_eta_sweep,oisvm_chi2_9class,oisvm_timings}.csv\n",
      args.out.c_str());
  return 0;
}

}  // namespace
}  // namespace hribench::learn

int main(int argc, char** argv) {
  try {
    return hribench::learn::Main(argc, argv);
  } catch (const hribench::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
