// "chapter7": people detection and tracking with a VLP-16 (thesis 7.2.1, issue 17) on the
// simulated InLiDa-like sequences of `hribench data inlida` (the real InLiDa is not available).
//
// One job = one (sequence, tracker, clustering): job.h. The options and their config keys:
// options.h. Aggregation (tables, claims, figures): aggregate.h.
#include <map>
#include <string>
#include <vector>

#include "experiments/chapter7/aggregate.h"
#include "experiments/chapter7/job.h"
#include "experiments/chapter7/options.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/params.h"

namespace hribench::exp {
namespace {

using json = nlohmann::json;

class Chapter7 : public Experiment {
 public:
  std::string name() const override { return "chapter7"; }
  std::string description() const override {
    return "People detection and tracking on simulated VLP-16 sequences (thesis 7.2.1, Table 7.1)";
  }

  std::vector<ParamSpec> params() const override {
    ch7::Chapter7Options o;
    ParamBinder b;
    ch7::BindChapter7Options(b, &o);
    return b.Specs();
  }

  json RunJob(JobContext& ctx) const override { return ch7::RunChapter7Job(ctx); }

  AggregateOutput Aggregate(const std::vector<JobOutcome>& jobs) const override {
    AggregateOutput out;
    ch7::BySequence by_seq;
    for (const auto& j : jobs)
      if (j.ok) by_seq.emplace(j.result.at("sequence").get<int>(), j.result);
    out.tables.push_back(ch7::InlidaStatisticsTable(by_seq));
    ch7::Grid grid;
    int failed = 0;
    Table acc;
    ch7::TrackingTables(jobs, &grid, &failed, &acc);
    out.tables.push_back(acc);
    out.tables.push_back(ch7::TimingTable(jobs, grid));
    if (Table t = ch7::GroupIdf1Table(grid); !t.rows.empty()) out.tables.push_back(t);
    ch7::AddClaimsAndFindings(by_seq, grid, failed, &out);
    ch7::AddFigures(grid, &out);
    return out;
  }
};

HRIBENCH_REGISTER_EXPERIMENT(Chapter7);

}  // namespace
}  // namespace hribench::exp
