#include "toyrun/harness/stress.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

Knob knob(const std::string& name, const std::string& value) {
  std::vector<Knob> k = find_knobs("#ifndef " + name + "\n#define " + name + " " + value + "\n");
  return k.at(0);
}

TEST(AutoSweep, StepCountsGoFromAQuarterToFourTimes) {
  EXPECT_EQ(auto_sweep_values(knob("MAX_STEPS", "256")),
            (std::vector<std::string>{"64", "128", "256", "512", "1024"}));
  EXPECT_EQ(auto_sweep_values(knob("ITERATIONS", "2")),
            (std::vector<std::string>{"1", "2", "4", "8"}));  // 2/4 and 2/2 both clamp to 1
}

TEST(AutoSweep, EpsilonsGoFromTenTimesToAThousandth) {
  EXPECT_EQ(auto_sweep_values(knob("HIT_EPS", "0.001")),
            (std::vector<std::string>{"0.01", "0.001", "0.0001", "1e-05", "1e-06"}));
}

TEST(AutoSweep, OtherKnobsAreNotSwept) {
  EXPECT_TRUE(auto_sweep_values(knob("MAX_DIST", "100.0")).empty());
  EXPECT_TRUE(auto_sweep_values(knob("SHADOW_K", "14.0")).empty());
  EXPECT_TRUE(auto_sweep_values(knob("LIGHT_POS", "vec3(1, 2, 3)")).empty());
  EXPECT_TRUE(auto_sweep_values(knob("EPS_COUNT", "0")).empty());
}

TEST(StressReport, OverallIsTheWorstVerdictAndFileNamesAreSafe) {
  StressReport r;
  EXPECT_EQ(r.overall(), Verdict::kPass);
  r.checks.resize(3);
  r.checks[1].verdict = Verdict::kWarn;
  EXPECT_EQ(r.overall(), Verdict::kWarn);
  r.checks[2].verdict = Verdict::kFail;
  EXPECT_EQ(r.overall(), Verdict::kFail);
  EXPECT_EQ(heatmap_file_name("knob:MAX_STEPS"), "knob_MAX_STEPS.png");
  EXPECT_STREQ(to_string(Verdict::kWarn), "warn");
}

TEST(ChaosClass, ChaoticWhenPixelsMoveAtTheProbeSensitiveWhenOnlyLater) {
  StressThresholds t;  // probe 1e-6, chaotic above 1%, sensitive when any pixel moves
  auto steps = [](double a, double b, double c, double d) {
    return std::vector<ChaosStep>{{1e-7, a}, {1e-6, b}, {1e-5, c}, {1e-4, d}};
  };
  EXPECT_STREQ(classify_chaos(steps(0, 0, 0, 0), t), "stable");
  EXPECT_STREQ(classify_chaos(steps(0, 0, 0, 0.0003), t), "sensitive");
  EXPECT_STREQ(classify_chaos(steps(0, 0.01, 0.01, 0.01), t), "sensitive");  // 1%: not above
  EXPECT_STREQ(classify_chaos(steps(0, 0, 0, 0.5), t), "sensitive");
  EXPECT_STREQ(classify_chaos(steps(0, 0.005, 0.5, 0.9), t), "sensitive");  // under 1% at 1e-6
  EXPECT_STREQ(classify_chaos(steps(0, 0.02, 0.5, 0.9), t), "chaotic");
  EXPECT_STREQ(classify_chaos(steps(0.9, 0.9, 0.9, 0.9), t), "chaotic");
  EXPECT_STREQ(classify_chaos({{-1e-6, 0.5}}, t), "chaotic");  // |e| decides, not its sign
  EXPECT_STREQ(classify_chaos({}, t), "stable");
  t.chaos_probe = 1e-5;
  EXPECT_STREQ(classify_chaos(steps(0, 0.005, 0.5, 0.9), t), "chaotic");
  t.sensitive_fraction = 0.001;
  EXPECT_STREQ(classify_chaos(steps(0, 0, 0, 0.001), t), "stable");  // at the bound: not above
}

}  // namespace
}  // namespace toyrun
