#include "toyrun/harness/review_page.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "toyrun/harness/golden.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("toyrun_review_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Image solid(int w, int h, uint8_t r) {
  Image im = Image::make(w, h, PixelFormat::kRGBA8);
  for (size_t i = 0; i < im.bytes.size(); i += 4) {
    im.bytes[i] = r;
    im.bytes[i + 1] = 20;
    im.bytes[i + 2] = 30;
    im.bytes[i + 3] = 255;
  }
  return im;
}

// A report as `toyrun test --json FILE` writes it (report_json with the file's path), with a
// passing case first and a failing one whose name and message need escaping.
std::string sample_report(const fs::path& dir) {
  const fs::path art = dir / "artifacts" / "b";
  fs::create_directories(art);
  EXPECT_TRUE(write_image((art / "actual.png").string(), solid(4, 3, 200)).ok());
  EXPECT_TRUE(write_image((art / "golden.png").string(), solid(4, 3, 190)).ok());
  EXPECT_TRUE(write_image((art / "diff.png").string(), solid(4, 3, 255)).ok());
  SuiteReport r;
  CaseReport pass;
  pass.name = "a/4x3/t0/egl";
  pass.manifest = "m.golden.json";
  pass.result = CaseResult::kPass;
  pass.time_ms = 12;
  pass.checks = {{{Metric::kRmse, CheckChannel::kAll, 0.01}, 0.001, true},
                 {{Metric::kSsim, CheckChannel::kAll, 0.9}, 0.95, true}};
  CaseReport fail;
  fail.name = "b<script>&'\"/4x3/t0/egl";
  fail.manifest = "m.golden.json";
  fail.result = CaseResult::kFail;
  fail.time_ms = 34;
  fail.checks = {{{Metric::kRmse, CheckChannel::kAll, 0.01}, 0.02, false}};
  fail.messages = {"rmse 0.02 > max 0.01 <b>"};
  for (const char* f : {"actual.png", "golden.png", "diff.png"}) {
    fail.artifacts.push_back((art / f).string());
  }
  r.cases = {pass, fail};
  return report_json(r, (dir / "report.json").string());
}

TEST(ReviewPage, ReportJsonHoldsRelativeArtifactsAndTheUpdateCommand) {
  const fs::path dir = fresh_dir("json");
  auto j = nlohmann::json::parse(sample_report(dir));
  const auto& fail = j["cases"][1];
  EXPECT_EQ(fail["artifacts_relative"]["actual"], "artifacts/b/actual.png");
  EXPECT_EQ(fail["artifacts_relative"]["diff"], "artifacts/b/diff.png");
  // The name holds < & ' and ": one word for a POSIX shell.
  EXPECT_EQ(fail["update_command"],
            "toyrun test m.golden.json --update --case 'b<script>&'\\''\"/4x3/t0/egl'");
  EXPECT_FALSE(j["cases"][0].contains("update_command"));
  EXPECT_FALSE(j["cases"][0].contains("artifacts_relative"));
  fs::remove_all(dir);
}

TEST(ReviewPage, ReadsTheReportFailuresFirst) {
  const fs::path dir = fresh_dir("read");
  auto page = review_from_report_json(sample_report(dir), (dir / "report.json").string());
  ASSERT_TRUE(page.ok()) << page.error().message;
  ASSERT_EQ(page->cases.size(), 2u);
  EXPECT_EQ(page->cases[1].headline, "rmse 0.02 > max 0.01 <b>");
  EXPECT_EQ(page->cases[1].checks.at(0).text, "rmse 0.02 > max 0.01");
  EXPECT_FALSE(page->cases[1].checks.at(0).ok);
  // A pass shows the check that used most of its tolerance (ssim: 0.5 of it, rmse 0.1).
  EXPECT_EQ(page->cases[0].headline, "ssim 0.95 >= min 0.9");
  EXPECT_EQ(page->cases[1].actual.path, (dir / "artifacts/b/actual.png").string());
  EXPECT_EQ(review_order(*page), (std::vector<size_t>{1, 0}));
  fs::remove_all(dir);
}

TEST(ReviewPage, WritesASelfContainedEscapedPage) {
  const fs::path dir = fresh_dir("write");
  auto page = review_from_report_json(sample_report(dir), (dir / "report.json").string());
  ASSERT_TRUE(page.ok());
  const fs::path out = dir / "html";
  auto written = write_review_page(*page, out.string());
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_EQ(written->cases, 2);
  EXPECT_EQ(written->images, 3);
  EXPECT_TRUE(written->warnings.empty());
  // The failure is case 0 of the page: its images were copied byte for byte.
  EXPECT_EQ(slurp(out / "img/0/actual.png"), slurp(dir / "artifacts/b/actual.png"));
  EXPECT_EQ(slurp(out / "img/0/diff.png"), slurp(dir / "artifacts/b/diff.png"));
  const std::string js = slurp(out / "img/0/pixels.js");
  EXPECT_NE(js.find("\"golden\":\"data:image/png;base64," +
                    base64_encode(slurp(dir / "artifacts/b/golden.png")) + "\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(out / "img/1"));  // the pass has no images
  EXPECT_FALSE(slurp(out / "review.js").empty());
  EXPECT_FALSE(slurp(out / "review.css").empty());
  const std::string html = slurp(out / "index.html");
  EXPECT_EQ(html.find("<script>&"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("data-name=\"b&lt;script&gt;&amp;&#39;&quot;/4x3/t0/egl\""),
            std::string::npos);
  EXPECT_NE(html.find("rmse 0.02 &gt; max 0.01 &lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("src=\"img/0/actual.png\""), std::string::npos);
  EXPECT_NE(html.find("data-b=\"img/0/golden.png\""), std::string::npos);
  // The failure's row comes before the pass's.
  EXPECT_LT(html.find("data-status=\"fail\""), html.find("data-status=\"pass\""));
  EXPECT_EQ(html.find("@ROWS@"), std::string::npos);
  EXPECT_EQ(html.find("@TITLE@"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReviewPage, AMissingImageIsAWarningOnThePage) {
  const fs::path dir = fresh_dir("missing");
  auto page = review_from_report_json(sample_report(dir), (dir / "report.json").string());
  ASSERT_TRUE(page.ok());
  fs::remove(dir / "artifacts/b/golden.png");
  auto written = write_review_page(*page, (dir / "html").string());
  ASSERT_TRUE(written.ok());
  ASSERT_EQ(written->warnings.size(), 1u);
  EXPECT_NE(written->warnings[0].find("golden.png"), std::string::npos) << written->warnings[0];
  const std::string html = slurp(dir / "html/index.html");
  EXPECT_NE(html.find("golden image not shown"), std::string::npos);
  EXPECT_EQ(html.find("data-b="), std::string::npos);  // no flip without a golden
  fs::remove_all(dir);
}

TEST(ReviewPage, EncodesFloatImagesAsPng) {
  const fs::path dir = fresh_dir("float");
  ReviewPage page;
  ReviewCase c;
  c.name = "f";
  c.result = "fail";
  Image f = Image::make(2, 1, PixelFormat::kRGBA32F);
  for (int i = 0; i < 8; ++i) f.floats()[i] = i < 4 ? 1.5f : 0.5f;  // 1.5 clamps to 255
  c.actual.pixels = f;
  c.golden.pixels = solid(2, 1, 7);
  page.cases = {c};
  auto written = write_review_page(page, (dir / "html").string());
  ASSERT_TRUE(written.ok()) << written.error().message;
  auto back = read_image((dir / "html/img/0/actual.png").string());
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->bytes[0], 255);
  EXPECT_EQ(back->bytes[4], 128);  // 0.5 rounds to 128
  fs::remove_all(dir);
}

TEST(ReviewPage, BadReportsNameTheFileAndField) {
  auto bad = review_from_report_json("{", "r.json");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message, "r.json: not valid JSON");
  auto no_cases = review_from_report_json("{\"x\": 1}", "r.json");
  ASSERT_FALSE(no_cases.ok());
  EXPECT_NE(no_cases.error().message.find("\"cases\""), std::string::npos);
  auto no_result = review_from_report_json("{\"cases\": [{\"name\": \"a\"}]}", "r.json");
  ASSERT_FALSE(no_result.ok());
  EXPECT_EQ(no_result.error().message, "r.json: cases[0].result: expected a string");
  EXPECT_EQ(no_result.error().kind, ErrorKind::kInput);
  // Fields of another type than toyrun test writes are errors naming the field (they were
  // shown as unknown before; the merge of the same reports refused them).
  auto field_error = [](const std::string& entry) {
    auto r = review_from_report_json(
        R"({"cases": [{"name": "a", "result": "fail", )" + entry + "}]}", "r.json");
    return r.ok() ? std::string("read") : r.error().message;
  };
  EXPECT_EQ(field_error(R"("time_ms": "x")"),
            "r.json: cases[0]: \"time_ms\" is a string, not a number");
  EXPECT_EQ(field_error(R"("messages": [1])"),
            "r.json: cases[0]: \"messages\"[0] is 1, not a string");
  EXPECT_EQ(field_error(R"("checks": [{"metric": 3}])"),
            "r.json: cases[0]: \"checks\"[0]: \"metric\" is 3, not a string");
  EXPECT_EQ(field_error(R"("artifacts": [2])"),
            "r.json: cases[0]: \"artifacts\"[0] is 2, not a string");
  EXPECT_EQ(field_error(R"("artifacts_relative": {"actual": 5})"),
            "r.json: cases[0]: \"artifacts_relative\"[\"actual\"] is 5, not a string");
  EXPECT_EQ(field_error(R"("manifest": 7)"), "r.json: cases[0]: \"manifest\" is 7, not a string");
  auto top = review_from_report_json(R"({"cases": [], "summary": {"wall_ms": [1]}})", "r.json");
  ASSERT_FALSE(top.ok());
  EXPECT_EQ(top.error().message, "r.json: \"summary\": \"wall_ms\" is an array, not a number");
  EXPECT_EQ(top.error().kind, ErrorKind::kInput);
  // A figure the run could not compute is null (NaN) and shows as unknown.
  auto odd = review_from_report_json(
      R"({"cases": [{"name": "a", "result": "fail",
          "checks": [{"metric": "rmse", "ok": false, "value": null, "max": 0.01}]}]})",
      "r.json");
  ASSERT_TRUE(odd.ok()) << odd.error().message;
  EXPECT_EQ(odd->cases[0].checks.at(0).text, "rmse ? > max 0.01");
  EXPECT_FALSE(odd->cases[0].checks.at(0).ok);
}

TEST(ReviewPage, Base64) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\x10", 3)), "/wAQ");
}

}  // namespace
}  // namespace toyrun
