#include "toyrun/prelude.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

LoadedSource loaded(const std::string& text, const std::string& file) {
  auto r = load_source_from_string(text, file);
  EXPECT_TRUE(r.ok());
  return r.ok() ? std::move(r).value() : LoadedSource{};
}

int line_of(const std::string& text, const std::string& needle) {
  size_t pos = text.find(needle);
  if (pos == std::string::npos) return -1;
  int line = 1;
  for (size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  return line;
}

TEST(Prelude, SiteOrderWithMainBeforeUserCode) {
  WrappedSource w = wrap_source(
      loaded("void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n", "a.glsl"), nullptr, {});
  const std::string& t = w.text;
  EXPECT_EQ(t.rfind("#version 300 es\n", 0), 0u);
  // version, precision, HW_PERFORMANCE, uniforms in the site's order, samplers, prototype, main
  int version = line_of(t, "#version"), precision = line_of(t, "precision highp float;"),
      hw = line_of(t, "#define HW_PERFORMANCE 1"), res = line_of(t, "uniform vec3 iResolution;"),
      time = line_of(t, "uniform float iTime;"),
      ctime = line_of(t, "uniform float iChannelTime[4];"),
      mouse = line_of(t, "uniform vec4 iMouse;"), date = line_of(t, "uniform vec4 iDate;"),
      rate = line_of(t, "uniform float iSampleRate;"),
      cres = line_of(t, "uniform vec3 iChannelResolution[4];"),
      frame = line_of(t, "uniform int iFrame;"), delta = line_of(t, "uniform float iTimeDelta;"),
      fps = line_of(t, "uniform float iFrameRate;"), ch0 = line_of(t, "iChannel0;"),
      proto = line_of(t, "void mainImage(out vec4 c, in vec2 f);"),
      main = line_of(t, "void main()"), line1 = line_of(t, "#line 1\n"),
      user = line_of(t, "void mainImage(out vec4 c, in vec2 f) {");
  std::vector<int> order = {version, precision, hw,    res, time, ctime, mouse, date,  rate,
                            cres,    frame,     delta, fps, ch0,  proto, main,  line1, user};
  for (size_t i = 1; i < order.size(); ++i) EXPECT_LT(order[i - 1], order[i]) << "item " << i;
  EXPECT_EQ(w.user_first_line, line1 + 1);
  EXPECT_EQ(user, w.user_first_line);
}

TEST(Prelude, ImagePassForcesAlphaBufferKeepsIt) {
  LoadedSource s = loaded("void mainImage(out vec4 c, in vec2 f) {}\n", "a.glsl");
  PreludeOptions image, buffer;
  buffer.pass = PassKind::kBuffer;
  EXPECT_NE(wrap_source(s, nullptr, image).text.find("vec4(color.rgb, 1.0)"), std::string::npos);
  std::string b = wrap_source(s, nullptr, buffer).text;
  EXPECT_EQ(b.find("vec4(color.rgb, 1.0)"), std::string::npos);
  EXPECT_NE(b.find("toyrun_FragColor = color;"), std::string::npos);
}

TEST(Prelude, CubeChannelsAreSamplerCubeOthersSampler2D) {
  PreludeOptions opt;
  opt.channel_types = {ChannelType::kNone, ChannelType::kCubeMap, ChannelType::kTexture2D,
                       ChannelType::kKeyboard};
  std::string t = wrap_source(loaded("\n", "a.glsl"), nullptr, opt).text;
  EXPECT_NE(t.find("uniform highp sampler2D iChannel0;"), std::string::npos);
  EXPECT_NE(t.find("uniform highp samplerCube iChannel1;"), std::string::npos);
  EXPECT_NE(t.find("uniform highp sampler2D iChannel2;"), std::string::npos);
  EXPECT_NE(t.find("uniform highp sampler2D iChannel3;"), std::string::npos);
}

TEST(Prelude, VolumeChannelsAreSampler3D) {  // as the site declares them
  PreludeOptions opt;
  opt.channel_types = {ChannelType::kVolume, ChannelType::kNone, ChannelType::kNone,
                       ChannelType::kVolume};
  std::string t = wrap_source(loaded("\n", "a.glsl"), nullptr, opt).text;
  EXPECT_NE(t.find("uniform highp sampler3D iChannel0;"), std::string::npos);
  EXPECT_NE(t.find("uniform highp sampler2D iChannel1;"), std::string::npos);
  EXPECT_NE(t.find("uniform highp sampler3D iChannel3;"), std::string::npos);
}

TEST(Prelude, DefinesComeBeforeLineOne) {
  PreludeOptions opt;
  opt.defines = {{"MAX_STEPS", "64"}, {"FAST", ""}};
  std::string t = wrap_source(loaded("x\n", "a.glsl"), nullptr, opt).text;
  int steps = line_of(t, "#define MAX_STEPS 64\n"), fast = line_of(t, "#define FAST\n");
  EXPECT_GT(steps, 0);
  EXPECT_GT(fast, 0);
  EXPECT_LT(steps, line_of(t, "#line 1"));
}

TEST(Prelude, CommonThenCodeShareOneLineMap) {
  LoadedSource common = loaded("float c1;\nfloat c2;\n", "common.glsl");
  LoadedSource code = loaded("float p1;\n", "image.glsl");
  WrappedSource w = wrap_source(code, &common, {});
  ASSERT_EQ(w.line_map.size(), 3);
  EXPECT_EQ(w.line_map.lookup(2)->file, "common.glsl");
  EXPECT_EQ(w.line_map.lookup(3)->file, "image.glsl");
  EXPECT_EQ(w.line_map.lookup(3)->line, 1);
  EXPECT_EQ(line_of(w.text, "float p1;"), w.user_first_line + 2);
}

TEST(Prelude, ParseDefine) {
  auto d = parse_define("SHADOW_K=8.0");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->name, "SHADOW_K");
  EXPECT_EQ(d->value, "8.0");
  auto flag = parse_define("FAST");
  ASSERT_TRUE(flag.ok());
  EXPECT_EQ(flag->value, "");
  auto expr = parse_define("LIGHT_POS=vec3(-2, 2.1, 1)");
  ASSERT_TRUE(expr.ok());
  EXPECT_EQ(expr->value, "vec3(-2, 2.1, 1)");
  EXPECT_FALSE(parse_define("1BAD=2").ok());
  EXPECT_FALSE(parse_define("=2").ok());
  EXPECT_FALSE(parse_define("A-B=2").ok());
  EXPECT_EQ(parse_define("A-B").error().kind, ErrorKind::kUsage);
}

// A value that ends in a backslash splices the prelude's next line into the macro; a CR (like
// a newline) ends the #define and starts a directive of the user's choosing.
TEST(Prelude, ParseDefineRejectsLineSplicesAndBreaks) {
  const std::string splice =
      "SceneOptions.defines K: the value may not end in a backslash (it would join the next line)";
  EXPECT_EQ(parse_define("K=1\\").error().message, splice);
  EXPECT_EQ(parse_define("K=1\\  ").error().message, splice);
  const std::string brk = "SceneOptions.defines K: the value may not contain a line break (CR or LF)";
  EXPECT_EQ(parse_define("K=1\r#define iResolution vec3(0)").error().message, brk);
  EXPECT_EQ(parse_define("K=1\n#error").error().message, brk);
  EXPECT_TRUE(parse_define("K=a\\b").ok());  // a backslash inside is the user's business
}

}  // namespace
}  // namespace toyrun
