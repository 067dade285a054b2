// The Slurm executor: `hribench run CONFIG --backend slurm` submits the pending work of a sweep as
// Slurm job arrays over a manifest; `hribench job` runs one task of it inside Slurm;
// `hribench status RUN` reports what is done, pending, running and failed.
//
// What a submission writes into the run folder (all paths absolute; the run folder, the cache and
// the hribench executable must be on a file system every node sees):
//   <run>/slurm/manifest.json            the tasks: resolved config + one entry per pending job
//   <run>/config.resolved.yaml           the resolved config the tasks rebuild their jobs from
//   <run>/slurm/task.sh                  the batch script every array task runs
//   <run>/slurm/submitted.json           the arrays submitted: job ids, task ranges, log patterns
//   <run>/slurm/logs/<array>-<id>_<t>.out  Slurm's output of each task (sbatch --output)
//   <run>/slurm/aggregate.json           written by the aggregation job: what it found
//   <run>/logs/<hash12>.log              each job's own log (as with the local backend)
//
// Tasks in the manifest: first the stage tasks, then the job tasks. Experiments compute stages only
// inside jobs (JobContext::Stage), so a stage task runs the first pending job that needs a stage no
// earlier stage task computes and whose artifact is not in the cache (Experiment::PlannedStages);
// the job array waits for the stage array (afterany) and then reuses the artifacts. Arrays longer
// than the cluster's MaxArraySize are split into chunks; an aggregation job waits (afterany) for
// every chunk and builds tables and report from whichever results exist.
//
// Slurm's exit codes are never trusted: a task is done when its job's result record exists in the
// cache and validates (ReadJobResult), whatever sacct or squeue said.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "experiments/harness/runner.h"

namespace hribench::exp {

struct SlurmOptions {
  std::string partition;  // sbatch --partition; empty: the cluster's default partition
  int max_parallel = 0;   // at most N tasks of the sweep at once (array %N); <= 0: no cap
  std::string time;       // sbatch --time per task ("30", "1:00:00", "2-00:00:00"); empty: default
  std::string mem;        // sbatch --mem per task ("2G", "500M"); empty: the partition's default
  bool wait = false;      // after submitting, poll squeue until every submitted job has left it
  double poll_seconds = 0.5;  // squeue polling interval for `wait`
};

// Checks the options against Slurm's formats before anything is written or submitted; throws
// ConfigError naming the option ("<command line>: --time '1h': expected ...").
void CheckSlurmOptions(const SlurmOptions& options);

// One task of a manifest: a job to run (stage tasks run a job too, to compute its stages first).
struct SlurmTask {
  enum class Kind { kStage, kJob };
  Kind kind = Kind::kJob;
  size_t job_index = 0;  // position of the job in the plan's grid order
  std::string hash;      // the job's hash (its result record's name in the cache)
  nlohmann::json params = nlohmann::json::object();  // the job's parameters, canonical strings
  std::vector<std::string> stages;                   // "name:key" of the stages it plans
};
const char* SlurmTaskKindName(SlurmTask::Kind kind);  // "stage" | "job"

struct SlurmManifest {
  std::string path;  // where it was read from / is written to
  std::string experiment;
  std::string config;       // the user's config (recorded, never re-read by tasks)
  std::string config_name;  // its file stem: names the report like a local run
  std::vector<std::string> overrides;
  std::string resolved_config;  // <run>/config.resolved.yaml
  std::string resolved_sha256;  // of that file; a task refuses to run when it changed
  std::string cache;
  std::string run_dir;
  std::string hribench;  // absolute path of the executable the tasks run
  std::string workdir;   // the submitter's working folder: tasks run there, so relative
                         // paths in the config (dataset.root) mean what they mean locally
  int threads = 1;       // threads per task (sbatch --cpus-per-task)
  std::vector<std::string> all_jobs;  // hashes of every job of the plan, grid order
  std::vector<SlurmTask> tasks;       // stage tasks first, then job tasks
};

nlohmann::json ManifestToJson(const SlurmManifest& m);
// Parses and validates; throws hribench::Error naming the file and the field on any problem.
SlurmManifest ManifestFromJson(const nlohmann::json& j, const std::string& path);
SlurmManifest ReadManifest(const std::string& path);

// One sbatch --array call: tasks [offset, offset + count) of the manifest, run as array indices
// 0..count-1 (task = offset + SLURM_ARRAY_TASK_ID).
struct ArrayChunk {
  SlurmTask::Kind kind = SlurmTask::Kind::kJob;
  size_t offset = 0;
  size_t count = 0;
  int chunk = 0;  // number of this chunk within its kind
};
// Splits the stage tasks [0, n_stage) and the job tasks [n_stage, n_stage + n_job) into chunks of
// at most max_array_size tasks (array indices must stay below MaxArraySize).
std::vector<ArrayChunk> ChunkTasks(size_t n_stage, size_t n_job, long max_array_size);
// "0-(count-1)" plus "%max_parallel" when max_parallel > 0.
std::string ArraySpec(size_t count, int max_parallel);
// MaxArraySize from `scontrol show config` output; throws hribench::Error when absent or not a
// positive number.
long ParseMaxArraySize(const std::string& scontrol_show_config);
// `squeue -h -r -o "%i %T"` output -> {"123_4": "RUNNING", "125": "PENDING", ...}. Lines that are
// not "ID STATE" are ignored.
std::map<std::string, std::string> ParseSqueue(const std::string& out);

// Builds the manifest's task list from a plan: jobs with a valid cached result are left out;
// of the rest, a job becomes a stage task when it plans a stage that is neither cached nor planned
// by an earlier stage task; every other pending job becomes a job task. Grid order within each.
std::vector<SlurmTask> PlanSlurmTasks(const Plan& plan, const std::string& cache_dir);

// `hribench run CONFIG --backend slurm`. Returns the exit code: 0 submitted (with `wait`: every job
// has a valid result and the aggregation ran), 1 failure, 2 config error.
int RunSlurm(const RunOptions& run, const SlurmOptions& slurm);
// `hribench job --manifest FILE --index I`: runs task I of the manifest in this process (the batch
// script passes I = chunk offset + $SLURM_ARRAY_TASK_ID). Exit 0 when the job's result record
// validates afterwards; throws hribench::Error on a bad manifest or index.
int RunSlurmTask(const std::string& manifest_path, long index);
// `hribench job --manifest FILE --aggregate`: tables, plots, report, results.jsonl and
// provenance.json in the run folder from whichever results exist. Exit 0 when none is missing.
int RunSlurmAggregate(const std::string& manifest_path);
// `hribench status RUN`: per array, done / pending / running / failed, with the log of every
// failed task. Returns 0 when everything is done, 1 when some task failed and nothing is queued
// any more, 3 while tasks are still pending or running.
int SlurmStatus(const std::string& run_dir, std::ostream& out);

}  // namespace hribench::exp
