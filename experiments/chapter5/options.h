// Chapter 5.1's options, bound once to the config keys (experiments/harness/params.h): every
// field is defaulted here, and `hribench list`'s chapter5 schema is read off BindChapter5Options.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/cloud/benchmark.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch5 {

// The tasks and algorithms of params.method, in the schema's order.
const std::vector<std::string>& Methods();

struct IssParams {
  bool follow_scale = false;  // radii follow the scale (salient = scale, non-max = 2/3 scale)
  double salient_mr = 6.0;    // fixed radii of issue 4 when follow_scale is false
  double nonmax_mr = 4.0;
  double gamma_21 = 0.975;
  double gamma_32 = 0.975;
  int min_neighbours = 5;
};

struct HarrisParams {
  bool follow_scale = false;  // radius = scale
  double radius_mr = 6.0;     // fixed radius of issue 4 when follow_scale is false
  double threshold = 0.0;     // minimum response (PCL default 0)
};

struct Chapter5Options {
  // ---- dataset.* ----
  std::string root;        // required: folder of one benchmark dataset
  std::string name;        // label in tables; empty: from the root's last folder
  double noise_mr = -1.0;  // -1: all levels
  int64_t max_scenes = 0;  // 0: all
  // dataset.layout.*: the values of cloud::BenchmarkLayoutFields() by key (dataset_layout.h).
  ParamMap layout_params;

  // ---- params.* ----
  std::string method = "det_sbp";
  double scale = 6.0;  // support radius R in mesh resolutions
  std::string sbp_rule = "N30";
  std::vector<std::string> sbp_rules = {"F5",  "F10", "F20", "F30",  "m20",  "m26",
                                        "m32", "m38", "m44", "N10",  "N20",  "N26",
                                        "N30", "N32", "N40", "M100", "M300", "M1000"};
  int sbp_min_neighbours = 5;
  double visibility_mr = 2.0;
  double eps_mr = 2.0;
  IssParams iss;
  HarrisParams harris;
  double normals_radius_mr = 5.0;
  int64_t desc_points = 1000;
  int64_t desc_seed = 1;

  bool is_detector() const { return method.rfind("det_", 0) == 0; }
  // The layout the job loads: root, name and every dataset.layout.* field (not yet filtered by
  // noise level or max_scenes; LoadDataset does that). Throws hribench::Error naming the key.
  cloud::BenchmarkLayout Layout() const;
  // dataset.name, else the thesis-style label of the root's last folder ("Random Views").
  std::string DatasetName() const;
};

// Binds every chapter5 key to its field of `o` (the schema is Specs() of this binding).
void BindChapter5Options(ParamBinder& b, Chapter5Options* o);
std::vector<ParamSpec> Chapter5Schema();
// The options of a job's resolved parameters. Throws hribench::Error naming a bad key.
Chapter5Options Chapter5FromParams(const ParamMap& params);

// Thesis-style dataset label ("Random Views") from a folder or index name ("random_views").
std::string DatasetLabel(const std::string& name);

}  // namespace hribench::exp::ch5
