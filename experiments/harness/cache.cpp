#include "experiments/harness/cache.h"

#include <cstdlib>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "experiments/harness/text.h"

namespace hribench::exp {

std::string ResolveCacheDir(const std::string& flag) {
  if (!flag.empty()) return flag;
  if (const char* env = std::getenv("HRIBENCH_CACHE"); env && *env) return env;
  return std::filesystem::absolute("results/cache").lexically_normal().string();
}

std::string JobResultPath(const std::string& cache_dir, const std::string& experiment,
                          const std::string& hash) {
  return StrCat(cache_dir, "/jobs/", experiment, "/", hash.substr(0, 2), "/", hash, ".json");
}

std::string JobLockPath(const std::string& cache_dir, const std::string& hash) {
  return StrCat(cache_dir, "/locks/job-", hash, ".lock");
}

std::string StageDir(const std::string& cache_dir, const std::string& stage,
                     const std::string& key) {
  return StrCat(cache_dir, "/stages/", stage, "/", key.substr(0, 2));
}

std::string StageBase(const std::string& cache_dir, const std::string& stage,
                      const std::string& key) {
  return StrCat(StageDir(cache_dir, stage, key), "/", key);
}

std::string StageLockPath(const std::string& cache_dir, const std::string& key) {
  return StrCat(cache_dir, "/locks/stage-", key, ".lock");
}

bool StageCached(const std::string& cache_dir, const StageSpec& spec) {
  const std::string base = StageBase(cache_dir, spec.name, spec.Key());
  return FileExists(base + ".json") && FileExists(base + ".bin");
}

std::string JobLogDir(const std::string& run_dir) { return run_dir + "/logs"; }

std::string JobLogPath(const std::string& run_dir, const std::string& hash) {
  return StrCat(JobLogDir(run_dir), "/", Hex12(hash), ".log");
}

}  // namespace hribench::exp
