// toyrun test and toyrun compare on bad input: every problem is reported, the case is marked
// failed or errored (never passed), the other cases still run, and the exit code says so.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kGradient =
    R"(void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1); })";
// NaN in the bottom row from x = 4 on; everything else finite.
const char* kNan = R"(void mainImage(out vec4 c, in vec2 p) {
  float z = p.x * 0.0;
  c = (p.y < 1.0 && p.x > 4.0) ? vec4(z / z) : vec4(0.25);
})";
const char* kBroken = "void mainImage(out vec4 c, in vec2 p) { c = vec4(p.hxx, 1); }\n";

json entry(const std::string& name, const std::string& shader) {
  return {{"name", name},
          {"shader", shader},
          {"size", "16x8"},
          {"backend", "egl"},
          {"checks", {{{"metric", "max_abs"}, {"max", 0.0}}}}};
}

std::map<std::string, json> by_name(const json& report) {
  std::map<std::string, json> out;
  for (const json& c : report["cases"]) out[c["name"]] = c;
  return out;
}

TEST(GoldenCli, BadInputIsReportedAndTheRunContinues) {
  TempDir tmp;
  tmp.write("gradient.glsl", kGradient);
  tmp.write("nan.glsl", kNan);
  tmp.write("broken.glsl", kBroken);
  json cases = json::array({entry("ok", "gradient.glsl"), entry("missing", "gradient.glsl"),
                            entry("resized", "gradient.glsl"), entry("garbage", "gradient.glsl"),
                            entry("broken", "broken.glsl"), entry("nan", "nan.glsl"),
                            entry("typo", "gradient.glsl")});
  cases[5]["float"] = true;
  cases[6]["sizez"] = "1x1";
  const json manifest = {{"golden_dir", "golden"}, {"cases", cases}};
  tmp.write("a.golden.json", manifest.dump(2));
  tmp.write("z.golden.json", "{\"cases\": [");  // unusable: the other manifest still runs

  // Create the golden of "ok" (and only that one), then damage two others by hand.
  CommandResult update =
      run_toyrun("test a.golden.json --update --case ok/16x8/t0/egl", tmp.path());
  ASSERT_EQ(update.exit_code, 0) << update.err;
  ASSERT_TRUE(fs::exists(tmp.file("golden/ok/16x8/t0.png")));
  ASSERT_TRUE(fs::exists(tmp.file("golden/ok/16x8/t0.json")));
  ASSERT_FALSE(fs::exists(tmp.file("golden/missing/16x8/t0.png")));  // only --update writes
  fs::create_directories(tmp.file("golden/resized/16x8"));
  ASSERT_TRUE(
      write_image(tmp.file("golden/resized/16x8/t0.png"), Image::make(4, 4, PixelFormat::kRGBA8))
          .ok());
  tmp.write("golden/garbage/16x8/t0.png", "not a png");

  CommandResult r =
      run_toyrun("test . --json report.json --junit junit.xml --artifacts art", tmp.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;  // an unusable manifest outranks failed cases
  EXPECT_NE(r.err.find("z.golden.json"), std::string::npos) << r.err;
  const json report = json::parse(read_file(tmp.file("report.json")), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  auto cases_by_name = by_name(report);
  ASSERT_EQ(cases_by_name.size(), 7u) << report.dump(2);
  auto message = [&](const std::string& name) { return cases_by_name[name]["messages"].dump(); };

  EXPECT_EQ(cases_by_name["ok/16x8/t0/egl"]["result"], "pass");
  EXPECT_EQ(cases_by_name["missing/16x8/t0/egl"]["result"], "fail");
  EXPECT_NE(message("missing/16x8/t0/egl").find("--update --case missing/16x8/t0/egl"),
            std::string::npos)
      << message("missing/16x8/t0/egl");
  EXPECT_EQ(cases_by_name["resized/16x8/t0/egl"]["result"], "fail");
  EXPECT_NE(message("resized/16x8/t0/egl").find("is 4x4, the render 16x8"), std::string::npos);
  EXPECT_EQ(cases_by_name["garbage/16x8/t0/egl"]["result"], "fail");
  EXPECT_NE(message("garbage/16x8/t0/egl").find("unreadable golden"), std::string::npos);
  EXPECT_EQ(cases_by_name["broken/16x8/t0/egl"]["result"], "error");
  EXPECT_NE(message("broken/16x8/t0/egl").find("broken.glsl:1"), std::string::npos)
      << message("broken/16x8/t0/egl");
  EXPECT_EQ(cases_by_name["typo"]["result"], "error");
  EXPECT_NE(message("typo").find("case 'typo': field 'sizez'"), std::string::npos);
  // NaN: 12 pixels (fragCoord.x 4.5 .. 15.5) of the bottom row (y = 7 from the top), R, G and B
  // each (the Image pass forces alpha to 1): 36 values; the first at x = 4.
  EXPECT_EQ(cases_by_name["nan/16x8/t0/egl"]["result"], "fail");
  EXPECT_NE(message("nan/16x8/t0/egl").find("36 NaN"), std::string::npos)
      << message("nan/16x8/t0/egl");
  EXPECT_NE(message("nan/16x8/t0/egl").find("pixel (4, 7)"), std::string::npos)
      << message("nan/16x8/t0/egl");
  // A failed comparison leaves the actual image for inspection; the passing case leaves nothing.
  EXPECT_TRUE(fs::exists(tmp.file("art/missing/16x8/t0/egl/actual.png")));
  EXPECT_FALSE(fs::exists(tmp.file("art/ok")));
  const std::string xml = read_file(tmp.file("junit.xml"));
  EXPECT_NE(xml.find("failures=\"4\" errors=\"3\""), std::string::npos) << xml;

  // Without the broken manifest the exit code is 1 (checks failed).
  CommandResult only_a = run_toyrun("test a.golden.json -q", tmp.path());
  EXPECT_EQ(only_a.exit_code, 1) << only_a.err;
}

// A float golden with allow_non_finite holds the render's NaN and Inf; the next run of the same
// shader passes against it (it failed with max_abs inf and ssim 0), and compare of the file with
// itself says equal.
TEST(GoldenCli, AFloatGoldenWithNonFiniteValuesPassesTheNextRun) {
  TempDir tmp;
  tmp.write("nf.glsl", R"(void mainImage(out vec4 c, in vec2 p) {
  float z = p.x * 0.0;
  c = p.x < 4.0 ? vec4(z / z) : p.x < 8.0 ? vec4(1.0 / z) : p.x < 12.0 ? vec4(-1.0 / z)
                                                                        : vec4(0.25);
})");
  json c = entry("nf", "nf.glsl");
  c["float"] = true;
  c["allow_non_finite"] = true;
  c["checks"] = {{{"metric", "max_abs"}, {"max", 0.0}},
                 {{"metric", "ssim"}, {"min", 0.99}},
                 {{"metric", "fraction_over"}, {"max", 0.0}}};
  tmp.write("m.golden.json", json({{"golden_dir", "golden"}, {"cases", {c}}}).dump());
  CommandResult update = run_toyrun("test m.golden.json --update", tmp.path());
  ASSERT_EQ(update.exit_code, 0) << update.err;
  CommandResult again = run_toyrun("test m.golden.json --json r.json", tmp.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  const json report = json::parse(read_file(tmp.file("r.json")));
  EXPECT_EQ(report["cases"][0]["result"], "pass") << report.dump(2);
  EXPECT_EQ(report["cases"][0]["metrics"]["max_abs"], 0.0);
  EXPECT_EQ(report["cases"][0]["metrics"]["rmse"], 0.0);
  EXPECT_EQ(report["cases"][0]["metrics"]["ssim"], 1.0);
  CommandResult cmp = run_toyrun(
      "compare golden/nf/16x8/t0.exr golden/nf/16x8/t0.exr --json --flip --check 'max_abs<=0'",
      tmp.path());
  EXPECT_EQ(cmp.exit_code, 0) << cmp.err;
  const json out = json::parse(cmp.out, nullptr, false);
  ASSERT_FALSE(out.is_discarded()) << cmp.out;
  EXPECT_EQ(out["actual"]["nan"], 96);  // R, G and B of 4 columns x 8 rows (alpha is 1)
  EXPECT_EQ(out["metrics"]["max_abs"], 0.0);
  EXPECT_EQ(out["metrics"]["rmse"], 0.0);
  EXPECT_EQ(out["metrics"]["psnr"], "inf");
  EXPECT_EQ(out["metrics"]["ssim"], 1.0);
  EXPECT_EQ(out["metrics"]["fraction_over"], 0.0);
  EXPECT_EQ(out["metrics"]["flip"]["mean"], 0.0);
}

TEST(GoldenCli, FailingChecksWriteHeatmapAndGoldenArtifacts) {
  TempDir tmp;
  tmp.write("s.glsl", kGradient);
  json manifest = {{"golden_dir", "golden"}, {"cases", {entry("g", "s.glsl")}}};
  tmp.write("m.golden.json", manifest.dump());
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  // The shader changes its blue channel from 0.5 to 0.6: 128 -> 153 in 8 bits, max_abs
  // 25/255 = 0.09804 > 0.
  tmp.write("s.glsl",
            R"(void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.6, 1); })");
  CommandResult r = run_toyrun("test m.golden.json --artifacts art", tmp.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("max_abs 0.09804"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("> max 0"), std::string::npos) << r.err;
  for (const char* f : {"actual.png", "golden.png", "diff.png"}) {
    EXPECT_TRUE(fs::exists(tmp.file(std::string("art/g/16x8/t0/egl/") + f))) << f;
  }
  // The golden itself is untouched by a failing run.
  auto golden = read_image(tmp.file("golden/g/16x8/t0.png"));
  ASSERT_TRUE(golden.ok());
  EXPECT_EQ(golden->bytes[2], 128);  // 0.5 * 255 rounded
}

TEST(GoldenCli, CompareReportsMetricsAndChecks) {
  TempDir tmp;
  Image a = Image::make(4, 4, PixelFormat::kRGBA8), b = a;
  for (size_t i = 0; i < a.bytes.size(); ++i) a.bytes[i] = b.bytes[i] = (i % 4 == 3) ? 255 : 100;
  a.bytes[0] = 151;  // one red value 51 levels = 0.2 higher
  ASSERT_TRUE(write_image(tmp.file("a.png"), a).ok());
  ASSERT_TRUE(write_image(tmp.file("b.png"), b).ok());
  CommandResult r = run_toyrun("compare a.png b.png --json --check 'max_abs<=0.25'", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_NEAR(j["metrics"]["max_abs"].get<double>(), 0.2, 1e-6);
  EXPECT_NEAR(j["metrics"]["fraction_over"].get<double>(), 1.0 / 16, 1e-9);
  EXPECT_EQ(run_toyrun("compare a.png b.png --check 'max_abs<=0.1'", tmp.path()).exit_code, 1);
  EXPECT_EQ(run_toyrun("compare a.png b.png --check 'ssim<=0.1'", tmp.path()).exit_code, 2);
  EXPECT_EQ(run_toyrun("compare a.png missing.png", tmp.path()).exit_code, 3);
}

}  // namespace
}  // namespace toyrun::testing
