#include "core/learn/svm.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/learn/serialize.h"
#include "core/util/error.h"
#include "core/util/parallel.h"

namespace hribench::learn {
namespace {
void Silent(const char*) {}
// libsvm's cache per problem: the option, or (0) the whole n x n matrix of floats plus libsvm's
// per-row bookkeeping, never under libsvm's default of 100 MB.
double CacheMb(const SvmOptions& o, int n) {
  if (o.cache_mb > 0.0) return o.cache_mb;
  const double whole = (static_cast<double>(n) * n * sizeof(float) + 64.0 * n) / 1048576.0;
  return std::max(100.0, 1.05 * whole + 1.0);
}
std::once_flag g_silence_once;
// One C-SVC per class on the libsvm rows (precomputed-kernel or feature layout).
std::vector<BinarySvm> TrainBinaries(std::vector<svm_node*>& rows, const std::vector<int>& labels,
                                     int num_classes, const SvmOptions& options, int kernel_type,
                                     double gamma) {
  const int n = static_cast<int>(labels.size());
  std::vector<BinarySvm> binaries(num_classes);
  ParallelFor(static_cast<size_t>(num_classes), options.threads, [&](size_t c) {
    BinarySvm& bin = binaries[c];
    std::vector<double> y(n);
    int positives = 0;
    for (int i = 0; i < n; ++i) {
      y[i] = labels[i] == static_cast<int>(c) ? 1.0 : -1.0;
      positives += labels[i] == static_cast<int>(c);
    }
    if (positives == 0 || positives == n) {
      bin.rho = positives == 0 ? 1e9 : -1e9;
      return;
    }
    svm_problem prob;
    prob.l = n;
    prob.y = y.data();
    prob.x = rows.data();
    svm_parameter param{};
    param.svm_type = C_SVC;
    param.kernel_type = kernel_type;
    param.gamma = gamma;
    param.cache_size = CacheMb(options, n);
    param.eps = options.epsilon;
    param.C = options.c;
    param.shrinking = options.shrinking ? 1 : 0;
    param.probability = 0;
    param.nr_weight = 0;
    const char* perr = svm_check_parameter(&prob, &param);
    HRIBENCH_CHECK_MSG(perr == nullptr, "libsvm parameter: ", perr ? perr : "");
    svm_model* m = svm_train(&prob, &param);
    // libsvm's decision value is positive for model->label[0], the first label it met.
    const double sign = m->label[0] == 1 ? 1.0 : -1.0;
    bin.sv.resize(m->l);
    bin.coef.resize(m->l);
    for (int s = 0; s < m->l; ++s) {
      bin.sv[s] = m->sv_indices[s] - 1;
      bin.coef[s] = sign * m->sv_coef[0][s];
    }
    bin.rho = sign * m->rho[0];
    svm_free_and_destroy_model(&m);
  });
  return binaries;
}

}  // namespace

std::string SvmOptions::Check() const {
  if (!(c > 0.0)) return StrCat("svm.c must be > 0, got ", c);
  if (!(epsilon > 0.0)) return StrCat("svm.epsilon must be > 0, got ", epsilon);
  if (!(cache_mb >= 0.0)) return StrCat("svm.cache_mb must be >= 0 (0 = whole Q), got ", cache_mb);
  if (threads < 0) return "svm.threads must be >= 0";
  return "";
}

OneVsAllSvm OneVsAllSvm::TrainRbf(const Matrix& x, const std::vector<int>& labels, int num_classes,
                                  double gamma, const SvmOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  if (!(gamma > 0.0)) throw Error(StrCat("svm.gamma must be > 0, got ", gamma));
  const int n = static_cast<int>(x.rows()), dim = static_cast<int>(x.cols());
  HRIBENCH_CHECK(static_cast<int>(labels.size()) == n && num_classes > 0);
  for (int l : labels) HRIBENCH_CHECK_MSG(l >= 0 && l < num_classes, "label ", l, " out of range");
  std::call_once(g_silence_once, [] { svm_set_print_string_function(&Silent); });
  // Dense feature layout: nodes 1..dim, then the terminator.
  std::vector<svm_node> nodes(static_cast<size_t>(n) * (dim + 1));
  std::vector<svm_node*> rows(n);
  for (int i = 0; i < n; ++i) {
    svm_node* r = &nodes[static_cast<size_t>(i) * (dim + 1)];
    rows[i] = r;
    for (int j = 0; j < dim; ++j) r[j] = svm_node{j + 1, x(i, j)};
    r[dim] = svm_node{-1, 0.0};
  }
  OneVsAllSvm model;
  model.num_train_ = n;
  model.binaries_ = TrainBinaries(rows, labels, num_classes, options, RBF, gamma);
  return model;
}

OneVsAllSvm OneVsAllSvm::Train(const Matrix& k_train, const std::vector<int>& labels,
                               int num_classes, const SvmOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error(err);
  const int n = static_cast<int>(k_train.rows());
  HRIBENCH_CHECK(k_train.cols() == n && static_cast<int>(labels.size()) == n && num_classes > 0);
  for (int l : labels) HRIBENCH_CHECK_MSG(l >= 0 && l < num_classes, "label ", l, " out of range");
  std::call_once(g_silence_once, [] { svm_set_print_string_function(&Silent); });

  // Precomputed-kernel layout: node 0 = sample serial number (1-based), nodes 1..n = K(i, j).
  std::vector<svm_node> nodes(static_cast<size_t>(n) * (n + 2));
  std::vector<svm_node*> rows(n);
  for (int i = 0; i < n; ++i) {
    svm_node* r = &nodes[static_cast<size_t>(i) * (n + 2)];
    rows[i] = r;
    r[0].index = 0;
    r[0].value = i + 1;
    for (int j = 0; j < n; ++j) {
      r[j + 1].index = j + 1;
      r[j + 1].value = k_train(i, j);
    }
    r[n + 1].index = -1;
    r[n + 1].value = 0.0;
  }

  OneVsAllSvm model;
  model.num_train_ = n;
  model.binaries_ = TrainBinaries(rows, labels, num_classes, options, PRECOMPUTED, 0.0);
  return model;
}

void OneVsAllSvm::Margins(const double* k_row, double* margins) const {
  for (size_t c = 0; c < binaries_.size(); ++c) {
    const BinarySvm& b = binaries_[c];
    double s = -b.rho;
    for (size_t i = 0; i < b.sv.size(); ++i) s += b.coef[i] * k_row[b.sv[i]];
    margins[c] = s;
  }
}

Matrix OneVsAllSvm::Margins(const Matrix& k_test) const {
  HRIBENCH_CHECK_MSG(k_test.cols() == num_train_, "kernel has ", k_test.cols(),
                     " columns, model was trained on ", num_train_);
  Matrix out(k_test.rows(), num_classes());
  std::vector<double> row(num_train_), m(num_classes());
  for (Eigen::Index i = 0; i < k_test.rows(); ++i) {
    for (int j = 0; j < num_train_; ++j) row[j] = k_test(i, j);
    Margins(row.data(), m.data());
    for (int c = 0; c < num_classes(); ++c) out(i, c) = m[c];
  }
  return out;
}

std::vector<int> OneVsAllSvm::Predict(const Matrix& k_test) const {
  return ArgMaxRows(Margins(k_test));
}

std::vector<int> OneVsAllSvm::SupportVectors() const {
  std::vector<int> all;
  for (const auto& b : binaries_) all.insert(all.end(), b.sv.begin(), b.sv.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

std::string OneVsAllSvm::Summary() const {
  return StrCat(num_classes(), " classes, ", SupportVectors().size(), " SVs (union) of ",
                num_train_, " training samples");
}

std::string OneVsAllSvm::Serialize() const {
  Matrix head(1, 2);
  head << num_train_, num_classes();
  std::vector<std::string> parts{SerializeMatrix(head)};
  for (const BinarySvm& b : binaries_) {
    Matrix m(static_cast<Eigen::Index>(b.sv.size()) + 1, 2);
    m(0, 0) = b.rho;
    m(0, 1) = static_cast<double>(b.sv.size());
    for (size_t i = 0; i < b.sv.size(); ++i) m(i + 1, 0) = b.sv[i], m(i + 1, 1) = b.coef[i];
    parts.push_back(SerializeMatrix(m));
  }
  return PackParts(parts);
}

OneVsAllSvm OneVsAllSvm::Deserialize(const std::string& bytes) {
  const std::vector<std::string> parts = UnpackParts(bytes, "svm model");
  if (parts.empty()) throw Error("svm model: no header");
  const Matrix head = DeserializeMatrix(parts[0]);
  if (head.rows() != 1 || head.cols() != 2 || head(0, 1) + 1 != static_cast<double>(parts.size()))
    throw Error("svm model: bad header");
  OneVsAllSvm model;
  model.num_train_ = static_cast<int>(head(0, 0));
  for (size_t c = 1; c < parts.size(); ++c) {
    const Matrix m = DeserializeMatrix(parts[c]);
    if (m.cols() != 2 || m.rows() < 1 || m(0, 1) + 1 != static_cast<double>(m.rows()))
      throw Error(StrCat("svm model: class ", c - 1, " is malformed"));
    BinarySvm b;
    b.rho = m(0, 0);
    for (Eigen::Index i = 1; i < m.rows(); ++i) {
      const int sv = static_cast<int>(m(i, 0));
      if (sv < 0 || sv >= model.num_train_)
        throw Error(
            StrCat("svm model: support vector ", sv, " outside [0, ", model.num_train_, ")"));
      b.sv.push_back(sv);
      b.coef.push_back(m(i, 1));
    }
    model.binaries_.push_back(std::move(b));
  }
  return model;
}

std::vector<int> ArgMaxRows(const Matrix& m) {
  std::vector<int> out(m.rows(), 0);
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Eigen::Index best = 0;
    for (Eigen::Index c = 1; c < m.cols(); ++c)
      if (m(i, c) > m(i, best)) best = c;
    out[i] = static_cast<int>(best);
  }
  return out;
}

}  // namespace hribench::learn
