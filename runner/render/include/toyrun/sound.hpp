// The Sound pass: `vec2 mainSound(int samp, float time)` rendered as shadertoy.com does it, in
// blocks of 512x512 samples (one sample per pixel, sample = block * 512 * 512 + y * 512 + x,
// time = iTimeOffset + (y * 512 + x) / 44100), each channel quantised to 16 bits as
// floor((0.5 + 0.5 * v) * 65536), and written as a 16-bit PCM stereo WAV at 44100 Hz.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "toyrun/render_spec.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/result.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {

inline constexpr int kSoundSampleRate = 44100;
inline constexpr int kSoundBlockSide = 512;  // a block is 512x512 samples
inline constexpr int kSoundBlockSamples = kSoundBlockSide * kSoundBlockSide;
// The site plays a sound shader for 180 s; --duration is at most that.
inline constexpr double kMaxSoundSeconds = 180.0;

// Interleaved stereo 16-bit PCM: samples[2 * i] left, samples[2 * i + 1] right.
struct Sound {
  int sample_rate = kSoundSampleRate;
  std::vector<int16_t> samples;
  size_t frames() const { return samples.size() / 2; }
};

// The site's 16-bit code of one channel (0..65535, 32768 = silence) as a signed PCM sample.
// Non-finite values are silence; out-of-range ones are clamped.
int16_t sound_code_to_pcm(float code);

// The scene that renders `scene`'s Sound pass: a .json export's "sound" pass (with the export's
// Common code), or the Image pass of a .glsl file that defines mainSound. Its one Image pass
// calls mainSound per pixel and writes the two codes to red and green (a float target keeps the
// 16-bit codes exact). No Sound pass is ErrorKind::kInput naming `path`.
Result<Scene> sound_scene(const Scene& scene, const std::string& path);

// The number of samples of `duration_s` seconds (at least 1).
int64_t sound_sample_count(double duration_s);

struct SoundStats {
  double load_ms = 0, context_ms = 0, compile_ms = 0, draw_ms = 0, readback_ms = 0, encode_ms = 0,
         total_ms = 0;
  int blocks = 0;
  int64_t samples = 0;
  std::vector<Diagnostic> warnings;
};

// Loads `sound` (from sound_scene) into `renderer` and renders `duration_s` seconds, one
// 512x512 draw per block; the renderer's target is left at 512x512 RGBA32F. A duration outside
// (0, kMaxSoundSeconds] is ErrorKind::kUsage naming the value.
Result<Sound> render_sound(Renderer& renderer, const Scene& sound, double duration_s,
                           double timeout_s, SoundStats* stats = nullptr);

// RIFF/WAVE, PCM format 1, 16-bit, stereo, the sound's sample rate.
std::string encode_wav(const Sound& sound);
// The reverse (for tests and tools): a 16-bit PCM stereo WAV; anything else is ErrorKind::kInput.
Result<Sound> decode_wav(const std::string& bytes);

// `toyrun render --sound`: loads spec.shader (with spec.scene), opens a session on spec.context,
// renders `duration_s` seconds and writes the WAV to `path` atomically.
Result<SoundStats> render_sound_once(const RenderSpec& spec, double duration_s,
                                     const std::string& path);

}  // namespace toyrun
