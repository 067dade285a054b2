// Small text helpers the harness shares (one spelling each): short hashes, shell quoting, times
// and durations, trimmed and joined strings, parameter maps as JSON and as progress text.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/harness/value.h"

namespace hribench::exp {

// The first 12 hex digits of a hash: how jobs, stages and logs are named to a reader.
std::string Hex12(const std::string& hash);

// 'text' quoted for a POSIX shell (only Slurm's generated task.sh needs it: no value of ours
// ever reaches a shell otherwise).
std::string ShellQuote(const std::string& s);

// ISO 8601 UTC, e.g. 2026-12-15T14:38:06Z.
std::string IsoTime(std::chrono::system_clock::time_point t);
std::string IsoNow();

// Seconds as MM:SS or H:MM:SS; "--:--" for negative or non-finite values.
std::string FormatDuration(double seconds);

std::string Trim(std::string s);
std::string Join(const std::vector<std::string>& v, const std::string& sep);
// The non-empty pieces of `s` between separators ("a,,b," -> {"a", "b"}).
std::vector<std::string> SplitNonEmpty(const std::string& s, char sep);

// A `key=value` argument of a data command as a finite number (`positive`: also > 0). Throws
// ConfigError "COMMAND: KEY='TEXT': expected a number" (or "a positive number").
double NumberArg(const std::string& command, const std::string& key, const std::string& text,
                 bool positive = false);

// {key: canonical value text}: how parameters appear in result records and manifests.
nlohmann::json ParamsJson(const ParamMap& m);

// "key=value key=value" of the given keys present in `params` ("params." dropped): the swept
// values a progress line or a status table shows.
std::string SweptText(const ParamMap& params, const std::vector<std::string>& keys);

}  // namespace hribench::exp
