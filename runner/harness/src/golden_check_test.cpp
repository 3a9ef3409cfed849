#include "toyrun/harness/golden_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace toyrun {
namespace {

// 4x4 RGBA8, every channel `value`, alpha 255.
Image flat(uint8_t value) {
  Image img = Image::make(4, 4, PixelFormat::kRGBA8);
  for (size_t i = 0; i < img.bytes.size(); ++i) img.bytes[i] = (i % 4 == 3) ? 255 : value;
  return img;
}

TEST(GoldenCheck, ParsesTheCompactForm) {
  auto ssim = parse_check_spec("ssim>=0.99");
  ASSERT_TRUE(ssim.ok()) << ssim.error().message;
  EXPECT_EQ(ssim->metric, Metric::kSsim);
  EXPECT_DOUBLE_EQ(ssim->bound, 0.99);
  auto frac = parse_check_spec("fraction_over@0.05<=0.001");
  ASSERT_TRUE(frac.ok()) << frac.error().message;
  EXPECT_EQ(frac->metric, Metric::kFractionOver);
  EXPECT_DOUBLE_EQ(frac->threshold, 0.05);
  EXPECT_DOUBLE_EQ(frac->bound, 0.001);
  auto mean = parse_check_spec("mean_diff.r<=0.01");
  ASSERT_TRUE(mean.ok()) << mean.error().message;
  EXPECT_EQ(mean->channel, CheckChannel::kR);
}

TEST(GoldenCheck, RejectsWrongDirectionsAndNames) {
  EXPECT_FALSE(parse_check_spec("ssim<=0.99").ok());    // ssim is bounded below
  EXPECT_FALSE(parse_check_spec("max_abs>=0.1").ok());  // max_abs is bounded above
  EXPECT_FALSE(parse_check_spec("sharpness<=1").ok());
  EXPECT_FALSE(parse_check_spec("rmse<=abc").ok());
  EXPECT_FALSE(parse_check_spec("rmse").ok());
  EXPECT_FALSE(parse_check_spec("mean_diff.x<=1").ok());
}

TEST(GoldenCheck, MeasuresOneChangedPixel) {
  Image golden = flat(100), actual = flat(100);
  actual.bytes[0] = 110;  // pixel (0,0), red +10 levels
  std::vector<Check> checks = {
      {Metric::kMaxAbs, CheckChannel::kAll, 0.03},  // 10/255 = 0.0392 > 0.03: fails
      {Metric::kMaxAbs, CheckChannel::kG, 0.0},     // green untouched: holds
      {Metric::kFractionOver, CheckChannel::kAll, 0.0625, 1.0 / 255},  // 1 of 16 pixels
      {Metric::kMeanDiff, CheckChannel::kR, 1.0},
      {Metric::kPsnr, CheckChannel::kAll, 10.0},
  };
  Comparison all;
  auto out = evaluate_checks(actual, golden, checks, &all);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_EQ(out->size(), checks.size());
  EXPECT_NEAR((*out)[0].value, 10.0 / 255, 1e-9);
  EXPECT_FALSE((*out)[0].ok);
  EXPECT_DOUBLE_EQ((*out)[1].value, 0.0);
  EXPECT_TRUE((*out)[1].ok);
  EXPECT_DOUBLE_EQ((*out)[2].value, 1.0 / 16);
  EXPECT_TRUE((*out)[2].ok);  // at the bound is inside it
  EXPECT_NEAR((*out)[3].value, 10.0 / 255 / 16, 1e-9);
  // RMSE over the 48 RGB values: sqrt((10/255)^2 / 48); PSNR = -20 log10(rmse).
  const double rmse = std::sqrt((10.0 / 255) * (10.0 / 255) / 48);
  EXPECT_NEAR((*out)[4].value, -20 * std::log10(rmse), 1e-3);
  EXPECT_NEAR(all.max_abs, 10.0 / 255, 1e-9);
  EXPECT_NE((*out)[0].message().find("> max 0.03"), std::string::npos) << (*out)[0].message();
}

TEST(GoldenCheck, SizesMustMatch) {
  Image small = Image::make(2, 2, PixelFormat::kRGBA8);
  EXPECT_FALSE(evaluate_checks(small, flat(0), {{Metric::kRmse, CheckChannel::kAll, 1}}).ok());
}

TEST(GoldenCheck, BudgetAndNaN) {
  CheckOutcome ssim{{Metric::kSsim, CheckChannel::kAll, 0.99}, 0.995, true};
  EXPECT_NEAR(ssim.budget_used(), 0.5, 1e-9);  // used 0.005 of 0.01
  CheckOutcome rmse{{Metric::kRmse, CheckChannel::kAll, 0.02}, 0.03, false};
  EXPECT_NEAR(rmse.budget_used(), 1.5, 1e-9);
  CheckOutcome psnr{
      {Metric::kPsnr, CheckChannel::kAll, 40}, std::numeric_limits<double>::infinity(), true};
  EXPECT_DOUBLE_EQ(psnr.budget_used(), 0.0);

  Image golden = Image::make(1, 1, PixelFormat::kRGBA32F), actual = golden;
  actual.floats()[0] = std::numeric_limits<float>::quiet_NaN();
  auto out = evaluate_checks(
      actual, golden,
      {{Metric::kMaxAbs, CheckChannel::kAll, 1e9}, {Metric::kSsim, CheckChannel::kAll, -1}});
  ASSERT_TRUE(out.ok());
  EXPECT_FALSE((*out)[0].ok);  // NaN is never within a bound
  EXPECT_EQ(fraction_over(actual, golden, 0.5, CheckChannel::kAll), 1.0);
}

}  // namespace
}  // namespace toyrun
