// dataset.layout.*: where a RobotVision@ImageCLEF 2012 / 2013 copy keeps its files
// (imageclef::LayoutPatterns), for the chapter3 experiment and `hribench data imageclef-inspect`.
// Patterns are relative to dataset.root; {seq} is a sequence folder (a name of dataset.training,
// dataset.tests or dataset.sequences), {n} the frame number zero-padded to dataset.layout.digits;
// an empty pattern means the copy has no such files. The defaults are the edition's
// (imageclef::DefaultPatterns, what `hribench data rooms` writes); configs/datasets/
// imageclef2012-real.yaml and imageclef2013-real.yaml show every key for a copy of the real data.
// The keys are left out of job hashes at their defaults (ParamSpec::hash_only_when_set), so jobs
// cached before they existed keep their hashes.
#pragma once

#include "core/image/imageclef.h"
#include "experiments/harness/params.h"

namespace hribench::exp::ch3 {

// Binds dataset.layout.visual, depth, raw_depth, labels, digits and, with `with_cloud`, cloud
// (2013 point clouds; Chapter 3.1 reads images only). Defaults: the values `p` holds.
void BindLayout(ParamBinder& b, imageclef::LayoutPatterns* p, bool with_cloud);

}  // namespace hribench::exp::ch3
