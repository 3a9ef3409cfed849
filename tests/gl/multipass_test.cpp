// Buffers A-D: ping-pong, the site's read order, cleared at frame 0, alpha kept; the JSON export.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

class Multipass : public ::testing::Test {
 protected:
  void SetUp() override {
    gl_ = make_gl(Backend::kEgl);
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  // Loads `path`, draws `frames` frames of 2x2 and returns the last, as floats.
  Image run(const std::string& path, int frames) {
    auto scene = load_scene(path);
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().format());
    if (!scene.ok()) return {};
    auto report = gl_.renderer->load(*scene);
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.error().format());
    if (!report.ok()) return {};
    EXPECT_TRUE(gl_.renderer->set_target({2, 2, true}).ok());
    FrameInput in;
    for (int f = 0; f < frames; ++f) {
      in.timing = fixed_timestep(f, std::nullopt, 60.0);
      EXPECT_TRUE(gl_.renderer->draw(in, 30.0).ok());
    }
    auto img = gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
    return img.ok() ? std::move(img).value() : Image{};
  }
  GlFixture gl_;
  TempDir tmp_;
};

TEST_F(Multipass, ABufferReadingItselfAccumulatesFromZero) {
  tmp_.write("a.glsl",
             "#iChannel0 \"self\"\n"
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  c = texelFetch(iChannel0, ivec2(f), 0) + vec4(0.25, 0.0, 0.0, 0.5);\n"
             "}\n");
  tmp_.write("image.glsl",
             "#iChannel0 \"file://a.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  vec4 a = texelFetch(iChannel0, ivec2(f), 0);\n"
             "  c = vec4(a.r, a.a, iChannelResolution[0].x, 0.0);\n"
             "}\n");
  // Frame 0 reads the cleared buffer: 0.25, then 0.5, then 0.75. Alpha accumulates too (the
  // buffer pass keeps it): 0.5, 1.0, 1.5.
  Image img = run(tmp_.file("image.glsl"), 3);
  ASSERT_EQ(img.width, 2);
  EXPECT_EQ(img.at(1, 1, 0), 0.75f);
  EXPECT_EQ(img.at(1, 1, 1), 1.5f);
  EXPECT_EQ(img.at(1, 1, 2), 2.0f);  // a buffer's iChannelResolution is the viewport's
  EXPECT_EQ(img.at(1, 1, 3), 1.0f);  // the Image pass still forces alpha
}

TEST_F(Multipass, LaterBuffersSeeThisFrameEarlierOnesSeeTheLast) {
  tmp_.write("a.glsl",
             "#iChannel0 \"file://b.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  c = texelFetch(iChannel0, ivec2(f), 0) + 1.0;\n"  // B of the previous frame
             "}\n");
  tmp_.write("b.glsl",
             "#iChannel0 \"file://a.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  c = texelFetch(iChannel0, ivec2(f), 0) * 10.0;\n"  // A of this frame
             "}\n");
  tmp_.write(
      "image.glsl",
      "#iChannel0 \"file://a.glsl\"\n"
      "#iChannel1 \"file://b.glsl\"\n"
      "void mainImage(out vec4 c, in vec2 f) {\n"
      "  c = vec4(texelFetch(iChannel0, ivec2(f), 0).r, texelFetch(iChannel1, ivec2(f), 0).r,"
      " 0.0, 1.0);\n"
      "}\n");
  // Order A, B, Image. Frame 0: A = 0 + 1, B = 10. Frame 1: A = 10 + 1, B = 110.
  Image img = run(tmp_.file("image.glsl"), 2);
  EXPECT_EQ(img.at(0, 0, 0), 11.0f);
  EXPECT_EQ(img.at(0, 0, 1), 110.0f);
}

TEST_F(Multipass, ShadertoyJsonExportWithCommonAndABuffer) {
  tmp_.write("export.json", R"({"Shader": {"ver": "0.1", "info": {"id": "x", "name": "t"},
    "renderpass": [
      {"name": "Image", "type": "image", "code":
        "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel1, ivec2(f), 0) + K; }",
       "inputs": [{"id": 257, "channel": 1, "ctype": "buffer",
                   "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true"}}],
       "outputs": [{"id": 37, "channel": 0}]},
      {"name": "Buffer A", "type": "buffer", "code":
        "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + K; }",
       "inputs": [{"id": 257, "channel": 0, "ctype": "buffer"}],
       "outputs": [{"id": 257, "channel": 0}]},
      {"name": "Common", "type": "common", "code": "const float K = 0.125;", "inputs": [],
       "outputs": []}
    ]}})");
  // Buffer A adds K per frame to itself; Image adds K once: after 2 frames 0.25 + 0.125.
  Image img = run(tmp_.file("export.json"), 2);
  EXPECT_EQ(img.at(0, 0, 0), 0.375f);
}

TEST_F(Multipass, CubeAPassIsDrawnPerFaceAndSampledByDirection) {
  // Cube A writes its ray direction; the Image pass samples it in 14 directions (axes and
  // diagonals) and returns the largest error against the direction it asked for. A face drawn
  // with the wrong orientation or order returns another direction.
  tmp_.write("cube.json", R"json({"Shader": {"renderpass": [
      {"name": "Cube A", "type": "cubemap", "inputs": [], "outputs": [{"id": "4dX3Rr", "channel": 0}],
       "code": "void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd) { c = vec4(rd, iResolution.x); }"},
      {"name": "Image", "type": "image", "outputs": [{"id": 37, "channel": 0}],
       "inputs": [{"id": "4dX3Rr", "channel": 0, "ctype": "cubemap",
                   "sampler": {"filter": "linear", "wrap": "clamp", "vflip": "false"}}],
       "code": "void mainImage(out vec4 c, in vec2 f) {  vec3 d[14] = vec3[14](vec3(1,0,0), vec3(-1,0,0), vec3(0,1,0), vec3(0,-1,0), vec3(0,0,1), vec3(0,0,-1), vec3(1,1,1), vec3(-1,1,1), vec3(1,-1,1), vec3(1,1,-1), vec3(-1,-1,1), vec3(-1,1,-1), vec3(1,-1,-1), vec3(-1,-1,-1));  float worst = 0.0;  for (int i = 0; i < 14; i++) { vec3 n = normalize(d[i]); worst = max(worst, length(texture(iChannel0, n).xyz - n)); }  c = vec4(worst, texture(iChannel0, vec3(1,0,0)).w, iChannelResolution[0].x, 1.0); }"}
    ]}})json");
  Image img = run(tmp_.file("cube.json"), 1);
  ASSERT_EQ(img.width, 2);
  // Sampling returns the directions of the nearest texel centres (1024 per face: within about
  // 1/1024) rounded to RGBA16F (11-bit mantissa); a wrong face would be off by more than 1.
  EXPECT_LT(img.at(0, 0, 0), 0.004f);
  EXPECT_EQ(img.at(0, 0, 1), 1024.0f);  // iResolution of the cube pass
  EXPECT_EQ(img.at(0, 0, 2), 1024.0f);  // iChannelResolution of a cube input
}

TEST_F(Multipass, ErrorsInABufferNameItsFile) {
  tmp_.write("a.glsl", "void mainImage(out vec4 c, in vec2 f) {\n  c = vec4(nope);\n}\n");
  tmp_.write("image.glsl",
             "#iChannel0 \"file://a.glsl\"\nvoid mainImage(out vec4 c, in vec2 f) "
             "{ c = texture(iChannel0, f); }\n");
  auto scene = load_scene(tmp_.file("image.glsl"));
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto report = gl_.renderer->load(*scene);
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().kind, ErrorKind::kCompile);
  ASSERT_FALSE(report.error().diagnostics.empty());
  EXPECT_EQ(report.error().diagnostics[0].file, tmp_.file("a.glsl"));
  EXPECT_EQ(report.error().diagnostics[0].line, 2);
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// One sampler vocabulary: a JSON export's sampler values are parsed as flags and directives
// are, and a value outside it is reported (naming the input), not silently ignored.
TEST(ShadertoyJson, UnknownSamplerValuesAreReported) {
  TempDir tmp;
  tmp.write("export.json", R"({"Shader": {"renderpass": [
      {"name": "Image", "type": "image", "code":
        "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }",
       "inputs": [{"id": 257, "channel": 0, "ctype": "buffer",
                   "sampler": {"filter": "bicubic", "wrap": "Repeat", "vflip": "maybe"}}],
       "outputs": []},
      {"name": "Buffer A", "type": "buffer", "code":
        "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }",
       "inputs": [], "outputs": [{"id": 257, "channel": 0}]}
    ]}})");
  auto scene = load_scene(tmp.file("export.json"));
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  std::vector<std::string> messages;
  for (const PassDesc& p : scene->passes) {
    for (const Diagnostic& d : p.source.warnings) messages.push_back(d.message);
  }
  for (const Diagnostic& d : scene->warnings) messages.push_back(d.message);
  auto has = [&](const std::string& text) {
    return std::any_of(messages.begin(), messages.end(),
                       [&](const std::string& m) { return m.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("sampler filter 'bicubic' is not nearest, linear or mipmap")) << messages.size();
  EXPECT_TRUE(has("sampler vflip 'maybe' is not true or false")) << messages.size();
  EXPECT_FALSE(has("sampler wrap")) << "Repeat is in the vocabulary (case-insensitive)";
  const ChannelSpec& ch = scene->passes.back().channels[0];
  ASSERT_TRUE(ch.wrap.has_value());
  EXPECT_EQ(*ch.wrap, Wrap::kRepeat);
  EXPECT_FALSE(ch.filter.has_value());  // the buffer's default stays
}

}  // namespace
}  // namespace toyrun::testing

namespace toyrun::testing {
namespace {

// The site's multipass rules on real renders, on both backends (docs/webgl-semantics.md).
class SiteMultipassRules : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    gl_ = make_gl(GetParam());
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  // Frame 0 of the export at 4x2, as floats.
  Image frame0(const std::string& passes) {
    tmp_.write("export.json", "{\"Shader\": {\"renderpass\": [" + passes + "]}}");
    auto scene = load_scene(tmp_.file("export.json"));
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().format());
    if (!scene.ok()) return {};
    auto report = gl_.renderer->load(*scene);
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.error().format());
    if (!report.ok()) return {};
    EXPECT_TRUE(gl_.renderer->set_target({4, 2, true}).ok());
    FrameInput in;
    in.timing = fixed_timestep(0, std::nullopt, 60.0);
    EXPECT_TRUE(gl_.renderer->draw(in, 30.0).ok());
    auto img = gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
    return img.ok() ? std::move(img).value() : Image{};
  }
  GlFixture gl_;
  TempDir tmp_;
};

// Buffer D listed before Buffer A runs first: copying A, it sees A's last frame (zeros at frame
// 0). In A..D order it would see this frame's 1.0.
TEST_P(SiteMultipassRules, BuffersRunInTheExportsListOrder) {
  Image img = frame0(R"(
    {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 257}], "outputs": [{"id": 260}]},
    {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }",
     "inputs": [], "outputs": [{"id": 257}]},
    {"type": "image", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).r, texelFetch(iChannel1, ivec2(f), 0).r, 0.0, 1.0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 260}, {"channel": 1, "ctype": "buffer", "id": 257}], "outputs": []})");
  ASSERT_EQ(img.width, 4);
  EXPECT_EQ(img.at(0, 0, 0), 0.0f) << "Buffer D ran after Buffer A";
  EXPECT_EQ(img.at(0, 0, 1), 1.0f);
}

// Buffer C has no pass: it reads zeros everywhere (texture and texelFetch), at the viewport's
// size, where it used to be an input error.
TEST_P(SiteMultipassRules, ABufferWithoutAPassReadsZeros) {
  Image img = frame0(R"(
    {"type": "image", "code": "void mainImage(out vec4 c, in vec2 f) { vec4 a = texelFetch(iChannel1, ivec2(f), 0); vec4 b = texture(iChannel1, f / iResolution.xy); c = vec4(a.r + a.a + 0.25, b.g + b.a + 0.5, float(textureSize(iChannel1, 0) == ivec2(iResolution.xy) && iChannelResolution[1].xy == iResolution.xy), 1.0); }",
     "inputs": [{"channel": 1, "ctype": "buffer", "id": 259}], "outputs": []})");
  ASSERT_EQ(img.width, 4);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 4; ++x) {
      EXPECT_EQ(img.at(x, y, 0), 0.25f) << x << "," << y;
      EXPECT_EQ(img.at(x, y, 1), 0.5f) << x << "," << y;
      EXPECT_EQ(img.at(x, y, 2), 1.0f) << "the size of a zero buffer is the viewport's";
    }
  }
}

// Buffer A holds x + 1 per column (1, 2, 3, 4). The Image pass asks for repeat and samples past
// the right edge (u = 1.125: column 0 with repeat, column 3 with clamp); Buffer B, listed after
// it, asks for clamp, so clamp holds for both readers.
TEST_P(SiteMultipassRules, TheLastLoadedReaderSetsTheBuffersWrap) {
  const std::string a = R"(
    {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(floor(f.x) + 1.0); }",
     "inputs": [], "outputs": [{"id": 257}]})";
  const std::string image = R"(
    {"type": "image", "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(texture(iChannel0, vec2(1.125, 0.25)).r, 0.0, 0.0, 1.0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 257, "sampler": {"wrap": "repeat", "filter": "nearest"}}], "outputs": []})";
  const std::string b = R"(
    {"type": "buffer", "code": "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": 257, "sampler": {"wrap": "clamp", "filter": "nearest"}}], "outputs": [{"id": 258}]})";
  Image clamped = frame0(a + "," + image + "," + b);
  ASSERT_EQ(clamped.width, 4);
  EXPECT_EQ(clamped.at(0, 0, 0), 4.0f) << "Buffer B's clamp, loaded last, holds";
  // Without Buffer B, the Image pass's own repeat holds.
  Image repeated = frame0(a + "," + image);
  ASSERT_EQ(repeated.width, 4);
  EXPECT_EQ(repeated.at(0, 0, 0), 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Backends, SiteMultipassRules,
                         ::testing::Values(Backend::kEgl, Backend::kOsmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// A buffer that reads nothing that changes between frames is drawn once and kept: its output
// would be the same; one reading time, itself, the keyboard or an every-frame buffer is drawn
// every frame. The image is the same as drawing every pass each frame gives (the frame drawn
// again from reset_buffers, where every pass draws once).
TEST_F(Multipass, PassesWhoseInputsDoNotChangeAreDrawnOnce) {
  tmp_.write("a.glsl",  // static: reads only iResolution
             "void mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0.5, 1); }\n");
  tmp_.write("b.glsl",  // static: reads A, earlier and drawn once
             "#iChannel0 \"file://a.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) * "
             "2.0; }\n");
  tmp_.write("c.glsl",  // every frame: reads iTime
             "#iChannel0 \"file://b.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + "
             "iTime; }\n");
  tmp_.write("d.glsl",  // every frame: reads itself (last frame's output)
             "#iChannel0 \"self\"\n"
             "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + "
             "1.0; }\n");
  tmp_.write("image.glsl",  // passes run in the order first met by channel: A, B, C, D
             "#iChannel0 \"file://a.glsl\"\n"
             "#iChannel1 \"file://b.glsl\"\n"
             "#iChannel2 \"file://c.glsl\"\n"
             "#iChannel3 \"file://d.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  c = vec4(texelFetch(iChannel1, ivec2(f), 0).r, texelFetch(iChannel2, ivec2(f), "
             "0).r, texelFetch(iChannel3, ivec2(f), 0).r, 1.0);\n"
             "}\n");
  Image img = run(tmp_.file("image.glsl"), 4);
  ASSERT_EQ(img.width, 2);
  const std::vector<PassSchedule> s = gl_.renderer->pass_schedule();
  ASSERT_EQ(s.size(), 5u);
  // A .glsl scene's passes are named by their files (an export's by "Buffer A" ...).
  EXPECT_NE(s[0].name.find("a.glsl"), std::string::npos) << s[0].name;
  EXPECT_TRUE(s[0].once);
  EXPECT_EQ(s[0].draws, 1);
  EXPECT_EQ(s[0].why, "reads nothing that changes between frames");
  EXPECT_TRUE(s[1].once);
  EXPECT_EQ(s[1].draws, 1);
  EXPECT_FALSE(s[2].once);
  EXPECT_EQ(s[2].draws, 4);
  EXPECT_EQ(s[2].why, "reads iTime");
  EXPECT_FALSE(s[3].once);
  EXPECT_EQ(s[3].why, "reads iChannel0 (" + s[3].name + ", last frame's)");
  EXPECT_NE(s[4].name.find("image.glsl"), std::string::npos) << s[4].name;
  EXPECT_EQ(s[4].draws, 4);
  // Pixel (1, 1) of 2x2: fragCoord 1.5 / 2 = 0.75, so A.r = 0.75 and B.r = 1.5; C adds frame
  // 3's iTime (3/60 s); D counts four frames.
  EXPECT_EQ(img.at(1, 1, 0), 1.5f);
  EXPECT_FLOAT_EQ(img.at(1, 1, 1), 1.5f + 3.0f / 60.0f);
  EXPECT_EQ(img.at(1, 1, 2), 4.0f);
  // A new size reallocates the buffers: the drawn-once passes draw again.
  ASSERT_TRUE(gl_.renderer->set_target({4, 4, true}).ok());
  FrameInput in;
  in.timing = fixed_timestep(0, std::nullopt, 60.0);
  ASSERT_TRUE(gl_.renderer->draw(in, 30.0).ok());
  EXPECT_EQ(gl_.renderer->pass_schedule()[0].draws, 2);
  auto big = gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(big->at(3, 3, 0), 2.0f * (3.5f / 4.0f));  // B of the new size
  // Redrawn every frame, as the site does (bench --all-passes): every pass counts each draw,
  // and the image is the same.
  gl_.renderer->set_redraw_every_frame(true);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(gl_.renderer->draw(in, 30.0).ok());
  EXPECT_EQ(gl_.renderer->pass_schedule()[0].draws, 5);
  EXPECT_EQ(gl_.renderer->pass_schedule()[1].draws, 5);
  auto redrawn = gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
  ASSERT_TRUE(redrawn.ok());
  EXPECT_EQ(redrawn->at(3, 3, 0), 2.0f * (3.5f / 4.0f));
  gl_.renderer->set_redraw_every_frame(false);
  ASSERT_TRUE(gl_.renderer->draw(in, 30.0).ok());
  EXPECT_EQ(gl_.renderer->pass_schedule()[0].draws, 5);
}

// A scene whose buffers are all drawn once, and whose Image pass reads nothing per frame, is
// static: a --frames sequence is drawn once.
TEST_F(Multipass, AllDrawnOnceBuffersAndAStaticImageMakeAStaticScene) {
  tmp_.write("a.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.25); }\n");
  tmp_.write("image.glsl",
             "#iChannel0 \"file://a.glsl\"\n"
             "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }\n");
  auto scene = load_scene(tmp_.file("image.glsl"));
  ASSERT_TRUE(scene.ok());
  auto report = gl_.renderer->load(*scene);
  ASSERT_TRUE(report.ok()) << report.error().format();
  EXPECT_FALSE(report->usage.stateful);
  EXPECT_FALSE(report->usage.animated());
}

}  // namespace
}  // namespace toyrun::testing
