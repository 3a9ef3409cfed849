#include "toyrun/audio_texture.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace toyrun {
namespace {

// In-place radix-2 FFT (n a power of two), forward: X[k] = sum x[n] e^(-2 pi i k n / N).
void fft(std::vector<std::complex<double>>& a) {
  const size_t n = a.size();
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (size_t len = 2; len <= n; len <<= 1) {
    const double angle = -2 * std::numbers::pi / static_cast<double>(len);
    const std::complex<double> step(std::cos(angle), std::sin(angle));
    for (size_t i = 0; i < n; i += len) {
      std::complex<double> w(1);
      for (size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
        w *= step;
      }
    }
  }
}

uint8_t clamp_byte(double v) { return static_cast<uint8_t>(std::clamp(std::floor(v), 0.0, 255.0)); }

}  // namespace

std::array<uint8_t, 2 * kAudioTextureWidth> analyse_audio(const std::vector<float>& window,
                                                          AnalyserState& state,
                                                          const AnalyserSettings& s) {
  const size_t n = static_cast<size_t>(s.fft_size);
  const size_t bins = n / 2;
  std::vector<std::complex<double>> x(n);
  constexpr double kAlpha = 0.16;  // Web Audio: the Blackman window's alpha
  const double a0 = (1 - kAlpha) / 2, a1 = 0.5, a2 = kAlpha / 2;
  for (size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n);
    const double w =
        a0 - a1 * std::cos(2 * std::numbers::pi * t) + a2 * std::cos(4 * std::numbers::pi * t);
    x[i] = (i < window.size() ? window[i] : 0.0f) * w;
  }
  fft(x);
  state.smoothed.resize(bins, 0.0);
  std::array<uint8_t, 2 * kAudioTextureWidth> out{};
  const double scale = 255.0 / (s.max_db - s.min_db);
  for (size_t k = 0; k < bins; ++k) {
    const double magnitude = std::abs(x[k]) / static_cast<double>(n);
    double& smoothed = state.smoothed[k];
    smoothed = s.smoothing * smoothed + (1 - s.smoothing) * magnitude;
    if (!std::isfinite(smoothed)) smoothed = 0;  // the spec resets non-finite values
    if (k >= kAudioTextureWidth) continue;
    const double db = smoothed > 0 ? 20 * std::log10(smoothed) : -INFINITY;
    out[k] = std::isfinite(db) ? clamp_byte(scale * (db - s.min_db)) : 0;
  }
  for (size_t k = 0; k < kAudioTextureWidth; ++k) {
    const double v = k < window.size() ? window[k] : 0.0;
    out[kAudioTextureWidth + k] = clamp_byte(128 * (1 + v));
  }
  return out;
}

AudioAnalysis::AudioAnalysis(std::vector<float> samples, bool loop)
    : samples_(std::move(samples)), loop_(loop) {
  std::fill(bytes_.begin() + kAudioTextureWidth, bytes_.end(), uint8_t{128});
}

double AudioAnalysis::duration() const {
  return static_cast<double>(samples_.size()) / kAudioSampleRate;
}

void AudioAnalysis::analyse_at(double time) {
  const AnalyserSettings settings;
  // The analyser holds what was rendered up to the first render quantum boundary at or after
  // `time`: where an OfflineAudioContext suspended at `time` stops (Chromium: suspend(0.75)
  // stops at 33152 = 259 * 128 samples), and, as in a live context, it includes the quantum
  // being played at `time`.
  const double frames = time * kAudioSampleRate;
  const int64_t end = static_cast<int64_t>(std::ceil(frames / kRenderQuantum)) * kRenderQuantum;
  std::vector<float> window(static_cast<size_t>(settings.fft_size), 0.0f);
  const int64_t len = static_cast<int64_t>(samples_.size());
  for (int64_t i = 0; i < settings.fft_size; ++i) {
    const int64_t at = end - settings.fft_size + i;
    if (at < 0 || len == 0) continue;  // before the track started: silence
    if (at < len) {
      window[static_cast<size_t>(i)] = samples_[static_cast<size_t>(at)];
    } else if (loop_) {
      window[static_cast<size_t>(i)] = samples_[static_cast<size_t>(at % len)];
    }
  }
  bytes_ = analyse_audio(window, state_, settings);
  ++analyses_;
}

const std::array<uint8_t, 2 * kAudioTextureWidth>& AudioAnalysis::at(int frame, double time,
                                                                     double fps) {
  if (frame < next_frame_ - 1 || next_frame_ == 0) {
    state_ = {};
    next_frame_ = 0;
  } else if (frame == next_frame_ - 1) {
    return bytes_;  // the frame analysed last
  }
  for (int k = next_frame_; k <= frame; ++k) {
    analyse_at(k == frame ? time : (fps > 0 ? k / fps : time));
  }
  next_frame_ = frame + 1;
  return bytes_;
}

}  // namespace toyrun
