// WebGL2's defined behaviour (ANGLE's rewrite), not the driver's: probe shaders whose value on
// the site is known exactly, rendered at 4x4 on both backends.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

class WebglSemantics : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    gl_ = make_gl(GetParam());
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  // Renders `code` (a whole shader) at 4x4 into a float target; every pixel must be the same:
  // returns pixel (0, 0).
  std::array<float, 4> render(const std::string& code, const WebglOptions& webgl = {}) {
    SceneOptions options;
    options.webgl = webgl;
    auto img = render_text(*gl_.renderer, code, 4, 4, true, {}, "probe.glsl", options);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
    if (!img.ok()) return {-1, -1, -1, -1};
    for (int y = 0; y < 4; ++y) {
      for (int x = 0; x < 4; ++x) {
        for (int c = 0; c < 4; ++c) EXPECT_EQ(img->at(x, y, c), img->at(0, 0, c)) << x << "," << y;
      }
    }
    return {img->at(0, 0, 0), img->at(0, 0, 1), img->at(0, 0, 2), img->at(0, 0, 3)};
  }
  GlFixture gl_;
};

using Rgba = std::array<float, 4>;

TEST_P(WebglSemantics, OutParameterReadBeforeWrittenStartsAtZero) {
  EXPECT_EQ(render("void add(out vec4 c, float k) { c += vec4(0.25, 0.5, 0.75, 1.0) * k; }\n"
                   "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  vec4 acc;\n"
                   "  add(acc, 1.0);\n"
                   "  fragColor = acc;\n"
                   "}\n"),
            (Rgba{0.25f, 0.5f, 0.75f, 1.0f}));
  // mainImage's own fragColor is an out parameter too: zero on entry, as on the site.
  EXPECT_EQ(render("void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  fragColor += vec4(0.5, 0.25, 0.125, 0.0);\n"
                   "}\n"),
            (Rgba{0.5f, 0.25f, 0.125f, 1.0f}));
}

TEST_P(WebglSemantics, LoopCounterWithoutValueStartsAtZero) {
  EXPECT_EQ(render("void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  float s = 0.0;\n"
                   "  for (float i; i < 4.; i++) s += i;\n"  // 0 + 1 + 2 + 3
                   "  int n;\n"
                   "  for (int k; k < 3; k++) n += 2;\n"
                   "  fragColor = vec4(s / 8.0, float(n) / 8.0, 0.0, 1.0);\n"
                   "}\n"),
            (Rgba{0.75f, 0.75f, 0.0f, 1.0f}));
}

TEST_P(WebglSemantics, LocalsArraysStructsAndGlobalsStartAtZero) {
  EXPECT_EQ(
      render("struct S { vec2 a; float b[2]; };\n"
             "float g;\n"
             "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
             "  vec3 v; float a[3]; S s; mat2 m;\n"
             "  g += 0.5;\n"
             "  fragColor = vec4(v.x + a[1] + s.b[1] + m[1][0] + 0.25, s.a.y + g, 0.0, 1.0);\n"
             "}\n"),
      (Rgba{0.25f, 0.5f, 0.0f, 1.0f}));
}

TEST_P(WebglSemantics, DynamicIndicesAreClamped) {
  // i = 5 and -5 at any size: iResolution.x is 4.
  EXPECT_EQ(render("void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  int i = int(iResolution.x) + 1;\n"
                   "  vec3 v = vec3(0.0);\n"
                   "  v[i] = 1.0;\n"  // writes v.z
                   "  vec3 w = vec3(0.25, 0.5, 0.75);\n"
                   "  float a[4] = float[4](0.125, 0.25, 0.375, 0.5);\n"
                   "  fragColor = vec4(v.z + v.x + v.y, w[i], w[-i] + a[i], 1.0);\n"
                   "}\n"),
            (Rgba{1.0f, 0.75f, 0.75f, 1.0f}));
  // A matrix's columns, and a uint index.
  EXPECT_EQ(render("void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  uint u = uint(iResolution.x) * 2u;\n"
                   "  int i = int(u);\n"
                   "  mat2 m = mat2(0.125, 0.25, 0.5, 0.75);\n"
                   "  vec4 q = vec4(0.0, 0.0, 0.0, 0.5);\n"
                   "  fragColor = vec4(m[i][i], q[u], m[i].x, 1.0);\n"
                   "}\n"),
            (Rgba{0.75f, 0.5f, 0.5f, 1.0f}));
}

TEST_P(WebglSemantics, FunctionRunningOffItsEndReturnsZero) {
  EXPECT_EQ(render("bool f(float x) { if (x > 1e9) return true; }\n"
                   "float g(float x) { if (x > 1e9) return 1.0; }\n"
                   "vec2 h(float x) { if (x > 1e9) return vec2(1.0); }\n"
                   "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
                   "  fragColor = vec4(f(iTime) ? 1.0 : 0.5, g(iTime), h(iTime).y, 1.0);\n"
                   "}\n"),
            (Rgba{0.5f, 0.0f, 0.0f, 1.0f}));
}

// fract(0.7 * 43758.5453) at 32 bits: 0.7f * 43758.5453f rounds to 30630.982421875.
float fp32_hash() {
  volatile float a = 0.7f, b = 43758.5453f;
  float p = a * b;
  return p - std::floor(p);
}

TEST_P(WebglSemantics, MediumpComputesAt32Bits) {
  const std::string code =
      "precision mediump float;\n"
      "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
      "  float x = iResolution.x / iResolution.x * 0.7;\n"  // 0.7, not folded by the compiler
      "  fragColor = vec4(fract(x * 43758.5453), fract(0.7 * 43758.5453), 0.0, 1.0);\n"
      "}\n";
  Rgba webgl = render(code);
  EXPECT_EQ(webgl[0], fp32_hash());
  EXPECT_EQ(webgl[1], fp32_hash());
  // The driver's own precision: llvmpipe (both backends here run it; OSMesa is gallium's
  // llvmpipe too) computes mediump in fp16, as mobile GPUs do: 0.7 * 43758.5453 is 30630.98,
  // fp16's spacing there is 16, so the product is 30624 and its fract 0. The constant
  // expression is folded by Mesa's front end at 32 bits before precision lowering.
  WebglOptions driver;
  driver.precision = PrecisionMode::kDriver;
  Rgba native = render(code, driver);
  EXPECT_EQ(native[0], 0.0f) << gl_.renderer->device().renderer;
  EXPECT_EQ(native[1], fp32_hash()) << gl_.renderer->device().renderer;
  // Both from one renderer: the program cache tells the two apart.
  EXPECT_EQ(render(code)[0], fp32_hash());
}

TEST_P(WebglSemantics, CompileErrorsKeepTheUsersLineAndColumn) {
  // The rewrite moves columns on this line (lowp -> highp, " = vec3(0.0)"); the message must not.
  const std::string code =
      "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n"
      "  lowp vec3 v; fragColor = vec4(v, 1.0) + undefined_name;\n"
      "}\n";
  SceneOptions options;
  auto scene = scene_from_string(code, "probe.glsl", options);
  ASSERT_TRUE(scene.ok());
  auto report = gl_.renderer->load(*scene);
  ASSERT_FALSE(report.ok());
  const Error& e = report.error();
  EXPECT_EQ(e.kind, ErrorKind::kCompile);
  const int column = static_cast<int>(code.find("undefined_name") - code.find('\n'));
  bool found = false;
  for (const Diagnostic& d : e.diagnostics) {
    if (d.message.find("undefined_name") == std::string::npos) continue;
    found = true;
    EXPECT_EQ(d.file, "probe.glsl");
    EXPECT_EQ(d.line, 2) << d.format();
    EXPECT_EQ(d.column, column) << d.format();
  }
  EXPECT_TRUE(found) << e.format();
}

TEST_P(WebglSemantics, EveryPassIsRewrittenCommonBuffersAndCubeA) {
  // Common reads an uninitialised local; Buffer A and Cube A read their colour before writing
  // it (a buffer keeps alpha, so its alpha shows the zero start).
  TempDir tmp;
  tmp.write("export.json", R"json({"Shader": {"ver": "0.1", "renderpass": [
      {"name": "Common", "type": "common", "inputs": [], "outputs": [],
       "code": "float zero() { float z; return z; }"},
      {"name": "Buffer A", "type": "buffer", "inputs": [], "outputs": [{"id": 257, "channel": 0}],
       "code": "void mainImage(out vec4 c, in vec2 f) { c += vec4(0.25) + zero(); }"},
      {"name": "Cube A", "type": "cubemap", "inputs": [], "outputs": [{"id": "4dX3Rr", "channel": 0}],
       "code": "void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd) { c += vec4(0.5); }"},
      {"name": "Image", "type": "image", "outputs": [{"id": 37, "channel": 0}],
       "inputs": [{"id": 257, "channel": 0, "ctype": "buffer"},
                  {"id": "4dX3Rr", "channel": 1, "ctype": "cubemap"}],
       "code": "void mainImage(out vec4 c, in vec2 f) { vec4 b = texelFetch(iChannel0, ivec2(f), 0); c = vec4(b.a, texture(iChannel1, vec3(1, 0, 0)).x, zero(), 1.0); }"}
    ]}})json");
  auto scene = load_scene(tmp.file("export.json"));
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto report = gl_.renderer->load(*scene);
  ASSERT_TRUE(report.ok()) << report.error().format();
  ASSERT_TRUE(gl_.renderer->set_target({2, 2, true}).ok());
  ASSERT_TRUE(gl_.renderer->draw({}, 30.0).ok());
  auto img = gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img->at(1, 1, 0), 0.25f);
  EXPECT_EQ(img->at(1, 1, 1), 0.5f);
  EXPECT_EQ(img->at(1, 1, 2), 0.0f);
}

TEST_P(WebglSemantics, AShaderThatFailsRewrittenIsReportedAsWritten) {
  // glslang parses this (the rewrite applies) but the link fails: no mainImage. The original is
  // compiled too and its messages are the ones reported.
  auto scene = scene_from_string("float g() { float x; return x; }\n", "probe.glsl", {});
  ASSERT_TRUE(scene.ok());
  auto report = gl_.renderer->load(*scene);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().kind, ErrorKind::kCompile);
  EXPECT_NE(report.error().format().find("mainImage"), std::string::npos)
      << report.error().format();
}

TEST_P(WebglSemantics, NotesSayWhatChanged) {
  auto scene = scene_from_string(
      "void mainImage(out vec4 c, in vec2 f) {\n  vec3 v;\n  c = vec4(v[int(f.x)]);\n}\n",
      "probe.glsl", {});
  ASSERT_TRUE(scene.ok());
  auto report = gl_.renderer->load(*scene);
  ASSERT_TRUE(report.ok()) << report.error().format();
  std::string all;
  for (const Diagnostic& d : report->webgl_notes) all += d.format() + "\n";
  EXPECT_EQ(all,
            "probe.glsl:1:40: note: out-param: out parameter c of mainImage zeroed\n"
            "probe.glsl:2:9: note: zero-init: v = vec3(0.0)\n"
            "probe.glsl:3:14: note: index-clamp: index clamped to [0, 2]\n");
}

INSTANTIATE_TEST_SUITE_P(Backends, WebglSemantics,
                         ::testing::Values(Backend::kEgl, Backend::kOsmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace toyrun::testing
