// Input fingerprints: which files a job or stage read, by content (DVC / Snakemake checksums).
//
// Every file read through ReadFile/Sha256File while a job (or a stage's compute) runs is recorded
// by an InputRecorder (a ReadObserver): canonical absolute path, identity (size, mtime_ns, inode,
// device) taken before the bytes were read, and SHA-256 of the bytes. The list goes into the
// stage's sidecar and, as a content-addressed manifest, into the job record. On reuse the runner
// re-validates the list: stat first; only a file whose identity changed is rehashed, and only a
// changed hash invalidates. A persistent hash cache (<cache>/inputs/) maps (path, identity) to the
// hash, so a job that runs again does not rehash unchanged files either (27,160 Chapter 3 images
// are 27,160 stats, not minutes of SHA-256).
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/util/read_observer.h"

namespace hribench::exp {

// One file read: canonical absolute path, identity when read, content hash (hex SHA-256).
struct InputRecord {
  std::string path;
  FileStat stat;
  std::string sha256;
};

// [[path, size, mtime_ns, inode, device, sha256], ...] sorted by path.
nlohmann::json InputsToJson(const std::vector<InputRecord>& inputs);
// Throws std::exception on a malformed list.
std::vector<InputRecord> InputsFromJson(const nlohmann::json& j);

// The hash cache and the validation memo of one process (shared by all its jobs; thread-safe).
class InputHashes {
 public:
  explicit InputHashes(std::string cache_dir);

  // Canonical absolute form of `path` (symlinks resolved); `path` itself if it does not exist.
  static std::string Canonical(const std::string& path);
  // Content hash of the file at canonical path `canon` whose identity is `st`: from the memo or
  // the persistent cache when the identity matches, else from `bytes` (when the caller has read
  // the file already) or by reading the file.
  std::string Hash(const std::string& canon, const FileStat& st, const std::string_view* bytes);
  // Stat + Hash of `path`: the record of a file a job depends on without reading it itself
  // (its content hash goes into stage keys). Throws hribench::Error when it cannot be read.
  InputRecord Fingerprint(const std::string& path);
  // The recorded files whose content is not what was recorded (missing, or a different hash).
  // Each path is checked once per process; an unchanged identity costs one stat.
  std::vector<std::string> Changed(const std::vector<InputRecord>& recorded);

  // Content-addressed manifests of job inputs (<cache>/inputs/sets/): written once, verified on
  // read. Save returns the manifest's hash; Load throws when missing or corrupt.
  std::string SaveManifest(const std::vector<InputRecord>& inputs);
  std::shared_ptr<const std::vector<InputRecord>> LoadManifest(const std::string& sha256);
  // Changed() of a manifest, memoised by its hash (every job of a dataset shares one manifest).
  std::vector<std::string> ManifestChanged(const std::string& sha256);

  // Every input found changed in this process (for the run summary).
  std::set<std::string> changed_paths() const;

 private:
  struct Known {
    FileStat stat;
    std::string sha256;  // empty: file missing
  };
  bool CurrentState(const std::string& canon, Known* out);  // memoised stat (+ hash on demand)
  std::string EntryPath(const std::string& canon) const;

  std::string dir_;
  mutable std::mutex mu_;
  std::unordered_map<std::string, Known> hashes_;   // canon path -> last hash and its identity
  std::unordered_map<std::string, Known> current_;  // canon path -> state seen in this process
  std::unordered_map<std::string, std::vector<std::string>> manifest_changed_;
  std::unordered_map<std::string, std::shared_ptr<const std::vector<InputRecord>>> manifests_;
  std::set<std::string> changed_;
};

// Records the files read on the threads it is installed on (ScopedReadObserver) and forwards
// them to its parent (a stage's recorder feeds its job's).
class InputRecorder : public ReadObserver {
 public:
  InputRecorder(InputHashes* hashes, InputRecorder* parent) : hashes_(hashes), parent_(parent) {}
  void OnRead(const std::string& path, const FileStat& st, std::string_view bytes,
              const std::string* hashed) override;
  // Adds a record (a Fingerprint, or the inputs of a reused stage).
  void Add(const InputRecord& r);
  std::vector<InputRecord> Sorted() const;
  InputHashes* hashes() const { return hashes_; }

 private:
  InputHashes* hashes_;
  InputRecorder* parent_;
  mutable std::mutex mu_;
  std::unordered_map<std::string, InputRecord> by_path_;
};

}  // namespace hribench::exp
