#include "toyrun/image.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace toyrun {
namespace {

TEST(Image, MakeAllocatesZeroedPixels) {
  Image a = Image::make(3, 2, PixelFormat::kRGBA8);
  EXPECT_EQ(a.width, 3);
  EXPECT_EQ(a.height, 2);
  EXPECT_EQ(a.bytes.size(), 3u * 2 * 4);
  EXPECT_EQ(a.row_bytes(), 12u);
  for (uint8_t b : a.bytes) EXPECT_EQ(b, 0);

  Image f = Image::make(5, 4, PixelFormat::kRGBA32F);
  EXPECT_EQ(f.bytes.size(), 5u * 4 * 16);
  EXPECT_EQ(f.row_bytes(), 80u);
  EXPECT_EQ(f.at(4, 3, 3), 0.0f);

  EXPECT_TRUE(Image::make(0, 7, PixelFormat::kRGBA8).empty());
  EXPECT_TRUE(Image::make(-2, 7, PixelFormat::kRGBA8).bytes.empty());
}

TEST(Image, ToRgba8ClampsAndRoundsToNearest) {
  const float inf = std::numeric_limits<float>::infinity();
  const float values[] = {-0.5f, 0.0f, 0.0019f,       0.002f, 0.498f, 0.5f,
                          1.0f,  1.5f, std::nanf(""), inf,    -inf,   0.2f};
  // v * 255 + 0.5, truncated: 0.0019 -> 0.98 -> 0, 0.002 -> 1.01 -> 1, 0.498 -> 127.49 -> 127,
  // 0.5 -> 128.0 -> 128, 0.2 -> 51.5 -> 51. Out of range clamps; NaN is 0.
  const uint8_t expected[] = {0, 0, 0, 1, 127, 128, 255, 255, 0, 255, 0, 51};
  Image f = Image::make(3, 1, PixelFormat::kRGBA32F);
  for (int i = 0; i < 12; ++i) f.floats()[i] = values[i];
  Image b = f.to_rgba8();
  ASSERT_EQ(b.format, PixelFormat::kRGBA8);
  ASSERT_EQ(b.width, 3);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(b.bytes[i], expected[i]) << "value " << values[i];
}

TEST(Image, ToRgba32fDividesBy255AndRoundTrips) {
  Image b = Image::make(64, 4, PixelFormat::kRGBA8);
  for (size_t i = 0; i < b.bytes.size(); ++i) b.bytes[i] = static_cast<uint8_t>(i % 256);
  Image f = b.to_rgba32f();
  ASSERT_EQ(f.format, PixelFormat::kRGBA32F);
  EXPECT_EQ(f.floats()[255], 1.0f);
  EXPECT_EQ(f.floats()[51], 51 / 255.0f);
  EXPECT_FLOAT_EQ(f.at(12, 0, 3), 51 / 255.0f);  // byte index 51
  Image back = f.to_rgba8();
  EXPECT_EQ(back.bytes, b.bytes);
  // Same-format conversions are copies.
  EXPECT_EQ(b.to_rgba8().bytes, b.bytes);
  EXPECT_EQ(f.to_rgba32f().bytes, f.bytes);
}

TEST(Image, FlipVerticallySwapsRows) {
  for (int height : {1, 2, 3, 4}) {
    Image image = Image::make(2, height, PixelFormat::kRGBA32F);
    for (int y = 0; y < height; ++y) {
      for (int i = 0; i < 8; ++i) reinterpret_cast<float*>(image.row(y))[i] = y * 10.0f + i;
    }
    image.flip_vertically();
    for (int y = 0; y < height; ++y) {
      EXPECT_EQ(image.at(0, y, 0), (height - 1 - y) * 10.0f) << "height " << height;
      EXPECT_EQ(image.at(1, y, 3), (height - 1 - y) * 10.0f + 7) << "height " << height;
    }
  }
}

}  // namespace
}  // namespace toyrun
