#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "toyrun/harness/bench.hpp"

namespace toyrun {
namespace {

BenchPoint point(const std::string& steps, double ms, double rmse) {
  BenchPoint p;
  p.config.defines = {{"STEPS", steps}};
  p.config.width = 8;
  p.config.height = 4;
  p.label = "STEPS=" + steps;
  p.frame_ms = summarize_times({ms * 0.9, ms, ms * 1.1});
  p.error.rmse = rmse;
  p.error.max_abs = rmse * 3;
  p.error.ssim = 1 - rmse;
  return p;
}

BenchResult sample_result() {
  BenchResult r;
  r.shader = "dir/scene.glsl";
  r.axes = {"STEPS"};
  r.reference_label = "STEPS=1024";
  r.size = {8, 4};
  r.points = {point("16", 1.0, 0.2), point("32", 2.0, 0.05), point("33", 3.0, 0.1),
              point("64", 4.0, 0.0)};
  mark_pareto(r.points, ErrorMetric::kRmse);
  return r;
}

TEST(BenchReport, ParetoOnMedianTimeAndTheChosenMetric) {
  BenchResult r = sample_result();
  // STEPS=33 is slower than STEPS=32 and has a larger error: the only dominated one.
  EXPECT_TRUE(r.points[0].pareto);
  EXPECT_TRUE(r.points[1].pareto);
  EXPECT_FALSE(r.points[2].pareto);
  EXPECT_TRUE(r.points[3].pareto);
  // On 1 - SSIM the order is the same here; on a metric where STEPS=33 is best it joins.
  r.points[2].error.max_abs = 0;
  r.points[3].error.max_abs = 0.01;
  mark_pareto(r.points, ErrorMetric::kMaxAbs);
  EXPECT_TRUE(r.points[2].pareto);
  EXPECT_FALSE(r.points[3].pareto);  // slower than STEPS=33 and worse
}

TEST(BenchReport, ErrorValues) {
  Comparison c;
  c.rmse = 0.1;
  c.max_abs = 0.4;
  c.ssim = 0.75;
  c.fraction_over = 0.3;
  EXPECT_DOUBLE_EQ(error_value(c, ErrorMetric::kRmse), 0.1);
  EXPECT_DOUBLE_EQ(error_value(c, ErrorMetric::kMaxAbs), 0.4);
  EXPECT_DOUBLE_EQ(error_value(c, ErrorMetric::kSsim), 0.25);
  EXPECT_DOUBLE_EQ(error_value(c, ErrorMetric::kFractionOver), 0.3);
  EXPECT_TRUE(parse_error_metric("ssim").ok());
  EXPECT_FALSE(parse_error_metric("psnr").ok());
}

TEST(BenchReport, CsvHasOneRowPerConfigurationWithTheSweptValue) {
  std::string csv = bench_csv(sample_result());
  std::vector<std::string> lines;
  for (size_t b = 0, e; (e = csv.find('\n', b)) != std::string::npos; b = e + 1) {
    lines.push_back(csv.substr(b, e - b));
  }
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("label,STEPS,width,height,supersample,compile_ms,", 0), 0u) << lines[0];
  EXPECT_EQ(lines[3].rfind("STEPS=33,33,8,4,1,", 0), 0u) << lines[3];
  EXPECT_EQ(lines[3].substr(lines[3].size() - 2), ",0");  // not on the front
  EXPECT_EQ(lines[4].substr(lines[4].size() - 2), ",1");
}

TEST(BenchReport, FlipIsAnErrorMetricAndAColumnWhenMeasured) {
  ASSERT_TRUE(parse_error_metric("flip").ok());
  EXPECT_EQ(*parse_error_metric("flip"), ErrorMetric::kFlip);
  EXPECT_STREQ(to_string(ErrorMetric::kFlip), "flip");
  Comparison c;
  EXPECT_TRUE(std::isnan(error_value(c, ErrorMetric::kFlip)));  // not measured
  c.flip = 0.125;
  EXPECT_DOUBLE_EQ(error_value(c, ErrorMetric::kFlip), 0.125);
  BenchResult r = sample_result();
  r.points[0].error.flip = 0.125;
  const std::string csv = bench_csv(r);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",fraction_over,flip,nan,"), std::string::npos) << header;
  const size_t row1 = csv.find('\n') + 1;
  const std::string first = csv.substr(row1, csv.find('\n', row1) - row1);
  EXPECT_NE(first.find(",0.125,"), std::string::npos) << first;
  const std::string second = csv.substr(csv.find('\n', row1) + 1);
  EXPECT_EQ(second.find(",0.125,"), std::string::npos);  // not measured: an empty field
  auto j = nlohmann::json::parse(bench_json(r));
  EXPECT_DOUBLE_EQ(j["points"][0]["error"]["flip"].get<double>(), 0.125);
  EXPECT_TRUE(j["points"][1]["error"]["flip"].is_null());
}

TEST(BenchReport, JsonCarriesTimesErrorsAndTheFront) {
  auto j = nlohmann::json::parse(bench_json(sample_result()));
  ASSERT_EQ(j["points"].size(), 4u);
  EXPECT_EQ(j["points"][1]["defines"]["STEPS"], "32");
  EXPECT_DOUBLE_EQ(j["points"][1]["frame_ms"]["median"].get<double>(), 2.0);
  EXPECT_EQ(j["points"][1]["frame_ms"]["repeats"], 3);
  EXPECT_DOUBLE_EQ(j["points"][1]["error"]["rmse"].get<double>(), 0.05);
  EXPECT_FALSE(j["points"][2]["pareto"].get<bool>());
  EXPECT_EQ(j["reference"], "STEPS=1024");
}

TEST(BenchReport, SvgLabelsTheFrontOnly) {
  std::string svg = bench_svg(sample_result());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  // Front points carry a visible label; the dominated one only a tooltip.
  EXPECT_NE(svg.find(">STEPS=32</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">STEPS=33</text>"), std::string::npos);
  EXPECT_NE(svg.find("<title>STEPS=33:"), std::string::npos);
  EXPECT_NE(svg.find("1/255"), std::string::npos);
  // The zero-error point is drawn on the floor with a note instead of at log(0).
  EXPECT_NE(svg.find("identical to the reference"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

}  // namespace
}  // namespace toyrun
