#include "toyrun/harness/sweep.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

TEST(ParseSweep, NameAndValues) {
  auto a = parse_sweep("MAX_STEPS=16,32,64");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->name, "MAX_STEPS");
  EXPECT_EQ(a->values, (std::vector<std::string>{"16", "32", "64"}));
  EXPECT_FALSE(parse_sweep("MAX_STEPS").ok());
  EXPECT_FALSE(parse_sweep("1X=3").ok());
  EXPECT_FALSE(parse_sweep("X=1,,2").ok());
}

// A sweep value becomes a -D value: the same check (check_define) refuses a line break, which
// would inject a directive, and a final backslash, which would join the prelude's next line.
TEST(ParseSweep, ValuesPassTheDefineCheck) {
  EXPECT_EQ(parse_sweep("K=1,2\n#error x").error().message,
            "BenchOptions.sweeps K value 2: the value may not contain a line break (CR or LF)");
  EXPECT_EQ(parse_sweep("K=1\r#define iTime 0.0,2").error().message,
            "BenchOptions.sweeps K value 1: the value may not contain a line break (CR or LF)");
  const auto splice = parse_sweep("K=1,2\\ ");
  ASSERT_FALSE(splice.ok());
  EXPECT_EQ(splice.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(splice.error().message,
            "BenchOptions.sweeps K value 2: the value may not end in a backslash (it would join the next "
            "line)");
  EXPECT_TRUE(parse_sweep("K=a\\b,vec2(1\\,2)").ok());  // a backslash inside is allowed
  // Axes made in code (bench and stress check theirs) pass the same check.
  EXPECT_FALSE(check_sweep({"K", {"1", "2\n#error"}}));
  EXPECT_FALSE(check_sweep({"1K", {"1"}}));
  EXPECT_TRUE(check_sweep({"K", {"1", "2"}}));
}

TEST(ExpandConfigs, CartesianProductLastAxisFastest) {
  std::vector<SweepAxis> axes = {{"A", {"1", "2"}}, {"B", {"x", "y", "z"}}};
  auto expanded = expand_configs({{"A", "0"}, {"K", "7"}}, axes, {{8, 4}, {16, 8}}, {1, 2});
  ASSERT_TRUE(expanded.ok());
  const std::vector<BenchConfig>& c = *expanded;
  ASSERT_EQ(c.size(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(c[0].value_of("A"), "1");
  EXPECT_EQ(c[0].value_of("B"), "x");
  EXPECT_EQ(c[1].value_of("B"), "y");
  EXPECT_EQ(c[3].value_of("A"), "2");
  EXPECT_EQ(c[3].value_of("K"), "7");  // base defines kept
  EXPECT_EQ(c[0].defines.size(), 3u);  // A replaced, not duplicated
  EXPECT_EQ(c[6].supersample, 2);
  EXPECT_EQ(c[12].width, 16);
  EXPECT_EQ(c[0].label({"A", "B"}, false, false), "A=1 B=x");
  EXPECT_EQ(c[12].label({"A"}, true, true), "A=1 16x8 ss1");
}

TEST(ExpandConfigs, NoAxesGivesOneConfigPerSizeAndFactor) {
  auto c = expand_configs({}, {}, {{8, 4}}, {1});
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c->size(), 1u);
  EXPECT_EQ((*c)[0].label({}, false, false), "default");
}

// Ten sweeps of ten values are 10^10 configurations: counted, not built, and refused past
// kMaxSweepConfigs with the counts named; exactly the limit is run.
TEST(ExpandConfigs, AProductPastTheLimitIsRefusedBeforeItIsBuilt) {
  const SweepAxis ten{"A", {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"}};
  std::vector<SweepAxis> axes(10, ten);
  for (size_t i = 0; i < axes.size(); ++i)
    axes[i].name = std::string(1, static_cast<char>('A' + i));
  auto c = expand_configs({}, axes, {{8, 4}}, {1});
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().kind, ErrorKind::kUsage);
  EXPECT_EQ(c.error().message,
            "bench: 1 size x 1 supersampling factor x sweeps of 10 (A), 10 (B), 10 (C), 10 (D), "
            "10 (E), 10 (F), 10 (G), 10 (H), 10 (I), 10 (J) values make 10000000000 "
            "configurations; at most 10000 are run");
  // 30 sweeps overflow 64 bits: still refused.
  std::vector<SweepAxis> many(30, ten);
  auto huge = count_configs(many, 1, 1);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.error().message.find("make more than 18446744073709551615 configurations"),
            std::string::npos)
      << huge.error().message;
  // 2 sizes x 2 factors x 2500 values: exactly the limit; one more value is past it.
  SweepAxis wide{"W", {}};
  for (int i = 0; i < 2500; ++i) wide.values.push_back(std::to_string(i));
  EXPECT_EQ(count_configs({wide}, 2, 2).value(), kMaxSweepConfigs);
  ASSERT_TRUE(expand_configs({}, {wide}, {{8, 4}, {4, 2}}, {1, 2}).ok());
  wide.values.push_back("2500");
  EXPECT_EQ(count_configs({wide}, 2, 2).error().message,
            "bench: 2 sizes x 2 supersampling factors x sweeps of 2501 (W) values make 10004 "
            "configurations; at most 10000 are run");
  // stress renders one sweep at a time: their values add up.
  EXPECT_TRUE(check_stress_sweeps({ten, ten}));
  EXPECT_EQ(check_stress_sweeps({wide, wide, wide, wide}).error().message,
            "stress: sweeps of 2501 (W), 2501 (W), 2501 (W), 2501 (W) values make 10004 renders; "
            "at most 10000 are run");
}

TEST(SummarizeTimes, MedianPercentilesAndMad) {
  // Sorted: 1 2 3 4 100. Median 3; |x-3| = 2 1 0 1 97 -> sorted 0 1 1 2 97 -> MAD 1.
  TimingStats t = summarize_times({4, 100, 1, 3, 2});
  EXPECT_EQ(t.repeats, 5);
  EXPECT_DOUBLE_EQ(t.median, 3);
  EXPECT_DOUBLE_EQ(t.mad, 1);
  EXPECT_DOUBLE_EQ(t.min, 1);
  EXPECT_DOUBLE_EQ(t.max, 100);
  EXPECT_DOUBLE_EQ(t.mean, 22);
  // p10 at position 0.4 between 1 and 2; p90 at position 3.6 between 4 and 100.
  EXPECT_DOUBLE_EQ(t.p10, 1.4);
  EXPECT_NEAR(t.p90, 4 + 0.6 * 96, 1e-9);
  EXPECT_DOUBLE_EQ(summarize_times({7, 9}).median, 8);
}

TEST(ParetoFront, KeepsOnlyUndominatedPoints) {
  // (time, error)
  std::vector<std::pair<double, double>> p = {
      {1, 0.5},  // fastest: front
      {2, 0.1},  // front
      {3, 0.2},  // slower and worse than (2, 0.1): dominated
      {4, 0.0},  // most accurate: front
      {2, 0.1},  // a tie with point 1: neither dominates the other
      {5, 0.0},  // as accurate as (4, 0) but slower: dominated
  };
  auto f = pareto_front(p);
  EXPECT_EQ(f, (std::vector<bool>{true, true, false, true, true, false}));
}

TEST(BoxDownsample, AveragesBlocksAndRounds) {
  Image img = Image::make(4, 2, PixelFormat::kRGBA8);
  // Left 2x2 block: red 0, 255, 255, 255 -> mean 191.25 -> 191. Right block: 10, 11, 11, 11 ->
  // 10.75 -> 11.
  const uint8_t reds[2][4] = {{0, 255, 10, 11}, {255, 255, 11, 11}};
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) img.row(y)[x * 4] = reds[y][x];
  }
  Image d = box_downsample(img, 2);
  ASSERT_EQ(d.width, 2);
  ASSERT_EQ(d.height, 1);
  EXPECT_EQ(d.format, PixelFormat::kRGBA8);
  EXPECT_EQ(d.bytes[0], 191);
  EXPECT_EQ(d.bytes[4], 11);
  EXPECT_EQ(box_downsample(img, 1).bytes, img.bytes);
}

}  // namespace
}  // namespace toyrun
