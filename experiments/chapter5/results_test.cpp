// CollectJobs (chapter5/results.h): jobs of two dataset roots whose datasets share a name are
// kept apart (labels "NAME [folder]"), not merged with the first job hiding the others; a name
// used by one root keeps its label.
#include "experiments/chapter5/results.h"

#include <catch.hpp>

using namespace hribench;
using namespace hribench::exp;

namespace {
JobOutcome Desc(const std::string& root, const std::string& name, double auc) {
  JobOutcome j;
  j.ok = true;
  j.params["dataset.root"] = Value(root);
  j.result = {{"dataset", name},       {"noise_mr", 0.0},      {"scale", 10.0},
              {"method", "desc_shot"}, {"kind", "descriptor"}, {"auc", auc}};
  return j;
}
}  // namespace

TEST_CASE("CollectJobs: roots sharing a dataset name are kept apart") {
  const std::vector<JobOutcome> jobs = {Desc("data/m/scan_0", "Dragon", 0.1),
                                        Desc("data/m/scan_168/", "Dragon", 0.2),
                                        Desc("data/other", "Bunny", 0.3)};
  const ch5::Ch5Jobs c = ch5::CollectJobs(jobs);
  REQUIRE(c.desc.size() == 3);
  CHECK((*c.desc[0])["dataset"] == "Dragon [scan_0]");
  CHECK((*c.desc[1])["dataset"] == "Dragon [scan_168]");
  CHECK((*c.desc[1])["auc"] == 0.2);
  CHECK((*c.desc[2])["dataset"] == "Bunny");
  CHECK(c.datasets.size() == 3);
  CHECK(c.origin.size() == 3);
  // One root: the label is the name, and a repeated (label, noise, scale, method) is one row.
  const std::vector<JobOutcome> same = {Desc("data/a", "Dragon", 0.1),
                                        Desc("data/a", "Dragon", 0.2)};
  const ch5::Ch5Jobs s = ch5::CollectJobs(same);
  REQUIRE(s.desc.size() == 1);
  CHECK((*s.desc[0])["dataset"] == "Dragon");
}
