#include "experiments/chapter3/layout.h"

namespace hribench::exp::ch3 {

void BindLayout(ParamBinder& b, imageclef::LayoutPatterns* p, bool with_cloud) {
  const char* keys[] = {"dataset.layout.visual", "dataset.layout.depth", "dataset.layout.raw_depth",
                        "dataset.layout.labels", "dataset.layout.digits"};
  b.Str(keys[0], &p->visual, "visual image of frame {n} of sequence {seq}, under dataset.root");
  b.Str(keys[1], &p->depth, "colour-coded depth image (what the thesis runs SIFT on; '' = none)");
  b.Str(keys[2], &p->raw_depth,
        "16-bit depth PNG in mm (params.depth_source=raw; '' = none, as the real 2012 release)");
  b.Str(keys[3], &p->labels,
        "ground-truth list of sequence {seq}: one 'IMAGE: Room' line per frame");
  b.Int(keys[4], &p->digits, 1, 9, "zero padding of {n} in the file patterns");
  for (const char* k : keys) b.HashOnlyWhenSet(k);
  if (with_cloud) {
    b.Str("dataset.layout.cloud", &p->cloud, "2013 organised XYZRGB point cloud ('' = none)");
    b.HashOnlyWhenSet("dataset.layout.cloud");
  }
}

}  // namespace hribench::exp::ch3
