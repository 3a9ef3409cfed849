// plan_compile: the --opt plumbing of bench, test and view (GL-free: it runs before any context).
#include "toyrun/render_job.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace toyrun {
namespace {

const std::string kShaders = std::string(TOYRUN_TEST_DATA_DIR) + "/../../shaders/";

// As written: the WebGL2 index clamps alone stop NIR's forced unrolling of this shader.
Scene heavy_scene() {
  SceneOptions o;
  o.webgl.zero_init = o.webgl.clamp_indices = o.webgl.implicit_return = false;
  auto s = load_scene(kShaders + "heavy/stratified_volume.glsl", o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  return s.ok() ? std::move(s).value() : Scene{};
}

Scene light_scene() {
  auto s = load_scene(kShaders + "soft_shadow.glsl");
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().format());
  return s.ok() ? std::move(s).value() : Scene{};
}

// GALLIVM_PERF is process state: each test starts without it and leaves none behind.
class PlanCompile : public ::testing::Test {
 protected:
  void SetUp() override { unsetenv("GALLIVM_PERF"); }
  void TearDown() override { unsetenv("GALLIVM_PERF"); }
  static std::string perf() {
    const char* v = std::getenv("GALLIVM_PERF");
    return v ? v : "<unset>";
  }
};

TEST_F(PlanCompile, AGoldenRunWithAHeavyShaderUsesNoptForTheProcess) {
  Scene heavy = heavy_scene(), light = light_scene();
  Workload w;
  w.command = Command::kTest;
  w.exact_pixels = true;
  CompileDecision d = plan_compile(OptRequest::kAuto, w, {&light, &heavy});
  EXPECT_EQ(d.mode.llvm, LlvmOpt::kFast) << d.reason;
  EXPECT_FALSE(d.mode.no_unroll) << "a rewrite would move pixels; goldens need Mesa's";
  EXPECT_EQ(perf(), "nopt");
}

TEST_F(PlanCompile, ALightSuiteStaysOnMesasDefault) {
  Scene light = light_scene();
  Workload w;
  w.command = Command::kTest;
  w.exact_pixels = true;
  CompileDecision d = plan_compile(OptRequest::kAuto, w, {&light});
  EXPECT_EQ(d.mode, CompileMode{}) << d.reason;
  EXPECT_EQ(perf(), "<unset>");
}

TEST_F(PlanCompile, TheViewerStartsAHeavyShaderWithoutUnrolling) {
  Scene heavy = heavy_scene();
  Workload w;
  w.command = Command::kView;
  w.frames = kUnboundedFrames;
  CompileDecision d = plan_compile(OptRequest::kAuto, w, {&heavy});
  EXPECT_TRUE(d.mode.no_unroll) << d.reason;
  EXPECT_EQ(perf(), "<unset>");
}

TEST_F(PlanCompile, BenchTimesMesasDefaultUnlessAsked) {
  Scene heavy = heavy_scene();
  Workload w;
  w.command = Command::kBench;
  EXPECT_EQ(plan_compile(OptRequest::kAuto, w, {&heavy}).mode, CompileMode{});
  EXPECT_TRUE(plan_compile(OptRequest::kNoUnroll, w, {&heavy}).mode.no_unroll);
  EXPECT_EQ(perf(), "<unset>");
  EXPECT_EQ(plan_compile(OptRequest::kFast, w, {}).mode.llvm, LlvmOpt::kFast);
  EXPECT_EQ(perf(), "nopt");
}

TEST_F(PlanCompile, TheUsersOwnGallivmPerfIsLeftAlone) {
  setenv("GALLIVM_PERF", "brilinear", 1);
  Workload w;
  CompileDecision d = plan_compile(OptRequest::kFast, w, {});
  EXPECT_EQ(d.mode.llvm, LlvmOpt::kFull) << d.reason;
  EXPECT_EQ(perf(), "brilinear");
}

}  // namespace
}  // namespace toyrun
