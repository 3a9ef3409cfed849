#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

TEST(BenchReport, JsonReadsBackWhatThePlotNeeds) {
  BenchResult r = sample_result();
  r.reference_file = "dir/scene.glsl";
  r.reference_defines = {{"STEPS", "1024"}};
  r.all_passes = true;
  auto back = bench_from_json(bench_json(r), "r.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->shader, r.shader);
  EXPECT_EQ(back->reference_file, "dir/scene.glsl");
  ASSERT_EQ(back->reference_defines.size(), 1u);
  EXPECT_EQ(back->reference_defines[0].value, "1024");
  EXPECT_TRUE(back->all_passes);
  EXPECT_EQ(back->size, r.size);
  ASSERT_EQ(back->points.size(), r.points.size());
  for (size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_EQ(back->points[i].label, r.points[i].label);
    EXPECT_EQ(back->points[i].frame_ms.median, r.points[i].frame_ms.median);
    EXPECT_EQ(back->points[i].error.rmse, r.points[i].error.rmse);
    EXPECT_EQ(back->points[i].pareto, r.points[i].pareto);
  }
}

TEST(BenchReport, JsonThatIsNoBenchReportIsAnInputError) {
  auto bad = bench_from_json("[1, 2]", "x.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kInput);
  EXPECT_EQ(bad.error().message, "x.json: not a JSON object (a toyrun bench --out report)");
  auto old = bench_from_json(R"({"shader": "a.glsl", "points": [], "metric": "rmse"})", "o.json");
  ASSERT_FALSE(old.ok());
  EXPECT_EQ(old.error().message,
            "o.json: no 'reference_file' field (a toyrun bench report, written by this version of "
            "toyrun)");
  nlohmann::json j = nlohmann::json::parse(bench_json(sample_result()));
  j["points"][1]["frame_ms"]["median"] = "fast";
  auto typed = bench_from_json(j.dump(), "t.json");
  ASSERT_FALSE(typed.ok());
  EXPECT_EQ(typed.error().kind, ErrorKind::kInput);
  EXPECT_EQ(typed.error().message, "t.json: points[1].frame_ms.median is a string, not a number");
}

// Each field of another type is named; an integer field holding a float is one (get<int>()
// would cast 1e300 unchecked); null is what bench_json writes for an infinite figure.
TEST(BenchReport, FieldsOfAnotherTypeAreNamed) {
  const nlohmann::json good = nlohmann::json::parse(bench_json(sample_result()));
  auto with = [&](const std::string& pointer, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[nlohmann::json::json_pointer(pointer)] = value;
    auto r = bench_from_json(j.dump(), "b.json");
    return r.ok() ? std::string("read") : r.error().message;
  };
  EXPECT_EQ(with("/shader", 3), "b.json: shader is a number, not a string");
  EXPECT_EQ(with("/device", "egl"), "b.json: device is a string, not an object");
  EXPECT_EQ(with("/size", "8x8"), "b.json: size is a string, not an array");
  EXPECT_EQ(with("/size", nlohmann::json::array({8})), "b.json: size: 1 values, not 2");
  EXPECT_EQ(with("/size/0", 1e300), "b.json: size[0] is 1e+300, not an integer");
  EXPECT_EQ(with("/reference_supersample", 2.5),
            "b.json: reference_supersample is 2.5, not an integer");
  EXPECT_EQ(with("/reference_defines", nlohmann::json({{"N", 4}})),
            "b.json: reference_defines.N is a number, not a string");
  EXPECT_EQ(with("/all_passes", "yes"), "b.json: all_passes is a string, not true or false");
  EXPECT_EQ(with("/axes", nlohmann::json::array({1})), "b.json: axes[0] is a number, not a string");
  EXPECT_EQ(with("/points", nlohmann::json::object()), "b.json: points is an object, not an array");
  EXPECT_EQ(with("/points/0", 5), "b.json: points[0] is a number, not an object");
  EXPECT_EQ(with("/points/0/width", 4294967296.0),
            "b.json: points[0].width is 4294967296.0, not an integer");
  EXPECT_EQ(with("/points/0/error", nullptr), "b.json: points[0].error is null, not an object");
  nlohmann::json no_label = good;
  no_label["points"][0].erase("label");
  EXPECT_EQ(bench_from_json(no_label.dump(), "b.json").error().message,
            "b.json: no 'points[0].label' field");
  nlohmann::json infinite = good;  // an rmse of +Inf (a NaN pixel against a number)
  infinite["points"][0]["error"]["rmse"] = std::numeric_limits<double>::infinity();
  auto inf = bench_from_json(infinite.dump(), "b.json");
  ASSERT_TRUE(inf.ok()) << inf.error().message;
  EXPECT_TRUE(std::isinf(inf->points[0].error.rmse));
}

// Two techniques against one reference: one front over both, each named in the legend.
TEST(BenchReport, CombinedPlotHasOneFrontOverAllTechniques) {
  BenchResult a = sample_result();  // (1 ms, 0.2) (2, 0.05) (3, 0.1) (4, 0)
  a.reference_file = "ref.glsl";
  BenchResult b = a;
  b.points = {point("8", 1.5, 0.01), point("9", 3.5, 0.3)};
  auto svg = combined_bench_svg({a, b}, {"map", "march"});
  ASSERT_TRUE(svg.ok()) << svg.error().message;
  // The front: map STEPS=16 (1 ms), march STEPS=8 (1.5 ms, better than everything slower but
  // map STEPS=64's 0), map STEPS=64 (4 ms, 0). map STEPS=32, on a's own front, is dominated.
  EXPECT_NE(svg->find(">map STEPS=16</text>"), std::string::npos);
  EXPECT_NE(svg->find(">march STEPS=8</text>"), std::string::npos);
  EXPECT_NE(svg->find(">map STEPS=64</text>"), std::string::npos);
  EXPECT_EQ(svg->find(">map STEPS=32</text>"), std::string::npos);
  EXPECT_NE(svg->find("<title>map STEPS=32:"), std::string::npos);
  EXPECT_EQ(svg->find(">march STEPS=9</text>"), std::string::npos);
  EXPECT_NE(svg->find(">map</text>"), std::string::npos);  // the legend
  EXPECT_NE(svg->find(">march</text>"), std::string::npos);
}

TEST(BenchReport, CombinedPlotRefusesDifferentReferences) {
  BenchResult a = sample_result();
  a.reference_file = "ref.glsl";
  a.reference_defines = {{"STEPS", "1024"}};
  BenchResult b = a;
  b.reference_defines = {{"STEPS", "512"}};
  auto svg = combined_bench_svg({a, b}, {"a", "b"});
  ASSERT_FALSE(svg.ok());
  EXPECT_EQ(svg.error().kind, ErrorKind::kInput);
  EXPECT_EQ(svg.error().message,
            "b measured its error against ref.glsl STEPS=512 at 8x4, a against ref.glsl "
            "STEPS=1024 at 8x4: their errors cannot share one axis");
}

}  // namespace
}  // namespace toyrun
