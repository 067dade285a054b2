#include "core/speech/audio.h"

#include <catch.hpp>
#include <cmath>

#include "core/util/error.h"

using namespace hribench;
using namespace hribench::speech;

namespace {
Audio Tone(int rate, double hz, double seconds, double amp = 0.5) {
  Audio a;
  a.sample_rate = rate;
  const int n = static_cast<int>(rate * seconds);
  for (int i = 0; i < n; ++i)
    a.samples.push_back(static_cast<float>(amp * std::sin(2 * M_PI * hz * i / rate)));
  return a;
}
double Power(const std::vector<float>& x) {
  double p = 0;
  for (float v : x) p += double(v) * v;
  return p / static_cast<double>(x.size());
}
}  // namespace

TEST_CASE("audio: WAV round trip and errors") {
  const Audio a = Tone(16000, 440, 0.1);
  const Audio b = ParseWav(EncodeWav(a), "mem");
  REQUIRE(b.samples.size() == a.samples.size());
  CHECK(b.sample_rate == 16000);
  for (size_t i = 0; i < a.samples.size(); i += 97)
    CHECK(b.samples[i] == Approx(a.samples[i]).margin(1e-4));
  CHECK_THROWS_WITH(ParseWav("RIFF....JUNK", "x.wav"), Catch::Contains("x.wav"));
  std::string bad = EncodeWav(a);
  bad[34] = 8;  // bits per sample
  CHECK_THROWS_WITH(ParseWav(bad, "y.wav"), Catch::Contains("y.wav") && Catch::Contains("16"));
}

TEST_CASE("audio: resampling keeps a tone in band and removes one above the new Nyquist") {
  const Audio in = Tone(22050, 1000, 0.5);
  const Audio out = Resample(in, 16000);
  CHECK(out.sample_rate == 16000);
  CHECK(std::abs(static_cast<double>(out.samples.size()) - 8000) <= 1);
  // Compare with the tone generated at 16 kHz directly (away from the edges).
  const Audio ref = Tone(16000, 1000, 0.5);
  double err = 0;
  for (size_t i = 200; i < 7800; ++i)
    err = std::max(err, double(std::abs(out.samples[i] - ref.samples[i])));
  CHECK(err < 0.01);
  // 10 kHz is above 8 kHz: filtered out.
  const Audio high = Resample(Tone(22050, 10000, 0.5), 16000);
  CHECK(Power(std::vector<float>(high.samples.begin() + 200, high.samples.end() - 200)) < 1e-4);
}

TEST_CASE("audio: noise at the requested SNR, a function of the seed only") {
  const Audio clean = Tone(16000, 300, 1.0);
  Audio a = clean, b = clean, c = clean;
  AddNoise(&a, 10.0, 7);
  AddNoise(&b, 10.0, 7);
  AddNoise(&c, 10.0, 8);
  CHECK(a.samples == b.samples);
  CHECK(a.samples != c.samples);
  std::vector<float> noise(a.samples.size());
  for (size_t i = 0; i < noise.size(); ++i) noise[i] = a.samples[i] - clean.samples[i];
  const double snr = 10 * std::log10(Power(clean.samples) / Power(noise));
  CHECK(snr == Approx(10.0).margin(0.2));
}
