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

}  // namespace
}  // namespace toyrun
