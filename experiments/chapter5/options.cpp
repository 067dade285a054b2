#include "experiments/chapter5/options.h"

#include <cctype>

#include "experiments/chapter5/dataset_layout.h"

namespace hribench::exp::ch5 {

const std::vector<std::string>& Methods() {
  static const std::vector<std::string> m = {"det_sbp",  "det_sbp_frame", "det_iss",   "det_harris",
                                             "desc_sbp", "desc_shot",     "desc_fpfh", "desc_si"};
  return m;
}

// The keys, ranges and docs are those of the schema before the binder: `hribench list`, the
// canonical defaults and so every job hash depend on them, byte for byte.
void BindChapter5Options(ParamBinder& b, Chapter5Options* o) {
  b.RequiredPath(
      "dataset.root", &o->root,
      "folder of one benchmark dataset (index.json + models/scenes/gt/configs), "
      "e.g. data/tombari/random_views; with dataset.layout.mode=patterns the folder the "
      "patterns are relative to (a copy of the real benchmark: configs/datasets/tombari-real*)");
  b.Str("dataset.name", &o->name,
        "dataset label in tables; empty: from the root's last folder (random_views -> Random "
        "Views, the thesis's Table 5.1 names)");
  b.Real("dataset.noise_mr", &o->noise_mr, -1.0, 100.0,
         "load only scenes of this noise level (sigma in mr); -1: all levels. A dataset with a "
         "single other level (Kinect) is loaded whole");
  b.Int("dataset.max_scenes", &o->max_scenes, 0, 1e9, "0: all scenes, else the first N");
  BindBenchmarkLayoutParams(b, &o->layout_params);
  b.Choice("params.method", &o->method, Methods(),
           "task_algorithm: det_{sbp,sbp_frame,iss,harris} or desc_{sbp,shot,fpfh,si}");
  b.Real("params.scale", &o->scale, 1.0, 100.0,
         "support radius R in mesh resolutions (thesis 5.1.4: the scale)");
  b.Str("params.sbp.rule", &o->sbp_rule,
        "selection rule of the SBP detector in comparisons (thesis: N30, Table 5.1)");
  b.StrList("params.sbp.rules", &o->sbp_rules, {},
            "selection rules evaluated by det_sbp jobs for Table 5.1 / Fig. 5.6 (Fn, mn, Nn, Mm)");
  b.Int("params.sbp.min_neighbours", &o->sbp_min_neighbours, 3, 1000,
        "minimum neighbours for a valid SBP (issue 4: 5)");
  b.Real("params.eval.visibility_mr", &o->visibility_mr, 0.1, 100.0,
         "a model keypoint is visible if a scene point is this close (mr) after the ground truth");
  b.Real("params.eval.eps_mr", &o->eps_mr, 0.1, 100.0,
         "repeatability / correct-match threshold eps (mr; thesis 2 mr)");
  b.Bool("params.iss.follow_scale", &o->iss.follow_scale,
         "ISS radii follow the scale (salient = scale, non-max = 2/3 scale); default false: the "
         "fixed salient_mr / nonmax_mr of issue 4 (6 / 4 mr), one detection shared by all scales");
  b.Real("params.iss.salient_mr", &o->iss.salient_mr, 0.1, 100.0,
         "ISS salient radius (mr) when follow_scale is false");
  b.Real("params.iss.nonmax_mr", &o->iss.nonmax_mr, 0.1, 100.0,
         "ISS non-maximum radius (mr) when follow_scale is false");
  b.Real("params.iss.gamma_21", &o->iss.gamma_21, 0.0, 1.0, "ISS lambda2/lambda1");
  b.Real("params.iss.gamma_32", &o->iss.gamma_32, 0.0, 1.0, "ISS lambda3/lambda2");
  b.Int("params.iss.min_neighbours", &o->iss.min_neighbours, 1, 1000, "ISS min neighbours");
  b.Bool("params.harris.follow_scale", &o->harris.follow_scale,
         "Harris3D radius = scale; default false: the fixed harris.radius_mr (6 mr)");
  b.Real("params.harris.radius_mr", &o->harris.radius_mr, 0.1, 100.0,
         "Harris3D radius (mr) when follow_scale is false");
  b.Real("params.harris.threshold", &o->harris.threshold, 0.0, 1e9,
         "Harris3D minimum response (PCL default 0)");
  b.Real("params.normals.radius_mr", &o->normals_radius_mr, 0.5, 100.0,
         "PCA normal radius (mr) for SHOT/FPFH/SI");
  b.Int("params.desc.points", &o->desc_points, 1, 1e7,
        "random scene points per scene for descriptor matching (thesis: 1000)");
  b.Int("params.desc.seed", &o->desc_seed, 0, 1e15,
        "seed of the scene point sample (shared by all descriptors for a fair comparison)");
}

std::vector<ParamSpec> Chapter5Schema() {
  Chapter5Options o;
  ParamBinder b;
  BindChapter5Options(b, &o);
  return b.Specs();
}

Chapter5Options Chapter5FromParams(const ParamMap& params) {
  Chapter5Options o;
  ParamBinder b;
  BindChapter5Options(b, &o);
  b.Apply(params);
  return o;
}

cloud::BenchmarkLayout Chapter5Options::Layout() const {
  cloud::BenchmarkLayout layout;
  layout.root = root;
  layout.name = root;
  ApplyBenchmarkLayoutParams(layout_params, &layout);
  return layout;
}

std::string Chapter5Options::DatasetName() const {
  if (!name.empty()) return name;
  std::string r = root;
  while (!r.empty() && r.back() == '/') r.pop_back();
  return DatasetLabel(r.substr(r.find_last_of('/') + 1));
}

std::string DatasetLabel(const std::string& name) {
  std::string out;
  bool up = true;
  for (char c : name) {
    if (c == '_' || c == '-' || c == ' ') {
      out += ' ';
      up = true;
    } else {
      out += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      up = false;
    }
  }
  return out;
}

}  // namespace hribench::exp::ch5
