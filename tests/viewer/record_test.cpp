// `toyrun view --record FILE`: the mouse and key events the viewer gave the shader, per iFrame,
// replayed by the input timeline (iMouse of every logged frame) and by `render --input` (the
// bytes of the viewer's last frame).
#include <gtest/gtest.h>

#include <cstdlib>

#include "toyrun/image_io.hpp"
#include "toyrun/input_timeline.hpp"
#include "viewer_run.hpp"

namespace toyrun::testing {
namespace {

using nlohmann::json;

bool is_frame(const json& e) { return e["event"] == "frame"; }

TEST(ViewerRecord, RecordedInputReplaysToTheSameFrames) {
  TempDir tmp;
  // Not animated: frames come only from input. Blue: iMouse's signs and the 'A' key's rows.
  std::string shader =
      tmp.write("rec.glsl",
                "#iChannel1 \"keyboard\"\n"
                "void mainImage(out vec4 c, in vec2 f) {\n"
                "  float z = iMouse.z > 0.0 ? 64.0 : (iMouse.z < 0.0 ? 128.0 : 0.0);\n"
                "  float w = iMouse.w > 0.0 ? 32.0 : (iMouse.w < 0.0 ? 16.0 : 0.0);\n"
                "  float a = texelFetch(iChannel1, ivec2(65, 0), 0).r;\n"
                "  float p = texelFetch(iChannel1, ivec2(65, 1), 0).r;\n"
                "  float t = texelFetch(iChannel1, ivec2(65, 2), 0).r;\n"
                "  c = vec4(iMouse.x / 255.0, iMouse.y / 255.0,\n"
                "           (z + w + 8.0 * a + 2.0 * p + 4.0 * t) / 255.0, 1.0);\n"
                "}\n");
  ASSERT_EQ(std::system("command -v xdotool >/dev/null"), 0) << "this test needs xdotool";
  ViewerRun run(tmp, shader, "--record " + tmp.file("rec.json"));
  ASSERT_STARTED(run);
  ASSERT_TRUE(run.next_screenshot(1)) << run.err();

  ASSERT_EQ(run.xdo("mousemove --window %1 10 20 mousedown 1"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("mousemove --window %1 30 12"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("mouseup 1"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("keydown --window %1 a"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();  // row 1 clears
  ASSERT_EQ(run.xdo("keyup --window %1 a"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("key --window %1 F12"), 0);
  json shot;
  auto last = run.next_screenshot(1, &shot);
  ASSERT_TRUE(last) << last.error().message;
  run.xdo("key --window %1 ctrl+q");
  ASSERT_EQ(run.process().wait(std::chrono::seconds(30)), 0) << run.err();

  auto timeline = load_input_timeline(tmp.file("rec.json"));
  ASSERT_TRUE(timeline.ok()) << timeline.error().format();
  ASSERT_GE(timeline->events.size(), 5u);  // down, move, up, A down, A up
  EXPECT_TRUE(timeline->has_keys());
  // Every frame the viewer drew had the iMouse that the timeline gives for its iFrame.
  int frames = 0;
  for (const json& e : read_events(run.log())) {
    if (!is_frame(e)) continue;
    const Mouse m = input_at(*timeline, e["frame"].get<int>()).mouse;
    EXPECT_EQ(e["mouse"], json({m.x, m.y, m.z, m.w})) << "frame " << e["frame"];
    ++frames;
  }
  EXPECT_GE(frames, 7);
  // `render --input` gives the viewer's last frame byte for byte.
  const int frame = shot["frame"].get<int>();
  CommandResult r = run_toyrun("render rec.glsl --input rec.json --size 64x48 --frame " +
                                   std::to_string(frame) + " -o replay.png",
                               tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto want = read_image(tmp.file("replay.png"), ReadAs::kRGBA8);
  ASSERT_TRUE(want);
  EXPECT_TRUE(last->bytes == want->bytes) << "frame " << frame;
  // And it is not the untouched first frame: the replay carried the input.
  EXPECT_NE(pixel(*want, 5, 5), (Rgba{0, 0, 0, 255}));
}

}  // namespace
}  // namespace toyrun::testing
