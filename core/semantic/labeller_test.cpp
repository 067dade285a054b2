#include "core/semantic/labeller.h"

#include <catch.hpp>
#include <numeric>

#include "core/semantic/classes.h"
#include "core/synth/home.h"

using namespace hribench;
using namespace hribench::semantic;

TEST_CASE("oracle: seeded confusion at the configured rate") {
  OracleOptions o;
  o.confusion = 0.3;
  int wrong = 0;
  for (uint64_t d = 0; d < 2000; ++d) {
    const auto p = OracleLabel(3, kNumClasses, o, d);
    REQUIRE(std::accumulate(p.begin(), p.end(), 0.0) == Approx(1.0));
    const int top = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
    wrong += top != 3;
    CHECK(p[static_cast<size_t>(top)] >= 0.5f);
  }
  CHECK(wrong / 2000.0 == Approx(0.3).margin(0.03));
  CHECK(OracleLabel(3, kNumClasses, o, 5) == OracleLabel(3, kNumClasses, o, 5));
  o.confusion = 0;
  CHECK(OracleLabel(6, kNumClasses, o, 9)[6] >= 0.5f);
}

TEST_CASE("bow_svm labeller trained on rendered homes labels another home's crops") {
  synth::ViewOptions vo;
  vo.per_object = 4;
  vo.background = 6;
  std::vector<ImageU8> crops;
  std::vector<int> labels;
  for (uint64_t seed : {101, 102}) {
    synth::HomeOptions ho;
    ho.seed = seed;
    const synth::HomeScene S = synth::BuildHomeScene(synth::MakeHomeLayout(ho), seed);
    const synth::HomeRenderer R(S);
    vo.seed = seed;
    for (auto& v : synth::RenderObjectViews(R, vo, synth::KinectOptions{}, 1.0, 2)) {
      crops.push_back(std::move(v.rgb));
      labels.push_back(v.cls);
    }
  }
  BowLabellerOptions bo;
  bo.threads = 2;
  bo.dictionary.size = 60;
  const BowSvmLabeller L = BowSvmLabeller::Train(crops, labels, kNumClasses, bo);
  const synth::HomeScene T = synth::BuildHomeScene(synth::MakeHomeLayout(synth::HomeOptions{}), 1);
  const synth::HomeRenderer RT(T);
  vo.seed = 1;
  vo.per_object = 3;
  const auto test = synth::RenderObjectViews(RT, vo, synth::KinectOptions{}, 1.0, 2);
  int correct = 0;
  for (const auto& v : test) {
    const auto p = L.Predict(v.rgb);
    REQUIRE(p.size() == static_cast<size_t>(kNumClasses));
    correct += static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin()) == v.cls;
  }
  const double acc = static_cast<double>(correct) / test.size();
  INFO(L.Summary() << "; accuracy " << acc << " on " << test.size() << " crops");
  // Chance is 1/8, the majority class ("other") about 0.4 of the test crops.
  CHECK(acc > 0.5);
  CHECK(L.Predict(test[0].rgb) == L.Predict(test[0].rgb));
  const BowSvmLabeller R = BowSvmLabeller::Deserialize(L.Serialize(), bo);
  for (size_t i = 0; i < 5; ++i) CHECK(R.Predict(test[i].rgb) == L.Predict(test[i].rgb));
  CHECK_THROWS(BowSvmLabeller::Deserialize("junk", bo));
}
