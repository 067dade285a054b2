#include "core/speech/audio.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/util/error.h"
#include "core/util/fs.h"
#include "core/util/rng.h"

namespace hribench::speech {
namespace {
uint32_t U32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
uint16_t U16(const std::string& b, size_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) |
                               (static_cast<unsigned char>(b[at + 1]) << 8));
}
void Put32(std::string& s, uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xFF);
}
void Put16(std::string& s, uint16_t v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>(v >> 8);
}
}  // namespace

Audio ParseWav(const std::string& b, const std::string& source) {
  if (b.size() < 12 || b.compare(0, 4, "RIFF") != 0 || b.compare(8, 4, "WAVE") != 0)
    throw Error(source + ": not a RIFF/WAVE file (expected 'RIFF'....'WAVE')");
  Audio a;
  int channels = 0, bits = 0;
  bool have_fmt = false;
  size_t pos = 12;
  while (pos + 8 <= b.size()) {
    const std::string id = b.substr(pos, 4);
    uint32_t size = U32(b, pos + 4);
    const size_t body = pos + 8;
    // Streamed WAVs (espeak-ng --stdout) leave the data size at 0xFFFFFFFF: read to the end.
    if (body + size > b.size()) size = static_cast<uint32_t>(b.size() - body);
    if (id == "fmt ") {
      if (size < 16) throw Error(source + ": 'fmt ' chunk shorter than 16 bytes");
      const uint16_t format = U16(b, body);
      channels = U16(b, body + 2);
      a.sample_rate = static_cast<int>(U32(b, body + 4));
      bits = U16(b, body + 14);
      if (format != 1 && format != 0xFFFE)
        throw Error(StrCat(source, ": 'fmt ' format ", format, ": expected 1 (PCM)"));
      if (bits != 16) throw Error(StrCat(source, ": bits per sample ", bits, ": expected 16"));
      if (channels < 1) throw Error(source + ": 'fmt ' channels 0: expected at least 1");
      have_fmt = true;
    } else if (id == "data") {
      if (!have_fmt) throw Error(source + ": 'data' chunk before 'fmt '");
      const size_t frame = 2 * static_cast<size_t>(channels);
      const size_t n = size / frame;
      a.samples.resize(n);
      for (size_t i = 0; i < n; ++i)
        a.samples[i] = static_cast<int16_t>(U16(b, body + i * frame)) / 32768.0f;
      return a;
    }
    pos = body + size + (size & 1);
  }
  throw Error(source + ": no 'data' chunk");
}

Audio ReadWav(const std::string& path) { return ParseWav(ReadFile(path), path); }

std::vector<int16_t> ToPcm16(const Audio& a) {
  std::vector<int16_t> out(a.samples.size());
  for (size_t i = 0; i < out.size(); ++i) {
    const float v = std::clamp(a.samples[i], -1.0f, 1.0f);
    out[i] = static_cast<int16_t>(std::lround(v * 32767.0f));
  }
  return out;
}

std::string EncodeWav(const Audio& a) {
  const std::vector<int16_t> pcm = ToPcm16(a);
  std::string s = "RIFF";
  Put32(s, static_cast<uint32_t>(36 + 2 * pcm.size()));
  s += "WAVEfmt ";
  Put32(s, 16);
  Put16(s, 1);
  Put16(s, 1);
  Put32(s, static_cast<uint32_t>(a.sample_rate));
  Put32(s, static_cast<uint32_t>(a.sample_rate * 2));
  Put16(s, 2);
  Put16(s, 16);
  s += "data";
  Put32(s, static_cast<uint32_t>(2 * pcm.size()));
  for (int16_t v : pcm) Put16(s, static_cast<uint16_t>(v));
  return s;
}

Audio Resample(const Audio& in, int rate, int half_taps) {
  HRIBENCH_CHECK(rate > 0 && in.sample_rate > 0 && half_taps > 0);
  if (rate == in.sample_rate) return in;
  Audio out;
  out.sample_rate = rate;
  const double ratio = static_cast<double>(rate) / in.sample_rate;
  const double cutoff = 0.95 * std::min(1.0, ratio);  // of the input Nyquist
  const size_t n = static_cast<size_t>(std::floor(in.samples.size() * ratio));
  out.samples.resize(n);
  const double width = half_taps / cutoff;  // kernel half-width in input samples
  const long len = static_cast<long>(in.samples.size());
  for (size_t k = 0; k < n; ++k) {
    const double t = k / ratio;
    const long lo = static_cast<long>(std::ceil(t - width)), hi = static_cast<long>(t + width);
    double acc = 0;
    for (long i = std::max(0L, lo); i <= std::min(len - 1, hi); ++i) {
      const double x = (t - i) * cutoff;
      const double sinc = x == 0 ? 1.0 : std::sin(M_PI * x) / (M_PI * x);
      const double w = 0.5 + 0.5 * std::cos(M_PI * (t - i) / width);
      acc += in.samples[i] * cutoff * sinc * w;
    }
    out.samples[k] = static_cast<float>(acc);
  }
  return out;
}

void AddNoise(Audio* a, double snr_db, uint64_t seed) {
  double p = 0;
  for (float v : a->samples) p += double(v) * v;
  if (a->samples.empty() || p == 0) return;
  p /= static_cast<double>(a->samples.size());
  const double sigma = std::sqrt(p / std::pow(10.0, snr_db / 10.0));
  Rng rng(seed);
  for (float& v : a->samples) v = static_cast<float>(v + sigma * rng.Normal());
}

}  // namespace hribench::speech
