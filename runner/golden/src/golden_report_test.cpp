#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "toyrun/harness/golden.hpp"

namespace toyrun {
namespace {

SuiteReport sample() {
  SuiteReport r;
  CaseReport pass;
  pass.name = "a/8x8/t0/egl";
  pass.result = CaseResult::kPass;
  pass.checks = {
      {{Metric::kPsnr, CheckChannel::kAll, 40}, std::numeric_limits<double>::infinity(), true}};
  CaseReport fail;
  fail.name = "b<&>/8x8/t0/egl";
  fail.result = CaseResult::kFail;
  fail.checks = {{{Metric::kRmse, CheckChannel::kAll, 0.01}, 0.02, false},
                 {{Metric::kSsim, CheckChannel::kAll, 0.9}, 0.95, true}};
  fail.messages = {"rmse 0.02 > max 0.01"};
  CaseReport error;
  error.name = "c";
  error.result = CaseResult::kError;
  error.messages = {"c.glsl:3:1: error: x"};
  r.cases = {pass, fail, error};
  return r;
}

TEST(GoldenReport, ExitCodes) {
  SuiteReport r = sample();
  EXPECT_EQ(r.exit_code(), 1);
  r.manifest_errors.push_back("m.golden.json: JSON syntax error");
  EXPECT_EQ(r.exit_code(), 3);
  SuiteReport ok;
  ok.cases = {sample().cases[0]};
  EXPECT_EQ(ok.exit_code(), 0);
}

TEST(GoldenReport, WorstIsTheFailedCheck) {
  SuiteReport r = sample();
  ASSERT_NE(r.cases[1].worst(), nullptr);
  EXPECT_EQ(r.cases[1].worst()->check.metric, Metric::kRmse);
  EXPECT_EQ(r.cases[2].worst(), nullptr);
}

TEST(GoldenReport, JsonKeepsInfinityAsText) {
  auto j = nlohmann::json::parse(report_json(sample()));
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["errors"], 1);
  EXPECT_EQ(j["cases"][0]["checks"][0]["value"], "inf");
  EXPECT_EQ(j["exit_code"], 1);
}

TEST(GoldenReport, JunitCountsAndEscapes) {
  const std::string xml = junit_xml(sample());
  EXPECT_NE(xml.find("tests=\"3\" failures=\"1\" errors=\"1\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"b&lt;&amp;&gt;/8x8/t0/egl\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("b<&>"), std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"rmse 0.02 &gt; max 0.01\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error message=\"c.glsl:3:1: error: x\""), std::string::npos) << xml;
}

TEST(GoldenReport, SummaryListsEveryCase) {
  const std::string table = summary_table(sample());
  EXPECT_NE(table.find("a/8x8/t0/egl"), std::string::npos);
  EXPECT_NE(table.find("rmse 0.02 > max 0.01"), std::string::npos) << table;
  EXPECT_NE(table.find("3 cases: 1 passed, 1 failed, 1 errors"), std::string::npos) << table;
}

// Where a case's time went is in the table and the JSON: compile (0 for a cached program) and
// the frame's draw, which holds llvmpipe's code generation for a new program.
TEST(GoldenReport, CompileAndDrawTimesAreReported) {
  SuiteReport r = sample();
  r.cases[0].time_ms = 400;
  r.cases[0].compile_ms = 12;
  r.cases[0].draw_ms = 340;
  r.cases[0].frames_simulated = 59;
  const std::string table = summary_table(r);
  EXPECT_NE(table.find("a/8x8/t0/egl     pass        400 ms      12 ms     340 ms"),
            std::string::npos)
      << table;
  auto j = nlohmann::json::parse(report_json(r));
  const auto& c = j["cases"][0];
  EXPECT_EQ(c["compile_ms"], 12.0);
  EXPECT_EQ(c["draw_ms"], 340.0);
  EXPECT_EQ(c["frames_simulated"], 59);
}

TEST(GoldenReport, WarningsAreInEveryReportAndFailNothing) {
  SuiteReport r;
  CaseReport c;
  c.name = "hash/8x8/t0/egl";
  c.result = CaseResult::kPass;
  c.warnings = {"chaotic at its tolerance: <x>"};
  r.cases = {c, sample().cases[0]};
  EXPECT_EQ(r.exit_code(), 0);
  auto j = nlohmann::json::parse(report_json(r));
  EXPECT_EQ(j["cases"][0]["warnings"][0], "chaotic at its tolerance: <x>");
  EXPECT_FALSE(j["cases"][1].contains("warnings"));
  EXPECT_NE(junit_xml(r).find("<system-out>warning: chaotic at its tolerance: &lt;x&gt;\n"),
            std::string::npos)
      << junit_xml(r);
  EXPECT_NE(summary_table(r).find("\n  warning: chaotic at its tolerance: <x>\n"),
            std::string::npos)
      << summary_table(r);
}

}  // namespace
}  // namespace toyrun
