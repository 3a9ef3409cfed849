// `toyrun stress` through the binary: an unstable shader is flagged by the right check and
// fails the run; a stable one passes; NaN and lost motion are found.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

// The bench shaders include the course library from shaders/lib, outside their folder: that
// folder is allowed with --media-dir (confinement, docs/reliability.md).
std::string bench_shader(const std::string& name) {
  return std::string("'") + TOYRUN_BENCH_SHADERS + "/" + name + "' --media-dir '" +
         TOYRUN_BENCH_SHADERS + "/../../../shaders/lib'";
}

nlohmann::json parse_json(const CommandResult& r) {
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out << r.err;
  return j;
}

std::string verdict(const nlohmann::json& j, const std::string& check) {
  for (const auto& c : j["checks"]) {
    if (c["name"] == check) return c["verdict"];
  }
  return "missing";
}

TEST(StressCli, ShadowAcneFailsTheJitterCheck) {
  TempDir tmp;
  CommandResult r = run_toyrun(
      "stress " + bench_shader("acne_shadow.glsl") + " --size 400x225 --no-knobs --json --out out",
      tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  auto j = parse_json(r);
  EXPECT_EQ(verdict(j, "jitter"), "fail") << r.out;
  EXPECT_EQ(verdict(j, "non_finite"), "pass");
  EXPECT_EQ(verdict(j, "time"), "pass");  // static: identical at every iTime
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/jitter.png")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/report.json")));
  // The same shader with its shadow ray started off the surface no longer fails.
  CommandResult fixed = run_toyrun("stress " + bench_shader("acne_shadow.glsl") +
                                       " --size 400x225 --no-knobs --json -D SHADOW_MINT=0.02 "
                                       "-D SHADOW_EPS=0.0001",
                                   tmp.path());
  EXPECT_EQ(fixed.exit_code, 0) << fixed.out;
  EXPECT_NE(verdict(parse_json(fixed), "jitter"), "fail");
}

TEST(StressCli, StableSceneRunsTheWholeBatteryAndPasses) {
  TempDir tmp;
  CommandResult r = run_toyrun(
      "stress " + bench_shader("stable_sphere.glsl") + " --size 160x90 --json", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  auto j = parse_json(r);
  for (const char* c : {"non_finite", "time", "jitter", "resolution"}) {
    EXPECT_EQ(verdict(j, c), "pass") << c << "\n" << r.out;
  }
  // The resolution check reached the driver's largest width.
  int max_w = j["device"]["max_size"][0];
  bool widest = false;
  for (const auto& c : j["checks"]) {
    if (c["name"] != "resolution") continue;
    for (const auto& row : c["rows"]) widest |= row["label"] == std::to_string(max_w) + "x2";
  }
  EXPECT_TRUE(widest);
}

TEST(StressCli, NanIsFoundWithItsFirstPixel) {
  TempDir tmp;
  // NaN in the right half only (0/0 at run time); the first pixel in reading order is at x = 4.
  tmp.write("nan.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  float z = f.x - f.x;\n"
            "  c = vec4(f.x > 4.0 ? z / z : 0.5);\n"
            "}\n");
  CommandResult r = run_toyrun("stress nan.glsl --size 8x4 --json --no-knobs", tmp.path());
  EXPECT_EQ(r.exit_code, 1);
  auto j = parse_json(r);
  EXPECT_EQ(verdict(j, "non_finite"), "fail");
  for (const auto& c : j["checks"]) {
    if (c["name"] != "non_finite") continue;
    EXPECT_EQ(c["figures"]["nan"], 4 * 4 * 3);  // 4 columns x 4 rows x RGB
    EXPECT_EQ(c["figures"]["first_x"], 4);
    EXPECT_EQ(c["figures"]["first_y"], 0);
  }
}

TEST(StressCli, LostFrameStepIsFlaggedForAnimatedShaders) {
  TempDir tmp;
  // Brightness follows fract(iTime): at iTime = 1e6 a float32 step is 0.0625 s, so iTime and
  // iTime + 1/60 are the same float and the frame stops changing.
  tmp.write("anim.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(fract(iTime)), 1); }\n");
  CommandResult within = run_toyrun(
      "stress anim.glsl --size 8x4 --json --no-knobs --times 0,100,1000000 --time-horizon 1e7",
      tmp.path());
  EXPECT_EQ(within.exit_code, 1) << within.out;
  EXPECT_EQ(verdict(parse_json(within), "time"), "fail");
  // Beyond the horizon the loss only warns.
  CommandResult beyond =
      run_toyrun("stress anim.glsl --size 8x4 --json --no-knobs --times 0,100,1000000", tmp.path());
  EXPECT_EQ(beyond.exit_code, 0) << beyond.out;
  EXPECT_EQ(verdict(parse_json(beyond), "time"), "warn");
}

TEST(StressCli, KnobSweepsFindTheCourseKnobs) {
  CommandResult r =
      run_toyrun("stress '" + source_path("shaders/soft_shadow.glsl") + "' --size 80x45 --json");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  auto j = parse_json(r);
  for (const char* k : {"knob:MAX_STEPS", "knob:HIT_EPS", "knob:NORMAL_EPS", "knob:SHADOW_STEPS"}) {
    EXPECT_NE(verdict(j, k), "missing") << k;
  }
  EXPECT_EQ(verdict(j, "knob:MAX_DIST"), "missing");  // not a step count or an epsilon
  EXPECT_EQ(verdict(j, "knob:SHADOW_K"), "missing");
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// stress of a feedback scene renders each frame after the frames before it; an iTime whose frame
// is past --max-simulated-frames is left out of the time check, and said so.
TEST(StressCli, AFeedbackSceneRunsTheFramesBeforeEachCheckedFrame) {
  TempDir tmp;
  tmp.write("acc.json", R"({"Shader": {"renderpass": [
    {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + 1.0 / 255.0; }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 257}], "outputs": [{"id": 257}]},
    {"type": "image", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 257}], "outputs": []}]}})");
  CommandResult r = run_toyrun(
      "stress acc.json --size 8x8 --time 0.5 --times 0,1,1000 --no-knobs --max-simulated-frames "
      "600 --json",
      tmp.path());
  auto j = parse_json(r);
  EXPECT_GT(j["frames_simulated"].get<int>(), 60) << r.out;
  bool skipped = false;
  for (const auto& c : j["checks"]) {
    if (c["name"] != "time") continue;
    for (const auto& row : c["rows"]) {
      skipped |= row["label"] == "skipped" &&
                 row["note"].get<std::string>().find("iTime 1000:") != std::string::npos;
      EXPECT_NE(row["label"], "iTime=1000") << "frame 60000 is past the cap";
    }
  }
  EXPECT_TRUE(skipped) << r.out;
}

}  // namespace
}  // namespace toyrun::testing
