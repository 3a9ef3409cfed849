#include "toyrun/harness/batch.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

namespace toyrun::harness {
namespace {

TEST(BatchList, OneShaderPerLineCommentsAndBlanksSkipped) {
  auto l = parse_batch_list(
      "# scenes\n"
      "shaders/a.glsl\n"
      "\n"
      "   shaders/my scene.glsl  \r\n"
      "  # indented comment\n"
      "b.json",
      "list.txt");
  ASSERT_TRUE(l.ok()) << l.error().message;
  EXPECT_EQ(*l, (std::vector<std::string>{"shaders/a.glsl", "shaders/my scene.glsl", "b.json"}));
}

TEST(BatchList, AnEmptyListIsAUsageErrorNamingTheList) {
  auto l = parse_batch_list("# nothing\n\n", "list.txt");
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().kind, ErrorKind::kUsage);
  EXPECT_NE(l.error().message.find("list.txt"), std::string::npos);
}

TEST(BatchOutputs, PercentSIsTheStemOtherConversionsStay) {
  EXPECT_EQ(expand_output_name("out/%s.png", "shaders/sdf/twist.glsl"), "out/twist.png");
  EXPECT_EQ(expand_output_name("out/%s/f%04d.png", "a.json"), "out/a/f%04d.png");
  EXPECT_EQ(expand_output_name("%s-%s.png", "x.glsl"), "x-x.png");
  EXPECT_EQ(expand_output_name("100%%/%s.png", "x.glsl"), "100%%/x.png");
  // A '%' in the name is doubled: format_frame_path turns it back into one.
  EXPECT_EQ(expand_output_name("%s.png", "d/50%.glsl"), "50%%.png");
  auto f = format_frame_path(expand_output_name("%s.png", "d/50%.glsl"), 0);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(*f, "50%.png");
  EXPECT_TRUE(has_name_conversion("o/%s.png"));
  EXPECT_FALSE(has_name_conversion("o/%%s.png"));
  EXPECT_FALSE(has_name_conversion("o/f%04d.png"));
}

TEST(BatchOutputs, SeveralShadersNeedThePattern) {
  auto o = batch_outputs("out.png", {"a.glsl", "b.glsl"});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.error().kind, ErrorKind::kUsage);
  EXPECT_NE(o.error().message.find("RenderJob.output out.png"), std::string::npos) << o.error().message;
  auto one = batch_outputs("out.png", {"a.glsl"});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(*one, (std::vector<std::string>{"out.png"}));
}

TEST(BatchOutputs, SameNameFromTwoFoldersIsAnErrorNamingBoth) {
  auto o = batch_outputs("out/%s.png", {"a/scene.glsl", "c.glsl", "b/scene.glsl"});
  ASSERT_FALSE(o.ok());
  EXPECT_EQ(o.error().kind, ErrorKind::kUsage);
  EXPECT_NE(o.error().message.find("a/scene.glsl and b/scene.glsl would both write out/scene.png"),
            std::string::npos)
      << o.error().message;
  // Spelled differently, the same file.
  EXPECT_FALSE(batch_outputs("out/./%s.png", {"x/a.glsl", "a.json"}).ok());
  auto ok = batch_outputs("out/%s.png", {"a/one.glsl", "b/two.glsl"});
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(*ok, (std::vector<std::string>{"out/one.png", "out/two.png"}));
}

BatchResult sample_failed() {
  BatchResult r;
  r.shader = "bad.glsl";
  r.output = "out/bad.png";
  r.status = BatchStatus::kFailed;
  r.exit_code = 4;
  r.kind = "compile error";
  r.message = "bad.glsl: compile failed";
  Diagnostic d;
  d.file = "bad.glsl";
  d.line = 3;
  d.column = 7;
  d.message = "'hxx' : unknown swizzle";
  d.origin = "glslang";
  r.diagnostics.push_back(d);
  r.total_ms = 12.5;
  return r;
}

TEST(BatchResultWire, RoundTripsThroughOneLine) {
  BatchResult r = sample_failed();
  r.warnings.push_back({Severity::kWarning, "bad.glsl", 1, 2, "unused", "driver"});
  const std::string line = encode_result(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  auto back = decode_result(line);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->shader, r.shader);
  EXPECT_EQ(back->status, BatchStatus::kFailed);
  EXPECT_EQ(back->exit_code, 4);
  EXPECT_EQ(back->kind, "compile error");
  ASSERT_EQ(back->diagnostics.size(), 1u);
  EXPECT_EQ(back->diagnostics[0].format(), r.diagnostics[0].format());
  ASSERT_EQ(back->warnings.size(), 1u);
  EXPECT_EQ(back->warnings[0].severity, Severity::kWarning);
  EXPECT_DOUBLE_EQ(back->total_ms, 12.5);
  EXPECT_FALSE(decode_result("not json").ok());
  EXPECT_FALSE(decode_result("{\"status\": \"odd\"}").ok());
}

std::vector<BatchResult> sample_batch() {
  BatchResult good;
  good.shader = "a.glsl";
  good.output = "out/a.png";
  good.status = BatchStatus::kRendered;
  good.compile_ms = 3.25;
  good.first_draw_ms = 20.0;
  good.total_ms = 30.0;
  BatchResult hang;
  hang.shader = "hang.glsl";
  hang.output = "out/hang.png";
  hang.status = BatchStatus::kTimedOut;
  hang.exit_code = 6;
  hang.kind = "timeout";
  hang.message =
      "hang.glsl: the shader did not finish a frame within 1 s (stage: compile and "
      "first draw)";
  hang.stage = "compile and first draw";
  return {good, sample_failed(), hang};
}

TEST(BatchSummary, CountsAndExitCode) {
  auto results = sample_batch();
  BatchSummary s = summarize(results, 2, 1500);
  EXPECT_EQ(s.rendered, 1);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.timed_out, 1);
  EXPECT_EQ(s.crashed, 0);
  EXPECT_EQ(batch_exit_code(s), 7);
  EXPECT_EQ(batch_exit_code(summarize({results[0]}, 1, 10)), 0);
}

TEST(BatchSummary, TextHasOneLinePerShaderInOrderThenTotals) {
  auto results = sample_batch();
  std::string t = batch_summary_text(results, summarize(results, 2, 1500));
  EXPECT_NE(t.find("rendered  a.glsl -> out/a.png  compile 3.2 ms, first draw 20.0 ms, total "
                   "30.0 ms\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("failed    bad.glsl  (compile error, exit 4)\n    bad.glsl:3:7: error: 'hxx'"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("timed out hang.glsl  (timeout, exit 6)\n    hang.glsl: the shader did not"),
            std::string::npos)
      << t;
  EXPECT_LT(t.find("a.glsl"), t.find("bad.glsl"));
  EXPECT_LT(t.find("bad.glsl"), t.find("hang.glsl"));
  EXPECT_NE(t.find("3 shaders in 1.50 s (2 workers): 1 rendered, 1 failed, 1 timed out, 0 "
                   "crashed\n"),
            std::string::npos)
      << t;
}

TEST(BatchSummary, JsonReport) {
  auto results = sample_batch();
  auto j = nlohmann::json::parse(batch_report_json(results, summarize(results, 2, 1500)));
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_EQ(j["exit_code"], 7);
  EXPECT_EQ(j["counts"]["shaders"], 3);
  EXPECT_EQ(j["counts"]["rendered"], 1);
  EXPECT_EQ(j["counts"]["timed_out"], 1);
  EXPECT_EQ(j["workers"], 2);
  ASSERT_EQ(j["shaders"].size(), 3u);
  EXPECT_EQ(j["shaders"][0]["status"], "rendered");
  EXPECT_EQ(j["shaders"][0]["times_ms"]["first_draw"], 20.0);
  EXPECT_FALSE(j["shaders"][0].contains("error"));
  EXPECT_EQ(j["shaders"][1]["diagnostics"][0]["line"], 3);
  EXPECT_EQ(j["shaders"][2]["status"], "timed_out");
  EXPECT_EQ(j["shaders"][2]["stage"], "compile and first draw");
}

}  // namespace
}  // namespace toyrun::harness
