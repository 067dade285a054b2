#include "experiments/chapter3/words.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>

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
const StageVersion kHistStage{"ch3_hist", "1"};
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

namespace {

StageSpec WordsSpec(const ParamMap& dsift_params, const FrameSet& frames, size_t i, int t,
                    const std::string& dict_key) {
  StageSpec spec{
      kWordsStage.name, dsift_params, {frames.file_hash[i][t], dict_key}, kWordsStage.version};
  spec.params["type"] = Value(kTypes[t]);
  return spec;
}

// Every histogram of every frame from the words (stage "ch3_words", computed or read per frame
// and image type) into h->cat.
void HistogramsFromWords(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                         const Dictionaries& dicts, const std::string dict_key[2], Histograms* h) {
  const ParamMap dsift_params = DsiftStageParams(o);
  const auto& specs = h->specs;
  ParallelFor(frames.all.size(), std::max(1, ctx.threads()), [&](size_t i) {
    for (int t = 0; t < 2; ++t) {
      const Artifact a = ctx.Stage(WordsSpec(dsift_params, frames, i, t, dict_key[t]), [&] {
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
        std::memcpy(h->cat.row(static_cast<Eigen::Index>(i)).data() + h->col_off[s], v.data(),
                    sizeof(float) * v.size());
      }
    }
  });
}

}  // namespace

Histograms ComputeHistograms(JobContext& ctx, const Chapter3Options& o, const FrameSet& frames,
                             const Dictionaries& dicts) {
  const ParamMap dsift_params = DsiftStageParams(o);
  Histograms h;
  h.specs = MakeDescSpecs(o);
  const auto& specs = h.specs;
  h.col_off.assign(specs.size() + 1, 0);
  for (size_t s = 0; s < specs.size(); ++s) h.col_off[s + 1] = h.col_off[s] + specs[s].size();
  h.cat.resize(static_cast<Eigen::Index>(frames.all.size()), h.col_off.back());
  const std::string dict_key[2] = {Sha256Hex(dicts.keys[0]), Sha256Hex(dicts.keys[1])};

  // Stage "ch3_hist": one descriptor's histograms of all frames, keyed by the keys of the word
  // stages it is made of (in frame order). Its bytes are SerializeMatrix(Block(s)), so its
  // content hash is the descriptor's hash that the distance and evaluation stages are keyed by.
  // It is there for resuming: a killed full-profile run re-read 27,160 word stages (40 s) before
  // its first new stage; with every "ch3_hist" cached, the words are not read at all.
  std::string word_keys[2];
  for (int t = 0; t < 2; ++t) {
    std::string all;
    for (size_t i = 0; i < frames.all.size(); ++i)
      all += WordsSpec(dsift_params, frames, i, t, dict_key[t]).Key();
    word_keys[t] = Sha256Hex(all);
  }
  std::vector<StageSpec> hist_specs;
  for (const DescSpec& d : specs) {
    StageSpec spec{kHistStage.name, dsift_params, {word_keys[d.type]}, kHistStage.version};
    spec.params["type"] = Value(kTypes[d.type]);
    spec.params["dict"] = Value(static_cast<int64_t>(d.dict));
    spec.params["level"] = Value(static_cast<int64_t>(d.pyr.level));
    spec.params["division"] = Value(d.Division());
    hist_specs.push_back(std::move(spec));
  }
  const bool all_cached = std::all_of(hist_specs.begin(), hist_specs.end(),
                                      [&](const StageSpec& s) { return ctx.Cached(s); });
  std::once_flag words_done;  // the words are read when a histogram stage must be computed
  auto from_words = [&] {
    std::call_once(words_done, [&] { HistogramsFromWords(ctx, o, frames, dicts, dict_key, &h); });
  };
  if (!all_cached) from_words();
  ctx.Log(StrCat("histograms of ", specs.size(), " descriptors: ",
                 all_cached ? "read from the cache (words not read)" : "made from the words"));
  h.hash.resize(specs.size());
  // Sequential: a stage computed here may call from_words(), whose ParallelFor uses the threads.
  for (size_t s = 0; s < specs.size(); ++s) {
    const Artifact a = ctx.Stage(hist_specs[s], [&] {
      from_words();
      return learn::SerializeMatrix(h.Block(s));
    });
    if (a.reused) {
      const FeatureMatrix m = learn::DeserializeFeatureMatrix(a.data);
      if (m.rows() != h.cat.rows() || m.cols() != specs[s].size())
        throw Error(StrCat("stage ", kHistStage.name, " ", a.key.substr(0, 12), ": ", m.rows(),
                           " x ", m.cols(), " histograms, expected ", h.cat.rows(), " x ",
                           specs[s].size()));
      h.cat.middleCols(h.col_off[s], specs[s].size()) = m;
    }
    h.hash[s] = a.content_hash;
  }
  return h;
}

}  // namespace hribench::exp::ch3
