// The site's 512x2 audio texture (music, musicstream and microphone channels): row 0 the
// spectrum as Web Audio's AnalyserNode gives it (getByteFrequencyData), row 1 the waveform
// (getByteTimeDomainData), one byte a texel. docs/inputs.md says where each number comes from.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace toyrun {

// The analyser as the site makes it: createAnalyser() with no setting changed, so the Web Audio
// defaults (AnalyserOptions): fftSize 2048, smoothingTimeConstant 0.8, minDecibels -100,
// maxDecibels -30. frequencyBinCount = fftSize / 2 = 1024 bytes are read, the first 512 uploaded.
struct AnalyserSettings {
  int fft_size = 2048;
  double smoothing = 0.8;
  double min_db = -100;
  double max_db = -30;
};

inline constexpr int kAudioTextureWidth = 512;
inline constexpr int kAudioSampleRate = 44100;  // the rate toyrun decodes to (iSampleRate)
inline constexpr int kRenderQuantum = 128;      // Web Audio processes (and analyses) in these

// The smoothed magnitudes carried from one analysis to the next (fft_size / 2 of them).
struct AnalyserState {
  std::vector<double> smoothed;
};

// One getByteFrequencyData + getByteTimeDomainData call on the fft_size samples in `window`
// (oldest first), following the Web Audio spec's AnalyserNode algorithm: Blackman window
// (alpha 0.16: a0 0.42, a1 0.5, a2 0.08), FFT scaled by 1/N, |X[k]| smoothed as
// tau * previous + (1 - tau) * |X[k]|, 20 log10 to dB, then
// floor(255 / (max_db - min_db) * (dB - min_db)) clamped to 0-255. The waveform's bytes are
// floor(128 * (1 + x)) clamped, for the first 512 samples of the window (a 1024-byte array
// holds the first 1024 of the 2048, and the site uploads 512 of them).
// Returns the texture's 1024 bytes: row 0 then row 1.
std::array<uint8_t, 2 * kAudioTextureWidth> analyse_audio(const std::vector<float>& window,
                                                          AnalyserState& state,
                                                          const AnalyserSettings& settings = {});

// The analyser over a whole track for frames in order: frame N's texture is the analysis of the
// window ending at N's time (rounded up to a render quantum), after frames 0..N-1 were
// analysed (the smoothing carries over). Asking for an earlier frame starts again at frame 0.
class AudioAnalysis {
 public:
  // `samples` mono at kAudioSampleRate; `loop`: the track repeats (the site's <audio loop>).
  AudioAnalysis(std::vector<float> samples, bool loop);
  // The texture of `frame` at `fps` (frame k's time is k / fps; the last one `time`).
  const std::array<uint8_t, 2 * kAudioTextureWidth>& at(int frame, double time, double fps);
  double duration() const;                    // seconds; 0 for no samples
  int analyses() const { return analyses_; }  // windows analysed since construction

 private:
  void analyse_at(double time);
  std::vector<float> samples_;
  bool loop_;
  AnalyserState state_;
  int next_frame_ = 0;
  int analyses_ = 0;
  std::array<uint8_t, 2 * kAudioTextureWidth> bytes_{};
};

}  // namespace toyrun
