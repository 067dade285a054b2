#include "experiments/chapter3/words.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "core/image/dsift.h"
#include "core/image/pyramid.h"
#include "core/learn/serialize.h"
#include "core/util/hash.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"

namespace hribench::exp::ch3 {

namespace {
const StageVersion kDictSamplesStage{"ch3_dict_samples", "1"};
const StageVersion kDictStage{"ch3_dict", "1"};
const StageVersion kWordsStage{"ch3_words", "1"};
}  // namespace
namespace {

using learn::FeatureMatrix;

// Words of one frame for each dictionary + keypoint positions, packed for the stage cache.
struct FrameWords {
  int width = 0, height = 0;
  std::vector<float> x, y;
  std::vector<std::vector<int>> words;  // per dictionary
};
std::string PackWords(const FrameWords& f) {
  FeatureMatrix m(static_cast<Eigen::Index>(f.x.size()), 2 + f.words.size());
  for (size_t i = 0; i < f.x.size(); ++i) {
    m(i, 0) = f.x[i];
    m(i, 1) = f.y[i];
    for (size_t d = 0; d < f.words.size(); ++d) m(i, 2 + d) = static_cast<float>(f.words[d][i]);
  }
  return StrCat(f.width, " ", f.height, "\n") + learn::SerializeMatrix(m);
}
FrameWords UnpackWords(const std::string& s) {
  FrameWords f;
  const size_t nl = s.find('\n');
  if (nl == std::string::npos) throw Error("ch3_words artifact: malformed");
  if (std::sscanf(s.c_str(), "%d %d", &f.width, &f.height) != 2)
    throw Error("ch3_words artifact: bad header");
  const FeatureMatrix m = learn::DeserializeFeatureMatrix(s.substr(nl + 1));
  f.x.resize(m.rows());
  f.y.resize(m.rows());
  f.words.assign(m.cols() - 2, std::vector<int>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    f.x[i] = m(i, 0);
    f.y[i] = m(i, 1);
    for (Eigen::Index d = 0; d + 2 < m.cols(); ++d) f.words[d][i] = static_cast<int>(m(i, 2 + d));
  }
  return f;
}

// Stage "ch3_dict_samples": up to ceil(samples / training frames) random descriptors of each
// training frame of image type t, stacked.
Artifact SampleDescriptors(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames, int t,
                           int threads) {
  const size_t ntr = frames.ntr();
  const uint64_t seed = static_cast<uint64_t>(o.seed);
  StageSpec base{kDictSamplesStage.name, DsiftStageParams(o), {}, kDictSamplesStage.version};
  base.params["type"] = Value(kTypes[t]);
  base.params["samples"] = Value(o.dict_samples);
  base.params["seed"] = Value(o.seed);
  for (size_t i = 0; i < ntr; ++i) base.input_hashes.push_back(frames.file_hash[i][t]);
  return ctx.Stage(base, [&] {
    const int per = std::max(1, static_cast<int>((o.dict_samples + ntr - 1) / ntr));
    std::vector<FeatureMatrix> picked(ntr);
    ParallelFor(ntr, threads, [&](size_t i) {
      const image::DenseSift ds = image::ComputeDenseSift(ReadGrey(frames.train[i], t, o), o.dsift);
      Rng rng(DeriveSeed(seed, StrCat("dict-sample-", t, "-", i)));
      std::vector<int> idx(ds.size());
      for (size_t k = 0; k < idx.size(); ++k) idx[k] = static_cast<int>(k);
      rng.Shuffle(idx);
      const int m = std::min<int>(per, static_cast<int>(idx.size()));
      picked[i].resize(m, ds.descriptors.cols());
      for (int k = 0; k < m; ++k) picked[i].row(k) = ds.descriptors.row(idx[k]);
    });
    Eigen::Index rows = 0;
    for (const auto& m : picked) rows += m.rows();
    FeatureMatrix stacked(rows, 128);
    Eigen::Index r = 0;
    for (const auto& m : picked) {
      if (m.rows() == 0) continue;
      stacked.middleRows(r, m.rows()) = m;
      r += m.rows();
    }
    return learn::SerializeMatrix(stacked);
  });
}

}  // namespace

int Dictionaries::IndexOf(const Chapter3Options& o, int size) {
  return static_cast<int>(std::find(o.dict_sizes.begin(), o.dict_sizes.end(), size) -
                          o.dict_sizes.begin());
}

Dictionaries BuildDictionaries(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames) {
  const int threads = std::max(1, ctx.threads());
  const uint64_t seed = static_cast<uint64_t>(o.seed);
  Dictionaries out;
  for (int t = 0; t < 2; ++t) {
    const Artifact sample = SampleDescriptors(ctx, o, frames, t, threads);
    const FeatureMatrix pool = learn::DeserializeFeatureMatrix(sample.data);
    for (int d : o.dict_sizes) {
      StageSpec spec{
          kDictStage.name, {{"size", Value(d)}}, {sample.content_hash}, kDictStage.version};
      const Artifact a = ctx.Stage(spec, [&] {
        image::DictionaryOptions dopt;
        dopt.size = d;
        dopt.samples = static_cast<int>(pool.rows());
        dopt.seed = DeriveSeed(seed, StrCat("dict-", t, "-", d));
        dopt.threads = threads;
        return image::BuildDictionary({&pool}, dopt).Serialize();
      });
      out.dicts[t].push_back(image::Dictionary::Deserialize(a.data));
      out.keys[t] += a.content_hash;
    }
  }
  return out;
}

Histograms ComputeHistograms(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                             const Dictionaries& dicts) {
  const int threads = std::max(1, ctx.threads());
  const ParamMap dsift_params = DsiftStageParams(o);
  Histograms h;
  h.specs = MakeDescSpecs(o);
  const auto& specs = h.specs;
  h.col_off.assign(specs.size() + 1, 0);
  for (size_t s = 0; s < specs.size(); ++s) h.col_off[s + 1] = h.col_off[s] + specs[s].size();
  h.cat.resize(static_cast<Eigen::Index>(frames.all.size()), h.col_off.back());
  const std::string dict_key[2] = {Sha256Hex(dicts.keys[0]), Sha256Hex(dicts.keys[1])};
  ParallelFor(frames.all.size(), threads, [&](size_t i) {
    for (int t = 0; t < 2; ++t) {
      StageSpec spec{kWordsStage.name,
                     dsift_params,
                     {frames.file_hash[i][t], dict_key[t]},
                     kWordsStage.version};
      spec.params["type"] = Value(kTypes[t]);
      const Artifact a = ctx.Stage(spec, [&] {
        const image::DenseSift ds =
            image::ComputeDenseSift(ReadGrey(*frames.all[i], t, o), o.dsift);
        FrameWords fw;
        fw.width = ds.width;
        fw.height = ds.height;
        fw.x = ds.x;
        fw.y = ds.y;
        for (const auto& d : dicts.dicts[t]) fw.words.push_back(d.Assign(ds.descriptors));
        return PackWords(fw);
      });
      const FrameWords fw = UnpackWords(a.data);
      for (size_t s = 0; s < specs.size(); ++s) {
        const DescSpec& d = specs[s];
        if (d.type != t) continue;
        const std::vector<float> v =
            image::PyramidHistogram(fw.words[Dictionaries::IndexOf(o, d.dict)], fw.x, fw.y,
                                    fw.width, fw.height, d.dict, d.pyr);
        HRIBENCH_CHECK(static_cast<Eigen::Index>(v.size()) == d.size());
        std::memcpy(h.cat.row(static_cast<Eigen::Index>(i)).data() + h.col_off[s], v.data(),
                    sizeof(float) * v.size());
      }
    }
  });
  h.hash.resize(specs.size());
  ParallelFor(specs.size(), threads,
              [&](size_t s) { h.hash[s] = Sha256Hex(learn::SerializeMatrix(h.Block(s))); });
  return h;
}

}  // namespace hribench::exp::ch3
