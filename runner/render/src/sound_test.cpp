// The Sound pass's parts that need no GL: the 16-bit code to PCM, the WAV bytes, the sample
// count and the scene that wraps mainSound.
#include "toyrun/sound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace toyrun {
namespace {

TEST(Sound, CodeToPcmIsTheSitesOffsetBinary) {
  // floor((0.5 + 0.5 * v) * 65536): v = 0 is 32768, v = -1 is 0; PCM is the code - 32768.
  EXPECT_EQ(sound_code_to_pcm(32768.0f), 0);
  EXPECT_EQ(sound_code_to_pcm(0.0f), -32768);
  EXPECT_EQ(sound_code_to_pcm(65535.0f), 32767);
  EXPECT_EQ(sound_code_to_pcm(32769.0f), 1);
  EXPECT_EQ(sound_code_to_pcm(70000.0f), 32767);
  EXPECT_EQ(sound_code_to_pcm(-5.0f), -32768);
  EXPECT_EQ(sound_code_to_pcm(std::numeric_limits<float>::quiet_NaN()), 0);
  EXPECT_EQ(sound_code_to_pcm(std::numeric_limits<float>::infinity()), 0);
}

TEST(Sound, SampleCountRoundsToTheNearestSample) {
  EXPECT_EQ(sound_sample_count(2.0), 88200);
  EXPECT_EQ(sound_sample_count(1.0 / 44100.0 * 0.4), 1);  // never empty
  EXPECT_EQ(sound_sample_count(180.0), 7938000);
}

TEST(Sound, WavHeaderIsPcmStereo16At44100) {
  Sound s;
  s.samples = {1, -1, 32767, -32768};
  const std::string w = encode_wav(s);
  ASSERT_EQ(w.size(), 44u + 8u);
  EXPECT_EQ(w.substr(0, 4), "RIFF");
  EXPECT_EQ(w.substr(8, 8), "WAVEfmt ");
  auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(static_cast<uint8_t>(w[at])) |
           static_cast<uint32_t>(static_cast<uint8_t>(w[at + 1])) << 8 |
           static_cast<uint32_t>(static_cast<uint8_t>(w[at + 2])) << 16 |
           static_cast<uint32_t>(static_cast<uint8_t>(w[at + 3])) << 24;
  };
  EXPECT_EQ(u32(4), 36u + 8u);      // RIFF size: everything after these 8 bytes
  EXPECT_EQ(u32(16), 16u);          // fmt chunk size
  EXPECT_EQ(u32(20) & 0xffff, 1u);  // PCM
  EXPECT_EQ(u32(20) >> 16, 2u);     // channels
  EXPECT_EQ(u32(24), 44100u);       // sample rate
  EXPECT_EQ(u32(28), 44100u * 4u);  // byte rate: 2 channels x 2 bytes
  EXPECT_EQ(u32(32) & 0xffff, 4u);  // block align
  EXPECT_EQ(u32(32) >> 16, 16u);    // bits per sample
  EXPECT_EQ(w.substr(36, 4), "data");
  EXPECT_EQ(u32(40), 8u);
  // Little-endian two's complement: 1 = 01 00, -1 = ff ff, -32768 = 00 80.
  EXPECT_EQ(static_cast<uint8_t>(w[44]), 0x01);
  EXPECT_EQ(static_cast<uint8_t>(w[45]), 0x00);
  EXPECT_EQ(static_cast<uint8_t>(w[46]), 0xff);
  EXPECT_EQ(static_cast<uint8_t>(w[47]), 0xff);
  EXPECT_EQ(static_cast<uint8_t>(w[50]), 0x00);
  EXPECT_EQ(static_cast<uint8_t>(w[51]), 0x80);
}

TEST(Sound, WavRoundTripsAndRejectsOtherFiles) {
  Sound s;
  for (int i = 0; i < 100; ++i) s.samples.push_back(static_cast<int16_t>(i * 600 - 30000));
  auto back = decode_wav(encode_wav(s));
  ASSERT_TRUE(back.ok()) << back.error().format();
  EXPECT_EQ(back->sample_rate, 44100);
  EXPECT_EQ(back->samples, s.samples);
  EXPECT_FALSE(decode_wav("RIFF").ok());
  std::string truncated = encode_wav(s).substr(0, 60);
  EXPECT_FALSE(decode_wav(truncated).ok());
}

LoadedSource source(const std::string& code, const std::string& file) {
  LoadedSource s;
  s.code = code;
  int line = 1;
  for (char c : code) {
    if (c == '\n') s.line_map.push({file, line++});
  }
  return s;
}

TEST(Sound, SceneWrapsMainSoundAndKeepsTheUsersLines) {
  Scene glsl;
  PassDesc image;
  image.source =
      source("// a tone\nvec2 mainSound(int samp, float time) { return vec2(0); }\n", "tone.glsl");
  glsl.passes.push_back(image);
  auto s = sound_scene(glsl, "tone.glsl");
  ASSERT_TRUE(s.ok()) << s.error().format();
  ASSERT_EQ(s->passes.size(), 1u);
  const LoadedSource& code = s->passes[0].source;
  EXPECT_NE(code.code.find("vec2 mainSound"), std::string::npos);
  EXPECT_NE(code.code.find("void mainImage(out vec4 fragColor"), std::string::npos);
  // Every line is mapped, and the user's second line is still tone.glsl:2.
  int lines = 0;
  for (char c : code.code) lines += c == '\n';
  EXPECT_EQ(code.line_map.size(), lines);
  const size_t at = code.code.find("vec2 mainSound");
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += code.code[i] == '\n';
  ASSERT_NE(code.line_map.lookup(line), nullptr);
  EXPECT_EQ(code.line_map.lookup(line)->file, "tone.glsl");
  EXPECT_EQ(code.line_map.lookup(line)->line, 2);
}

TEST(Sound, ExportSoundPassWinsAndItsAbsenceIsAnInputError) {
  Scene scene;
  PassDesc image;
  image.source = source("void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n", "x#Image");
  scene.passes.push_back(image);
  auto none = sound_scene(scene, "x.json");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().kind, ErrorKind::kInput);
  EXPECT_NE(none.error().message.find("x.json: no Sound pass"), std::string::npos);
  scene.sound = source("vec2 mainSound(int s, float t) { return vec2(0.5); }\n", "x#Sound");
  scene.common = source("float k = 1.0;\n", "x#Common");
  auto s = sound_scene(scene, "x.json");
  ASSERT_TRUE(s.ok()) << s.error().format();
  EXPECT_NE(s->passes[0].source.code.find("vec2(0.5)"), std::string::npos);
  EXPECT_EQ(s->passes[0].source.code.find("c = vec4(1)"), std::string::npos);
  ASSERT_TRUE(s->common.has_value());
  EXPECT_EQ(s->common->code, "float k = 1.0;\n");
}

}  // namespace
}  // namespace toyrun
