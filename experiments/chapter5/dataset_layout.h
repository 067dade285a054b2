// The dataset.layout.* parameters (issue 3): how an experiment finds the files of a 3D Keypoint
// Detection Benchmark dataset, as cloud::BenchmarkLayout (core/cloud/benchmark.h) expects them.
// The fields, defaults and docs come from cloud::BenchmarkLayoutFields(); this file turns them
// into ParamSpecs and back (YAML is parsed only in experiments/, STYLE 5).
//
//   dataset.layout.mode: hribench   index.json + hribench scene configs (the generator's output;
//                                   the default, behaviour as before these parameters existed)
//   dataset.layout.mode: patterns   a copy of the real benchmark, found through the path patterns
//                                   of the other dataset.layout.* keys (configs/datasets/
//                                   tombari-real*.yaml document every key and carry the real
//                                   benchmark's folder names; docs/datasets.md)
//
// Chapter 5 and Chapter 8 bind these specs through BindBenchmarkLayoutParams (their options.cpp);
// dataset_layout_test.cpp checks that the schema has exactly these specs.
#pragma once

#include <vector>

#include "core/cloud/benchmark.h"
#include "experiments/harness/experiment.h"
#include "experiments/harness/params.h"
#include "experiments/harness/value.h"

namespace hribench::exp {

// One ParamSpec per cloud::BenchmarkLayoutField, keyed "dataset.layout.<name>".
std::vector<ParamSpec> BenchmarkLayoutParams();

// Binds every spec of BenchmarkLayoutParams() (ParamBinder::Custom: the defaults stay those of
// cloud::BenchmarkLayoutFields()); Apply() stores each checked value in `values` under its key,
// for ApplyBenchmarkLayoutParams.
void BindBenchmarkLayoutParams(ParamBinder& b, ParamMap* values);

// Sets every layout field from resolved params (defaults filled in, as JobContext::params() or
// ResolveFlatConfig give them) and patterns.field_prefix = "dataset.layout.". Throws
// hribench::Error naming the key when one is missing or of the wrong type.
void ApplyBenchmarkLayoutParams(const ParamMap& params, cloud::BenchmarkLayout* layout);

}  // namespace hribench::exp
