// The contact sheet's parts that need no GL: FIRST:LAST:STEP, the grid, the labels and the font.
#include "toyrun/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <set>

namespace toyrun {
namespace {

TEST(ContactSheet, FrameStepsParseAndList) {
  auto s = parse_frame_steps("0:10:5");
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->frames(), (std::vector<int>{0, 5, 10}));
  auto t = parse_frame_steps("3:9:4");
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t->frames(), (std::vector<int>{3, 7}));  // 11 is past LAST
  auto u = parse_frame_steps("2:4");
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->frames(), (std::vector<int>{2, 3, 4}));
  for (const char* bad : {"5", "4:2", "0:10:0", "0:10:-1", "a:b", "0:10:2:1", ":3", "0:1e9"}) {
    auto r = parse_frame_steps(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
    EXPECT_EQ(r.error().message.rfind(std::string(bad) + ": expected FIRST:LAST[:STEP]", 0), 0u)
        << r.error().message;
  }
}

TEST(ContactSheet, GridIsNearSquareWithALabelStrip) {
  auto l = sheet_layout(10, 64, 32);
  ASSERT_TRUE(l.ok());
  EXPECT_EQ(l->columns, 4);  // ceil(sqrt(10))
  EXPECT_EQ(l->rows, 3);
  EXPECT_EQ(l->label_height, kGlyphHeight + 4);
  EXPECT_EQ(l->width(), 4 * 64);
  EXPECT_EQ(l->height(), 3 * (32 + kGlyphHeight + 4));
  EXPECT_EQ(l->tile_x(5), 64);
  EXPECT_EQ(l->tile_y(5), 32 + kGlyphHeight + 4);
  auto one = sheet_layout(1, 8, 8);
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->columns, 1);
  EXPECT_EQ(one->rows, 1);
  auto big = sheet_layout(400, 2000, 100);
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.error().kind, ErrorKind::kUsage);
  EXPECT_NE(big.error().message.find("more than 16384 a side"), std::string::npos);
}

TEST(ContactSheet, LabelIsFrameAndTime) {
  EXPECT_EQ(sheet_label(30, 0.5), "#30 0.500s");
  EXPECT_EQ(sheet_label(0, 0.0), "#0 0.000s");
}

// The pixels a glyph sets, as a string of '#' and '.', row by row.
std::string rendered(const std::string& text, int scale) {
  Image img = Image::make(text_width(text, scale), kGlyphHeight * scale, PixelFormat::kRGBA8);
  draw_text(img, 0, 0, text, scale);
  std::string out;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) out += img.row(y)[4 * x] == 255 ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(ContactSheet, FontDrawsItsGlyphs) {
  EXPECT_EQ(text_width("12", 1), 11);
  EXPECT_EQ(text_width("12", 2), 22);
  EXPECT_EQ(rendered("1", 1),
            "..#..\n"
            ".##..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            "..#..\n"
            ".###.\n");
  EXPECT_EQ(rendered("-", 2).substr(6 * 11, 11), "##########\n");  // row 6 of 14: the bar
  // Every character a label uses looks different from every other.
  std::set<std::string> seen;
  for (char c : std::string("0123456789.#s ")) seen.insert(rendered(std::string(1, c), 1));
  EXPECT_EQ(seen.size(), 14u);
}

TEST(ContactSheet, TileIsCopiedUnchangedAndTheLabelStaysInItsStrip) {
  auto l = sheet_layout(2, 40, 3);
  ASSERT_TRUE(l.ok());
  Image sheet = make_sheet(*l);
  Image tile = Image::make(40, 3, PixelFormat::kRGBA8);
  for (size_t i = 0; i < tile.bytes.size(); ++i) tile.bytes[i] = static_cast<uint8_t>(i * 7);
  place_tile(sheet, *l, 1, tile, "#99999999 999.999s");  // wider than the strip: clipped
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 40; ++x) {
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(sheet.row(y)[4 * (40 + x) + c], tile.row(y)[4 * x + c]) << x << "," << y;
      }
    }
  }
  // Tile 0's slot and strip are untouched background.
  for (int y = 0; y < l->height(); ++y) {
    for (int x = 0; x < 40; ++x) ASSERT_EQ(sheet.row(y)[4 * x], 32) << x << "," << y;
  }
  // The label drew some white pixels in tile 1's strip.
  int white = 0;
  for (int y = 3; y < l->height(); ++y) {
    for (int x = 40; x < 80; ++x) white += sheet.row(y)[4 * x] == 255;
  }
  EXPECT_GT(white, 20);
}

}  // namespace
}  // namespace toyrun
