#include "experiments/harness/inputs.h"

#include <algorithm>
#include <filesystem>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/hash.h"

namespace hribench::exp {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// The hash cache's own reads are not inputs of the job that triggers them.
std::string ReadFileUnobserved(const std::string& path) {
  ScopedReadObserver none(nullptr);
  return ReadFile(path);
}
}  // namespace

json InputsToJson(const std::vector<InputRecord>& inputs) {
  json j = json::array();
  for (const auto& r : inputs)
    j.push_back({r.path, r.stat.size, r.stat.mtime_ns, r.stat.inode, r.stat.device, r.sha256});
  return j;
}

std::vector<InputRecord> InputsFromJson(const json& j) {
  std::vector<InputRecord> out;
  out.reserve(j.size());
  for (const auto& e : j) {
    InputRecord r;
    r.path = e.at(0).get<std::string>();
    r.stat.size = e.at(1).get<uint64_t>();
    r.stat.mtime_ns = e.at(2).get<int64_t>();
    r.stat.inode = e.at(3).get<uint64_t>();
    r.stat.device = e.at(4).get<uint64_t>();
    r.sha256 = e.at(5).get<std::string>();
    out.push_back(std::move(r));
  }
  return out;
}

InputHashes::InputHashes(std::string cache_dir) : dir_(std::move(cache_dir) + "/inputs") {}

std::string InputHashes::Canonical(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::canonical(path, ec);
  if (ec) p = fs::absolute(path, ec).lexically_normal();
  return p.string();
}

std::string InputHashes::EntryPath(const std::string& canon) const {
  const std::string h = Sha256Hex(canon);
  return StrCat(dir_, "/files/", h.substr(0, 2), "/", h, ".json");
}

std::string InputHashes::Hash(const std::string& canon, const FileStat& st,
                              const std::string_view* bytes) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = hashes_.find(canon);
    if (it != hashes_.end() && it->second.stat == st) return it->second.sha256;
  }
  const std::string entry = EntryPath(canon);
  std::string sha;
  try {  // the persistent cache: valid only for the very same identity
    const json e = json::parse(ReadFile(entry));
    if (e.at("path") == canon && e.at("size") == st.size && e.at("mtime_ns") == st.mtime_ns &&
        e.at("inode") == st.inode && e.at("device") == st.device)
      sha = e.at("sha256").get<std::string>();
  } catch (const std::exception&) {
  }
  if (sha.size() != 64) {
    sha = bytes ? Sha256Hex(*bytes) : Sha256Hex(ReadFileUnobserved(canon));
    const json e = {{"path", canon},     {"size", st.size},     {"mtime_ns", st.mtime_ns},
                    {"inode", st.inode}, {"device", st.device}, {"sha256", sha}};
    try {
      WriteFileAtomic(entry, e.dump() + "\n", Durability::kDeferred);
    } catch (const std::exception&) {
      // A read-only cache only loses the speed-up.
    }
  }
  std::lock_guard<std::mutex> lock(mu_);
  hashes_[canon] = {st, sha};
  return sha;
}

InputRecord InputHashes::Fingerprint(const std::string& path) {
  InputRecord r;
  r.path = Canonical(path);
  if (!StatFile(r.path, &r.stat)) throw Error(path + ": cannot read file (missing?)");
  r.sha256 = Hash(r.path, r.stat, nullptr);
  return r;
}

bool InputHashes::CurrentState(const std::string& canon, Known* out) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = current_.find(canon);
    if (it != current_.end()) {
      *out = it->second;
      return true;
    }
  }
  return false;
}

std::vector<std::string> InputHashes::Changed(const std::vector<InputRecord>& recorded) {
  std::vector<std::string> changed;
  for (const auto& r : recorded) {
    Known now;
    if (!CurrentState(r.path, &now)) {
      if (!StatFile(r.path, &now.stat)) {
        now.sha256.clear();
      } else if (now.stat == r.stat) {
        now.sha256 = r.sha256;  // same identity: trusted without rehashing
      } else {
        try {
          now.sha256 = Hash(r.path, now.stat, nullptr);
        } catch (const std::exception&) {
          now.sha256.clear();
        }
      }
      std::lock_guard<std::mutex> lock(mu_);
      now = current_.emplace(r.path, now).first->second;
    }
    if (now.sha256 != r.sha256) {
      changed.push_back(r.path);
      std::lock_guard<std::mutex> lock(mu_);
      changed_.insert(r.path);
    }
  }
  return changed;
}

std::string InputHashes::SaveManifest(const std::vector<InputRecord>& inputs) {
  const std::string text = InputsToJson(inputs).dump() + "\n";
  const std::string sha = Sha256Hex(text);
  const std::string path = StrCat(dir_, "/sets/", sha.substr(0, 2), "/", sha, ".json");
  if (!FileExists(path)) WriteFileAtomic(path, text, Durability::kDeferred);
  std::lock_guard<std::mutex> lock(mu_);
  manifests_.emplace(sha, std::make_shared<const std::vector<InputRecord>>(inputs));
  return sha;
}

std::shared_ptr<const std::vector<InputRecord>> InputHashes::LoadManifest(
    const std::string& sha256) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = manifests_.find(sha256);
    if (it != manifests_.end()) return it->second;
  }
  const std::string path = StrCat(dir_, "/sets/", sha256.substr(0, 2), "/", sha256, ".json");
  const std::string text = ReadFileUnobserved(path);
  if (Sha256Hex(text) != sha256) throw Error(path + ": content does not match its hash");
  auto list = std::make_shared<const std::vector<InputRecord>>(InputsFromJson(json::parse(text)));
  std::lock_guard<std::mutex> lock(mu_);
  return manifests_.emplace(sha256, std::move(list)).first->second;
}

std::vector<std::string> InputHashes::ManifestChanged(const std::string& sha256) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = manifest_changed_.find(sha256);
    if (it != manifest_changed_.end()) return it->second;
  }
  std::vector<std::string> changed;
  try {
    changed = Changed(*LoadManifest(sha256));
  } catch (const std::exception& e) {
    changed = {StrCat("(input list ", sha256.substr(0, 12), ": ", e.what(), ")")};
  }
  std::lock_guard<std::mutex> lock(mu_);
  return manifest_changed_.emplace(sha256, std::move(changed)).first->second;
}

std::set<std::string> InputHashes::changed_paths() const {
  std::lock_guard<std::mutex> lock(mu_);
  return changed_;
}

void InputRecorder::OnRead(const std::string& path, const FileStat& st, std::string_view bytes,
                           const std::string* hashed) {
  InputRecord r;
  r.path = InputHashes::Canonical(path);
  r.stat = st;
  if (hashed) {
    r.sha256 = *hashed;
  } else {
    r.sha256 = hashes_->Hash(r.path, st, &bytes);
  }
  Add(r);
}

void InputRecorder::Add(const InputRecord& r) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    by_path_.emplace(r.path, r);  // the first read wins: a later change shows at validation
  }
  if (parent_) parent_->Add(r);
}

std::vector<InputRecord> InputRecorder::Sorted() const {
  std::vector<InputRecord> out;
  {
    std::lock_guard<std::mutex> lock(mu_);
    out.reserve(by_path_.size());
    for (const auto& [_, r] : by_path_) out.push_back(r);
  }
  std::sort(out.begin(), out.end(),
            [](const InputRecord& a, const InputRecord& b) { return a.path < b.path; });
  return out;
}

}  // namespace hribench::exp
