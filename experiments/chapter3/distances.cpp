#include "experiments/chapter3/distances.h"

#include <algorithm>
#include <string>

#include "core/learn/chi2.h"
#include "core/learn/serialize.h"

namespace hribench::exp::ch3 {

namespace {
const StageVersion kDistStage{"ch3_dist", "1"};
}  // namespace
namespace {

using learn::FeatureMatrix;
using learn::Matrix;

// Float storage for distance matrices (halves the cache; chi2 sums need no more precision here).
std::string PackDist(const Matrix& a, const Matrix& b) {
  const FeatureMatrix fa = a.cast<float>(), fb = b.cast<float>();
  const std::string sa = learn::SerializeMatrix(fa);
  return std::to_string(sa.size()) + "\n" + sa + learn::SerializeMatrix(fb);
}
DistPair UnpackDist(const std::string& s) {
  const size_t nl = s.find('\n');
  const size_t n = std::stoull(s.substr(0, nl));
  DistPair d;
  d.train = learn::DeserializeFeatureMatrix(s.data() + nl + 1, n);
  d.test = learn::DeserializeFeatureMatrix(s.data() + nl + 1 + n, s.size() - nl - 1 - n);
  return d;
}

}  // namespace

DistPair Distances(JobContext& ctx, const Histograms& h, size_t s, size_t ntr) {
  const int threads = std::max(1, ctx.threads());
  // The histogram rows are training frames then test frames; ntr fixes the split.
  StageSpec spec{kDistStage.name,
                 {{"descriptor", Value(h.specs[s].Name())},
                  {"train_frames", Value(static_cast<int64_t>(ntr))}},
                 {},
                 kDistStage.version};
  spec.input_hashes.push_back(h.hash[s]);
  const Artifact a = ctx.Stage(spec, [&] {
    const FeatureMatrix b = h.Block(s);
    const FeatureMatrix htr = b.topRows(ntr), hte = b.bottomRows(b.rows() - ntr);
    return PackDist(learn::Chi2DistanceMatrix(htr, threads),
                    learn::Chi2DistanceMatrix(hte, htr, threads));
  });
  return UnpackDist(a.data);
}

}  // namespace hribench::exp::ch3
