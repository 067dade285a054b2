// Input fingerprinting hook: every file read through ReadFile or Sha256File is reported to the
// observer installed on the reading thread, with the identity the file had when it was opened.
// ParallelFor carries the caller's observer into its worker threads, so a job (or stage) that
// installs one sees every file its loaders read, on whichever thread. The core only reports; what
// is recorded and how it is keyed is the runner's business (experiments/inputs.h).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hribench {

// A file's identity on disk: what a hash cache compares before it rehashes (DVC, Snakemake).
struct FileStat {
  uint64_t size = 0;
  int64_t mtime_ns = 0;  // modification time, nanoseconds since the epoch
  uint64_t inode = 0;
  uint64_t device = 0;
  bool operator==(const FileStat& o) const {
    return size == o.size && mtime_ns == o.mtime_ns && inode == o.inode && device == o.device;
  }
  bool operator!=(const FileStat& o) const { return !(*this == o); }
};

// stat(2) of `path` (following symlinks); false if it does not exist or cannot be read.
bool StatFile(const std::string& path, FileStat* out);

class ReadObserver {
 public:
  virtual ~ReadObserver() = default;
  // `path` as the reader gave it; `st` taken on the open file before reading; `bytes` everything
  // read (empty view and `hashed` set when the reader hashed the file itself: Sha256File).
  virtual void OnRead(const std::string& path, const FileStat& st, std::string_view bytes,
                      const std::string* hashed) = 0;
};

// The observer of the calling thread (nullptr: none).
ReadObserver* CurrentReadObserver();

// Installs `obs` on this thread for the scope's lifetime (nullptr uninstalls), restoring the
// previous one afterwards.
class ScopedReadObserver {
 public:
  explicit ScopedReadObserver(ReadObserver* obs);
  ~ScopedReadObserver();
  ScopedReadObserver(const ScopedReadObserver&) = delete;
  ScopedReadObserver& operator=(const ScopedReadObserver&) = delete;

 private:
  ReadObserver* previous_;
};

}  // namespace hribench
