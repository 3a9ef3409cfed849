#include "toyrun/compile_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "toyrun/prelude.hpp"
#include "toyrun/source.hpp"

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

// ---- the estimator: NIR's unrolling rules, on source ----------------------------------------
CompileWeight weigh(const std::string& code) { return estimate_compile_weight(code); }

// A loop body heavy enough that NIR's size rule (cost x trips <= 32 x 26) keeps the loop unless
// it is forced.
const char* kHeavyBody =
    "    vec3 q = p - c[i];\n"
    "    d = min(d, length(q) - 0.3 + 0.1 * sin(q.x * 3.0) * cos(q.y * 5.0) * sin(q.z * 7.0)\n"
    "                + 0.05 * exp(-dot(q, q)) + pow(abs(q.x), 1.5));\n";

std::string sdf_shader(const std::string& array_decl, const std::string& fill, int trips) {
  return array_decl + "\nfloat map(vec3 p) {\n  float d = 1e9;\n  for (int i = 0; i < " +
         std::to_string(trips) + "; i++) {\n" + kHeavyBody +
         "  }\n  return d;\n}\n"
         "void mainImage(out vec4 o, in vec2 f) {\n" +
         fill + "  o = vec4(map(vec3(f, 1.0)));\n}\n";
}

TEST(Estimator, ForcesALoopOverARunTimeArrayOfTheSameSize) {
  CompileWeight w = weigh(sdf_shader("vec3 c[16];", "  c[3] = vec3(iTime);\n", 16));
  EXPECT_EQ(w.loops_kept, 0);
  EXPECT_EQ(w.loops_forced, 1);
  EXPECT_EQ(w.loops_unrolled, 1);
  CompileWeight kept = weigh(sdf_shader("vec3 c[17];", "  c[3] = vec3(iTime);\n", 16));
  EXPECT_EQ(kept.loops_forced, 0) << "array size != trip count: not forced";
  EXPECT_EQ(kept.loops_kept, 1);
  EXPECT_GT(w.largest_block, 10 * kept.largest_block);
  // a loop that fills the array with its counter is forced too (stores count like loads)
  CompileWeight fill = weigh(sdf_shader(
      "vec3 c[16];", "  for (int i = 0; i < 16; i++) c[i] = vec3(sin(iTime + float(i)));\n", 16));
  EXPECT_EQ(fill.loops_forced, 2);
}

TEST(Estimator, ConstAndNeverWrittenArraysDoNotForceUnrolling) {
  // Mesa turns them into uniforms: loads, not temporaries
  CompileWeight c = weigh(sdf_shader("const vec3 c[16] = vec3[16](vec3(0.0));", "", 16));
  EXPECT_EQ(c.loops_forced, 0);
  EXPECT_EQ(c.loops_kept, 1);
  CompileWeight unwritten = weigh(sdf_shader("vec3 c[16];", "", 16));
  EXPECT_EQ(unwritten.loops_forced, 0);
  EXPECT_EQ(unwritten.loops_kept, 1);
}

TEST(Estimator, NonConstantBoundsBreaksAndLongLoopsStayLoops) {
  auto loop = [](const std::string& header, const std::string& extra) {
    return "vec3 c[16];\nvoid mainImage(out vec4 o, in vec2 f) {\n"
           "  c[5] = vec3(f, 1.0);\n"
           "  vec3 p = vec3(f, 0.0); float d = 1e9;\n  for (" +
           header + ") {\n" + kHeavyBody + extra + "  }\n  o = vec4(d);\n}\n";
  };
  EXPECT_EQ(weigh(loop("int i = 0; i < 16; i++", "")).loops_forced, 1);
  EXPECT_EQ(weigh(loop("int i = min(iFrame, 0); i < 16; i++", "")).loops_forced, 0);
  EXPECT_EQ(weigh(loop("int i = 0; i < 16 + int(iTime); i++", "")).loops_forced, 0);
  EXPECT_EQ(weigh(loop("int i = 0; i < 16; i++", "    if (d < 0.001) break;\n")).loops_forced,
            0);
  EXPECT_EQ(weigh(loop("int i = 0; i < 16 && d > 0.0; i++", "")).loops_forced, 0);
  // 64 iterations: beyond llvmpipe's max_unroll_iterations, whatever the array
  CompileWeight long_loop = weigh(
      "vec3 c[64];\nvoid mainImage(out vec4 o, in vec2 f) {\n"
      "  for (int i = 0; i < 64; i++) c[i] = vec3(float(i) * f.x);\n"
      "  vec3 p = vec3(f, 0.0); float d = 1e9;\n"
      "  for (int i = 0; i < 64; i++) {\n" +
      std::string(kHeavyBody) + "  }\n  o = vec4(d);\n}\n");
  EXPECT_EQ(long_loop.loops_unrolled, 0);
  EXPECT_EQ(long_loop.loops_kept, 2);
}

TEST(Estimator, TripCountsOfOtherLoopForms) {
  auto trips_of = [](const std::string& header) {
    // a tiny body: unrolled by size whenever the trip count is known and <= 32
    CompileWeight w = weigh("void mainImage(out vec4 o, in vec2 f) {\n  float s = 0.0;\n  for (" +
                            header + ") s += f.x;\n  o = vec4(s);\n}\n");
    return w;
  };
  EXPECT_EQ(trips_of("int i = 0; i <= 7; i++").loops_unrolled, 1);
  EXPECT_EQ(trips_of("int i = 10; i > 0; i--").loops_unrolled, 1);
  EXPECT_EQ(trips_of("int i = 0; i < 64; i += 4").loops_unrolled, 1);  // 16 trips
  EXPECT_EQ(trips_of("int i = -1; i <= 1; ++i").loops_unrolled, 1);
  EXPECT_EQ(trips_of("int i = 0; i < 40; i++").loops_kept, 1);
  // code size scales with the trip count
  double eight = trips_of("int i = 0; i < 8; i++").code_ops;
  double sixteen = trips_of("int i = 0; i < 16; i++").code_ops;
  EXPECT_NEAR(sixteen / eight, 2.0, 0.25);
}

TEST(Estimator, NestedForcedLoopsMultiplyAndAnInnerKeptLoopKeepsTheOuter) {
  std::string nested =
      "float w[8];\n"
      "float pattern(vec2 p) { return sin(p.x * 3.0) * cos(p.y * 2.0) + exp(-dot(p, p)); }\n"
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  for (int i = 0; i < 8; i++) w[i] = exp(-float(i) * iTime);\n"
      "  float s = 0.0;\n"
      "  for (int j = 0; j < 8; j++)\n"
      "    for (int i = 0; i < 8; i++)\n"
      "      s += w[i] * w[j] * pattern(f + vec2(i, j));\n"
      "  o = vec4(s);\n}\n";
  CompileWeight w = weigh(nested);
  EXPECT_EQ(w.loops_kept, 0);
  EXPECT_GE(w.loops_forced, 2);  // the inner loop counts once per outer iteration: 1 + 8
  CompileWeight one = weigh(
      "float w[8];\n"
      "float pattern(vec2 p) { return sin(p.x * 3.0) * cos(p.y * 2.0) + exp(-dot(p, p)); }\n"
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  for (int i = 0; i < 8; i++) w[i] = exp(-float(i) * iTime);\n"
      "  float s = 0.0;\n"
      "  for (int i = 0; i < 8; i++) s += w[i] * pattern(f + vec2(i, 0));\n"
      "  o = vec4(s);\n}\n");
  EXPECT_GT(w.largest_block, 6.0 * one.largest_block);

  // the inner loop has a break: it stays a loop, and so does the outer one
  std::string blocked =
      "float w[8];\n"
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  for (int i = 0; i < 8; i++) w[i] = exp(-float(i) * iTime);\n"
      "  float s = 0.0;\n"
      "  for (int j = 0; j < 8; j++) {\n"
      "    for (int k = 0; k < 100; k++) { s += w[j] * sin(s); if (s > 1.0) break; }\n"
      "  }\n"
      "  o = vec4(s);\n}\n";
  CompileWeight b = weigh(blocked);
  EXPECT_EQ(b.loops_kept, 2);
}

TEST(Estimator, InlinesEveryCallAndCountsEverySwitchCase) {
  std::string calls =
      "float f1(vec2 p) { return sin(p.x) * cos(p.y); }\n"
      "void mainImage(out vec4 o, in vec2 f) { o = vec4(f1(f) + f1(f.yx) + f1(f * 2.0)); }\n";
  std::string one =
      "float f1(vec2 p) { return sin(p.x) * cos(p.y); }\n"
      "void mainImage(out vec4 o, in vec2 f) { o = vec4(f1(f)); }\n";
  EXPECT_GT(weigh(calls).code_ops, 2.5 * weigh(one).code_ops);
  EXPECT_EQ(weigh(calls).functions, 2);

  std::string sw =
      "float g(int c, vec2 p) {\n  float d = 1.0;\n  switch (c) {\n"
      "    case 0: d = length(p); break;\n    case 1: d = sin(p.x); break;\n"
      "    case 2: d = exp(p.y) * cos(p.x); break;\n    default: d = 0.0;\n  }\n  return d;\n}\n"
      "void mainImage(out vec4 o, in vec2 f) { o = vec4(g(int(f.x), f)); }\n";
  CompileWeight w = weigh(sw);
  EXPECT_GT(w.code_ops, 3 + 8 + 6 + 8);  // every case's body
  EXPECT_EQ(w.loops_kept, 0) << "a break in a switch does not make a loop";
}

TEST(Estimator, ArrayParametersAndIqsPolygonLoop) {
  std::string poly =
      "float sdPolygon(vec2 p, vec2 q[12]) {\n"
      "  float d = dot(p - q[0], p - q[0]); float s = 1.0;\n"
      "  for (int i = 0, j = 12 - 1; i < 12; j = i, i++) {\n"
      "    vec2 e = q[j] - q[i]; vec2 w = p - q[i];\n"
      "    vec2 b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);\n"
      "    d = min(d, dot(b, b));\n"
      "    bvec3 c = bvec3(p.y >= q[i].y, p.y < q[j].y, e.x * w.y > e.y * w.x);\n"
      "    if (all(c) || all(not(c))) s *= -1.0;\n"
      "  }\n  return s * sqrt(d);\n}\n"
      "void mainImage(out vec4 o, in vec2 f) {\n  vec2 v[12];\n"
      "  for (int i = 0; i < 12; i++) v[i] = vec2(cos(float(i) + iTime), sin(float(i)));\n"
      "  o = vec4(sdPolygon(f, v));\n}\n";
  CompileWeight w = weigh(poly);
  EXPECT_EQ(w.loops_forced, 2);  // the fill loop and the edge loop (over the parameter q)
  EXPECT_EQ(w.loops_kept, 0);
}

TEST(Estimator, AKeptLoopSplitsTheLargestBlock) {
  std::string code =
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  float a = sin(f.x) * cos(f.y) * exp(f.x) * pow(f.y, 2.0);\n"
      "  for (int i = 0; i < int(iTime); i++) a += sin(a) * cos(a);\n"
      "  float b = sin(a) * cos(a) * exp(a) * pow(a, 2.0);\n"
      "  o = vec4(a + b);\n}\n";
  CompileWeight w = weigh(code);
  EXPECT_EQ(w.loops_kept, 1);
  EXPECT_LT(w.largest_block, 0.7 * w.code_ops);
}

// The shaders of this repository: the heavy ones weigh far more than the course scenes.
CompileWeight weigh_file(const std::string& path, const std::vector<Define>& defines = {}) {
  auto src = load_source(path);
  EXPECT_TRUE(src) << path;
  if (!src) return {};
  PreludeOptions opt;
  opt.defines = defines;
  WrappedSource wrapped = wrap_source(*src, nullptr, opt);
  auto pre = preprocess_for_estimate(wrapped.text);
  EXPECT_TRUE(pre) << path << ": " << (pre ? "" : pre.error().message);
  return pre ? estimate_compile_weight(*pre) : CompileWeight{};
}

const std::string kShaders = std::string(TOYRUN_TEST_DATA_DIR) + "/../../shaders/";

TEST(Estimator, RepositoryShadersHeavyAgainstCourseScenes) {
  double course_max = 0;
  for (const char* s : {"raymarch", "hard_shadow", "soft_shadow", "envmap"}) {
    CompileWeight w = weigh_file(kShaders + s + ".glsl");
    EXPECT_EQ(w.loops_forced, 0) << s;
    course_max = std::max(course_max, w.largest_block);
    std::printf("%-28s code %8.0f ops, block %8.0f, unrolled %3d (forced %3d), kept %2d\n", s,
                w.code_ops, w.largest_block, w.loops_unrolled, w.loops_forced, w.loops_kept);
  }
  for (const char* s : {"stratified_volume", "gaussian_fbm", "hud_glyphs", "polygon_table"}) {
    CompileWeight w = weigh_file(kShaders + "heavy/" + s + ".glsl");
    std::printf("%-28s code %8.0f ops, block %8.0f, unrolled %3d (forced %3d), kept %2d\n", s,
                w.code_ops, w.largest_block, w.loops_unrolled, w.loops_forced, w.loops_kept);
    EXPECT_GT(w.loops_forced, 0) << s;
    EXPECT_GT(w.largest_block, 20 * course_max) << s;
    CompilePrediction p = predict_compile(w);
    EXPECT_GT(p.full_s, 5.0) << s;
    EXPECT_LT(p.fast_s, p.full_s) << s;
    EXPECT_LT(p.nounroll_s, 1.0) << s;  // measured: 0.26-0.53 s user
  }
  // Defeating the unrolling from the source (a non-constant loop start) makes it light again.
  CompileWeight z = weigh_file(kShaders + "heavy/stratified_volume.glsl",
                               {Define{"ZERO", "min(iFrame, 0)"}});
  EXPECT_EQ(z.loops_unrolled, 0);
  EXPECT_LT(predict_compile(z).full_s, 1.0);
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

TEST(DefeatUnrolling, TheEstimatorSeesNoTripCountAfterwards) {
  std::string code =
      "float w[8];\n"
      "void mainImage(out vec4 o, in vec2 f) {\n"
      "  for (int i = 0; i < 8; i++) w[i] = exp(-float(i) * iTime);\n"
      "  float s = 0.0;\n"
      "  for (int j = 0; j < 8; j++)\n"
      "    for (int i = 0; i < 8; i++) s += w[i] * w[j] * sin(f.x * float(i));\n"
      "  o = vec4(s);\n}\n";
  EXPECT_EQ(weigh(code).loops_kept, 0);
  CompileWeight after = weigh(defeat_unrolling(code).code);
  EXPECT_EQ(after.loops_unrolled, 0);
  EXPECT_EQ(after.loops_kept, 3);
}

// ---- the decision ---------------------------------------------------------------------------
// About what the estimator says of stratified_volume.glsl (measured: 30 s full, 5.5 s nopt,
// 0.4 s rewritten; 0.21 s a frame at 400x225).
CompileWeight heavy_weight() {
  CompileWeight w;
  w.code_ops = 76000;
  w.largest_block = 76000;
  w.rolled_block = 400;
  w.executed_ops = 76000;
  return w;
}

CompileWeight light_weight() {  // a course scene
  CompileWeight w;
  w.code_ops = 430;
  w.largest_block = 270;
  w.rolled_block = 270;
  w.executed_ops = 8000;
  return w;
}

TEST(Decision, PredictionsAreOrdered) {
  CompilePrediction p = predict_compile(heavy_weight());
  EXPECT_GT(p.full_s, 10.0);
  EXPECT_LT(p.fast_s, p.full_s / 2);
  EXPECT_LT(p.nounroll_s, 0.5);
  EXPECT_GT(p.frame_full_s, 0.2);
  CompilePrediction l = predict_compile(light_weight());
  EXPECT_LT(l.full_s, 0.2);
  EXPECT_NEAR(l.frame_full_s, 0.086, 0.05);  // course scenes: 31-45 ms
}

TEST(Decision, TheUsersGallivmPerfAndOptFlagWin) {
  Workload one;
  auto d = decide_compile_policy(OptRequest::kAuto, one, heavy_weight(), "nopt,brilinear");
  EXPECT_EQ(d.mode, (CompileMode{LlvmOpt::kFast, false}));
  EXPECT_NE(d.reason.find("set by the user"), std::string::npos);
  EXPECT_EQ(decide_compile_policy(OptRequest::kFast, one, heavy_weight(), "brilinear").mode,
            CompileMode{});
  EXPECT_EQ(decide_compile_policy(OptRequest::kFull, one, heavy_weight()).mode, CompileMode{});
  EXPECT_EQ(decide_compile_policy(OptRequest::kFast, one, light_weight()).mode.llvm,
            LlvmOpt::kFast);
  EXPECT_TRUE(decide_compile_policy(OptRequest::kNoUnroll, one, light_weight()).mode.no_unroll);
  EXPECT_EQ(to_string(CompileMode{LlvmOpt::kFast, true}), "nounroll+fast");
}

TEST(Decision, AutoRewritesAHeavyShaderForAFewFrames) {
  Workload w;
  w.frames = 1;
  auto d = decide_compile_policy(OptRequest::kAuto, w, heavy_weight());
  EXPECT_EQ(d.mode, (CompileMode{LlvmOpt::kFull, true})) << d.reason;
  EXPECT_FALSE(d.precompile_full_in_child);
  EXPECT_GT(d.break_even_frames, 5);
  EXPECT_LT(d.break_even_frames, 100);
  // ... never a light one, whatever the frame count
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, w, light_weight()).mode, CompileMode{});
  // ... and nothing when the shader is not known yet
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, w, std::nullopt).mode, CompileMode{});
}

TEST(Decision, BreakEvenFollowsTheFrameTime) {
  Workload w;
  w.frame_s = 2.0;
  auto slow = decide_compile_policy(OptRequest::kAuto, w, heavy_weight());
  w.frame_s = 0.02;
  auto quick = decide_compile_policy(OptRequest::kAuto, w, heavy_weight());
  EXPECT_LT(slow.break_even_frames, quick.break_even_frames);
  CompileCostModel m;
  double expected = (slow.predicted.full_s - slow.predicted.nounroll_s) /
                    (2.0 * (m.nounroll_frame_factor - 1.0));
  EXPECT_NEAR(slow.break_even_frames, expected, 1e-9);
  w.frame_s = 2.0;
  w.frames = static_cast<long>(slow.break_even_frames) + 1;
  EXPECT_FALSE(decide_compile_policy(OptRequest::kAuto, w, heavy_weight()).mode.no_unroll);
  w.frames = static_cast<long>(slow.break_even_frames);
  EXPECT_TRUE(decide_compile_policy(OptRequest::kAuto, w, heavy_weight()).mode.no_unroll);
  // the pixel count scales the predicted frame, hence the break-even
  Workload small, big;
  small.pixels = 400 * 225;
  big.pixels = 1920 * 1080;
  EXPECT_GT(decide_compile_policy(OptRequest::kAuto, small, heavy_weight()).break_even_frames,
            decide_compile_policy(OptRequest::kAuto, big, heavy_weight()).break_even_frames);
}

TEST(Decision, LongRunsBenchTestsAndView) {
  Workload long_run;
  long_run.frames = 10000;
  auto d = decide_compile_policy(OptRequest::kAuto, long_run, heavy_weight());
  EXPECT_EQ(d.mode, CompileMode{});
  EXPECT_FALSE(d.precompile_full_in_child);
  long_run.can_switch = true;  // a render sequence can continue in a new process
  d = decide_compile_policy(OptRequest::kAuto, long_run, heavy_weight());
  EXPECT_TRUE(d.mode.no_unroll);
  EXPECT_TRUE(d.precompile_full_in_child);

  Workload bench;
  bench.command = Command::kBench;
  bench.frames = 3;
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, bench, heavy_weight()).mode, CompileMode{});

  Workload test;
  test.command = Command::kTest;
  test.exact_pixels = true;
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, test, heavy_weight()).mode,
            (CompileMode{LlvmOpt::kFast, false}));
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, test, light_weight()).mode, CompileMode{});

  Workload view;
  view.command = Command::kView;
  view.frames = kUnboundedFrames;
  d = decide_compile_policy(OptRequest::kAuto, view, heavy_weight());
  EXPECT_TRUE(d.mode.no_unroll);
  EXPECT_TRUE(d.precompile_full_in_child);
  EXPECT_EQ(decide_compile_policy(OptRequest::kAuto, view, light_weight()).mode, CompileMode{});
}

TEST(GallivmPerf, TheUsersValueIsKeptOtherwiseNoptForFast) {
  EXPECT_EQ(gallivm_perf_value("", false, LlvmOpt::kFast), "nopt");
  EXPECT_EQ(gallivm_perf_value("", false, LlvmOpt::kFull), "");
  EXPECT_EQ(gallivm_perf_value("brilinear", true, LlvmOpt::kFast), "brilinear");
  EXPECT_EQ(gallivm_perf_value("", true, LlvmOpt::kFast), "");
}

}  // namespace
}  // namespace toyrun
