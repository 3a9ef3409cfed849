#include "toyrun/compile_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace toyrun {
namespace {

// ---- --opt ---------------------------------------------------------------------------------
TEST(OptRequest, ParsesTheThreeModes) {
  EXPECT_EQ(*parse_opt_request("auto"), OptRequest::kAuto);
  EXPECT_EQ(*parse_opt_request("full"), OptRequest::kFull);
  EXPECT_EQ(*parse_opt_request("fast"), OptRequest::kFast);
  EXPECT_EQ(*parse_opt_request("nounroll"), OptRequest::kNoUnroll);
  auto bad = parse_opt_request("nopt");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().kind, ErrorKind::kUsage);
  EXPECT_STREQ(to_string(OptRequest::kFast), "fast");
  EXPECT_STREQ(to_string(LlvmOpt::kFull), "full");
}

// ---- source-level unroll defeat ------------------------------------------------------------
TEST(DefeatUnrolling, RewritesLoopStartsAndKeepsLines) {
  std::string code =
      "#define N 16\n"
      "float f(vec2 p) {\n"
      "  float s = 0.0;\n"
      "  for (int i = 0; i < N; i++) s += p.x;\n"
      "  for(float t = 0.5 * p.y, u = 1.0; t < 4.0; t += 1.0) s += t;\n"
      "  for (uint k = 2u; k < 8u; ++k) s += float(k);\n"
      "  for (int j = min(iFrame, 0); j < 4; j++) s -= 1.0;\n"
      "  for (i = 0; i < 3; i++) s *= 2.0;  // no declaration: left alone\n"
      "  // for (int i = 0; i < 3; i++) in a comment\n"
      "  return s;\n"
      "}\n";
  UnrollDefeat d = defeat_unrolling(code);
  EXPECT_EQ(d.loops, 4);
  EXPECT_NE(d.code.find("for (int i = (0) + toyrun_Zero; i < N; i++)"), std::string::npos)
      << d.code;
  EXPECT_NE(d.code.find("for(float t = (0.5 * p.y) + float(toyrun_Zero), u = 1.0;"),
            std::string::npos)
      << d.code;
  EXPECT_NE(d.code.find("for (uint k = (2u) + uint(toyrun_Zero);"), std::string::npos);
  EXPECT_NE(d.code.find("for (int j = (min(iFrame, 0)) + toyrun_Zero;"), std::string::npos);
  EXPECT_NE(d.code.find("for (i = 0; i < 3; i++)"), std::string::npos);
  EXPECT_NE(d.code.find("// for (int i = 0; i < 3; i++) in a comment"), std::string::npos);
  EXPECT_EQ(std::count(d.code.begin(), d.code.end(), '\n'),
            std::count(code.begin(), code.end(), '\n'));
}

TEST(DefeatUnrolling, LeavesDirectivesAndIdentifiersAlone) {
  std::string code =
      "#define LOOP(n) for (int i = 0; i < n; i++)\n"
      "float format = 1.0; int fori = 2;\n"
      "void g() { for /* c */ ( /* d */ const int i = 1; i < 2; i++) {} }\n";
  UnrollDefeat d = defeat_unrolling(code);
  EXPECT_EQ(d.loops, 1);
  EXPECT_NE(d.code.find("#define LOOP(n) for (int i = 0; i < n; i++)\n"), std::string::npos);
  EXPECT_NE(d.code.find("float format = 1.0; int fori = 2;"), std::string::npos);
  EXPECT_NE(d.code.find("const int i = (1) + toyrun_Zero;"), std::string::npos) << d.code;
}

TEST(DefeatUnrolling, NestedLoopsAreEachRewrittenOnce) {
  std::string code =
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  float s = 0.0;\n"
      "  for (int j = 0; j < 8; j++)\n"
      "    for (int i = 0; i < 8; i++) s += sin(f.x * float(i + j));\n"
      "  o = vec4(s);\n}\n";
  UnrollDefeat d = defeat_unrolling(code);
  EXPECT_EQ(d.loops, 2);
  EXPECT_NE(d.code.find("for (int j = (0) + toyrun_Zero; j < 8; j++)"), std::string::npos);
  EXPECT_NE(d.code.find("for (int i = (0) + toyrun_Zero; i < 8; i++)"), std::string::npos);
}

// The loops the rewrite finds are glsl_scan's tokens: a continued directive, a comment
// inside the initialiser, a loop in an #if 0 branch and one written across lines.
TEST(DefeatUnrolling, ReadsGlslScansTokens) {
  std::string code =
      "#define BODY(n) \\\n  for (int i = 0; i < n; i++)\n"
      "void g() {\n"
      "  for (int a = 1 /* one */; a < 2; a++) {}\n"
      "#if 0\n"
      "  for (float b = 0.0; b < 1.0; b += 0.5) {}\n"
      "#endif\n"
      "  for\n  (\n  int c\n  =\n  0x1Fu\n  ; c < 40; c++) {}\n"
      "  for (int d == 0;;) {}\n"
      "  for (int e = f(1, 2)) {}\n"
      "}\n";
  UnrollDefeat d = defeat_unrolling(code);
  EXPECT_EQ(d.loops, 3) << d.code;
  EXPECT_NE(d.code.find("#define BODY(n) \\\n  for (int i = 0; i < n; i++)\n"), std::string::npos)
      << d.code;
  EXPECT_NE(d.code.find("for (int a = (1 /* one */) + toyrun_Zero; a < 2;"), std::string::npos)
      << d.code;
  EXPECT_NE(d.code.find("for (float b = (0.0) + float(toyrun_Zero); b < 1.0;"), std::string::npos)
      << d.code;
  EXPECT_NE(d.code.find("  =\n  (0x1Fu) + toyrun_Zero\n  ; c < 40;"), std::string::npos) << d.code;
  EXPECT_NE(d.code.find("for (int d == 0;;)"), std::string::npos);
  EXPECT_NE(d.code.find("for (int e = f(1, 2))"), std::string::npos);
  EXPECT_EQ(std::count(d.code.begin(), d.code.end(), '\n'),
            std::count(code.begin(), code.end(), '\n'));
}

// ---- the decision ---------------------------------------------------------------------------
Workload frames(long n) {
  Workload w;
  w.frames = n;
  return w;
}

TEST(Decision, TheUsersGallivmPerfAndOptFlagWin) {
  auto d = decide_compile_policy(OptRequest::kAuto, frames(1), "nopt,brilinear");
  EXPECT_EQ(d.mode, (CompileMode{LlvmOpt::kFast, false}));
  EXPECT_FALSE(d.probe_full);
  EXPECT_NE(d.reason.find("set by the user"), std::string::npos);
  d = decide_compile_policy(OptRequest::kAuto, frames(kUnboundedFrames), "brilinear");
  EXPECT_EQ(d.mode, CompileMode{});
  EXPECT_FALSE(d.probe_full) << "the user's level is not probed";
  EXPECT_EQ(decide_compile_policy(OptRequest::kFast, frames(1), "brilinear").mode, CompileMode{});
  EXPECT_EQ(decide_compile_policy(OptRequest::kFull, frames(1)).mode, CompileMode{});
  EXPECT_EQ(decide_compile_policy(OptRequest::kFast, frames(1000)).mode.llvm, LlvmOpt::kFast);
  EXPECT_TRUE(decide_compile_policy(OptRequest::kNoUnroll, frames(1)).mode.no_unroll);
  EXPECT_FALSE(decide_compile_policy(OptRequest::kFull, frames(1000)).probe_full)
      << "--opt full waits for the optimised compile, as asked";
  EXPECT_EQ(to_string(CompileMode{LlvmOpt::kFast, true}), "nounroll+fast");
}

TEST(Decision, AutoIsNoptBelowTheBreakEvenAndProbesFullFromIt) {
  CompileDecision one = decide_compile_policy(OptRequest::kAuto, frames(1));
  EXPECT_EQ(one.mode, (CompileMode{LlvmOpt::kFast, false}));
  EXPECT_FALSE(one.probe_full);
  EXPECT_EQ(one.reason, "auto: 1 frame, fewer than the 60 from which full optimisation pays: nopt");
  CompileDecision below = decide_compile_policy(OptRequest::kAuto, frames(kFullOptFromFrames - 1));
  EXPECT_EQ(below.mode.llvm, LlvmOpt::kFast);
  EXPECT_FALSE(below.probe_full);
  CompileDecision from = decide_compile_policy(OptRequest::kAuto, frames(kFullOptFromFrames));
  EXPECT_TRUE(from.probe_full);
  EXPECT_FALSE(from.mode.no_unroll) << "auto never rewrites loops";
  EXPECT_EQ(from.reason, "auto: 60 frames, full optimisation if it compiles within the budget");
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, frames(kUnboundedFrames)).reason,
            "auto: an open-ended run, full optimisation if it compiles within the budget");
}

TEST(GallivmPerf, TheUsersValueIsKeptOtherwiseNoptForFast) {
  EXPECT_EQ(gallivm_perf_value("", false, LlvmOpt::kFast), "nopt");
  EXPECT_EQ(gallivm_perf_value("", false, LlvmOpt::kFull), "");
  EXPECT_EQ(gallivm_perf_value("brilinear", true, LlvmOpt::kFast), "brilinear");
  EXPECT_EQ(gallivm_perf_value("", true, LlvmOpt::kFast), "");
}

}  // namespace
}  // namespace toyrun
