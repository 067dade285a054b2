// The byte codec of stage artifacts shared by the chapters (issue 13's "one artifact codec"):
// PODs and length-prefixed vectors of PODs, in host byte order (a cache is not moved between
// architectures). A short read throws hribench::Error "<label>: truncated stage artifact".
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace hribench::exp {

class ArtifactWriter {
 public:
  template <typename T>
  void Pod(const T& v) {
    s_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <typename T>
  void Vec(const std::vector<T>& v) {
    Pod<uint64_t>(v.size());
    s_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string str() && { return std::move(s_); }

 private:
  std::string s_;
};

class ArtifactReader {
 public:
  ArtifactReader(const std::string& s, const char* label) : s_(s), label_(label) {}
  template <typename T>
  T Pod() {
    Need(sizeof(T));
    T v;
    std::memcpy(&v, s_.data() + off_, sizeof(T));
    off_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> Vec() {
    const uint64_t n = Pod<uint64_t>();
    Need(n * sizeof(T));
    std::vector<T> v(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), s_.data() + off_, n * sizeof(T));
    off_ += n * sizeof(T);
    return v;
  }

 private:
  void Need(size_t n) const {
    if (off_ + n > s_.size()) throw Error(StrCat(label_, ": truncated stage artifact"));
  }
  const std::string& s_;
  const char* label_;
  size_t off_ = 0;
};

}  // namespace hribench::exp
