// The chapter7 experiment's aggregation, in parts: tables (tables.cpp), the thesis's claims and
// the findings (claims.cpp), the bird's-eye figures (figures.cpp). They read the jobs' results
// (job.h).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "experiments/harness/experiment.h"

namespace hribench::exp::ch7 {

// The successful jobs' results: (sequence, clustering) -> tracker -> result.
using Grid = std::map<std::pair<int, std::string>, std::map<std::string, nlohmann::json>>;
// One successful job's result per sequence (the Table 7.1 statistics do not depend on the method).
using BySequence = std::map<int, nlohmann::json>;

// NaN-safe JSON number (nlohmann writes NaN as null).
double Num(const nlohmann::json& j, const char* k);

// A group sequence has at least this many people per frame on average in its ground truth (the
// thesis's Table 7.1: 3.73, 2.15 and 3.09 for sequences 4-6, at most 1.19 for 1-3).
inline constexpr double kGroupPeoplePerFrame = 2.0;
bool IsGroupSequence(const nlohmann::json& result);

// The median (NaN when empty).
double Median(std::vector<double> v);

// A job's pipeline time per frame (ms): background + outliers + clustering + tracking.
double PipelineMs(const nlohmann::json& timing_ms);

// Table 7.1: ours (simulated) beside the thesis's.
Table InlidaStatisticsTable(const BySequence& by_seq);

// The tracking accuracy per sequence x tracker x clustering (a "failed" row per failed job). Fills
// *grid and counts the failed jobs in *failed.
void TrackingTables(const std::vector<JobOutcome>& jobs, Grid* grid, int* failed, Table* acc);

// The per-frame stage times per job, their ratios to the 100 ms period and of the Kalman
// tracker's time to the nearest-neighbour tracker's, and their means (a timing table).
Table TimingTable(const std::vector<JobOutcome>& jobs, const Grid& grid);

// IDF1 (and IDSW, MOTA) of the two trackers side by side on the group sequences, with means.
Table GroupIdf1Table(const Grid& grid);

// The warnings, findings and claims of the run (all on simulated data).
void AddClaimsAndFindings(const BySequence& by_seq, const Grid& grid, int failed,
                          AggregateOutput* out);

// The bird's-eye figures: the pipeline on three frames of one sequence (like the thesis's
// Fig. 7.2) and the tracks of one sequence (like Fig. 7.5).
void AddFigures(const Grid& grid, AggregateOutput* out);

}  // namespace hribench::exp::ch7
