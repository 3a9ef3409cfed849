#include "toyrun/flip.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace toyrun {
namespace {

Image flat(int w, int h, float r, float g, float b) {
  Image image = Image::make(w, h, PixelFormat::kRGBA32F);
  for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i) {
    float* p = image.floats() + i * 4;
    p[0] = r, p[1] = g, p[2] = b, p[3] = 1.0f;
  }
  return image;
}

Image noise(int w, int h, uint32_t seed) {
  Image image = Image::make(w, h, PixelFormat::kRGBA8);
  for (size_t i = 0; i < image.bytes.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    image.bytes[i] = (i % 4 == 3) ? 255 : static_cast<uint8_t>(seed >> 24);
  }
  return image;
}

void set_pixel(Image& image, int x, int y, float r, float g, float b) {
  float* p = image.floats() + (static_cast<size_t>(y) * image.width + x) * 4;
  p[0] = r, p[1] = g, p[2] = b;
}

// The colour half of FLIP for one pixel of two flat images (where filtering changes nothing and
// the feature term is 0), written out from the paper's formulas in double.
double hand_colour_error(std::array<double, 3> srgb_a, std::array<double, 3> srgb_b) {
  const double m[3][3] = {{0.4124564, 0.3575761, 0.1804375},
                          {0.2126729, 0.7151522, 0.0721750},
                          {0.0193339, 0.1191920, 0.9503041}};
  auto lab = [&](std::array<double, 3> srgb, bool encoded) {
    double f[3];
    for (int i = 0; i < 3; ++i) {
      double xyz = 0, white = 0;
      for (int j = 0; j < 3; ++j) {
        double v = srgb[j];
        if (encoded) v = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
        xyz += m[i][j] * v;
        white += m[i][j];
      }
      const double t = xyz / white, d = 6.0 / 29.0;
      f[i] = t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
    }
    const double l = 116 * f[1] - 16;
    return std::array<double, 3>{l, 0.01 * l * 500 * (f[0] - f[1]), 0.01 * l * 200 * (f[1] - f[2])};
  };
  auto hyab = [](std::array<double, 3> p, std::array<double, 3> q) {
    return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
  };
  const double cmax = std::pow(hyab(lab({0, 1, 0}, false), lab({0, 0, 1}, false)), 0.7);
  const double de = std::pow(hyab(lab(srgb_a, true), lab(srgb_b, true)), 0.7);
  const double knee = 0.4 * cmax;
  return de < knee ? de * 0.95 / knee : 0.95 + (de - knee) / (cmax - knee) * 0.05;
}

TEST(Flip, DefaultPixelsPerDegreeIsThePapers) {
  // 0.7 m * 3840 px / 0.7 m * pi / 180.
  EXPECT_NEAR(kFlipDefaultPixelsPerDegree, 67.0206, 1e-4);
  EXPECT_NEAR(flip_pixels_per_degree(1.0, 1920, 0.5), 67.0206, 1e-4);
}

TEST(Flip, IdenticalImagesGiveZeroEverywhere) {
  const Image a = noise(37, 23, 7);
  auto f = compute_flip(a, a);
  ASSERT_TRUE(f.ok()) << f.error().message;
  ASSERT_EQ(f->error.size(), 37u * 23u);
  for (float e : f->error) ASSERT_EQ(e, 0.0f);
  EXPECT_EQ(f->mean, 0.0);
}

TEST(Flip, BlackAgainstWhiteIsNearTheMaximum) {
  // HyAB = 100 (L* 0 against 100, no chroma): 100^0.7 = 25.12 is above pc * cmax, so the error
  // is pt + (25.12 - 0.4 cmax) / (0.6 cmax) * 0.05 with cmax = HyAB(green, blue)^0.7 = 41.2755
  // (checked with an independent script): 0.96738.
  auto f = compute_flip(flat(24, 16, 0, 0, 0), flat(24, 16, 1, 1, 1));
  ASSERT_TRUE(f.ok());
  EXPECT_NEAR(hand_colour_error({0, 0, 0}, {1, 1, 1}), 0.96738, 1e-5);
  EXPECT_NEAR(f->mean, hand_colour_error({0, 0, 0}, {1, 1, 1}), 1e-4);
  for (float e : f->error) EXPECT_NEAR(e, 0.96738, 1e-4);
}

TEST(Flip, UniformShiftMatchesTheColourPipelineByHand) {
  // Grey 0.5 against (0.6, 0.5, 0.5): L* 53.389 vs 55.712, Hunt a* b* 0 vs (5.444, 2.039):
  // HyAB^0.7 = 4.27, below the knee, so 0.95 * 4.27 / (0.4 cmax) = 0.24963.
  auto f = compute_flip(flat(20, 20, 0.6f, 0.5f, 0.5f), flat(20, 20, 0.5f, 0.5f, 0.5f));
  ASSERT_TRUE(f.ok());
  EXPECT_NEAR(hand_colour_error({0.6, 0.5, 0.5}, {0.5, 0.5, 0.5}), 0.24963, 1e-5);
  for (float e : f->error) EXPECT_NEAR(e, 0.24963, 2e-4);
  // A dark blue against a saturated green, far in the chroma plane: above the knee.
  const double expected = hand_colour_error({0.1, 0.2, 0.6}, {0.2, 0.8, 0.1});
  EXPECT_GT(expected, 0.95);
  auto g = compute_flip(flat(8, 8, 0.1f, 0.2f, 0.6f), flat(8, 8, 0.2f, 0.8f, 0.1f));
  ASSERT_TRUE(g.ok());
  EXPECT_NEAR(g->mean, expected, 2e-4);
}

TEST(Flip, EightBitAndFloatInputAgree) {
  Image a8 = Image::make(4, 4, PixelFormat::kRGBA8), b8 = a8;
  for (size_t i = 0; i < a8.bytes.size(); i += 4) {
    a8.bytes[i] = 51, a8.bytes[i + 1] = 102, a8.bytes[i + 2] = 204, a8.bytes[i + 3] = 255;
    b8.bytes[i] = 51, b8.bytes[i + 1] = 153, b8.bytes[i + 2] = 204, b8.bytes[i + 3] = 255;
  }
  auto f8 = compute_flip(a8, b8), ff = compute_flip(a8.to_rgba32f(), b8.to_rgba32f());
  ASSERT_TRUE(f8.ok() && ff.ok());
  EXPECT_NEAR(f8->mean, hand_colour_error({0.2, 0.4, 0.8}, {0.2, 0.6, 0.8}), 2e-4);
  EXPECT_NEAR(f8->mean, ff->mean, 1e-6);  // 8-bit levels go through a table in double
}

TEST(Flip, GrowsWithTheSizeOfAShift) {
  double last = 0;
  for (float d : {0.005f, 0.01f, 0.02f, 0.05f, 0.1f, 0.2f, 0.4f}) {
    auto f = compute_flip(flat(16, 16, 0.3f + d, 0.3f, 0.3f + d), flat(16, 16, 0.3f, 0.3f, 0.3f));
    ASSERT_TRUE(f.ok());
    EXPECT_GT(f->mean, last) << "shift " << d;
    last = f->mean;
  }
}

TEST(Flip, IsSymmetricAndInRange) {
  const Image a = noise(40, 30, 1), b = noise(40, 30, 2);
  auto ab = compute_flip(a, b), ba = compute_flip(b, a);
  ASSERT_TRUE(ab.ok() && ba.ok());
  EXPECT_GT(ab->mean, 0.1);
  for (size_t i = 0; i < ab->error.size(); ++i) {
    ASSERT_GE(ab->error[i], 0.0f);
    ASSERT_LE(ab->error[i], 1.0f);
    ASSERT_NEAR(ab->error[i], ba->error[i], 1e-6);
  }
}

TEST(Flip, ErrorStaysWithinTheFiltersReach) {
  // A one-pixel dot: the CSF radius is ceil(3 sqrt(0.04 / (2 pi^2)) 67.02) = 10 px and the
  // feature radius ceil(3 * 0.5 * 0.082 * 67.02) = 9 px, so pixels 11 px away are untouched.
  Image dot = flat(41, 41, 0.5f, 0.5f, 0.5f);
  set_pixel(dot, 20, 20, 0.55f, 0.5f, 0.5f);
  auto f = compute_flip(dot, flat(41, 41, 0.5f, 0.5f, 0.5f));
  ASSERT_TRUE(f.ok());
  EXPECT_GT(f->error[20 * 41 + 20], 0.0f);
  EXPECT_GT(f->error[20 * 41 + 25], 0.0f);
  for (int y = 0; y < 41; ++y) {
    for (int x = 0; x < 41; ++x) {
      if (std::max(std::abs(x - 20), std::abs(y - 20)) > 10) {
        ASSERT_EQ(f->error[y * 41 + x], 0.0f) << x << "," << y;
      }
    }
  }
}

TEST(Flip, AnEdgeRaisesTheErrorAboveTheColourErrorAlone) {
  // A step edge moved by one pixel. Around it the edge detector's responses differ, so dF > 0
  // and the error colour^(1 - dF) is above the colour term alone (colour < 1); on a flat part
  // the feature term is 0 and the error is the colour term. Far from the edge (more than the
  // 10 px CSF radius) the images are identical: 0.
  Image a = flat(64, 8, 0.2f, 0.2f, 0.2f), b = a;
  for (int y = 0; y < 8; ++y) {
    for (int x = 32; x < 64; ++x) set_pixel(a, x, y, 0.8f, 0.8f, 0.8f);
    for (int x = 33; x < 64; ++x) set_pixel(b, x, y, 0.8f, 0.8f, 0.8f);
  }
  FlipOptions o;
  o.keep_terms = true;
  auto f = compute_flip(a, b, o);
  ASSERT_TRUE(f.ok());
  ASSERT_EQ(f->colour.size(), f->error.size());
  EXPECT_EQ(f->error[4 * 64 + 2], 0.0f);
  EXPECT_EQ(f->error[4 * 64 + 61], 0.0f);
  EXPECT_EQ(f->feature[4 * 64 + 2], 0.0f);
  // At x = 32 both edges are half a pixel away (the same responses); the feature difference is
  // largest a few pixels to either side.
  const size_t row = 4 * 64;
  const size_t edge = std::max_element(f->feature.begin() + row, f->feature.begin() + row + 64) -
                      f->feature.begin();
  EXPECT_NE(edge, row + 32);
  EXPECT_GT(f->feature[edge], 0.1f);
  EXPECT_GT(f->colour[edge], 0.0f);
  EXPECT_LT(f->colour[edge], 1.0f);
  EXPECT_GT(f->error[edge], f->colour[edge]);
  for (size_t i = 0; i < f->error.size(); ++i) {
    ASSERT_NEAR(f->error[i], std::pow(f->colour[i], 1.0 - f->feature[i]), 1e-6) << i;
  }
  // Without keep_terms the terms are not returned; the error map is the same.
  auto plain = compute_flip(a, b);
  ASSERT_TRUE(plain.ok());
  EXPECT_TRUE(plain->colour.empty());
  EXPECT_EQ(plain->error, f->error);
}

TEST(Flip, FineDetailIsMoreVisibleFromCloser) {
  // A 1 px checkerboard against its mean: from the paper's 67 px/degree the CSF blurs most of it
  // away; at 10 px/degree (much closer, or a coarser monitor) it is far more visible.
  Image checker = flat(32, 32, 0, 0, 0);
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      const float v = (x + y) % 2 ? 0.7f : 0.3f;
      set_pixel(checker, x, y, v, v, v);
    }
  }
  const Image grey = flat(32, 32, 0.5f, 0.5f, 0.5f);
  auto far = compute_flip(checker, grey);
  FlipOptions near_options;
  near_options.pixels_per_degree = 10;
  auto near = compute_flip(checker, grey, near_options);
  ASSERT_TRUE(far.ok() && near.ok());
  EXPECT_GT(near->mean, far->mean);
}

TEST(Flip, NonFinitePixelsAreFullErrors) {
  Image a = flat(12, 12, 0.5f, 0.5f, 0.5f);
  set_pixel(a, 3, 4, std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f);
  auto f = compute_flip(a, flat(12, 12, 0.5f, 0.5f, 0.5f));
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->error[4 * 12 + 3], 1.0f);
  for (float e : f->error) EXPECT_TRUE(std::isfinite(e));
}

// NaN against NaN and +Inf against +Inf match (error 0 where nothing else differs); +Inf
// against -Inf or NaN against +Inf do not (error 1).
TEST(Flip, NonFiniteValuesOfOneClassMatch) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Image a = flat(12, 12, 0.5f, 0.5f, 0.5f);
  set_pixel(a, 3, 4, nan, inf, 0.5f);
  set_pixel(a, 8, 8, 0.5f, 0.5f, -inf);
  auto same = compute_flip(a, a);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->mean, 0.0);
  Image b = a;
  set_pixel(b, 3, 4, inf, inf, 0.5f);
  set_pixel(b, 8, 8, 0.5f, 0.5f, inf);
  auto other = compute_flip(a, b);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(other->error[4 * 12 + 3], 1.0f);
  EXPECT_EQ(other->error[8 * 12 + 8], 1.0f);
  EXPECT_EQ(other->error[0], 0.0f);
}

TEST(Flip, RejectsMismatchedSizesAndBadPixelsPerDegree) {
  auto sizes = compute_flip(flat(4, 4, 0, 0, 0), flat(4, 5, 0, 0, 0));
  ASSERT_FALSE(sizes.ok());
  EXPECT_EQ(sizes.error().kind, ErrorKind::kInput);
  EXPECT_NE(sizes.error().message.find("4x4"), std::string::npos);
  EXPECT_NE(sizes.error().message.find("4x5"), std::string::npos);
  for (double ppd : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    FlipOptions o;
    o.pixels_per_degree = ppd;
    auto bad = compute_flip(flat(4, 4, 0, 0, 0), flat(4, 4, 0, 0, 0), o);
    ASSERT_FALSE(bad.ok()) << ppd;
    EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
    EXPECT_NE(bad.error().message.find("pixels_per_degree"), std::string::npos);
  }
  auto empty = compute_flip(Image{}, Image{});
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->mean, 0.0);
}

TEST(Flip, PercentilesInterpolateBetweenOrderStatistics) {
  FlipResult r;
  r.width = 5, r.height = 1;
  r.error = {1.0f, 0.25f, 0.0f, 0.75f, 0.5f};
  EXPECT_DOUBLE_EQ(flip_percentile(r, 0), 0.0);
  EXPECT_DOUBLE_EQ(flip_percentile(r, 50), 0.5);
  EXPECT_DOUBLE_EQ(flip_percentile(r, 100), 1.0);
  EXPECT_DOUBLE_EQ(flip_percentile(r, 10), 0.1);      // position 0.4 between 0 and 0.25
  EXPECT_DOUBLE_EQ(flip_percentile(r, 87.5), 0.875);  // position 3.5 between 0.75 and 1
  EXPECT_DOUBLE_EQ(flip_percentile(r, 150), 1.0);
  EXPECT_DOUBLE_EQ(flip_percentile(FlipResult{}, 50), 0.0);
}

TEST(Flip, HeatmapRunsFromMagmaBlackToPaleYellow) {
  FlipResult r;
  r.width = 3, r.height = 1;
  r.error = {0.0f, 0.5f, 1.0f};
  const Image h = flip_heatmap(r);
  ASSERT_EQ(h.width, 3);
  ASSERT_EQ(h.format, PixelFormat::kRGBA8);
  EXPECT_EQ(h.bytes[0], 0);
  EXPECT_EQ(h.bytes[2], 4);
  EXPECT_EQ(h.bytes[4], 181);  // magma(0.5)
  EXPECT_EQ(h.bytes[8], 252);
  EXPECT_EQ(h.bytes[9], 253);
  EXPECT_EQ(h.bytes[10], 191);
  EXPECT_EQ(h.bytes[11], 255);
}

}  // namespace
}  // namespace toyrun
