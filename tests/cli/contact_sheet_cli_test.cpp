// `toyrun render --contact-sheet FILE.png --frames A:B:STEP`: the grid's size, each tile equal
// to the single render of its frame (a buffer scene's history included) and the refusals.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"
#include "toyrun/contact_sheet.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

// Whether slot k of `sheet` holds exactly `frame`'s pixels.
::testing::AssertionResult tile_equals(const Image& sheet, const SheetLayout& l, int k,
                                       const Image& frame) {
  if (frame.width != l.tile_width || frame.height != l.tile_height) {
    return ::testing::AssertionFailure() << "frame is " << frame.width << "x" << frame.height;
  }
  for (int y = 0; y < frame.height; ++y) {
    for (int x = 0; x < frame.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        const uint8_t a = sheet.row(l.tile_y(k) + y)[4 * (l.tile_x(k) + x) + c];
        const uint8_t b = frame.row(y)[4 * x + c];
        if (a != b) {
          return ::testing::AssertionFailure()
                 << "tile " << k << " pixel " << x << "," << y << " channel " << c << ": " << int(a)
                 << " vs " << int(b);
        }
      }
    }
  }
  return ::testing::AssertionSuccess();
}

Image read_png(const std::string& path) {
  auto img = read_image(path);
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
  return img.ok() ? std::move(img).value() : Image{};
}

TEST(ContactSheetCli, GridOfFramesEachEqualToItsSingleRender) {
  TempDir tmp;
  tmp.write("t.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = vec4(fract(iTime), f.x / iResolution.x, float(iFrame) / 32.0, 1.0);\n"
            "}\n");
  CommandResult r = run_toyrun(
      "render t.glsl --contact-sheet sheet.png --frames 0:20:5 --size 16x8 --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto l = sheet_layout(5, 16, 8);  // frames 0, 5, 10, 15, 20: 3 columns, 2 rows
  ASSERT_TRUE(l.ok());
  ASSERT_EQ(l->columns, 3);
  ASSERT_EQ(l->rows, 2);
  Image sheet = read_png(tmp.file("sheet.png"));
  EXPECT_EQ(sheet.width, 3 * 16);
  EXPECT_EQ(sheet.height, 2 * (8 + kGlyphHeight + 4));
  const int frames[] = {0, 5, 10, 15, 20};
  for (int k = 0; k < 5; ++k) {
    const std::string name = std::to_string(frames[k]).insert(0, 1, 'f') + ".png";
    CommandResult one =
        run_toyrun("render t.glsl -o " + name + " --size 16x8 --frame " + std::to_string(frames[k]),
                   tmp.path());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_TRUE(tile_equals(sheet, *l, k, read_png(tmp.file(name))));
  }
  // Tiles differ from each other (iFrame is in blue), so equality above is not by accident.
  EXPECT_FALSE(tile_equals(sheet, *l, 1, read_png(tmp.file("f0.png"))));
  // The empty sixth slot is the background.
  EXPECT_EQ(sheet.row(l->tile_y(5) + 2)[4 * (l->tile_x(5) + 2)], 32);
}

TEST(ContactSheetCli, BufferHistoryRunsBetweenTiles) {
  TempDir tmp;
  tmp.write("a.glsl",
            "#iChannel0 \"self\"\n"
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = texelFetch(iChannel0, ivec2(f), 0) + vec4(1.0 / 64.0, f.x / 512.0, 0.0, 0.0);\n"
            "}\n");
  tmp.write("image.glsl",
            "#iChannel0 \"file://a.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }\n");
  CommandResult r = run_toyrun(
      "render image.glsl --contact-sheet s.png --frames 3:12:3 --size 8x4 --stats", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Frames 0-2 before the first tile and the two between each pair of tiles: 3 + 3 * 2.
  EXPECT_NE(r.err.find("(4 frames, 9 simulated)"), std::string::npos) << r.err;
  auto l = sheet_layout(4, 8, 4);
  ASSERT_TRUE(l.ok());
  Image sheet = read_png(tmp.file("s.png"));
  const int frames[] = {3, 6, 9, 12};
  for (int k = 0; k < 4; ++k) {
    const std::string name = std::to_string(frames[k]).insert(0, 1, 'f') + ".png";
    CommandResult one = run_toyrun(
        "render image.glsl -o " + name + " --size 8x4 --frame " + std::to_string(frames[k]),
        tmp.path());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_TRUE(tile_equals(sheet, *l, k, read_png(tmp.file(name))));
  }
}

TEST(ContactSheetCli, RefusesBadRequests) {
  TempDir tmp;
  tmp.write("t.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }\n");
  CommandResult no_frames = run_toyrun("render t.glsl --contact-sheet s.png", tmp.path());
  EXPECT_EQ(no_frames.exit_code, 2) << no_frames.err;
  EXPECT_NE(no_frames.err.find("--contact-sheet needs --frames FIRST:LAST[:STEP]"),
            std::string::npos)
      << no_frames.err;
  CommandResult bad_step =
      run_toyrun("render t.glsl --contact-sheet s.png --frames 0:9:0", tmp.path());
  EXPECT_EQ(bad_step.exit_code, 2) << bad_step.err;
  EXPECT_NE(bad_step.err.find("--frames 0:9:0: expected FIRST:LAST[:STEP]"), std::string::npos)
      << bad_step.err;
  CommandResult not_png =
      run_toyrun("render t.glsl --contact-sheet s.exr --frames 0:9:3", tmp.path());
  EXPECT_EQ(not_png.exit_code, 2) << not_png.err;
  EXPECT_NE(not_png.err.find("--contact-sheet s.exr: a contact sheet is written as .png"),
            std::string::npos)
      << not_png.err;
  CommandResult too_big =
      run_toyrun("render t.glsl --contact-sheet s.png --frames 0:999 --size 2000x100", tmp.path());
  EXPECT_EQ(too_big.exit_code, 2) << too_big.err;
  EXPECT_NE(too_big.err.find("more than 16384 a side"), std::string::npos) << too_big.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("s.png")));
}

}  // namespace
}  // namespace toyrun::testing
