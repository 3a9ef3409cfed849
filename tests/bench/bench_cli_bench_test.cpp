// `toyrun bench` through the binary, on shaders whose errors can be worked out by hand.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

constexpr const char* kFast = " --warmup 1 --budget 0 --min-repeats 2 --max-repeats 2";

nlohmann::json parse_json(const CommandResult& r) {
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out << r.err;
  return j;
}

const nlohmann::json* find_point(const nlohmann::json& j, const std::string& label) {
  for (const auto& p : j["points"]) {
    if (p["label"] == label) return &p;
  }
  return nullptr;
}

TEST(BenchCli, ErrorAgainstTheReferenceConfiguration) {
  TempDir tmp;
  // Grey levels on the 1/255 grid: 102/255 = 0.4, 51/255 = 0.2.
  tmp.write("grey.glsl",
            "#ifndef LEVEL\n#define LEVEL 102.0\n#endif\n"
            "#ifndef BAD\n#define BAD 0\n#endif\n"
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = vec4(vec3(LEVEL / 255.0), 1);\n"
            "#if BAD\n"
            "  float z = f.x - f.x;\n"
            "  c.rgb = vec3(z / z);  // 0/0 at run time: NaN\n"
            "#endif\n"
            "}\n");
  CommandResult r = run_toyrun(std::string("bench grey.glsl --size 16x8 --sweep LEVEL=102.0,51.0 "
                                           "--sweep BAD=0,1 --reference LEVEL=102.0 --json") +
                                   kFast + " --out out/grey",
                               tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  ASSERT_EQ(j["points"].size(), 4u);
  const nlohmann::json* same = find_point(j, "LEVEL=102.0 BAD=0");
  const nlohmann::json* half = find_point(j, "LEVEL=51.0 BAD=0");
  const nlohmann::json* nan = find_point(j, "LEVEL=102.0 BAD=1");
  ASSERT_TRUE(same && half && nan) << j.dump();
  EXPECT_EQ((*same)["error"]["rmse"], 0.0);
  EXPECT_EQ((*same)["error"]["fraction_over"], 0.0);
  EXPECT_TRUE((*same)["pareto"].get<bool>());  // nothing is more accurate
  // Every RGB value is 51/255 = 0.2 off.
  EXPECT_NEAR((*half)["error"]["rmse"].get<double>(), 0.2, 1e-6);
  EXPECT_NEAR((*half)["error"]["max_abs"].get<double>(), 0.2, 1e-6);
  EXPECT_EQ((*half)["error"]["fraction_over"], 1.0);
  EXPECT_EQ((*same)["non_finite"]["nan"], 0);
  EXPECT_EQ((*nan)["non_finite"]["nan"], 16 * 8 * 3);  // R, G and B of every pixel
  EXPECT_GE((*half)["frame_ms"]["repeats"], 2);
  EXPECT_GT((*half)["compile_ms"].get<double>(), 0.0);
  for (const char* ext : {".csv", ".json", ".svg"}) {
    EXPECT_TRUE(std::filesystem::exists(tmp.file(std::string("out/grey") + ext))) << ext;
  }
  std::string csv = read_file(tmp.file("out/grey.csv"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
}

TEST(BenchCli, SupersamplingBoxFiltersAndTheReferenceCanBeSupersampled) {
  TempDir tmp;
  // Alternate columns black and white: 2x supersampling averages each pair to 0.5.
  tmp.write("stripes.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = vec4(vec3(mod(floor(f.x), 2.0)), 1);\n"
            "}\n");
  CommandResult r = run_toyrun(std::string("bench stripes.glsl --size 8x4 --supersample 1,2 "
                                           "--reference-supersample 2 --json") +
                                   kFast,
                               tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  const nlohmann::json* ss1 = find_point(j, "ss1");
  const nlohmann::json* ss2 = find_point(j, "ss2");
  ASSERT_TRUE(ss1 && ss2) << j.dump();
  EXPECT_EQ((*ss2)["error"]["max_abs"], 0.0);
  // 0.5 is stored as 128/255; the black columns are 128/255 away from it.
  EXPECT_NEAR((*ss1)["error"]["max_abs"].get<double>(), 128.0 / 255.0, 1e-6);
  EXPECT_EQ(j["reference"], "ss2");
}

TEST(BenchCli, ReferenceImageMustMatchTheSize) {
  TempDir tmp;
  tmp.write("flat.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.5); }\n");
  ASSERT_EQ(run_toyrun("render flat.glsl -o ref.png --size 8x4", tmp.path()).exit_code, 0);
  auto ok =
      run_toyrun(std::string("bench flat.glsl --size 8x4 --reference-image ref.png --json") + kFast,
                 tmp.path());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(parse_json(ok)["points"][0]["error"]["max_abs"], 0.0);
  auto bad = run_toyrun(std::string("bench flat.glsl --size 9x4 --reference-image ref.png") + kFast,
                        tmp.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// The reference from another shader: (LEVEL + OFFSET)/255 grey. The base -D (OFFSET=51) and
// --reference (LEVEL=102) apply to it, the sweep does not: the reference is 153/255 = 0.6.
TEST(BenchCli, ReferenceFromAnotherShader) {
  TempDir tmp;
  tmp.write("grey.glsl",
            "#ifndef LEVEL\n#define LEVEL 102.0\n#endif\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(LEVEL / 255.0), 1); }\n");
  tmp.write("ref.glsl",
            "#ifndef LEVEL\n#define LEVEL 0.0\n#endif\n"
            "#ifndef OFFSET\n#define OFFSET 0.0\n#endif\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3((LEVEL + OFFSET) / 255.0), 1); "
            "}\n");
  CommandResult r = run_toyrun(std::string("bench grey.glsl --size 8x4 -D OFFSET=51.0 "
                                           "--sweep LEVEL=153.0,102.0,0.0 --reference-shader "
                                           "ref.glsl --reference LEVEL=102.0 --json") +
                                   kFast,
                               tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  EXPECT_EQ(j["reference"], "ref.glsl LEVEL=102.0");
  const nlohmann::json* same = find_point(j, "LEVEL=153.0");
  const nlohmann::json* fifth = find_point(j, "LEVEL=102.0");
  const nlohmann::json* black = find_point(j, "LEVEL=0.0");
  ASSERT_TRUE(same && fifth && black) << j.dump();
  EXPECT_EQ((*same)["error"]["max_abs"], 0.0);
  EXPECT_NEAR((*fifth)["error"]["rmse"].get<double>(), 0.2, 1e-6);  // 51/255 off
  EXPECT_NEAR((*black)["error"]["rmse"].get<double>(), 0.6, 1e-6);  // 153/255 off
  EXPECT_GT(j["reference_frame_ms"].get<double>(), 0.0);

  // Without --reference the reference shader keeps its own LEVEL (0): 0 + 51 = 0.2.
  CommandResult plain =
      run_toyrun(std::string("bench grey.glsl --size 8x4 -D OFFSET=51.0 --sweep LEVEL=51.0,0.0 "
                             "--reference-shader ref.glsl --json") +
                     kFast,
                 tmp.path());
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  auto pj = parse_json(plain);
  EXPECT_EQ(pj["reference"], "ref.glsl");
  ASSERT_TRUE(find_point(pj, "LEVEL=51.0") && find_point(pj, "LEVEL=0.0")) << pj.dump();
  EXPECT_EQ((*find_point(pj, "LEVEL=51.0"))["error"]["max_abs"], 0.0);
  EXPECT_NEAR((*find_point(pj, "LEVEL=0.0"))["error"]["max_abs"].get<double>(), 0.2, 1e-6);

  // A missing reference shader is an input error, one that does not compile a compile error;
  // it excludes --reference-image.
  EXPECT_EQ(
      run_toyrun("bench grey.glsl --size 8x4 --reference-shader nope.glsl", tmp.path()).exit_code,
      3);
  tmp.write("broken.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(f.hxx, 1); }\n");
  CommandResult broken =
      run_toyrun("bench grey.glsl --size 8x4 --reference-shader broken.glsl", tmp.path());
  EXPECT_EQ(broken.exit_code, 4) << broken.err;
  EXPECT_NE(broken.err.find("broken.glsl:1:"), std::string::npos) << broken.err;
  EXPECT_EQ(run_toyrun("bench grey.glsl --size 8x4 --reference-shader ref.glsl "
                       "--reference-image x.png",
                       tmp.path())
                .exit_code,
            2);
}

TEST(BenchCli, UsageErrors) {
  TempDir tmp;
  tmp.write("flat.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.5); }\n");
  EXPECT_EQ(run_toyrun("bench flat.glsl --size 8x4", tmp.path()).exit_code, 2);  // no reference
  EXPECT_EQ(run_toyrun("bench flat.glsl --sweep X --reference X=1", tmp.path()).exit_code, 2);
  EXPECT_EQ(run_toyrun("bench flat.glsl --metric psnr --reference X=1", tmp.path()).exit_code, 2);
  EXPECT_EQ(run_toyrun("bench missing.glsl --reference X=1", tmp.path()).exit_code, 3);
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// Buffer A adds 1/255 to itself each frame, so frame N shows (N + 1)/255: exactly N + 1 in 8 bits.
constexpr const char* kAccumulate = R"({"Shader": {"renderpass": [
  {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + 1.0 / 255.0; }",
   "inputs": [{"channel": 0, "ctype": "buffer", "id": 257}], "outputs": [{"id": 257}]},
  {"type": "image", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }",
   "inputs": [{"channel": 0, "ctype": "buffer", "id": 257}], "outputs": []}]}})";

// bench of a feedback scene at iTime 0.5 measures frame 30, what frames 0..30 leave: the image
// it compares is the one `render --frame 30` writes (31/255), not the state after the timed
// draws.
TEST(BenchCli, AFeedbackSceneIsMeasuredAtItsFrame) {
  TempDir tmp;
  tmp.write("acc.json", kAccumulate);
  CommandResult ref = run_toyrun("render acc.json --size 8x8 --frame 30 -o ref.png", tmp.path());
  ASSERT_EQ(ref.exit_code, 0) << ref.err;
  CommandResult r = run_toyrun(
      std::string("bench acc.json --size 8x8 --time 0.5 --reference-image ref.png --json") + kFast,
      tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  ASSERT_EQ(j["points"].size(), 1u) << j.dump();
  EXPECT_EQ(j["points"][0]["error"]["max_abs"], 0.0) << j.dump();
  EXPECT_GE(j["frames_simulated"].get<int>(), 30) << j.dump();
}

TEST(BenchCli, OptIsAFlagWithItsVocabulary) {
  TempDir tmp;
  tmp.write("acc.json", kAccumulate);
  CommandResult bad = run_toyrun(
      std::string("bench acc.json --size 8x8 --reference-supersample 2 --opt o3") + kFast,
      tmp.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--opt"), std::string::npos) << bad.err;
  CommandResult nounroll = run_toyrun(
      std::string("bench acc.json --size 8x8 --reference-supersample 2 --opt nounroll") + kFast,
      tmp.path());
  EXPECT_EQ(nounroll.exit_code, 0) << nounroll.err;
  EXPECT_NE(nounroll.err.find("compile mode nounroll: --opt nounroll"), std::string::npos)
      << nounroll.err;
}

}  // namespace
}  // namespace toyrun::testing
