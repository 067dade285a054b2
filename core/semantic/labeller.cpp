#include "core/semantic/labeller.h"

#include <algorithm>
#include <cmath>

#include "core/learn/chi2.h"
#include "core/learn/serialize.h"
#include "core/util/error.h"
#include "core/util/parallel.h"
#include "core/util/rng.h"

namespace hribench::semantic {

const char* LabellerName(LabellerKind k) {
  return k == LabellerKind::kBowSvm ? "bow_svm" : "oracle";
}
std::vector<std::string> LabellerNames() { return {"bow_svm", "oracle"}; }
LabellerKind LabellerFromName(const std::string& name) {
  if (name == "bow_svm") return LabellerKind::kBowSvm;
  if (name == "oracle") return LabellerKind::kOracle;
  throw Error(StrCat("unknown labeller '", name, "' (valid: bow_svm, oracle)"));
}

std::string BowLabellerOptions::Check() const {
  if (image_size < 32) return "image_size: expected >= 32 px";
  if (min_side < 4 * dsift.bin_size) return "min_side: expected >= one descriptor (4 bins)";
  if (!(temperature > 0)) return "temperature: expected > 0";
  for (const std::string& e : {dsift.Check(), dictionary.Check(), pyramid.Check(), svm.Check()})
    if (!e.empty()) return e;
  return "";
}

ImageF ResizedGrey(const Subimage& s, int size, int min_side) {
  HRIBENCH_CHECK(s.rgb && s.rgb->channels == 3);
  const int sw = s.x1 - s.x0 + 1, sh = s.y1 - s.y0 + 1;
  HRIBENCH_CHECK(sw > 0 && sh > 0);
  const double scale = static_cast<double>(size) / std::max(sw, sh);
  const int w = std::max(min_side, static_cast<int>(std::lround(sw * scale)));
  const int h = std::max(min_side, static_cast<int>(std::lround(sh * scale)));
  ImageF out(w, h, 1);
  const ImageU8& im = *s.rgb;
  auto grey = [&](int x, int y) {
    x = std::clamp(x, s.x0, s.x1);
    y = std::clamp(y, s.y0, s.y1);
    return (0.299f * im.at(x, y, 0) + 0.587f * im.at(x, y, 1) + 0.114f * im.at(x, y, 2)) / 255.f;
  };
  for (int y = 0; y < h; ++y) {
    const double fy = s.y0 + (y + 0.5) * sh / h - 0.5;
    const int y0 = static_cast<int>(std::floor(fy));
    const float ty = static_cast<float>(fy - y0);
    for (int x = 0; x < w; ++x) {
      const double fx = s.x0 + (x + 0.5) * sw / w - 0.5;
      const int x0 = static_cast<int>(std::floor(fx));
      const float tx = static_cast<float>(fx - x0);
      out.at(x, y) = (1 - ty) * ((1 - tx) * grey(x0, y0) + tx * grey(x0 + 1, y0)) +
                     ty * ((1 - tx) * grey(x0, y0 + 1) + tx * grey(x0 + 1, y0 + 1));
    }
  }
  return out;
}

std::vector<float> BowSvmLabeller::Histogram(const ImageF& grey) const {
  const image::DenseSift ds = image::ComputeDenseSift(grey, options_.dsift);
  const std::vector<int> words = dictionary_.Assign(ds.descriptors, 1);
  return image::PyramidHistogram(words, ds.x, ds.y, ds.width, ds.height, dictionary_.size(),
                                 options_.pyramid);
}

BowSvmLabeller BowSvmLabeller::Train(const std::vector<ImageU8>& crops,
                                     const std::vector<int>& labels, int num_classes,
                                     const BowLabellerOptions& options) {
  const std::string err = options.Check();
  if (!err.empty()) throw Error("BowLabellerOptions: " + err);
  if (crops.empty() || crops.size() != labels.size())
    throw Error("bow_svm labeller: expected a non-empty training set with one label per crop");
  BowSvmLabeller L;
  L.options_ = options;
  const size_t n = crops.size();
  std::vector<learn::FeatureMatrix> desc(n);
  std::vector<image::DenseSift> sifts(n);
  ParallelFor(n, options.threads, [&](size_t i) {
    const Subimage s{&crops[i], 0, 0, crops[i].width - 1, crops[i].height - 1};
    sifts[i] = image::ComputeDenseSift(ResizedGrey(s, options.image_size, options.min_side),
                                       options.dsift);
  });
  std::vector<const learn::FeatureMatrix*> ptrs;
  for (const auto& s : sifts) ptrs.push_back(&s.descriptors);
  image::DictionaryOptions dopt = options.dictionary;
  dopt.threads = options.threads;
  L.dictionary_ = image::BuildDictionary(ptrs, dopt);
  const int dim = image::PyramidSize(L.dictionary_.size(), options.pyramid);
  L.train_.resize(static_cast<Eigen::Index>(n), dim);
  ParallelFor(n, options.threads, [&](size_t i) {
    const std::vector<int> words = L.dictionary_.Assign(sifts[i].descriptors, 1);
    const std::vector<float> h =
        image::PyramidHistogram(words, sifts[i].x, sifts[i].y, sifts[i].width, sifts[i].height,
                                L.dictionary_.size(), options.pyramid);
    for (int k = 0; k < dim; ++k)
      L.train_(static_cast<Eigen::Index>(i), k) = h[static_cast<size_t>(k)];
  });
  learn::Matrix d = learn::Chi2DistanceMatrix(L.train_, options.threads);
  L.a_ = learn::MeanPairDistance(d);
  if (!(L.a_ > 0)) L.a_ = 1.0;
  learn::ExpChi2KernelInPlace(&d, L.a_);
  learn::SvmOptions sopt = options.svm;
  sopt.threads = options.threads;
  L.svm_ = learn::OneVsAllSvm::Train(d, labels, num_classes, sopt);
  L.sv_ = L.svm_.SupportVectors();
  return L;
}

std::vector<float> BowSvmLabeller::Predict(const Subimage& s) const {
  const std::vector<float> h = Histogram(ResizedGrey(s, options_.image_size, options_.min_side));
  std::vector<double> k_row(static_cast<size_t>(train_.rows()), 0.0);
  for (int j : sv_) {
    const double d =
        learn::Chi2Distance(h.data(), train_.row(j).data(), static_cast<int>(h.size()));
    k_row[static_cast<size_t>(j)] = std::exp(-d / a_);
  }
  std::vector<double> m(static_cast<size_t>(svm_.num_classes()));
  svm_.Margins(k_row.data(), m.data());
  const double mx = *std::max_element(m.begin(), m.end());
  double sum = 0;
  for (double& x : m) sum += (x = std::exp((x - mx) / options_.temperature));
  std::vector<float> p(m.size());
  for (size_t c = 0; c < m.size(); ++c) p[c] = static_cast<float>(m[c] / sum);
  return p;
}

std::vector<float> BowSvmLabeller::Predict(const ImageU8& crop) const {
  return Predict(Subimage{&crop, 0, 0, crop.width - 1, crop.height - 1});
}

std::string BowSvmLabeller::Summary() const {
  return StrCat(dictionary_.size(), " words, ", train_.cols(), "-D pyramid (",
                options_.pyramid.Name(), "), ", svm_.Summary());
}

std::string BowSvmLabeller::Serialize() const {
  learn::Matrix a(1, 1);
  a(0, 0) = a_;
  return learn::PackParts({dictionary_.Serialize(), learn::SerializeMatrix(train_),
                           learn::SerializeMatrix(a), svm_.Serialize()});
}

BowSvmLabeller BowSvmLabeller::Deserialize(const std::string& bytes,
                                           const BowLabellerOptions& options) {
  const std::vector<std::string> parts = learn::UnpackParts(bytes, "bow_svm labeller", 4);
  BowSvmLabeller L;
  L.options_ = options;
  L.dictionary_ = image::Dictionary::Deserialize(parts[0]);
  L.train_ = learn::DeserializeFeatureMatrix(parts[1]);
  const learn::Matrix a = learn::DeserializeMatrix(parts[2]);
  if (a.rows() != 1 || a.cols() != 1) throw Error("bow_svm labeller: malformed kernel normaliser");
  L.a_ = a(0, 0);
  L.svm_ = learn::OneVsAllSvm::Deserialize(parts[3]);
  if (L.svm_.num_train() != L.train_.rows())
    throw Error("bow_svm labeller: SVM and training histograms disagree");
  L.sv_ = L.svm_.SupportVectors();
  return L;
}

std::string OracleOptions::Check() const {
  if (!(confusion >= 0 && confusion <= 1)) return "confusion: expected in [0, 1]";
  if (!(min_conf > 0 && min_conf <= max_conf && max_conf <= 1))
    return "min_conf, max_conf: expected 0 < min_conf <= max_conf <= 1";
  return "";
}

std::vector<float> OracleLabel(int true_class, int n, const OracleOptions& o, uint64_t draw) {
  HRIBENCH_CHECK(true_class >= 0 && true_class < n && n >= 2);
  Rng rng(DeriveSeed(o.seed, draw));
  int top = true_class;
  if (rng.Uniform() < o.confusion) {
    top = static_cast<int>(rng.UniformInt(static_cast<uint64_t>(n - 1)));
    if (top >= true_class) ++top;
  }
  const double c = rng.Uniform(o.min_conf, o.max_conf);
  std::vector<float> p(static_cast<size_t>(n), static_cast<float>((1 - c) / (n - 1)));
  p[static_cast<size_t>(top)] = static_cast<float>(c);
  return p;
}

}  // namespace hribench::semantic
