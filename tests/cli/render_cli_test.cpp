// The toyrun binary as a user runs it: exit codes, diagnostics in the user's lines, outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

// The lecture's calcNormal as printed, with its typo `e.hxx` on line 8 of this file.
constexpr const char* kBrokenCalcNormal =
    "float sdScene(vec3 p) { return length(p) - 1.0; }\n"  // 1
    "\n"                                                   // 2
    "vec3 calcNormal(vec3 p) {\n"                          // 3
    "    vec2 e = vec2(1.0, -1.0) * 0.0005; // epsilon\n"  // 4
    "    return normalize(\n"                              // 5
    "        e.xyy * sdScene(p + e.xyy) +\n"               // 6
    "        e.yyx * sdScene(p + e.yyx) +\n"               // 7
    "        e.hxx * sdScene(p + e.hxx));\n"               // 8
    "}\n"
    "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
    "    fragColor = vec4(calcNormal(vec3(fragCoord, 1.0)), 1.0);\n"
    "}\n";

TEST(RenderCli, LectureTypoReportsTheUsersLine) {
  TempDir tmp;
  tmp.write("broken.glsl", kBrokenCalcNormal);
  CommandResult r = run_toyrun("render broken.glsl -o x.png --size 8x8", tmp.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  // 'hxx' starts at column 11 of line 8 ("        e.hxx").
  EXPECT_NE(r.err.find("broken.glsl:8:11: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hxx"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("x.png")));
}

TEST(RenderCli, ErrorInAnIncludedFileNamesThatFile) {
  TempDir tmp;
  tmp.write("lib/normal.glsl", std::string("\n") + kBrokenCalcNormal);  // typo now on line 9
  tmp.write("main.glsl", "// main\n#include \"lib/normal.glsl\"\n");
  CommandResult r = run_toyrun("render main.glsl -o x.png --size 8x8", tmp.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_NE(r.err.find("normal.glsl:9:11: error:"), std::string::npos) << r.err;
}

TEST(RenderCli, ValidateNeedsNoContextAndReportsJson) {
  TempDir tmp;
  tmp.write("broken.glsl", kBrokenCalcNormal);
  CommandResult r = run_toyrun("validate broken.glsl --json", tmp.path());
  EXPECT_EQ(r.exit_code, 4);
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.out;
  EXPECT_FALSE(j["ok"].get<bool>());
  ASSERT_GE(j["diagnostics"].size(), 1u);
  EXPECT_EQ(j["diagnostics"][0]["line"], 8);
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
}

TEST(RenderCli, GlslangAloneNeverBlocksAShaderTheDriverRuns) {
  // glslang rejects transpose() in a const initializer; WebGL2 and Mesa accept it.
  TempDir tmp;
  tmp.write("t.glsl",
            "const mat2 m = transpose(mat2(1.0, 2.0, 3.0, 4.0));\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(m[0][1] / 4.0, 0.0, 0.0, 1.0); }\n");
  CommandResult r = run_toyrun("render t.glsl -o t.png --size 2x2", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("t.glsl:1:14: warning: glslang:"), std::string::npos) << r.err;
  // transpose of columns (1,2),(3,4) has m[0] = (1,3): 3 / 4 = 0.75 -> 191
  auto img = read_image(tmp.file("t.png"));
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->bytes[0], 191);
}

TEST(RenderCli, SameCommandTwiceGivesIdenticalBytes) {
  TempDir tmp;
  std::string shader = source_path("shaders/soft_shadow.glsl");
  auto a = run_toyrun("render '" + shader + "' -o a.png --size 96x54 --time 1.5", tmp.path());
  auto b = run_toyrun("render '" + shader + "' -o b.png --size 96x54 --time 1.5", tmp.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::string pa = read_file(tmp.file("a.png")), pb = read_file(tmp.file("b.png"));
  EXPECT_GT(pa.size(), 100u);
  EXPECT_EQ(pa, pb);
}

TEST(RenderCli, HangingShaderIsStoppedByTheTimeout) {
  TempDir tmp;
  // llvmpipe ends any loop after 65535 iterations per invocation, so a `for (;;)` is not endless
  // there; 65535 iterations of trigonometry on 512x512 pixels take tens of seconds instead.
  tmp.write("hang.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  float x = f.x;\n"
            "  for (;;) { x = sin(x) * 1.0001 + cos(x * 1.3); if (x > 1e30) break; }\n"
            "  c = vec4(x);\n"
            "}\n");
  CommandResult r = run_toyrun("render hang.glsl -o x.png --size 512x512 --timeout 1", tmp.path());
  EXPECT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("hang.glsl: the shader did not finish a frame within 1 s"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(tmp.file("x.png")));
}

TEST(RenderCli, ExitCodesForBadInput) {
  TempDir tmp;
  tmp.write("ok.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n");
  EXPECT_EQ(run_toyrun("render", tmp.path()).exit_code, 2);  // no shader
  EXPECT_EQ(run_toyrun("render ok.glsl -o x.png --size 0x4", tmp.path()).exit_code, 2);
  EXPECT_EQ(run_toyrun("render ok.glsl -o x.png --size 100000x4", tmp.path()).exit_code, 2);
  EXPECT_EQ(run_toyrun("render ok.glsl -o x.png --backend vulkan", tmp.path()).exit_code, 2);
  auto missing = run_toyrun("render missing.glsl -o x.png", tmp.path());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_NE(missing.err.find("missing.glsl"), std::string::npos) << missing.err;
  auto tex = run_toyrun("render ok.glsl -o x.png --channel0 nope.png", tmp.path());
  // The shader never reads iChannel0, so the missing file is not even opened.
  EXPECT_EQ(tex.exit_code, 0) << tex.err;
  tmp.write("tex.glsl", "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f); }\n");
  auto tex2 = run_toyrun("render tex.glsl -o x.png --channel0 nope.png", tmp.path());
  EXPECT_EQ(tex2.exit_code, 3);
  EXPECT_NE(tex2.err.find("nope.png"), std::string::npos) << tex2.err;
}

TEST(RenderCli, AMissingDriverIsNamed) {
  TempDir tmp;
  tmp.write("ok.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n");
  // Mesa's EGL cannot find its software driver in an empty folder.
  auto r = run_toyrun("render ok.glsl -o x.png --size 2x2", tmp.path(),
                      "LIBGL_DRIVERS_PATH=" + tmp.path() + "/none");
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_NE(r.err.find("libgl1-mesa-dri"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--backend osmesa"), std::string::npos) << r.err;
}

TEST(RenderCli, OsmesaBackendRendersTheSameBytes) {
  TempDir tmp;
  std::string shader = source_path("shaders/hard_shadow.glsl");
  auto a = run_toyrun("render '" + shader + "' -o a.png --size 64x36", tmp.path());
  auto b = run_toyrun("render '" + shader + "' -o b.png --size 64x36 --backend osmesa", tmp.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  ASSERT_EQ(b.exit_code, 0) << b.err;
  auto ia = read_image(tmp.file("a.png")), ib = read_image(tmp.file("b.png"));
  ASSERT_TRUE(ia.ok() && ib.ok());
  EXPECT_EQ(ia->bytes, ib->bytes);
}

TEST(RenderCli, SequenceWritesEveryFrameOfThePattern) {
  TempDir tmp;
  tmp.write("t.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(fract(iTime)); }\n");
  auto r =
      run_toyrun("render t.glsl -o 'seq/f%04d.png' --frames 3:5 --fps 4 --size 2x2", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // frame 5 at 4 fps: iTime = 1.25, fract = 0.25 -> 64 (0.25 * 255 = 63.75 rounds to 64)
  auto f5 = read_image(tmp.file("seq/f0005.png"));
  ASSERT_TRUE(f5.ok());
  EXPECT_EQ(f5->bytes[0], 64);
  EXPECT_TRUE(std::filesystem::exists(tmp.file("seq/f0003.png")));
  EXPECT_FALSE(std::filesystem::exists(tmp.file("seq/f0006.png")));
  auto bad = run_toyrun("render t.glsl -o f.png --frames 0:3 --size 2x2", tmp.path());
  EXPECT_EQ(bad.exit_code, 2);  // a sequence into one file name
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// `--frame 12` of a buffer scene with feedback gives the same bytes as the 13th file of
// `--frames 0:12`, and --stats --json says how many frames were simulated.
TEST(RenderCli, FrameOfAStatefulSceneEqualsTheSequencesFrame) {
  TempDir tmp;
  tmp.write("a.glsl",
            "#iChannel0 \"self\"\n"
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = texelFetch(iChannel0, ivec2(f), 0) * 0.9 + vec4(0.1, f.x / 40.0, 0.0, 0.0)"
            " * (1.0 + sin(iTime));\n"
            "}\n");
  tmp.write("image.glsl",
            "#iChannel0 \"file://a.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }\n");
  auto seq =
      run_toyrun("render image.glsl -o 'seq/f%02d.png' --size 16x8 --frames 0:12", tmp.path());
  ASSERT_EQ(seq.exit_code, 0) << seq.err;
  auto one = run_toyrun("render image.glsl -o one.png --size 16x8 --frame 12 --json", tmp.path());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(read_file(tmp.file("one.png")), read_file(tmp.file("seq/f12.png")));
  EXPECT_NE(read_file(tmp.file("one.png")), read_file(tmp.file("seq/f11.png")));
  EXPECT_NE(one.out.find("\"frames_simulated\": 12"), std::string::npos) << one.out;
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// A file name reaches the terminal in every diagnostic: its control bytes (an escape sequence
// that would retitle or clear the terminal) are printed as \xNN.
TEST(RenderCli, ControlBytesInDiagnosticsAreEscaped) {
  TempDir tmp;
  tmp.write("e\x1b]0;owned\x07\x1b[2J.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(undefined_name); }\n");
  // Single quotes pass the bytes to the shell as they are.
  CommandResult r =
      run_toyrun("render 'e\x1b]0;owned\x07\x1b[2J.glsl' -o x.png --size 8x8", tmp.path());
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("e\\x1b]0;owned\\x07\\x1b[2J.glsl:1:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace toyrun::testing
