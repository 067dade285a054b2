#include "core/learn/serialize.h"

#include <cstdint>
#include <cstring>

#include "core/util/error.h"

namespace hribench::learn {
namespace {
template <typename T>
std::string Write(char tag, int64_t rows, int64_t cols, const T* row_major) {
  std::string out("HRBM");
  out.push_back(tag);
  out.append(reinterpret_cast<const char*>(&rows), 8);
  out.append(reinterpret_cast<const char*>(&cols), 8);
  out.append(reinterpret_cast<const char*>(row_major), sizeof(T) * rows * cols);
  return out;
}
template <typename T>
const T* Read(const char* b, size_t size, char tag, int64_t* rows, int64_t* cols) {
  if (size < 21 || std::memcmp(b, "HRBM", 4) != 0 || b[4] != tag)
    throw Error(StrCat("matrix blob: bad header (expected HRBM", tag, ")"));
  std::memcpy(rows, b + 5, 8);
  std::memcpy(cols, b + 13, 8);
  if (*rows < 0 || *cols < 0 || size != 21 + sizeof(T) * (*rows) * (*cols))
    throw Error(StrCat("matrix blob: size ", size, " does not match ", *rows, "x", *cols));
  return reinterpret_cast<const T*>(b + 21);
}
template <typename T>
const T* Read(const std::string& b, char tag, int64_t* rows, int64_t* cols) {
  return Read<T>(b.data(), b.size(), tag, rows, cols);
}
}  // namespace

std::string SerializeMatrix(const FeatureMatrix& m) {
  return Write('f', m.rows(), m.cols(), m.data());
}
std::string SerializeMatrix(const Matrix& m) {
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
  return Write('d', r.rows(), r.cols(), r.data());
}
FeatureMatrix DeserializeFeatureMatrix(const std::string& b) {
  return DeserializeFeatureMatrix(b.data(), b.size());
}
FeatureMatrix DeserializeFeatureMatrix(const char* b, size_t size) {
  int64_t r = 0, c = 0;
  const float* p = Read<float>(b, size, 'f', &r, &c);
  FeatureMatrix m(r, c);
  if (r > 0 && c > 0) std::memcpy(m.data(), p, sizeof(float) * r * c);
  return m;
}
Matrix DeserializeMatrix(const std::string& b) {
  int64_t r = 0, c = 0;
  const double* p = Read<double>(b, 'd', &r, &c);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(r, c);
  if (r > 0 && c > 0) std::memcpy(m.data(), p, sizeof(double) * r * c);
  return m;
}

std::string PackParts(const std::vector<std::string>& parts) {
  std::string out("HRBP");
  const uint64_t n = parts.size();
  out.append(reinterpret_cast<const char*>(&n), 8);
  for (const auto& p : parts) {
    const uint64_t size = p.size();
    out.append(reinterpret_cast<const char*>(&size), 8);
  }
  for (const auto& p : parts) out += p;
  return out;
}

std::vector<std::string> UnpackParts(const std::string& b, const char* what, size_t expected) {
  if (b.size() < 12 || std::memcmp(b.data(), "HRBP", 4) != 0)
    throw Error(StrCat(what, ": bad header (expected HRBP)"));
  uint64_t n = 0;
  std::memcpy(&n, b.data() + 4, 8);
  if (n > (b.size() - 12) / 8)
    throw Error(StrCat(what, ": ", n, " parts do not fit in ", b.size(), " bytes"));
  if (expected != 0 && n != expected)
    throw Error(StrCat(what, ": ", n, " parts, expected ", expected));
  size_t off = 12 + 8 * n;
  std::vector<std::string> parts(n);
  for (uint64_t i = 0; i < n; ++i) {
    uint64_t size = 0;
    std::memcpy(&size, b.data() + 12 + 8 * i, 8);
    if (size > b.size() - off)
      throw Error(StrCat(what, ": part ", i, " of ", size, " bytes runs past the end"));
    parts[i] = b.substr(off, size);
    off += size;
  }
  if (off != b.size()) throw Error(StrCat(what, ": ", b.size() - off, " trailing bytes"));
  return parts;
}

}  // namespace hribench::learn
