// `toyrun render --input FILE.json`: iMouse and the keyboard texture frame by frame from an
// input timeline, read back from the rendered pixels.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

// Pixel 0 holds iMouse.xy and z, pixel 1 iMouse.w and key 65's rows 0-1, pixel 2 its row 2; all
// as (v + 64) / 255: small integers, signs included, come back as the byte v + 64 exactly.
constexpr const char* kShader =
    "#iChannel0 \"keyboard\"\n"
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  float k0 = texelFetch(iChannel0, ivec2(65, 0), 0).x;\n"
    "  float k1 = texelFetch(iChannel0, ivec2(65, 1), 0).x;\n"
    "  float k2 = texelFetch(iChannel0, ivec2(65, 2), 0).x;\n"
    "  vec3 v = f.x < 1.0 ? iMouse.xyz : f.x < 2.0 ? vec3(iMouse.w, k0 * 10.0, k1 * 10.0)\n"
    "                                               : vec3(k2 * 10.0, 0.0, 0.0);\n"
    "  c = vec4((v + 64.0) / 255.0, 1.0);\n"
    "}\n";

constexpr const char* kTimeline = R"({"events": [
  {"frame": 1, "mouse": "down", "x": 10, "y": 20},
  {"frame": 2, "mouse": "move", "x": 15, "y": 22},
  {"frame": 3, "mouse": "up"},
  {"frame": 2, "key": 65, "down": true},
  {"frame": 4, "key": 65, "down": false}
]})";

uint8_t code(float v) { return static_cast<uint8_t>(v + 64.0f); }

TEST(InputCli, TimelineGivesIMouseAndKeyboardPerFrame) {
  TempDir tmp;
  tmp.write("m.glsl", kShader);
  tmp.write("in.json", kTimeline);
  CommandResult r =
      run_toyrun("render m.glsl --input in.json --size 3x1 --frames 0:4 -o 'f%d.png'", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  struct Want {
    float x, y, z, w, down, pressed, toggled;
  };
  const Want want[] = {
      {0, 0, 0, 0, 0, 0, 0},          // never clicked
      {10, 20, 10, 20, 0, 0, 0},      // click frame
      {15, 22, 10, -20, 10, 10, 10},  // dragged; A went down
      {15, 22, -10, -20, 10, 0, 10},  // released; A held
      {15, 22, -10, -20, 0, 0, 10},   // A up, still toggled
  };
  for (int f = 0; f < 5; ++f) {
    auto img = read_image(tmp.file(std::to_string(f).insert(0, 1, 'f') + ".png"));
    ASSERT_TRUE(img.ok()) << img.error().format();
    const uint8_t* p = img->row(0);
    const Want& w = want[f];
    EXPECT_EQ(p[0], code(w.x)) << "frame " << f;
    EXPECT_EQ(p[1], code(w.y)) << "frame " << f;
    EXPECT_EQ(p[2], code(w.z)) << "frame " << f;
    EXPECT_EQ(p[4], code(w.w)) << "frame " << f;
    EXPECT_EQ(p[5], code(w.down)) << "frame " << f;
    EXPECT_EQ(p[6], code(w.pressed)) << "frame " << f;
    EXPECT_EQ(p[8], code(w.toggled)) << "frame " << f;
  }
  // A single frame gives what the sequence gave for it.
  CommandResult one =
      run_toyrun("render m.glsl --input in.json --size 3x1 --frame 2 -o one.png", tmp.path());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(read_file(tmp.file("one.png")), read_file(tmp.file("f2.png")));
}

TEST(InputCli, BadTimelineNamesFileEventAndField) {
  TempDir tmp;
  tmp.write("m.glsl", kShader);
  tmp.write("bad.json", R"({"events": [{"frame": 0, "mouse": "down", "x": 1}]})");
  CommandResult r = run_toyrun("render m.glsl --input bad.json -o x.png --size 3x1", tmp.path());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("--input bad.json: events[0].y: expected a number of pixels"),
            std::string::npos)
      << r.err;
  CommandResult both =
      run_toyrun("render m.glsl --input bad.json --mouse 1,2 -o x.png --size 3x1", tmp.path());
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("no --mouse with it"), std::string::npos) << both.err;
}

}  // namespace
}  // namespace toyrun::testing
