#include "toyrun/mipmap.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

TEST(Mipmap, ChainHalvesDownToOnePixel) {
  Image base = Image::make(5, 2, PixelFormat::kRGBA8);
  std::vector<Image> chain = build_mip_chain(base);
  ASSERT_EQ(chain.size(), 2u);  // 5x2 -> 2x1 -> 1x1
  EXPECT_EQ(chain[0].width, 2);
  EXPECT_EQ(chain[0].height, 1);
  EXPECT_EQ(chain[1].width, 1);
  EXPECT_EQ(chain[1].height, 1);
}

TEST(Mipmap, BoxFilterAveragesAndRounds) {
  Image base = Image::make(2, 2, PixelFormat::kRGBA8);
  const uint8_t reds[4] = {0, 255, 255, 255};  // mean 191.25 -> 191
  const uint8_t greens[4] = {1, 2, 2, 2};      // mean 1.75 -> 2
  for (int i = 0; i < 4; ++i) {
    base.bytes[i * 4 + 0] = reds[i];
    base.bytes[i * 4 + 1] = greens[i];
  }
  std::vector<Image> chain = build_mip_chain(base);
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].bytes[0], 191);
  EXPECT_EQ(chain[0].bytes[1], 2);
}

TEST(Mipmap, FloatImagesStayFloat) {
  Image base = Image::make(2, 1, PixelFormat::kRGBA32F);
  base.floats()[0] = 1.0f;
  base.floats()[4] = 4.0f;
  std::vector<Image> chain = build_mip_chain(base);
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_EQ(chain[0].format, PixelFormat::kRGBA32F);
  // 2x1 -> 1x1: the odd edge repeats the row, so (1 + 4 + 1 + 4) / 4.
  EXPECT_FLOAT_EQ(chain[0].floats()[0], 2.5f);
}

}  // namespace
}  // namespace toyrun
