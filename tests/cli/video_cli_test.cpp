// `toyrun render -o out.mp4|.webm`: every frame in the file (decoded back), the first and last
// close to the PNG renders of the same frames, FFmpeg loaded only by a run that writes a video.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/video.hpp"

namespace toyrun::testing {
namespace {

// A smooth picture that changes from frame to frame (lossy codecs keep smooth gradients well).
constexpr const char* kShader =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  vec2 uv = f / iResolution.xy;\n"
    "  c = vec4(uv.x, uv.y, 0.5 + 0.5 * sin(float(iFrame) * 0.35), 1.0);\n"
    "}\n";

// Mean absolute difference of the RGB channels, in 0-255 steps.
double mean_abs_diff(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (a.bytes.size() != b.bytes.size()) return 1e9;
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.bytes.size(); ++i) {
    if (i % 4 == 3) continue;
    sum += std::abs(static_cast<int>(a.bytes[i]) - static_cast<int>(b.bytes[i]));
    ++n;
  }
  return sum / static_cast<double>(n);
}

Image png(const std::string& path) {
  auto img = read_image(path, ReadAs::kRGBA8);
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
  return img.ok() ? std::move(img).value() : Image{};
}

void check_video(const std::string& ext, const std::string& flags) {
  TempDir tmp;
  tmp.write("v.glsl", kShader);
  CommandResult pngs =
      run_toyrun("render v.glsl --size 64x32 --frames 0:11 -o 'f%02d.png'", tmp.path());
  ASSERT_EQ(pngs.exit_code, 0) << pngs.err;
  CommandResult r = run_toyrun(
      "render v.glsl --size 64x32 --frames 0:11 -o out." + ext + " " + flags, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto video = decode_video(tmp.file("out." + ext));
  ASSERT_TRUE(video.ok()) << video.error().format();
  EXPECT_EQ(video->width, 64);
  EXPECT_EQ(video->height, 32);
  ASSERT_EQ(video->frames.size(), 12u);  // fixed timestep, none dropped or repeated
  const Image first = png(tmp.file("f00.png")), last = png(tmp.file("f11.png"));
  // Lossy: within 3 steps on average of the PNG of the same frame...
  EXPECT_LT(mean_abs_diff(video->frames.front(), first), 3.0);
  EXPECT_LT(mean_abs_diff(video->frames.back(), last), 3.0);
  // ...while frames 0 and 11 differ by far more (blue 0.5 vs 0.5 + 0.5 sin(3.85) = 0.17).
  ASSERT_GT(mean_abs_diff(first, last), 20.0);
  EXPECT_GT(mean_abs_diff(video->frames.front(), last), 20.0);
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp.path())) {
    files += e.path().filename().string().find(".partial-") != std::string::npos;
  }
  EXPECT_EQ(files, 0);
}

TEST(VideoCli, Mp4HasEveryFrameCloseToThePngs) { check_video("mp4", "--crf 18"); }
TEST(VideoCli, WebmHasEveryFrameCloseToThePngs) { check_video("webm", "--crf 20"); }

TEST(VideoCli, FfmpegIsLoadedOnlyForAVideo) {
  TempDir tmp;
  tmp.write("v.glsl", kShader);
  // LD_DEBUG=files names every library the dynamic loader opens, dlopen included.
  CommandResult p = run_toyrun("render v.glsl --size 16x8 -o x.png", tmp.path(), "LD_DEBUG=files");
  ASSERT_EQ(p.exit_code, 0) << p.err.substr(0, 2000);
  EXPECT_EQ(p.err.find("libavcodec"), std::string::npos);
  EXPECT_EQ(p.err.find("libtoyrun_video"), std::string::npos);
  CommandResult v = run_toyrun("render v.glsl --size 16x8 -o x.mp4", tmp.path(), "LD_DEBUG=files");
  ASSERT_EQ(v.exit_code, 0) << v.err.substr(0, 2000);
  EXPECT_NE(v.err.find("libavcodec"), std::string::npos);
}

TEST(VideoCli, RefusesWhatItCannotEncode) {
  TempDir tmp;
  tmp.write("v.glsl", kShader);
  CommandResult odd = run_toyrun("render v.glsl --size 63x32 --frames 0:2 -o o.mp4", tmp.path());
  EXPECT_EQ(odd.exit_code, 2) << odd.err;
  EXPECT_NE(odd.err.find("63x32: a video needs an even width and height"), std::string::npos)
      << odd.err;
  CommandResult codec =
      run_toyrun("render v.glsl --size 64x32 --frames 0:2 -o o.mp4 --codec nope", tmp.path());
  EXPECT_EQ(codec.exit_code, 2) << codec.err;
  EXPECT_NE(codec.err.find("no FFmpeg encoder named 'nope'"), std::string::npos) << codec.err;
  CommandResult crf = run_toyrun("render v.glsl --size 64x32 -o o.png --crf 20", tmp.path());
  EXPECT_EQ(crf.exit_code, 2) << crf.err;
  EXPECT_NE(crf.err.find("--codec and --crf are for a video output"), std::string::npos) << crf.err;
  CommandResult flt = run_toyrun("render v.glsl --size 64x32 -o o.mp4 --float", tmp.path());
  EXPECT_EQ(flt.exit_code, 2) << flt.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("o.mp4")));
}

}  // namespace
}  // namespace toyrun::testing
