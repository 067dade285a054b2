// Chapter 6's job records as aggregation reads them: the jobs grouped by system (ASR row x NLU)
// and corpus, in the grid's first-appearance order, and the row labels every table uses.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "experiments/chapter6/options.h"
#include "experiments/harness/experiment.h"

namespace hribench::exp::ch6 {

// The corpora of Tables 6.1-6.3, in the thesis's column order.
const std::vector<std::string>& Corpora();

// Table labels of an NLU system ("ursus", "floor") and of an ASR system ("gold", "ps_domain", ...).
std::string NluLabel(const std::string& nlu);
std::string AsrLabel(const std::string& asr);
// The ASR column of a job: "Gold", or the system's label with its voice and condition.
std::string AsrRowLabel(const Chapter6Options& o);

// Successful jobs by (AsrRowLabel, nlu) and corpus; `order` lists the keys as they first appear.
struct Ch6Jobs {
  using Key = std::pair<std::string, std::string>;
  std::vector<Key> order;
  std::map<Key, std::map<std::string, const nlohmann::json*>> by_system;
  // The options of each successful job, beside its result (the figures' axes).
  std::vector<std::pair<Chapter6Options, const nlohmann::json*>> all;
  // The result of system `key` on `corpus`, or nullptr.
  const nlohmann::json* Find(const Key& key, const std::string& corpus) const;
};
Ch6Jobs GroupJobs(const std::vector<JobOutcome>& jobs);

}  // namespace hribench::exp::ch6
