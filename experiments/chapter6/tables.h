// Chapter 6's tables (thesis 6.3): Table 6.1 (corpus statistics), Table 6.2 (WER/SER of the
// recognisers) with their real-time factors, Table 6.3 (AcC/AgC per system) with its details
// and the parser's time per utterance; every cell from the jobs' records.
#pragma once

#include <vector>

#include "experiments/chapter6/results.h"

namespace hribench::exp::ch6 {

// Table 6.1 from the first finished job of each corpus.
Table Table61(const std::vector<JobOutcome>& jobs);

// Table 6.2 and the real-time factors, from the first NLU system of each recogniser (the NLU
// system does not change the transcription); nothing when no job decoded audio.
void AddAsrTables(const Ch6Jobs& g, AggregateOutput* out);

// Table 6.3, its details (P/R/F, head-only AgC) and the parser's time per utterance.
struct NluTables {
  Table acc_agc, details, time;
};
NluTables MakeNluTables(const Ch6Jobs& g);

}  // namespace hribench::exp::ch6
