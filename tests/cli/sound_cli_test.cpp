// `toyrun render --sound`: a .glsl with mainSound alone, a .json export's Sound pass (with its
// Common code), the user's lines in errors and the flags it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "toyrun/sound.hpp"

namespace toyrun::testing {
namespace {

TEST(SoundCli, GlslWithMainSoundAloneWritesAWav) {
  TempDir tmp;
  tmp.write("dc.glsl", "vec2 mainSound(int samp, float time) { return vec2(0.5, -0.25); }\n");
  CommandResult r = run_toyrun("render dc.glsl --sound dc.wav --duration 2", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto wav = decode_wav(read_file(tmp.file("dc.wav")));
  ASSERT_TRUE(wav.ok()) << wav.error().format();
  EXPECT_EQ(wav->sample_rate, 44100);
  ASSERT_EQ(wav->frames(), 88200u);
  // floor((0.5 + 0.5 * 0.5) * 65536) - 32768 = 16384; floor(0.375 * 65536) - 32768 = -8192.
  EXPECT_EQ(wav->samples[0], 16384);
  EXPECT_EQ(wav->samples[1], -8192);
  EXPECT_EQ(wav->samples[2 * 88199], 16384);
  EXPECT_EQ(wav->samples[2 * 88199 + 1], -8192);
}

TEST(SoundCli, ExportSoundPassRunsWithItsCommonCode) {
  TempDir tmp;
  nlohmann::json doc = {
      {"Shader",
       {{"ver", "0.1"},
        {"info", {{"id", "snd"}, {"name", "snd"}}},
        {"renderpass",
         {{{"name", "Image"},
           {"type", "image"},
           {"code", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }\n"},
           {"inputs", nlohmann::json::array()},
           {"outputs", {{{"id", 37}, {"channel", 0}}}}},
          {{"name", "Common"}, {"type", "common"}, {"code", "const float kLevel = -0.5;\n"}},
          {{"name", "Sound"},
           {"type", "sound"},
           {"code", "vec2 mainSound(int samp, float time) { return vec2(kLevel, 0.0); }\n"},
           {"inputs", nlohmann::json::array()},
           {"outputs", nlohmann::json::array()}}}}}}};
  tmp.write("export.json", doc.dump());
  CommandResult r =
      run_toyrun("render export.json --sound out.wav --duration 0.5 --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The image render's warning ("the Sound pass is not run by an image render") is not printed.
  EXPECT_EQ(r.err.find("Sound pass"), std::string::npos) << r.err;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_EQ(j["samples"], 22050);
  EXPECT_EQ(j["blocks"], 1);
  auto wav = decode_wav(read_file(tmp.file("out.wav")));
  ASSERT_TRUE(wav.ok()) << wav.error().format();
  ASSERT_EQ(wav->frames(), 22050u);
  EXPECT_EQ(wav->samples[0], -16384);  // floor(0.25 * 65536) - 32768
  EXPECT_EQ(wav->samples[1], 0);
  // The same export rendered as an image still says the Sound pass is not run there.
  CommandResult img = run_toyrun("render export.json -o x.png --size 4x4", tmp.path());
  EXPECT_EQ(img.exit_code, 0) << img.err;
  EXPECT_NE(img.err.find("the Sound pass is not run by an image render"), std::string::npos)
      << img.err;
}

TEST(SoundCli, CompileErrorNamesTheUsersLine) {
  TempDir tmp;
  tmp.write("bad.glsl",
            "// line 1\n"
            "vec2 mainSound(int samp, float time) {\n"
            "  return vec2(nope);\n"
            "}\n");
  CommandResult r = run_toyrun("render bad.glsl --sound x.wav --duration 1", tmp.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("bad.glsl:3:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("x.wav")));
}

TEST(SoundCli, RefusesWhatItCannotDo) {
  TempDir tmp;
  tmp.write("img.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }\n");
  tmp.write("dc.glsl", "vec2 mainSound(int samp, float time) { return vec2(0.0); }\n");
  CommandResult none = run_toyrun("render img.glsl --sound x.wav --duration 1", tmp.path());
  EXPECT_EQ(none.exit_code, 3) << none.err;
  EXPECT_NE(none.err.find("img.glsl: no Sound pass"), std::string::npos) << none.err;
  CommandResult no_duration = run_toyrun("render dc.glsl --sound x.wav", tmp.path());
  EXPECT_EQ(no_duration.exit_code, 2) << no_duration.err;
  EXPECT_NE(no_duration.err.find("--sound needs --duration SECONDS"), std::string::npos)
      << no_duration.err;
  CommandResult too_long = run_toyrun("render dc.glsl --sound x.wav --duration 181", tmp.path());
  EXPECT_EQ(too_long.exit_code, 2) << too_long.err;
  EXPECT_NE(too_long.err.find("--duration"), std::string::npos) << too_long.err;
  CommandResult no_output = run_toyrun("render img.glsl", tmp.path());
  EXPECT_EQ(no_output.exit_code, 2) << no_output.err;
  EXPECT_NE(no_output.err.find("render needs -o FILE (or --sound FILE.wav, --contact-sheet "
                               "FILE.png, --pointcloud FILE.ply)"),
            std::string::npos)
      << no_output.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("x.wav")));
}

}  // namespace
}  // namespace toyrun::testing
