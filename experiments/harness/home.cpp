#include "experiments/harness/home.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "experiments/harness/text.h"

namespace hribench::exp {

namespace fs = std::filesystem;

namespace {

std::string FindHome() {
  if (const char* env = std::getenv("HRIBENCH_HOME"); env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = exe.parent_path() / ".." / "share" / "hribench";
    if (fs::is_directory(share, ec)) return fs::weakly_canonical(share, ec).string();
    // The build tree's marker, beside the executable or (for test programs in the build tree's
    // subfolders) a few folders above it.
    fs::path dir = exe.parent_path();
    for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      std::ifstream marker(dir / "hribench-home");
      std::string src;
      if (marker && std::getline(marker, src) && fs::is_directory(Trim(src), ec)) return Trim(src);
      if (dir == dir.root_path()) break;
    }
  }
  return fs::current_path(ec).string();
}

}  // namespace

std::string HomeDir() {
  static const std::string home = FindHome();
  return home;
}

std::string ReferenceDir() { return HomeDir() + "/results/reference/thesis"; }

std::string ResolveDataPath(const std::string& path) {
  std::error_code ec;
  if (path.empty() || fs::path(path).is_absolute() || fs::exists(path, ec)) return path;
  const fs::path alt = fs::path(HomeDir()) / path;
  return fs::exists(alt, ec) ? alt.string() : path;
}

}  // namespace hribench::exp
