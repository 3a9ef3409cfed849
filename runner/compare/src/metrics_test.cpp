#include "toyrun/metrics.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace toyrun {
namespace {

constexpr double kC1 = 0.0001;  // (0.01 * 1)^2
constexpr double kC2 = 0.0009;  // (0.03 * 1)^2

Image constant_float(int w, int h, float r, float g, float b, float a = 1.0f) {
  Image image = Image::make(w, h, PixelFormat::kRGBA32F);
  for (size_t i = 0; i < static_cast<size_t>(w) * h; ++i) {
    float* p = image.floats() + i * 4;
    p[0] = r, p[1] = g, p[2] = b, p[3] = a;
  }
  return image;
}

Image noise_rgba8(int w, int h, uint32_t seed) {
  Image image = Image::make(w, h, PixelFormat::kRGBA8);
  for (size_t i = 0; i < image.bytes.size(); ++i) {
    seed = seed * 1664525u + 1013904223u;
    image.bytes[i] = (i % 4 == 3) ? 255 : static_cast<uint8_t>(seed >> 24);
  }
  return image;
}

// SSIM straight from the definition: every window summed directly, in double.
double reference_ssim(const Image& a, const Image& b) {
  auto luma = [](const Image& im, int x, int y) {
    return 0.299 * im.at(x, y, 0) + 0.587 * im.at(x, y, 1) + 0.114 * im.at(x, y, 2);
  };
  double w[11], total = 0;
  for (int i = 0; i < 11; ++i) total += w[i] = std::exp(-(i - 5) * (i - 5) / (2 * 1.5 * 1.5));
  double sum = 0;
  int n = 0;
  for (int y = 0; y + 11 <= a.height; ++y) {
    for (int x = 0; x + 11 <= a.width; ++x) {
      double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
      for (int j = 0; j < 11; ++j) {
        for (int i = 0; i < 11; ++i) {
          const double k = w[i] * w[j] / (total * total);
          const double va = luma(a, x + i, y + j), vb = luma(b, x + i, y + j);
          ma += k * va, mb += k * vb, saa += k * va * va, sbb += k * vb * vb, sab += k * va * vb;
        }
      }
      const double va = saa - ma * ma, vb = sbb - mb * mb, cov = sab - ma * mb;
      sum += (2 * ma * mb + kC1) * (2 * cov + kC2) / ((ma * ma + mb * mb + kC1) * (va + vb + kC2));
      ++n;
    }
  }
  return sum / n;
}

TEST(Compare, IdenticalImagesAreExact) {
  Image a = noise_rgba8(40, 30, 7);
  Result<Comparison> c = compare_images(a, a);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->max_abs, 0.0);
  EXPECT_EQ(c->rmse, 0.0);
  EXPECT_EQ(c->psnr, std::numeric_limits<double>::infinity());
  EXPECT_EQ(c->ssim, 1.0);
  EXPECT_EQ(c->fraction_over, 0.0);
  EXPECT_EQ(c->worst_x, -1);
  for (int ch = 0; ch < 4; ++ch) EXPECT_EQ(c->mean_diff[ch], 0.0);
}

TEST(Compare, ConstantOffsetOfOneTenth) {
  Image golden = constant_float(32, 24, 0.5f, 0.5f, 0.5f);
  Image actual = constant_float(32, 24, 0.6f, 0.6f, 0.6f);
  Result<Comparison> c = compare_images(actual, golden);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->max_abs, 0.1, 1e-6);
  EXPECT_NEAR(c->rmse, 0.1, 1e-6);
  EXPECT_NEAR(c->psnr, 20.0, 1e-4);  // 20 log10(1 / 0.1)
  EXPECT_EQ(c->fraction_over, 1.0);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c->mean_diff[ch], 0.1, 1e-6);
  EXPECT_EQ(c->mean_diff[3], 0.0);
  for (int ch = 0; ch < 4; ++ch) EXPECT_NEAR(c->stddev_diff[ch], 0.0, 1e-9);
  // Luma is 0.6 and 0.5 (the weights sum to 1), no variance: SSIM = (2 mu_a mu_b + C1) /
  // (mu_a^2 + mu_b^2 + C1) * (0 + C2) / (0 + C2) = 0.6001 / 0.6101.
  EXPECT_NEAR(c->ssim, (2 * 0.6 * 0.5 + kC1) / (0.36 + 0.25 + kC1), 1e-6);
  EXPECT_NEAR(c->ssim, 0.6001 / 0.6101, 1e-6);

  Result<Comparison> same = compare_images(golden, golden);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(same->ssim, 1.0);
}

TEST(Ssim, MatchesTheDefinitionOnNoise) {
  Image a = noise_rgba8(37, 29, 1);
  Image b = a;
  for (size_t i = 0; i < b.bytes.size(); i += 7) {
    b.bytes[i] = static_cast<uint8_t>(255 - b.bytes[i]);
  }
  Result<Comparison> c = compare_images(a, b);
  ASSERT_TRUE(c.ok());
  const double expected = reference_ssim(a, b);
  EXPECT_LT(expected, 0.9);  // the images do differ
  EXPECT_NEAR(c->ssim, expected, 1e-5);
}

TEST(Ssim, InvertedCheckerboardIsAnticorrelated) {
  Image a = Image::make(24, 24, PixelFormat::kRGBA8), b = a;
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 24; ++x) {
      const uint8_t v = ((x + y) % 2) ? 255 : 0;
      for (int ch = 0; ch < 3; ++ch) a.row(y)[x * 4 + ch] = v, b.row(y)[x * 4 + ch] = 255 - v;
      a.row(y)[x * 4 + 3] = b.row(y)[x * 4 + 3] = 255;
    }
  }
  Result<Comparison> c = compare_images(a, b);
  ASSERT_TRUE(c.ok());
  EXPECT_LT(c->ssim, 0.0);
  EXPECT_NEAR(c->ssim, reference_ssim(a, b), 1e-5);
}

TEST(Ssim, SmallImagesUseAClampedWindow) {
  Image golden = constant_float(5, 3, 0.5f, 0.5f, 0.5f);
  Image actual = constant_float(5, 3, 0.6f, 0.6f, 0.6f);
  Result<Comparison> c = compare_images(actual, golden);
  ASSERT_TRUE(c.ok());
  EXPECT_NEAR(c->ssim, 0.6001 / 0.6101, 1e-6);
  Result<Comparison> one =
      compare_images(constant_float(1, 1, 0, 0, 0), constant_float(1, 1, 0, 0, 0));
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->ssim, 1.0);  // (0 + C1) / (0 + C1)
}

TEST(Compare, ThresholdWorstPixelAndAlpha) {
  Image golden = Image::make(4, 3, PixelFormat::kRGBA8);
  for (size_t i = 0; i < golden.bytes.size(); ++i) golden.bytes[i] = 100;
  Image actual = golden;
  actual.row(0)[1 * 4 + 0] = 101;  // one level: not more than the 1/255 threshold
  actual.row(2)[3 * 4 + 1] = 103;  // three levels: the worst pixel
  actual.row(1)[0 * 4 + 2] = 98;   // two levels
  actual.row(1)[2 * 4 + 3] = 0;    // alpha only
  Result<Comparison> c = compare_images(actual, golden);
  ASSERT_TRUE(c.ok());
  EXPECT_DOUBLE_EQ(c->max_abs, 3 / 255.0);
  EXPECT_EQ(c->worst_x, 3);
  EXPECT_EQ(c->worst_y, 2);
  EXPECT_DOUBLE_EQ(c->fraction_over, 2 / 12.0);
  // RMSE over 12 pixels x 3 channels: sqrt((1 + 9 + 4) / 36) levels.
  EXPECT_NEAR(c->rmse, std::sqrt(14.0 / 36.0) / 255.0, 1e-12);

  CompareOptions with_alpha;
  with_alpha.include_alpha = true;
  Result<Comparison> ca = compare_images(actual, golden, with_alpha);
  ASSERT_TRUE(ca.ok());
  EXPECT_DOUBLE_EQ(ca->max_abs, 100 / 255.0);
  EXPECT_EQ(ca->worst_x, 2);
  EXPECT_EQ(ca->worst_y, 1);
  EXPECT_DOUBLE_EQ(ca->fraction_over, 3 / 12.0);
  EXPECT_NEAR(ca->rmse, std::sqrt((14.0 + 10000.0) / 48.0) / 255.0, 1e-12);
}

TEST(Compare, NonFiniteValuesAreInfinitelyDifferent) {
  Image golden = constant_float(16, 16, 0.5f, 0.5f, 0.5f);
  Image actual = golden;
  actual.floats()[(5 * 16 + 7) * 4 + 1] = std::nanf("");
  Result<Comparison> c = compare_images(actual, golden);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->max_abs, std::numeric_limits<double>::infinity());
  EXPECT_EQ(c->worst_x, 7);
  EXPECT_EQ(c->worst_y, 5);
  EXPECT_EQ(c->psnr, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(c->ssim, 0.0);
  // Equal infinities do not differ.
  Image inf = constant_float(4, 4, std::numeric_limits<float>::infinity(), 0, 0);
  Result<Comparison> ci = compare_images(inf, inf);
  ASSERT_TRUE(ci.ok());
  EXPECT_EQ(ci->max_abs, 0.0);
}

TEST(Compare, ValueDifferenceMatchesNonFiniteValuesOfOneClass) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(value_difference(0.25, 0.75), 0.5);
  EXPECT_EQ(value_difference(nan, nan), 0.0);
  EXPECT_EQ(value_difference(inf, inf), 0.0);
  EXPECT_EQ(value_difference(-inf, -inf), 0.0);
  for (auto [a, b] : {std::pair{nan, 0.5},
                      {0.5, nan},
                      {inf, -inf},
                      {-inf, inf},
                      {nan, inf},
                      {-inf, nan},
                      {inf, 1.0},
                      {0.0, -inf}}) {
    EXPECT_EQ(value_difference(a, b), inf) << a << " vs " << b;
  }
}

// An image with NaN, +Inf and -Inf (what an allow_non_finite golden holds) against itself: every
// metric says equal. It used to be max_abs inf, rmse inf, ssim 0.
TEST(Compare, MatchingNonFiniteValuesAreEqual) {
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  Image image = Image::make(16, 16, PixelFormat::kRGBA32F);
  for (size_t i = 0; i < 16 * 16 * 4; ++i) image.floats()[i] = (i % 7) / 7.0f;
  image.floats()[(2 * 16 + 3) * 4 + 0] = nan;
  image.floats()[(2 * 16 + 3) * 4 + 1] = inf;
  image.floats()[(9 * 16 + 12) * 4 + 2] = -inf;
  image.floats()[(9 * 16 + 13) * 4 + 3] = nan;  // alpha
  for (bool alpha : {false, true}) {
    CompareOptions o;
    o.include_alpha = alpha;
    o.flip = true;
    Result<Comparison> c = compare_images(image, image, o);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->max_abs, 0.0);
    EXPECT_EQ(c->rmse, 0.0);
    EXPECT_EQ(c->psnr, std::numeric_limits<double>::infinity());
    EXPECT_NEAR(c->ssim, 1.0, 1e-6);
    EXPECT_EQ(c->fraction_over, 0.0);
    EXPECT_EQ(c->mean_diff, (std::array<double, 4>{}));
    EXPECT_EQ(c->stddev_diff, (std::array<double, 4>{}));
    EXPECT_EQ(c->flip, 0.0);
  }
  Image heat = difference_heatmap(image, image);
  for (size_t i = 0; i < heat.bytes.size(); ++i) ASSERT_EQ(heat.bytes[i], i % 4 == 3 ? 255 : 0);
}

// One value of another class is the largest difference: +Inf in max_abs and rmse, the pixel
// over any threshold, ssim 0 (R, G, B), that channel's mean_diff and stddev_diff +Inf.
TEST(Compare, NonFiniteValuesOfAnotherClassAreTheLargestDifference) {
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  const double dinf = std::numeric_limits<double>::infinity();
  Image golden = constant_float(4, 4, 0.5f, 0.5f, 0.5f);
  golden.floats()[5 * 4 + 0] = inf;
  golden.floats()[6 * 4 + 1] = nan;
  struct Pair {
    int pixel, channel;
    float value;
  };
  for (Pair p :
       {Pair{5, 0, -inf}, {5, 0, nan}, {5, 0, 0.5f}, {6, 1, inf}, {6, 1, 0.5f}, {7, 2, nan}}) {
    Image actual = golden;
    actual.floats()[p.pixel * 4 + p.channel] = p.value;
    CompareOptions o;
    o.threshold = 1e300;
    Result<Comparison> c = compare_images(actual, golden, o);
    ASSERT_TRUE(c.ok());
    EXPECT_EQ(c->max_abs, dinf) << p.pixel << " " << p.value;
    EXPECT_EQ(c->rmse, dinf);
    EXPECT_EQ(c->worst_x, p.pixel % 4);
    EXPECT_EQ(c->fraction_over, 1 / 16.0);
    EXPECT_EQ(c->ssim, 0.0);
    EXPECT_EQ(c->mean_diff[p.channel], dinf);
    EXPECT_EQ(c->stddev_diff[p.channel], dinf);
    EXPECT_EQ(c->mean_diff[3], 0.0);
  }
  // Alpha only counts where it is compared, but its mean_diff says so either way.
  Image actual = golden;
  actual.floats()[3] = nan;
  Result<Comparison> c = compare_images(actual, golden);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->max_abs, 0.0);
  EXPECT_EQ(c->mean_diff[3], dinf);
  CompareOptions with_alpha;
  with_alpha.include_alpha = true;
  EXPECT_EQ(compare_images(actual, golden, with_alpha)->max_abs, dinf);
  Image heat = difference_heatmap(golden, constant_float(4, 4, 0.5f, 0.5f, 0.5f));
  EXPECT_EQ(heat.bytes[5 * 4], 255);  // +Inf against 0.5: white
  EXPECT_EQ(heat.bytes[0], 0);        // 0.5 against 0.5: black
}

TEST(Compare, SizeMismatchIsAnInputError) {
  Result<Comparison> c = compare_images(Image::make(4, 3, PixelFormat::kRGBA8),
                                        Image::make(3, 4, PixelFormat::kRGBA8));
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::kInput);
  EXPECT_NE(c.error().message.find("4x3"), std::string::npos) << c.error().message;
  EXPECT_NE(c.error().message.find("3x4"), std::string::npos) << c.error().message;
}

TEST(Compare, MixedFormatsCompareOnTheSameScale) {
  Image a8 = noise_rgba8(20, 20, 3);
  Result<Comparison> c = compare_images(a8, a8.to_rgba32f());
  ASSERT_TRUE(c.ok());
  EXPECT_LT(c->max_abs, 1e-7);
  EXPECT_NEAR(c->ssim, 1.0, 1e-6);
}

TEST(Compare, HeatmapColors) {
  Image golden = constant_float(3, 1, 0.5f, 0.5f, 0.5f);
  Image actual = golden;
  actual.floats()[4 + 0] = 0.5f + 0.05f / 3;  // diff = scale / 6: halfway up the red band
  actual.floats()[8 + 2] = 0.9f;              // diff 0.4 >= scale: white
  Image heat = difference_heatmap(actual, golden, 0.1);
  ASSERT_EQ(heat.width, 3);
  ASSERT_EQ(heat.format, PixelFormat::kRGBA8);
  EXPECT_EQ(std::vector<uint8_t>(heat.bytes.begin(), heat.bytes.begin() + 4),
            (std::vector<uint8_t>{0, 0, 0, 255}));
  EXPECT_NEAR(heat.bytes[4], 128, 1);  // t = (0.05/3) / 0.1 * 3 = 0.5 -> half red
  EXPECT_EQ(heat.bytes[5], 0);
  EXPECT_EQ(std::vector<uint8_t>(heat.bytes.begin() + 8, heat.bytes.end()),
            (std::vector<uint8_t>{255, 255, 255, 255}));
}

TEST(Stats, KnownImage) {
  // R: 0, 51, 102, 255 -> 0, 0.2, 0.4, 1; mean 0.4; deviations -0.4 -0.2 0 0.6, squares sum
  // 0.56, population variance 0.14.
  const uint8_t r[4] = {0, 51, 102, 255};
  Image a8 = Image::make(2, 2, PixelFormat::kRGBA8);
  for (int i = 0; i < 4; ++i) {
    a8.bytes[i * 4 + 0] = r[i];
    a8.bytes[i * 4 + 1] = 10;
    a8.bytes[i * 4 + 2] = static_cast<uint8_t>(i < 2 ? 0 : 255);
    a8.bytes[i * 4 + 3] = 255;
  }
  for (const Image& image : {a8, a8.to_rgba32f()}) {
    ImageStats s = compute_stats(image);
    EXPECT_EQ(s.width, 2);
    EXPECT_EQ(s.height, 2);
    const ChannelStats& red = s.channels[0];
    EXPECT_NEAR(red.mean, 0.4, 1e-7);
    EXPECT_NEAR(red.stddev, std::sqrt(0.14), 1e-7);
    EXPECT_EQ(red.min, 0.0);
    EXPECT_EQ(red.max, 1.0);
    // floor(v * 256) puts level k in bin k: 0.2 -> 51.2, 0.4 -> 102.4.
    for (int bin = 0; bin < kHistogramBins; ++bin) {
      const bool filled = bin == 0 || bin == 51 || bin == 102 || bin == 255;
      EXPECT_EQ(red.histogram[bin], filled ? 1u : 0u) << "bin " << bin;
    }
    EXPECT_NEAR(s.channels[1].mean, 10 / 255.0, 1e-7);
    EXPECT_NEAR(s.channels[1].stddev, 0.0, 1e-7);
    EXPECT_EQ(s.channels[1].histogram[10], 4u);
    EXPECT_NEAR(s.channels[2].mean, 0.5, 1e-7);
    EXPECT_NEAR(s.channels[2].stddev, 0.5, 1e-7);
    EXPECT_EQ(s.channels[3].min, 1.0);
    EXPECT_EQ(s.non_finite.nan_count, 0u);
    EXPECT_EQ(s.non_finite.first_x, -1);
  }
}

TEST(Stats, NonFiniteValuesAreCountedAndLeftOut) {
  Image image = constant_float(4, 3, 0.25f, 0.5f, 0.75f);
  auto at = [&](int x, int y, int c) -> float& { return image.floats()[(y * 4 + x) * 4 + c]; };
  at(3, 2, 0) = std::numeric_limits<float>::infinity();
  at(0, 2, 2) = -std::numeric_limits<float>::infinity();
  at(2, 1, 1) = std::nanf("");
  at(1, 0, 1) = 1.5f;  // finite, above 1: in the stats, clamped into the top histogram bin
  ImageStats s = compute_stats(image);
  EXPECT_EQ(s.non_finite.nan_count, 1u);
  EXPECT_EQ(s.non_finite.inf_count, 2u);
  EXPECT_EQ(s.non_finite.first_x, 2);  // row 1 comes before row 2
  EXPECT_EQ(s.non_finite.first_y, 1);
  EXPECT_DOUBLE_EQ(s.channels[0].mean, 0.25);  // 11 finite values of 0.25
  EXPECT_EQ(s.channels[0].max, 0.25);
  // Green: 10 values of 0.5 and one of 1.5 -> mean 6.5 / 11.
  EXPECT_NEAR(s.channels[1].mean, 6.5 / 11, 1e-12);
  EXPECT_EQ(s.channels[1].max, 1.5);
  EXPECT_EQ(s.channels[1].histogram[128], 10u);
  EXPECT_EQ(s.channels[1].histogram[255], 1u);
  EXPECT_EQ(s.channels[2].min, 0.75);
}

TEST(Compare, DISABLED_Timing800x450) {
  Image a = noise_rgba8(800, 450, 1), b = noise_rgba8(800, 450, 2);
  auto t0 = std::chrono::steady_clock::now();
  constexpr int kRuns = 20;
  for (int i = 0; i < kRuns; ++i) ASSERT_TRUE(compare_images(a, b).ok());
  auto ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0);
  std::printf("compare_images 800x450 RGBA8: %.2f ms\n", ms.count() / kRuns);
}

}  // namespace
}  // namespace toyrun
