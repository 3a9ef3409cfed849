#include "toyrun/harness/golden_check.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(GoldenCheck, ParsesFlipAndItsPercentiles) {
  auto mean = parse_check_spec("flip<=0.05");
  ASSERT_TRUE(mean.ok()) << mean.error().message;
  EXPECT_EQ(mean->metric, Metric::kFlip);
  EXPECT_EQ(mean->describe(), "flip <= 0.05");
  auto p95 = parse_check_spec("flip_p95<=0.2");
  ASSERT_TRUE(p95.ok()) << p95.error().message;
  EXPECT_EQ(p95->metric, Metric::kFlipPercentile);
  EXPECT_DOUBLE_EQ(p95->threshold, 95);
  EXPECT_EQ(metric_name(*p95), "flip_p95");
  EXPECT_EQ(p95->describe(), "flip_p95 <= 0.2");
  EXPECT_TRUE(parse_check_spec("flip_p0<=1").ok());
  EXPECT_TRUE(parse_check_spec("flip_p100<=1").ok());
  for (const char* bad :
       {"flip>=0.1", "flip_p101<=0.1", "flip_p<=0.1", "flip_p9x<=0.1", "flip_p-5<=0.1",
        "flip.r<=0.1", "flip@0.1<=0.1", "flip<=-0.1", "flip_p1000<=0.1"}) {
    auto c = parse_check_spec(bad);
    ASSERT_FALSE(c.ok()) << bad;
    EXPECT_EQ(c.error().kind, ErrorKind::kUsage);
  }
  EXPECT_EQ(parse_check_spec("flip_p101<=0.1").error().message,
            "flip_p101<=0.1: unknown metric 'flip_p101': a FLIP percentile is flip_pNN "
            "with NN an integer 0-100, e.g. flip_p95 (expected METRIC[.CHANNEL][@THRESHOLD]<=VALUE "
            "or >=VALUE, e.g. ssim>=0.99)");
  // "flip_p" alone is no metric name: to_string's label is internal.
  EXPECT_FALSE(parse_metric("flip_p").ok());
}

TEST(GoldenCheck, FlipChecksMeasureTheFlipMapOnlyWhenAsked) {
  Image golden = flat(100), actual = flat(100);
  for (size_t i = 0; i < 4; ++i) actual.bytes[i * 4] = 200;  // the top row's red: 4 of 16 pixels
  FlipResult map;
  auto none =
      evaluate_checks(actual, golden, {{Metric::kRmse, CheckChannel::kAll, 1}}, nullptr, {}, &map);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(map.error.empty());
  Check mean{Metric::kFlip, CheckChannel::kAll, 0.01};
  Check p0{Metric::kFlipPercentile, CheckChannel::kAll, 1.0, 0};
  Check p100{Metric::kFlipPercentile, CheckChannel::kAll, 1.0, 100};
  auto out = evaluate_checks(actual, golden, {mean, p0, p100}, nullptr, {}, &map);
  ASSERT_TRUE(out.ok()) << out.error().message;
  ASSERT_EQ(map.error.size(), 16u);
  auto direct = compute_flip(actual, golden);
  ASSERT_TRUE(direct.ok());
  EXPECT_DOUBLE_EQ((*out)[0].value, direct->mean);
  EXPECT_GT((*out)[0].value, 0.01);  // a visible red change: the 0.01 bound fails
  EXPECT_FALSE((*out)[0].ok);
  EXPECT_DOUBLE_EQ((*out)[1].value, *std::min_element(map.error.begin(), map.error.end()));
  EXPECT_DOUBLE_EQ((*out)[2].value, *std::max_element(map.error.begin(), map.error.end()));
  EXPECT_TRUE((*out)[2].ok);
  EXPECT_EQ((*out)[2].message().substr(0, 10), "flip_p100 ");
  auto same = evaluate_checks(golden, golden, {mean}, nullptr, {}, &map);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ((*same)[0].value, 0.0);
  EXPECT_TRUE((*same)[0].ok);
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

// A float golden written with allow_non_finite holds the render's NaN and Inf: the same render
// passes every check against it (it failed max_abs, rmse and ssim before), another class fails.
TEST(GoldenCheck, NonFiniteValuesThatMatchPassEveryCheck) {
  Image golden = Image::make(4, 4, PixelFormat::kRGBA32F);
  for (size_t i = 0; i < 4 * 4 * 4; ++i) golden.floats()[i] = 0.25f;
  golden.floats()[0] = std::numeric_limits<float>::quiet_NaN();
  golden.floats()[5 * 4 + 1] = std::numeric_limits<float>::infinity();
  golden.floats()[9 * 4 + 2] = -std::numeric_limits<float>::infinity();
  std::vector<Check> checks;
  for (const char* spec :
       {"max_abs<=0", "rmse<=0", "ssim>=0.999", "psnr>=100", "fraction_over@0<=0",
        "fraction_over.g@0<=0", "mean_diff<=0", "stddev_diff.b<=0", "max_abs.r<=0", "flip<=0"}) {
    auto c = parse_check_spec(spec);
    ASSERT_TRUE(c.ok()) << c.error().message;
    checks.push_back(*c);
  }
  auto same = evaluate_checks(golden, golden, checks);
  ASSERT_TRUE(same.ok());
  for (const CheckOutcome& o : *same) EXPECT_TRUE(o.ok) << o.message();
  Image actual = golden;
  actual.floats()[5 * 4 + 1] = -std::numeric_limits<float>::infinity();  // +Inf was golden
  auto other = evaluate_checks(actual, golden, checks);
  ASSERT_TRUE(other.ok());
  for (const CheckOutcome& o : *other) {
    const bool blind = o.check.channel == CheckChannel::kR || o.check.channel == CheckChannel::kB;
    EXPECT_EQ(o.ok, blind) << o.message();  // only the checks of another channel pass
  }
}

}  // namespace
}  // namespace toyrun
