#include "toyrun/audio_texture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace toyrun {
namespace {

constexpr int kN = 2048;

std::vector<float> sine(double frequency, double amplitude, int count, int offset = 0) {
  std::vector<float> out(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    out[static_cast<size_t>(i)] = static_cast<float>(
        amplitude * std::sin(2 * std::numbers::pi * frequency * (i + offset) / kAudioSampleRate));
  }
  return out;
}

TEST(AudioTexture, ASineAtABinFrequencyPeaksInThatBin) {
  for (int bin : {10, 100, 300}) {
    const double f = bin * static_cast<double>(kAudioSampleRate) / kN;  // bin k is k * sr / N
    AnalyserState state;
    const auto bytes = analyse_audio(sine(f, 0.5, kN), state);
    const auto peak = std::max_element(bytes.begin(), bytes.begin() + kAudioTextureWidth);
    EXPECT_EQ(peak - bytes.begin(), bin) << f << " Hz";
    // Blackman's main lobe is 3 bins either side; 10 bins away the spectrum is far down.
    EXPECT_GT(*peak, bytes[static_cast<size_t>(bin + 10)] + 100) << f << " Hz";
  }
}

TEST(AudioTexture, SilenceIsZeroSpectrumAndAMidWave) {
  AnalyserState state;
  const auto bytes = analyse_audio(std::vector<float>(kN, 0.0f), state);
  for (int k = 0; k < kAudioTextureWidth; ++k) {
    ASSERT_EQ(bytes[static_cast<size_t>(k)], 0) << k;
    ASSERT_EQ(bytes[static_cast<size_t>(kAudioTextureWidth + k)], 128) << k;
  }
}

TEST(AudioTexture, WaveRowIsTheFirstSamplesOfTheWindowAsBytes) {
  std::vector<float> window(kN, 0.0f);
  window[0] = -1.0f;     // floor(128 * 0) = 0
  window[1] = 1.0f;      // floor(128 * 2) = 256, clamped to 255
  window[2] = 0.5f;      // floor(192) = 192
  window[511] = -0.25f;  // floor(96) = 96
  window[512] = 1.0f;    // past the 512 texels uploaded
  AnalyserState state;
  const auto bytes = analyse_audio(window, state);
  const uint8_t* wave = bytes.data() + kAudioTextureWidth;
  EXPECT_EQ(wave[0], 0);
  EXPECT_EQ(wave[1], 255);
  EXPECT_EQ(wave[2], 192);
  EXPECT_EQ(wave[3], 128);
  EXPECT_EQ(wave[511], 96);
}

// A constant 0.01: bin 0 of the windowed FFT is 0.01 * a0 = 0.0042 (the Blackman window's mean
// is a0 = 0.42; the cosines sum to 0 over a period). With tau = 0.8, starting from 0:
//   call 1: 0.2 * 0.0042 = 0.00084;  20 log10 = -61.514 dB; floor(255/70 * 38.486) = 140
//   call 2: 0.8 * 0.00084 + 0.2 * 0.0042 = 0.001512; -56.409 dB; floor(255/70 * 43.591) = 158
TEST(AudioTexture, SmoothingFollowsTheSpecFormula) {
  AnalyserState state;
  const std::vector<float> dc(kN, 0.01f);
  EXPECT_EQ(analyse_audio(dc, state)[0], 140);
  EXPECT_NEAR(state.smoothed[0], 0.00084, 1e-9);
  EXPECT_EQ(analyse_audio(dc, state)[0], 158);
  EXPECT_NEAR(state.smoothed[0], 0.001512, 1e-9);
}

TEST(AudioTexture, AnalysisCarriesSmoothingInFrameOrder) {
  const std::vector<float> track = sine(1000, 0.5, kAudioSampleRate);  // one second
  AudioAnalysis analysis(track, true);
  const auto frame5 = analysis.at(5, 5 / 30.0, 30);  // frames 0..5 analysed in order
  EXPECT_EQ(analysis.analyses(), 6);
  // The same by hand: six windows, each ending at the render quantum at or after k / 30 s.
  AnalyserState state;
  std::array<uint8_t, 2 * kAudioTextureWidth> expected{};
  for (int k = 0; k <= 5; ++k) {
    const int64_t end = static_cast<int64_t>(std::ceil(k / 30.0 * kAudioSampleRate / 128)) * 128;
    std::vector<float> window(kN, 0.0f);
    for (int i = 0; i < kN; ++i) {
      const int64_t at = end - kN + i;
      if (at >= 0) window[static_cast<size_t>(i)] = track[static_cast<size_t>(at)];
    }
    expected = analyse_audio(window, state);
  }
  EXPECT_EQ(frame5, expected);
  EXPECT_EQ(analysis.at(5, 5 / 30.0, 30), expected);  // asked again: not analysed again
  EXPECT_EQ(analysis.analyses(), 6);
  EXPECT_EQ(analysis.at(2, 2 / 30.0, 30)[100], analysis.at(2, 2 / 30.0, 30)[100]);
  EXPECT_EQ(analysis.analyses(), 6 + 3);  // an earlier frame starts again from frame 0
}

// An OfflineAudioContext suspended at time t stops at the first render quantum boundary at or
// after t * 44100 (Chromium 156, measured by scripts/webgl's page: suspend(0.75), 33075 samples,
// stops at 33152 = 259 * 128; suspend(33024 / 44100) at 33024), so the analyser holds the
// samples up to there. The track: 0 before sample 31000, 0.5 from there on; the wave row's texel
// 0 is the window's first sample, end - 2048.
TEST(AudioTexture, TheWindowEndsAtTheRenderQuantumAtOrAfterTheFrameTime) {
  std::vector<float> track(40000, 0.0f);
  std::fill(track.begin() + 31000, track.end(), 0.5f);
  AudioAnalysis analysis(track, false);
  const auto& at075 = analysis.at(0, 0.75, 60);  // ends at 33152: starts at 31104, after the step
  EXPECT_EQ(at075[kAudioTextureWidth], 192);     // floor(128 * 1.5)
  AudioAnalysis boundary(track, false);
  const auto& at_quantum = boundary.at(0, 33024.0 / kAudioSampleRate, 60);  // ends at 33024
  EXPECT_EQ(at_quantum[kAudioTextureWidth + 23], 128);  // sample 30999: before the step
  EXPECT_EQ(at_quantum[kAudioTextureWidth + 24], 192);  // sample 31000
}

TEST(AudioTexture, TheTrackLoopsAndSilenceBeforeItsStart) {
  AudioAnalysis looped(sine(1000, 0.5, kAudioSampleRate / 10), true);  // 0.1 s
  AudioAnalysis once(sine(1000, 0.5, kAudioSampleRate / 10), false);
  EXPECT_GT(looped.at(0, 0.5, 2)[46], 0);  // 1000 Hz is bin 46.4; 0.5 s is the 5th loop
  EXPECT_EQ(once.at(0, 0.5, 2)[46], 0);    // played once: silence after 0.1 s
  AudioAnalysis start(sine(1000, 0.5, kAudioSampleRate), true);
  EXPECT_EQ(start.at(0, 0, 30)[46], 0);  // at time 0 nothing has played yet
}

}  // namespace
}  // namespace toyrun
