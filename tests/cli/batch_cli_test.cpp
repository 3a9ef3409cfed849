// `toyrun render` with several shaders: one batch process, a failing and a hanging shader among
// good ones reported for themselves while the rest render.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

constexpr const char* kGoodA =
    "void mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0.25, 1.0); }\n";
constexpr const char* kGoodB =
    "float sd(vec3 p) { return length(p) - 1.0; }\n"
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  vec2 uv = (2.0 * f - iResolution.xy) / iResolution.y;\n"
    "  vec3 ro = vec3(0, 0, 3), rd = normalize(vec3(uv, -1.5));\n"
    "  float t = 0.0;\n"
    "  for (int i = 0; i < 64; i++) { float d = sd(ro + t * rd); if (d < 1e-3) break; t += d; }\n"
    "  c = vec4(vec3(t < 10.0 ? 1.0 / t : 0.0), 1.0);\n"
    "}\n";
constexpr const char* kBad =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  c = vec4(f.zw, 0.0, 1.0);\n"  // line 2: a vec2 has no .zw
    "}\n";
// As RenderCli.HangingShaderIsStoppedByTheTimeout: tens of seconds at 512x512 on llvmpipe.
constexpr const char* kHang =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  float x = f.x;\n"
    "  for (;;) { x = sin(x) * 1.0001 + cos(x * 1.3); if (x > 1e30) break; }\n"
    "  c = vec4(x);\n"
    "}\n";

void write_shaders(const TempDir& tmp) {
  tmp.write("good_a.glsl", kGoodA);
  tmp.write("bad.glsl", kBad);
  tmp.write("hang.glsl", kHang);
  tmp.write("sub/good_b.glsl", kGoodB);
}

// One worker: the hang ends it, and a fresh one renders the shader after it.
TEST(BatchCli, FailingAndHangingShadersAreReportedAndTheRestRender) {
  TempDir tmp;
  write_shaders(tmp);
  CommandResult r = run_toyrun(
      "render good_a.glsl bad.glsl hang.glsl sub/good_b.glsl -o out/%s.png --size 512x512 "
      "--timeout 1 --jobs 1 --json",
      tmp.path());
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/good_a.png")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/good_b.png")));
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/bad.png")));
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out/hang.png")));

  // The summary: one line per shader in the order given, the compile error's line, the totals.
  EXPECT_NE(r.err.find("rendered  good_a.glsl -> out/good_a.png  compile "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("failed    bad.glsl  (compile error, exit 4)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.glsl:2:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("timed out hang.glsl  (timeout, exit 6)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hang.glsl: the shader did not finish a frame within 1 s (stage: compile "
                       "and first draw)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("rendered  sub/good_b.glsl -> out/good_b.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("4 shaders in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(1 worker): 2 rendered, 1 failed, 1 timed out, 0 crashed"),
            std::string::npos)
      << r.err;

  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_EQ(j["exit_code"], 7);
  EXPECT_EQ(j["counts"]["rendered"], 2);
  EXPECT_EQ(j["counts"]["failed"], 1);
  EXPECT_EQ(j["counts"]["timed_out"], 1);
  ASSERT_EQ(j["shaders"].size(), 4u);
  EXPECT_EQ(j["shaders"][0]["status"], "rendered");
  EXPECT_GT(j["shaders"][0]["times_ms"]["first_draw"].get<double>(), 0.0);
  EXPECT_EQ(j["shaders"][1]["status"], "failed");
  EXPECT_EQ(j["shaders"][1]["exit_code"], 4);
  EXPECT_EQ(j["shaders"][1]["diagnostics"][0]["line"], 2);
  EXPECT_EQ(j["shaders"][2]["status"], "timed_out");
  EXPECT_EQ(j["shaders"][2]["exit_code"], 6);
  EXPECT_EQ(j["shaders"][2]["stage"], "compile and first draw");
  EXPECT_EQ(j["shaders"][3]["status"], "rendered");
  EXPECT_EQ(j["shaders"][3]["shader"], "sub/good_b.glsl");

  // A batch's pictures are the single renders' bytes.
  for (const char* name : {"good_a.glsl", "sub/good_b.glsl"}) {
    CommandResult one =
        run_toyrun(std::string("render ") + name + " -o single.png --size 512x512", tmp.path());
    ASSERT_EQ(one.exit_code, 0) << one.err;
    const std::string stem = std::filesystem::path(name).stem().string();
    EXPECT_EQ(read_file(tmp.file("single.png")), read_file(tmp.file("out/" + stem + ".png")))
        << name;
  }
}

// A list file, two workers side by side, and the batch that all renders exits 0.
TEST(BatchCli, ListFileWithTwoWorkers) {
  TempDir tmp;
  write_shaders(tmp);
  tmp.write("list.txt",
            "# the good ones\n"
            "good_a.glsl\n"
            "\n"
            "  sub/good_b.glsl  \n");
  CommandResult r =
      run_toyrun("render --batch list.txt -o 'out/%s-x.png' --size 64x36 --jobs 2", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/good_a-x.png")));
  EXPECT_TRUE(std::filesystem::exists(tmp.file("out/good_b-x.png")));
  EXPECT_NE(r.err.find("2 shaders in "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(2 workers): 2 rendered, 0 failed, 0 timed out, 0 crashed"),
            std::string::npos)
      << r.err;
  // A missing shader is that shader's input error; the batch goes on.
  tmp.write("list2.txt", "missing.glsl\ngood_a.glsl\n");
  CommandResult m =
      run_toyrun("render --batch list2.txt -o m/%s.png --size 16x16 --json", tmp.path());
  EXPECT_EQ(m.exit_code, 7) << m.err;
  auto j = nlohmann::json::parse(m.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << m.out;
  EXPECT_EQ(j["shaders"][0]["status"], "failed");
  EXPECT_EQ(j["shaders"][0]["exit_code"], 3);
  EXPECT_EQ(j["shaders"][1]["status"], "rendered");
  EXPECT_TRUE(std::filesystem::exists(tmp.file("m/good_a.png")));
}

TEST(BatchCli, OutputNameProblemsStopTheBatchBeforeItRenders) {
  TempDir tmp;
  write_shaders(tmp);
  tmp.write("other/good_a.glsl", kGoodA);
  CommandResult same = run_toyrun("render good_a.glsl other/good_a.glsl -o out/%s.png", tmp.path());
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("good_a.glsl and other/good_a.glsl would both write out/good_a.png"),
            std::string::npos)
      << same.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("out")));
  CommandResult flat = run_toyrun("render good_a.glsl bad.glsl -o out.png", tmp.path());
  EXPECT_EQ(flat.exit_code, 2);
  EXPECT_NE(flat.err.find("-o out.png: several shaders need a name pattern"), std::string::npos)
      << flat.err;
  EXPECT_EQ(run_toyrun("render --batch nope.txt -o out/%s.png", tmp.path()).exit_code, 3);
  EXPECT_EQ(run_toyrun("render -o out/%s.png", tmp.path()).exit_code, 2);
}

// --stats reports the first frame's draw, the driver's compile inside it included.
// Every shader of a batch starts from what a fresh process gives: a shader that discards
// pixels shows zeros there, never the picture of the shader rendered before it in the same
// worker. Rendered in both orders, each output has the bytes of its own single render.
TEST(BatchCli, EachShaderStartsFromClearedTargetsInEitherOrder) {
  TempDir tmp;
  tmp.write("red.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1, 0, 0, 1); }\n");
  tmp.write("holes.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  if (int(f.x) % 2 == 0) discard;\n"
            "  c = vec4(0, 0, 1, 1);\n"
            "}\n");
  for (const char* name : {"red", "holes"}) {
    CommandResult one = run_toyrun(std::string("render ") + name + ".glsl -o single_" + name +
                                       ".png --size 8x4",
                                   tmp.path());
    ASSERT_EQ(one.exit_code, 0) << one.err;
  }
  for (const char* order : {"red.glsl holes.glsl", "holes.glsl red.glsl"}) {
    std::filesystem::remove_all(tmp.file("out"));
    CommandResult r = run_toyrun(std::string("render ") + order + " -o out/%s.png --size 8x4 --jobs 1",
                                 tmp.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"red", "holes"}) {
      EXPECT_EQ(read_file(tmp.file(std::string("out/") + name + ".png")),
                read_file(tmp.file(std::string("single_") + name + ".png")))
          << name << " rendered in the batch '" << order << "' differs from its single render";
    }
  }
}

TEST(RenderStatsCli, FirstDrawIsReported) {
  TempDir tmp;
  tmp.write("anim.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(fract(iTime), f / 64.0, 1.0); }\n");
  CommandResult r = run_toyrun(
      "render anim.glsl -o f%02d.png --frames 0:2 --size 64x36 --stats --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  const double first = j["stats"]["first_draw_ms"].get<double>();
  const double draw = j["stats"]["draw_ms"].get<double>();
  EXPECT_EQ(j["stats"]["frames_drawn"], 3);
  EXPECT_GT(first, 0.0);
  EXPECT_LT(first, draw) << "the first of three frames is part of the draw total";
  EXPECT_NE(r.err.find("  first   "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(the first frame: the driver compiles the shader inside it)"),
            std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace toyrun::testing
