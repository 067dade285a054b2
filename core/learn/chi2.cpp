#include "core/learn/chi2.h"

#include <immintrin.h>

#include <cmath>
#include <cstdlib>

#include "core/util/error.h"
#include "core/util/parallel.h"

namespace hribench::learn {

std::string Chi2KernelOptions::Check() const {
  if (!std::isfinite(a)) return "chi2 kernel: a must be finite (<= 0 selects the mean chi2)";
  if (threads < 0) return "chi2 kernel: threads must be >= 0";
  return "";
}

double Chi2Distance(const float* a, const float* b, int dim) {
  double s = 0.0;
  for (int i = 0; i < dim; ++i) {
    const double sum = static_cast<double>(a[i]) + b[i];
    if (sum > 0.0) {
      const double diff = static_cast<double>(a[i]) - b[i];
      s += diff * diff / sum;
    }
  }
  return s;
}

namespace {

// y rows in blocks of 4, interleaved by dimension: block b holds y(4b + l, k) at [b][4 k + l]
// (rows past the end are zeros; their results are never stored).
std::vector<float> InterleaveFour(const FeatureMatrix& y) {
  const Eigen::Index m = y.rows(), dim = y.cols();
  const Eigen::Index blocks = (m + 3) / 4;
  std::vector<float> out(static_cast<size_t>(blocks * 4 * dim), 0.f);
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index k = 0; k < dim; ++k)
      out[static_cast<size_t>((j / 4) * 4 * dim + 4 * k + j % 4)] = y(j, k);
  return out;
}

// chi2(x, y_l) for the four rows l of an interleaved block, one AVX2 lane per pair. Each lane does
// exactly the double operations of Chi2Distance in the same order (no FMA; a term whose sum is
// not > 0 adds +0.0, which leaves the sum unchanged), so the results are bit-identical to the
// scalar loop: tables do not depend on which path ran.
__attribute__((target("avx2"))) void Chi2FourAvx2(const float* x, const float* yb, int dim,
                                                  double* out) {
  __m256d s = _mm256_setzero_pd();
  const __m256d zero = _mm256_setzero_pd();
  for (int k = 0; k < dim; ++k) {
    const __m256d a = _mm256_set1_pd(static_cast<double>(x[k]));
    const __m256d b = _mm256_cvtps_pd(_mm_loadu_ps(yb + 4 * k));
    const __m256d sum = _mm256_add_pd(a, b);
    const __m256d diff = _mm256_sub_pd(a, b);
    const __m256d term = _mm256_div_pd(_mm256_mul_pd(diff, diff), sum);
    s = _mm256_add_pd(s, _mm256_and_pd(term, _mm256_cmp_pd(sum, zero, _CMP_GT_OQ)));
  }
  _mm256_storeu_pd(out, s);
}

bool UseAvx2() {
  static const bool use =
      __builtin_cpu_supports("avx2") && std::getenv("HRIBENCH_NO_AVX2") == nullptr;
  return use;
}

// Row i of D against the y rows [j0, m), into d(i, j) (d column-major).
void Chi2Row(const float* xi, const FeatureMatrix& y, const std::vector<float>& yb, Eigen::Index j0,
             Matrix* d, Eigen::Index i) {
  const int dim = static_cast<int>(y.cols());
  const Eigen::Index m = y.rows();
  if (yb.empty()) {
    for (Eigen::Index j = j0; j < m; ++j) (*d)(i, j) = Chi2Distance(xi, y.row(j).data(), dim);
    return;
  }
  double four[4];
  for (Eigen::Index b = j0 / 4; b * 4 < m; ++b) {
    Chi2FourAvx2(xi, yb.data() + static_cast<size_t>(b * 4 * dim), dim, four);
    for (Eigen::Index l = 0; l < 4; ++l) {
      const Eigen::Index j = 4 * b + l;
      if (j >= j0 && j < m) (*d)(i, j) = four[l];
    }
  }
}

}  // namespace

bool Chi2UsesAvx2() { return UseAvx2(); }

Matrix Chi2DistanceMatrix(const FeatureMatrix& x, const FeatureMatrix& y, int threads) {
  HRIBENCH_CHECK_MSG(x.cols() == y.cols(), "chi2: ", x.cols(), " vs ", y.cols(), " columns");
  Matrix d(x.rows(), y.rows());
  const std::vector<float> yb = UseAvx2() ? InterleaveFour(y) : std::vector<float>();
  ParallelFor(static_cast<size_t>(x.rows()), threads, [&](size_t i) {
    Chi2Row(x.row(i).data(), y, yb, 0, &d, static_cast<Eigen::Index>(i));
  });
  return d;
}

Matrix Chi2DistanceMatrix(const FeatureMatrix& x, int threads) {
  const Eigen::Index n = x.rows();
  Matrix d = Matrix::Zero(n, n);
  const std::vector<float> xb = UseAvx2() ? InterleaveFour(x) : std::vector<float>();
  ParallelFor(static_cast<size_t>(n), threads, [&](size_t i) {
    Chi2Row(x.row(i).data(), x, xb, static_cast<Eigen::Index>(i) + 1, &d,
            static_cast<Eigen::Index>(i));
  });
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) d(j, i) = d(i, j);
  return d;
}

double MeanPairDistance(const Matrix& d, const std::vector<int>& indices) {
  HRIBENCH_CHECK(d.rows() == d.cols());
  double s = 0.0;
  double count = 0.0;
  if (indices.empty()) {
    for (Eigen::Index j = 0; j < d.cols(); ++j)
      for (Eigen::Index i = 0; i < j; ++i) s += d(i, j);
    count = 0.5 * static_cast<double>(d.rows()) * static_cast<double>(d.rows() - 1);
  } else {
    for (size_t b = 0; b < indices.size(); ++b)
      for (size_t a = 0; a < b; ++a) s += d(indices[a], indices[b]);
    count = 0.5 * static_cast<double>(indices.size()) * static_cast<double>(indices.size() - 1);
  }
  return count > 0 ? s / count : 0.0;
}

Matrix ExpChi2Kernel(const Matrix& d, double a) {
  HRIBENCH_CHECK_MSG(a > 0.0, "exp-chi2 kernel needs A > 0, got ", a);
  return (-d.array() / a).exp().matrix();
}

void ExpChi2KernelInPlace(Matrix* d, double a) {
  HRIBENCH_CHECK_MSG(a > 0.0, "exp-chi2 kernel needs A > 0, got ", a);
  // Coefficient-wise, so writing into the operand is safe (same expression as ExpChi2Kernel).
  *d = (-d->array() / a).exp().matrix();
}

Matrix Slice(const Matrix& m, const std::vector<int>& rows, const std::vector<int>& cols) {
  Matrix out(rows.size(), cols.size());
  for (size_t j = 0; j < cols.size(); ++j)
    for (size_t i = 0; i < rows.size(); ++i) out(i, j) = m(rows[i], cols[j]);
  return out;
}

}  // namespace hribench::learn
