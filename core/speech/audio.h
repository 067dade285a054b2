// Mono 16-bit PCM audio for the Chapter 6 speech stand-ins: WAV IO, resampling and seeded
// additive noise at a given SNR.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hribench::speech {

struct Audio {
  int sample_rate = 16000;     // Hz
  std::vector<float> samples;  // in [-1, 1]
  double Seconds() const { return sample_rate ? double(samples.size()) / sample_rate : 0.0; }
};

// Reads a RIFF/WAVE file of 16-bit PCM (mono, or the first channel of several). Throws
// hribench::Error naming `source` and the field (chunk, format, bits) otherwise.
Audio ParseWav(const std::string& bytes, const std::string& source);
Audio ReadWav(const std::string& path);
// 16-bit PCM mono WAV bytes (samples clipped to [-1, 1]).
std::string EncodeWav(const Audio& a);
// 16-bit samples as pocketsphinx takes them.
std::vector<int16_t> ToPcm16(const Audio& a);

// Band-limited resampling (windowed sinc, Hann window, `half_taps` zero crossings each side, cutoff
// at 0.95 of the lower Nyquist frequency).
Audio Resample(const Audio& in, int rate, int half_taps = 16);

// Adds white Gaussian noise so that 10 log10(P_signal / P_noise) = snr_db, with P_signal the mean
// square of the whole utterance; the noise sequence is a function of `seed` only.
void AddNoise(Audio* a, double snr_db, uint64_t seed);

}  // namespace hribench::speech
