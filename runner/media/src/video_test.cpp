// The plugin's YUV <-> RGB conversions against what a browser shows (docs/fidelity.md, "Video
// and audio"): a video toyrun writes reads back in its own colours, also through the rule
// browsers apply to untagged streams, and a BT.709-tagged stream decodes with BT.709.
#include "toyrun/video.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace toyrun {
namespace {

// One flat colour that BT.601 and BT.709 decode 10/255 or more apart (Chromium shows an
// untagged VP9 stream with BT.709: 239/119/179 for this colour written with BT.601 values).
constexpr uint8_t kColour[3] = {229, 102, 178};

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("toyrun_video_test_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

void expect_within(const Image& frame, const uint8_t (&want)[3], int tolerance,
                   const std::string& what) {
  const size_t centre = (static_cast<size_t>(frame.height / 2) * frame.width + frame.width / 2) * 4;
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(frame.bytes[centre + c], want[c], tolerance) << what << " component " << c;
  }
}

TEST(VideoColour, AWebmToyrunWritesReadsBackInItsOwnColours) {
  const std::string path = temp_path("flat.webm");
  auto writer = VideoWriter::open(path, 32, 32, 10, {});
  ASSERT_TRUE(writer.ok()) << writer.error().format();
  Image img = Image::make(32, 32, PixelFormat::kRGBA8);
  for (size_t p = 0; p < img.bytes.size(); p += 4) {
    for (int c = 0; c < 3; ++c) img.bytes[p + c] = kColour[c];
    img.bytes[p + 3] = 255;
  }
  for (int i = 0; i < 3; ++i) ASSERT_TRUE((*writer)->write(img).ok());
  ASSERT_TRUE((*writer)->finish().ok());
  auto video = decode_video(path);
  std::remove(path.c_str());
  ASSERT_TRUE(video.ok()) << video.error().format();
  ASSERT_FALSE(video->frames.empty());
  // Lossy VP9 of a flat colour: within 2 steps once the stream says which matrix it holds.
  expect_within(video->frames[0], kColour, 2, "frame 0");
}

TEST(VideoColour, ABt709TaggedStreamDecodesWithBt709) {
  // tests/webgl/probes/media/a/testcard_bt709.webm (scripts/webgl/make-media.mjs): frame 12's
  // bottom-left-centre block is kCycle3[0] = (0.9, 0.4, 0.7) of testcard.glsl, converted with
  // BT.709 and tagged so; the exact conversion back gives 229.5, 102, 178.5.
  const std::string path =
      std::string(TOYRUN_SOURCE_DIR) + "/tests/webgl/probes/media/a/testcard_bt709.webm";
  auto video = VideoStream::open(path);
  ASSERT_TRUE(video.ok()) << video.error().format();
  ASSERT_TRUE((*video)->seek(1.25).ok());
  const Image& f = (*video)->frame();
  const size_t at = (static_cast<size_t>(27) * f.width + 24) * 4;  // block 1 of the bottom row
  const int want[3] = {230, 102, 178};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.bytes[at + c], want[c], 2) << "component " << c;
}

}  // namespace
}  // namespace toyrun
