// `toyrun info` and the work toyrun skips because of what it reports: unread channels are not
// loaded, a static sequence is drawn once, no float target unless asked. Each skip is shown to
// happen and to leave the output unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

nlohmann::json parse_json(const CommandResult& r) {
  auto j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out << r.err;
  return j;
}

// A file named like an image that no decoder can read.
void write_corrupt_png(const TempDir& tmp) { tmp.write("corrupt.png", "this is not a PNG file"); }

TEST(InfoSkip, UnreadChannelWithAnUnreadableFileIsNotAnError) {
  TempDir tmp;
  write_corrupt_png(tmp);
  tmp.write("unread.glsl",
            "#iChannel1 \"file://corrupt.png\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0, 1); }\n");
  CommandResult r = run_toyrun("info unread.glsl --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  EXPECT_TRUE(j["channels"][1]["configured"].get<bool>());
  EXPECT_FALSE(j["channels"][1]["read"].get<bool>());
  EXPECT_FALSE(j["channels"][1]["loaded"].get<bool>());
  EXPECT_NE(r.err.find("iChannel1 is configured but the shader never reads it"), std::string::npos)
      << r.err;
  // `render` of the same shader also succeeds, with the same output as without the channel.
  tmp.write("plain.glsl",
            "\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0, 1); }\n");
  ASSERT_EQ(run_toyrun("render unread.glsl -o a.png --size 16x8", tmp.path()).exit_code, 0);
  ASSERT_EQ(run_toyrun("render plain.glsl -o b.png --size 16x8", tmp.path()).exit_code, 0);
  EXPECT_EQ(read_file(tmp.file("a.png")), read_file(tmp.file("b.png")));
}

TEST(InfoSkip, ReadChannelWithAnUnreadableFileIsAnInputError) {
  TempDir tmp;
  write_corrupt_png(tmp);
  tmp.write("read.glsl",
            "#iChannel1 \"file://corrupt.png\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel1, f / 8.0); }\n");
  CommandResult r = run_toyrun("info read.glsl --json", tmp.path());
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("corrupt.png"), std::string::npos) << r.out;
}

TEST(InfoSkip, ChannelResolutionAloneLoadsTheChannel) {
  // iChannelResolution needs the image's size, so the channel must be decoded: an error again.
  TempDir tmp;
  write_corrupt_png(tmp);
  tmp.write("res.glsl",
            "#iChannel2 \"file://corrupt.png\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(iChannelResolution[2], 1); }\n");
  EXPECT_EQ(run_toyrun("info res.glsl", tmp.path()).exit_code, 3);
}

TEST(InfoSkip, PreprocessorAndDeadCodeCountAsTheCompilerSeesThem) {
  TempDir tmp;
  tmp.write("dead.glsl",
            "vec4 unused(vec2 f) { return iMouse / iDate; }  // never called\n"
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "#if 0\n"
            "  c = vec4(iTime);\n"
            "#else\n"
            "  c = vec4(f / iResolution.xy, 0, 1);\n"
            "#endif\n"
            "  if (false) c.r = float(iFrame);\n"
            "}\n");
  CommandResult r = run_toyrun("info dead.glsl --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  EXPECT_EQ(j["usage"]["uniforms"], nlohmann::json::array({"iResolution"}));
  for (const char* k : {"time", "frame", "mouse", "date", "animated"}) {
    EXPECT_FALSE(j["depends_on"][k].get<bool>()) << k;
  }
  // The same inputs read for real are reported. (Not in alpha: the Image pass forces alpha to 1,
  // so the compiler drops whatever is written there.)
  tmp.write("live.glsl",
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = vec4(iTime, float(iFrame), iMouse.x + iDate.w, 1);\n"
            "}\n");
  auto live = run_toyrun("info live.glsl --json", tmp.path());
  ASSERT_EQ(live.exit_code, 0) << live.err;
  auto l = parse_json(live);
  for (const char* k : {"time", "frame", "mouse", "date", "animated"}) {
    EXPECT_TRUE(l["depends_on"][k].get<bool>()) << k;
  }
}

TEST(InfoSkip, CubeAndTwoDChannelsAndTheirMipmaps) {
  TempDir tmp;
  tmp.write("two.glsl",
            "#iChannel0 \"builtin://sky\"\n"
            "#iChannel0::Type \"CubeMap\"\n"
            "#iChannel1 \"builtin://noise\"\n"
            "#iChannel1::MinFilter \"Linear\"\n"
            "void mainImage(out vec4 c, in vec2 f) {\n"
            "  c = texture(iChannel0, vec3(f, 1)) + texture(iChannel1, f);\n"
            "}\n");
  CommandResult r = run_toyrun("info two.glsl --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  EXPECT_EQ(j["channels"][0]["sampler_type"], "samplerCube");
  EXPECT_TRUE(j["channels"][0]["read"].get<bool>());
  EXPECT_TRUE(j["channels"][0]["mipmapped"].get<bool>());  // cube maps default to mipmap
  EXPECT_EQ(j["channels"][1]["sampler_type"], "sampler2D");
  EXPECT_TRUE(j["channels"][1]["read"].get<bool>());
  EXPECT_EQ(j["channels"][1]["filter"], "linear");
  EXPECT_FALSE(j["channels"][1]["mipmapped"].get<bool>());
  EXPECT_FALSE(j["channels"][2]["configured"].get<bool>());
  // The human-readable form says the same.
  auto text = run_toyrun("info two.glsl", tmp.path());
  EXPECT_NE(text.out.find("read as samplerCube"), std::string::npos) << text.out;
}

TEST(InfoSkip, KnobsAreListedWithTheirDefaults) {
  auto r = run_toyrun("info '" + source_path("shaders/soft_shadow.glsl") + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  bool steps = false, k = false;
  for (const auto& knob : j["knobs"]) {
    steps |= knob["name"] == "SHADOW_STEPS" && knob["default"] == "256";
    k |= knob["name"] == "SHADOW_K" && knob["default"] == "14.0";
  }
  EXPECT_TRUE(steps && k) << j["knobs"].dump();
}

TEST(InfoSkip, StaticSequenceIsDrawnOnceWithUnchangedBytes) {
  TempDir tmp;
  std::string shader = "'";
  shader += source_path("shaders/soft_shadow.glsl") + "'";
  CommandResult seq = run_toyrun(
      "render " + shader + " -o f%02d.png --size 64x36 --frames 0:59 --json", tmp.path());
  ASSERT_EQ(seq.exit_code, 0) << seq.err;
  auto j = parse_json(seq);
  EXPECT_EQ(j["stats"]["frames_drawn"], 1);
  EXPECT_EQ(j["stats"]["frames_written"], 60);
  ASSERT_EQ(run_toyrun("render " + shader + " -o one.png --size 64x36", tmp.path()).exit_code, 0);
  std::string one = read_file(tmp.file("one.png"));
  ASSERT_GT(one.size(), 100u);
  EXPECT_EQ(read_file(tmp.file("f00.png")), one);
  EXPECT_EQ(read_file(tmp.file("f59.png")), one);
  // Frame 59 rendered on its own (iTime = 59/60) gives the same bytes too.
  ASSERT_EQ(
      run_toyrun("render " + shader + " -o f59b.png --size 64x36 --frame 59", tmp.path()).exit_code,
      0);
  EXPECT_EQ(read_file(tmp.file("f59b.png")), one);
}

TEST(InfoSkip, AnimatedSequenceIsDrawnEveryFrame) {
  TempDir tmp;
  tmp.write("anim.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(fract(iTime), 0, 0, 1); }\n");
  CommandResult r =
      run_toyrun("render anim.glsl -o f%d.png --size 4x4 --frames 0:2 --json", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = parse_json(r);
  EXPECT_EQ(j["stats"]["frames_drawn"], 3);
  EXPECT_NE(read_file(tmp.file("f0.png")), read_file(tmp.file("f2.png")));
}

TEST(InfoSkip, NoFloatTargetUnlessAsked) {
  // 0.3 + 0.1/255 is 76.6/255: an RGBA8 target stores 77/255 = 0.30196, a float one 0.30039.
  TempDir tmp;
  tmp.write("grey.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(0.3 + 0.1 / 255.0), 1); }\n");
  ASSERT_EQ(run_toyrun("render grey.glsl -o a.exr --size 2x2", tmp.path()).exit_code, 0);
  ASSERT_EQ(run_toyrun("render grey.glsl -o b.exr --size 2x2 --float", tmp.path()).exit_code, 0);
  auto a = read_image(tmp.file("a.exr"), ReadAs::kRGBA32F);
  auto b = read_image(tmp.file("b.exr"), ReadAs::kRGBA32F);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NEAR(a->at(0, 0, 0), 77.0 / 255.0, 3e-4);
  EXPECT_NEAR(b->at(0, 0, 0), 0.3 + 0.1 / 255.0, 3e-4);
}

// A buffer channel the Image pass declares without reading it, to give the buffers their order
// (ssao.glsl does), is no waste when another pass reads that buffer: no warning. A buffer that
// no pass reads is still warned about.
TEST(InfoSkip, ABufferChannelReadByAnotherPassIsNotWarnedAbout) {
  TempDir tmp;
  tmp.write("a.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.25); }\n");
  tmp.write(
      "b.glsl",
      "#iChannel0 \"file://a.glsl\"\n"
      "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) * 2.0; }\n");
  tmp.write("unused.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n");
  tmp.write("image.glsl",
            "#iChannel0 \"file://a.glsl\"\n#iChannel1 \"file://b.glsl\"\n"
            "#iChannel2 \"file://unused.glsl\"\n"
            "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel1, ivec2(f), 0); }\n");
  CommandResult r = run_toyrun("render image.glsl -o out.png --size 8x8", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("iChannel0 is configured"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("iChannel2 is configured but the shader never reads it"), std::string::npos)
      << r.err;
  auto image = read_image(tmp.file("out.png"));
  ASSERT_TRUE(image.ok()) << image.error().format();
  EXPECT_NEAR(image->at(0, 0, 0), 0.5, 1.0 / 255);  // B = 2 A: the passes ran in A, B order
}

}  // namespace
}  // namespace toyrun::testing
