#include "experiments/chapter3/frames.h"

#include <algorithm>

#include "core/image/imageclef.h"
#include "core/util/parallel.h"

namespace hribench::exp::ch3 {
namespace {

constexpr auto kEdition = imageclef::Edition::k2012;

std::vector<FrameRef> LoadSequences(const Chapter3Options& o,
                                    const std::vector<std::string>& names) {
  const bool raw_depth = o.depth_source == DepthSource::kRaw;
  imageclef::LayoutPatterns patterns = o.layout;
  // Only the depth images used must exist (the real 2012 release has no raw depth).
  (raw_depth ? patterns.depth : patterns.raw_depth) = "";
  std::vector<FrameRef> out;
  for (size_t s = 0; s < names.size(); ++s) {
    const imageclef::Sequence seq =
        imageclef::LoadSequence(o.root, names[s], kEdition, patterns, true);
    const size_t n = seq.frames.size();
    const size_t take = o.max_frames > 0 ? std::min<size_t>(n, o.max_frames) : n;
    for (size_t k = 0; k < take; ++k) {
      const auto& f = seq.frames[take == n ? k : k * n / take];
      FrameRef r;
      r.seq = names[s];
      r.seq_index = static_cast<int>(s);
      r.category = f.category;
      // LoadSequence already resolved the paths against the dataset root.
      r.path[0] = f.visual_path;
      r.path[1] = raw_depth ? f.raw_depth_path : f.depth_path;
      if (r.path[1].empty())
        throw Error(StrCat(seq.list_path, ": no ", raw_depth ? "raw " : "",
                           "depth image pattern (dataset.layout.",
                           raw_depth ? "raw_depth" : "depth", " is empty)"));
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace

FrameSet LoadFrames(JobContext& ctx, const Chapter3Options& o) {
  const int threads = std::max(1, ctx.threads());
  FrameSet fs;
  fs.classes = static_cast<int>(imageclef::Categories(kEdition).size());
  fs.train = LoadSequences(o, o.training);
  for (const auto& t : o.tests) fs.tests.push_back(LoadSequences(o, {t}));
  for (const auto& f : fs.train) fs.all.push_back(&f);
  for (const auto& t : fs.tests)
    for (const auto& f : t) fs.all.push_back(&f);
  ctx.Log(StrCat("chapter3: ", fs.ntr(), " training frames, ", fs.num_test(), " test frames"));

  // File content hashes identify the frames in stage keys (from the runner's hash cache: a stat
  // per unchanged file, not a read).
  fs.file_hash.resize(fs.all.size());
  ParallelFor(fs.all.size(), threads, [&](size_t i) {
    for (int t = 0; t < 2; ++t) fs.file_hash[i][t] = ctx.InputHash(fs.all[i]->path[t]);
  });

  std::vector<int> seq_ids;
  for (const auto& f : fs.train) fs.y_train.push_back(f.category), seq_ids.push_back(f.seq_index);
  fs.folds = eval::BlockFolds(fs.ntr(), o.folds, seq_ids);
  for (const auto& t : fs.tests) {
    fs.y_test.emplace_back();
    for (const auto& f : t) fs.y_test.back().push_back(f.category);
  }
  return fs;
}

ImageF ReadGrey(const FrameRef& f, int t, const Chapter3Options& o) {
  if (t == 1 && o.depth_source == DepthSource::kRaw)
    return image::DepthToGrey(imageclef::ReadDepth16(f.path[1]));
  return image::ToGrey(imageclef::ReadRgb(f.path[t]));
}

ParamMap DsiftStageParams(const Chapter3Options& o) {
  return {{"backend", Value(image::DsiftBackendToString(o.dsift.backend))},
          {"step", Value(o.dsift.step)},
          {"bin_size", Value(o.dsift.bin_size)},
          {"magnification", Value(o.dsift.magnification)},
          {"depth_source", Value(DepthSourceToString(o.depth_source))}};
}

}  // namespace hribench::exp::ch3
