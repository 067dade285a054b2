#include "experiments/chapter3/classify.h"

#include <algorithm>

#include "core/eval/accuracy.h"
#include "core/eval/folds.h"
#include "core/learn/chi2.h"
#include "core/learn/serialize.h"
#include "core/util/error.h"
#include "core/util/parallel.h"

namespace hribench::exp::ch3 {
namespace {

// Rows/columns of a float distance matrix, as double (learn::Slice on the float original: the
// values are the same, without a double copy of the whole matrix).
Matrix SliceAsDouble(const FeatureMatrix& m, const std::vector<int>& rows,
                     const std::vector<int>& cols) {
  Matrix out(rows.size(), cols.size());
  for (size_t j = 0; j < cols.size(); ++j)
    for (size_t i = 0; i < rows.size(); ++i) out(i, j) = m(rows[i], cols[j]);
  return out;
}

}  // namespace

learn::OnlineOisvmOptions OnlineOptions(const ClassifierOptions& co, int threads) {
  learn::OnlineOisvmOptions o;
  o.c = co.oisvm_options.c;
  o.eta = co.oisvm_options.eta;
  o.max_newton = co.oisvm_options.max_newton;
  o.threads = threads;  // per-class updates; results do not depend on it
  return o;
}

learn::OneVsAllOisvm TrainOnlineOisvm(const Matrix& k_train, const std::vector<int>& y, int classes,
                                      const ClassifierOptions& co) {
  learn::OnlineOisvm online(classes, OnlineOptions(co, co.svm.threads));
  auto kernel = [&](int i, int j) { return k_train(i, j); };
  for (int label : y) online.Add(label, kernel);
  online.Refit();
  return online.ToBatchModel();
}

TrainedModel TrainedModel::Train(const Matrix& k_train, const std::vector<int>& y, int classes,
                                 const ClassifierOptions& co, double a) {
  TrainedModel m;
  m.is_oisvm = co.oisvm();
  m.a = a;
  if (co.online())
    m.oisvm = TrainOnlineOisvm(k_train, y, classes, co);
  else if (co.oisvm())
    m.oisvm = learn::OneVsAllOisvm::Train(k_train, y, classes, co.oisvm_options);
  else
    m.svm = learn::OneVsAllSvm::Train(k_train, y, classes, co.svm);
  return m;
}
Matrix TrainedModel::Margins(const Matrix& k_test) const {
  return is_oisvm ? oisvm.Margins(k_test) : svm.Margins(k_test);
}
void TrainedModel::Margins(const double* k_row, double* margins) const {
  if (is_oisvm)
    oisvm.Margins(k_row, margins);
  else
    svm.Margins(k_row, margins);
}
std::vector<int> TrainedModel::Vectors() const {
  if (!is_oisvm) return svm.SupportVectors();
  std::vector<int> b = oisvm.basis();
  std::sort(b.begin(), b.end());
  return b;
}

Evaluation TrainTest(Matrix d_train, Matrix d_test, const std::vector<int>& y_train,
                     const std::vector<int>& y_test, int classes, const ClassifierOptions& co) {
  const double a = learn::MeanPairDistance(d_train);
  const double aa = a > 0 ? a : 1.0;
  learn::ExpChi2KernelInPlace(&d_train, aa);
  const TrainedModel svm = TrainedModel::Train(d_train, y_train, classes, co, aa);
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
                                        const ClassifierOptions& co, TrainedModel* model) {
  const double a = learn::MeanPairDistance(d_train);
  const double aa = a > 0 ? a : 1.0;
  learn::ExpChi2KernelInPlace(&d_train, aa);
  const TrainedModel svm = TrainedModel::Train(d_train, y_train, classes, co, aa);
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
std::string PackEvaluations(const std::vector<Evaluation>& evals,
                            const std::vector<std::string>& extra) {
  std::vector<std::string> parts;
  for (const auto& e : evals) parts.push_back(learn::SerializeMatrix(e.margins));
  parts.insert(parts.end(), extra.begin(), extra.end());
  return learn::PackParts(parts);
}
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

std::vector<double> CrossValidate(const FeatureMatrix& d, const std::vector<int>& y,
                                  const std::vector<int>& folds, int num_folds, int classes,
                                  const ClassifierOptions& co, int threads) {
  std::vector<double> acc(num_folds, 0.0);
  ParallelFor(static_cast<size_t>(num_folds), threads, [&](size_t f) {
    const std::vector<int> tr = eval::FoldTrain(folds, static_cast<int>(f));
    const std::vector<int> te = eval::FoldTest(folds, static_cast<int>(f));
    std::vector<int> ytr, yte;
    for (int i : tr) ytr.push_back(y[i]);
    for (int i : te) yte.push_back(y[i]);
    ClassifierOptions one = co;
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

}  // namespace hribench::exp::ch3
