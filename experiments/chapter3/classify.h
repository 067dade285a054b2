// The classifiers of thesis 3.1 on precomputed chi2 distances: exp-chi2 kernel (A = mean training
// distance), one-vs-all C-SVC or OISVM, block cross-validation, and the codecs that store trained
// models and evaluations in the stage cache.
#pragma once

#include <string>
#include <vector>

#include "core/learn/oisvm.h"
#include "core/learn/oisvm_online.h"
#include "core/learn/svm.h"
#include "core/learn/types.h"
#include "experiments/chapter3/options.h"

namespace hribench::exp::ch3 {

using learn::FeatureMatrix;
using learn::Matrix;

struct Evaluation {
  double accuracy = 0;  // percent
  Matrix margins;       // test x classes
  std::vector<int> predicted;
};

// A trained model with its kernel normaliser (also used for the per-frame timings of Tables 3.1,
// 3.2).
struct TrainedModel {
  bool is_oisvm = false;
  learn::OneVsAllSvm svm;
  learn::OneVsAllOisvm oisvm;
  double a = 1.0;  // K = exp(-chi2 / a)
  static TrainedModel Train(const Matrix& k_train, const std::vector<int>& y, int classes,
                            const ClassifierOptions& co, double a);
  Matrix Margins(const Matrix& k_test) const;
  void Margins(const double* k_row, double* margins) const;
  // Training samples a test sample is compared with: support vectors (union) or the basis.
  std::vector<int> Vectors() const;
};

// The online OISVM's options from the job's (C, eta, Newton iterations), with `threads`.
learn::OnlineOisvmOptions OnlineOptions(const ClassifierOptions& co, int threads);
// params.classifier = oisvm_online: the training frames offered one by one in training order,
// then Refit, as the batch form's type (same basis and margins as OneVsAllOisvm::Train up to
// rounding, tested in chapter3_test).
learn::OneVsAllOisvm TrainOnlineOisvm(const Matrix& k_train, const std::vector<int>& y, int classes,
                                      const ClassifierOptions& co);

// Trains on the training block of a distance matrix and evaluates on the test rows. Takes the
// matrices by value and turns them into kernels in place (callers move them in).
Evaluation TrainTest(Matrix d_train, Matrix d_test, const std::vector<int>& y_train,
                     const std::vector<int>& y_test, int classes, const ClassifierOptions& co);
// Trains once and evaluates on the test sequences, whose rows are stacked in order in d_test.
// `model`, when given, receives the trained classifier.
std::vector<Evaluation> TrainTestBlocks(Matrix d_train, Matrix d_test,
                                        const std::vector<int>& y_train,
                                        const std::vector<std::vector<int>>& y_tests, int classes,
                                        const ClassifierOptions& co, TrainedModel* model = nullptr);
// Accuracy of each fold of the block cross-validation on one training distance matrix.
std::vector<double> CrossValidate(const FeatureMatrix& d, const std::vector<int>& y,
                                  const std::vector<int>& folds, int num_folds, int classes,
                                  const ClassifierOptions& co, int threads);
// Pairwise squared Euclidean distances (PCA features, Gaussian kernel).
Matrix SquaredEuclidean(const FeatureMatrix& x, const FeatureMatrix& y);

// Evaluations and models packed for the stage cache (stages "ch3_single", "ch3_dlc", "ch3_pca_*"),
// so a killed run resumes after the last finished descriptor, pair or PCA fold instead of
// retraining every SVM. Margins are stored as double, bit for bit; predictions and accuracies
// are recomputed from them on load, so a reused stage gives exactly the tables of a fresh one.
std::string PackModel(const TrainedModel& m);
TrainedModel UnpackModel(const std::string& bytes);
// Parts: the per-test margins, then `extra`.
std::string PackEvaluations(const std::vector<Evaluation>& evals,
                            const std::vector<std::string>& extra);
// Inverse of PackEvaluations for the test label lists `y_tests`; `extra` receives the rest.
std::vector<Evaluation> UnpackEvaluations(const std::string& bytes,
                                          const std::vector<std::vector<int>>& y_tests,
                                          size_t num_extra, std::vector<std::string>* extra);
std::string PackDoubles(const std::vector<double>& v);
std::vector<double> UnpackDoubles(const std::string& bytes, size_t expected);

}  // namespace hribench::exp::ch3
