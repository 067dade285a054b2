#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>

#include "core/util/error.h"
#include "core/util/hash.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp {
namespace {
template <typename T>
struct Reg {
  std::map<std::string, T> items;
};
Reg<std::function<std::unique_ptr<Experiment>()>>& Experiments() {
  static Reg<std::function<std::unique_ptr<Experiment>()>> r;
  return r;
}
Reg<DataCommand>& DataCommands() {
  static Reg<DataCommand> r;
  return r;
}
Reg<Bench>& Benches() {
  static Reg<Bench> r;
  return r;
}
template <typename M>
std::vector<std::string> Keys(const M& m) {
  std::vector<std::string> k;
  for (const auto& [name, _] : m) k.push_back(name);
  return k;
}
}  // namespace

const char* ParamTypeName(ParamType t) {
  switch (t) {
    case ParamType::kInt:
      return "integer";
    case ParamType::kReal:
      return "number";
    case ParamType::kBool:
      return "boolean";
    case ParamType::kString:
      return "string";
    case ParamType::kEnum:
      return "choice";
    case ParamType::kIntList:
      return "list of integers";
    case ParamType::kRealList:
      return "list of numbers";
    case ParamType::kStringList:
      return "list of strings";
  }
  return "?";
}

namespace {
std::map<std::string, std::string>& StageVersions() {
  static std::map<std::string, std::string> m;  // filled by static initialisers, read after main
  return m;
}
}  // namespace

StageVersion::StageVersion(std::string n, std::string v)
    : name(std::move(n)), version(std::move(v)) {
  auto [it, inserted] = StageVersions().emplace(name, version);
  if (!inserted && it->second != version) {
    std::fprintf(stderr, "hribench: stage '%s' declared with code versions '%s' and '%s'\n",
                 name.c_str(), it->second.c_str(), version.c_str());
    std::abort();
  }
}

const std::string* DeclaredStageVersion(const std::string& name) {
  auto it = StageVersions().find(name);
  return it == StageVersions().end() ? nullptr : &it->second;
}

namespace {
std::map<std::string, std::string>& JobVersions() {
  static std::map<std::string, std::string> m;  // filled by static initialisers, read after main
  return m;
}
}  // namespace

JobVersion::JobVersion(std::string e, std::string v)
    : experiment(std::move(e)), version(std::move(v)) {
  auto [it, inserted] = JobVersions().emplace(experiment, version);
  if (!inserted && it->second != version) {
    std::fprintf(stderr, "hribench: experiment '%s' declared with job versions '%s' and '%s'\n",
                 experiment.c_str(), it->second.c_str(), version.c_str());
    std::abort();
  }
}

const std::string& DeclaredJobVersion(const std::string& experiment) {
  static const std::string kDefault = "1";
  auto it = JobVersions().find(experiment);
  return it == JobVersions().end() ? kDefault : it->second;
}

std::string StageSpec::Key() const {
  Sha256 h;
  h.Update("stage\n").Update(name).Update("\n").Update(CanonicalSerialise(params));
  for (const auto& in : input_hashes) h.Update("input=").Update(in).Update("\n");
  h.Update("code=").Update(code_version).Update("\n");
  return h.HexDigest();
}

const Value& JobContext::Get(const std::string& key) const {
  auto it = params().find(key);
  if (it == params().end()) throw Error("job parameter '" + key + "' is not defined");
  return it->second;
}
std::vector<double> JobContext::RealList(const std::string& key) const {
  std::vector<double> out;
  for (const auto& v : Get(key).as_list()) out.push_back(v.as_real());
  return out;
}
std::vector<int64_t> JobContext::IntList(const std::string& key) const {
  std::vector<int64_t> out;
  for (const auto& v : Get(key).as_list()) out.push_back(v.as_int());
  return out;
}
std::vector<std::string> JobContext::StrList(const std::string& key) const {
  std::vector<std::string> out;
  for (const auto& v : Get(key).as_list()) out.push_back(v.as_string());
  return out;
}

void RegisterExperiment(std::function<std::unique_ptr<Experiment>()> factory) {
  const std::string name = factory()->name();
  HRIBENCH_CHECK_MSG(!Experiments().items.count(name), "experiment registered twice: ", name);
  Experiments().items[name] = std::move(factory);
}
std::unique_ptr<Experiment> CreateExperiment(const std::string& name) {
  auto it = Experiments().items.find(name);
  return it == Experiments().items.end() ? nullptr : it->second();
}
std::vector<std::string> ExperimentNames() { return Keys(Experiments().items); }

void RegisterDataCommand(DataCommand cmd) {
  HRIBENCH_CHECK_MSG(!DataCommands().items.count(cmd.name), "data command twice: ", cmd.name);
  DataCommands().items[cmd.name] = std::move(cmd);
}
const DataCommand* FindDataCommand(const std::string& name) {
  auto it = DataCommands().items.find(name);
  return it == DataCommands().items.end() ? nullptr : &it->second;
}
std::vector<std::string> DataCommandNames() { return Keys(DataCommands().items); }

void RegisterBench(Bench bench) {
  HRIBENCH_CHECK_MSG(!Benches().items.count(bench.name), "bench registered twice: ", bench.name);
  Benches().items[bench.name] = std::move(bench);
}
const Bench* FindBench(const std::string& name) {
  auto it = Benches().items.find(name);
  return it == Benches().items.end() ? nullptr : &it->second;
}
std::vector<std::string> BenchNames() { return Keys(Benches().items); }

}  // namespace hribench::exp
