#include "core/util/read_observer.h"

#include <sys/stat.h>

namespace hribench {

namespace {
thread_local ReadObserver* current_observer = nullptr;
}  // namespace

bool StatFile(const std::string& path, FileStat* out) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return false;
  out->size = static_cast<uint64_t>(st.st_size);
  out->mtime_ns = static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  out->inode = static_cast<uint64_t>(st.st_ino);
  out->device = static_cast<uint64_t>(st.st_dev);
  return true;
}

ReadObserver* CurrentReadObserver() { return current_observer; }

ScopedReadObserver::ScopedReadObserver(ReadObserver* obs) : previous_(current_observer) {
  current_observer = obs;
}

ScopedReadObserver::~ScopedReadObserver() { current_observer = previous_; }

}  // namespace hribench
