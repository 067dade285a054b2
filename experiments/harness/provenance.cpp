// Provenance of a run folder (git, compiler, libraries, machine) and the run folder itself.
#include <sys/utsname.h>

#include <chrono>
#include <ctime>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/parallel.h"
#include "experiments/harness/home.h"
#include "experiments/harness/process.h"
#include "experiments/harness/runner.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

namespace fs = std::filesystem;

nlohmann::json BaseProvenance() {
  nlohmann::json p;
  // The commit of the tree the binary runs from when that is a git checkout (a rebuilt but
  // uncommitted tree shows as dirty), else the commit it was built from.
  const std::string src = HomeDir();
  const ProcessResult head = RunProcess({"git", "-C", src, "rev-parse", "HEAD"});
  std::string commit = head.code == 0 ? Trim(head.out) : "";
  if (commit.empty()) commit = HRIBENCH_GIT_COMMIT;
  p["git_commit"] = commit;
  const ProcessResult status =
      RunProcess({"git", "-C", src, "status", "--porcelain", "--untracked-files=no"});
  p["git_dirty"] = status.code == 0 && !Trim(status.out).empty();
  p["hribench_version"] = HRIBENCH_VERSION;
  p["home"] = src;  // where configs, reference tables and third_party were read from
#if defined(__clang__)
  p["compiler"] = std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  p["compiler"] = std::string("gcc ") + __VERSION__;
#endif
  struct utsname u;
  if (uname(&u) == 0) {
    p["machine"] = {
        {"system", u.sysname}, {"release", u.release}, {"arch", u.machine}, {"host", u.nodename}};
  }
  p["cores"] = HardwareThreads();
  nlohmann::json libs = nlohmann::json::object();
  const std::string out =
      RunProcess({"dpkg-query", "-W", "-f=${Package} ${Version}\\n", "libpcl-dev", "libopencv-dev",
                  "libeigen3-dev", "libsvm-dev", "libceres-dev", "libyaml-cpp-dev", "libvlfeat-dev",
                  "libembree-dev", "gnuplot-nox"})
          .out;
  size_t pos = 0;
  while (pos < out.size()) {
    size_t nl = out.find('\n', pos);
    if (nl == std::string::npos) nl = out.size();
    const std::string line = out.substr(pos, nl - pos);
    const size_t sp = line.find(' ');
    if (sp != std::string::npos) libs[line.substr(0, sp)] = line.substr(sp + 1);
    pos = nl + 1;
  }
  p["libraries"] = libs;
  return p;
}

std::string MakeRunDir(const std::string& config_name, const std::string& out_dir,
                       const std::string& resolved_yaml) {
  if (!out_dir.empty()) {
    std::error_code ec;
    if (fs::is_directory(out_dir, ec) && !fs::is_empty(out_dir, ec)) {
      // Rerunning the same config into its folder is a resume; anything else would mix runs.
      const std::string prev = out_dir + "/config.resolved.yaml";
      if (!FileExists(prev))
        throw ConfigError(StrCat("--out ", out_dir,
                                 ": folder is not empty and is not a hribench run folder (no "
                                 "config.resolved.yaml); give an empty or new folder"));
      if (ReadFile(prev) != resolved_yaml)
        throw ConfigError(StrCat("--out ", out_dir, ": folder holds a run of another config (",
                                 prev,
                                 " differs from this run's); give an empty or new folder, "
                                 "or remove it"));
    }
    MakeDirs(out_dir);
    return out_dir;
  }
  const std::string base = fs::absolute("results/runs/" + config_name).lexically_normal().string();
  const auto now = std::chrono::system_clock::now();
  const std::time_t tt = std::chrono::system_clock::to_time_t(now);
  std::tm tm;
  localtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y%m%d-%H%M%S", &tm);
  std::string dir = base + "/" + buf;
  for (int i = 1; fs::exists(dir); ++i) dir = StrCat(base, "/", buf, "-", i);
  MakeDirs(dir);
  const std::string link = base + "/latest";
  std::error_code ec;
  fs::remove(link, ec);
  fs::create_directory_symlink(fs::path(dir).filename(), link, ec);
  return dir;
}

}  // namespace hribench::exp
