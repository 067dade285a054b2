#include "core/learn/toy2d.h"

#include <cmath>
#include <numeric>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace hribench::learn {

double NoisyHalfplane::BayesTestError() const {
  const int n = static_cast<int>(x.rows()), start = num_train();
  int wrong = 0;
  for (int i = start; i < n; ++i) wrong += flipped[i];
  return n > start ? static_cast<double>(wrong) / (n - start) : 0.0;
}

NoisyHalfplane MakeNoisyHalfplane(int n, double flip, uint64_t seed) {
  HRIBENCH_CHECK(n >= 2 && flip >= 0.0 && flip <= 1.0);
  Rng rng(seed);
  NoisyHalfplane p;
  p.x.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    p.x(i, 0) = rng.Normal();
    p.x(i, 1) = rng.Normal();
  }
  p.w[0] = rng.Normal();
  p.w[1] = rng.Normal();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  rng.Shuffle(order);
  p.flipped.assign(n, 0);
  const int flips = static_cast<int>(std::lround(flip * n));
  for (int k = 0; k < flips; ++k) p.flipped[order[k]] = 1;
  p.label.resize(n);
  for (int i = 0; i < n; ++i) {
    const bool positive = p.w[0] * p.x(i, 0) + p.w[1] * p.x(i, 1) > 0.0;
    p.label[i] = (positive != static_cast<bool>(p.flipped[i])) ? 1 : 0;
  }
  return p;
}

}  // namespace hribench::learn
