// The viewer's controls and inputs, driven through the X server with xdotool: pause, step,
// screenshot (the same bytes as `toyrun render` at that time), restart, quit; iMouse's signs and
// the keyboard texture as a shader sees them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "toyrun/image_io.hpp"
#include "viewer_run.hpp"

namespace toyrun::testing {
namespace {

using nlohmann::json;

bool is_frame(const json& e) { return e["event"] == "frame"; }

#define ASSERT_XDOTOOL() \
  ASSERT_EQ(std::system("command -v xdotool >/dev/null"), 0) << "these tests need xdotool"

TEST(ViewerControls, PauseStepScreenshotRestartQuit) {
  TempDir tmp;
  std::string shader = tmp.write("ctl.glsl",
                                 "void mainImage(out vec4 c, in vec2 f) {\n"
                                 "  vec2 uv = f / iResolution.xy;\n"
                                 "  c = vec4(uv, 0.5 + 0.5 * sin(iTime * 3.0 + uv.x * 6.0), 1.0);\n"
                                 "}\n");
  ASSERT_XDOTOOL();
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  ASSERT_TRUE(run.next_screenshot(1)) << run.err();

  ASSERT_EQ(run.xdo("key --window %1 ctrl+p"), 0);
  json paused = run.next_event("control");
  ASSERT_FALSE(paused.is_null()) << run.err();
  EXPECT_EQ(paused["action"], "pause");
  EXPECT_EQ(paused["paused"], true);
  // The last frame before the pause took effect (frames may still be logged after the key was
  // sent but before the viewer read it; none after the control event).
  json last;
  for (const json& e : read_events(run.log())) {
    if (e == paused) break;
    if (is_frame(e)) last = e;
  }
  ASSERT_FALSE(last.is_null());

  // Step: exactly one frame, the next iFrame, 1/60 s later in iTime.
  ASSERT_EQ(run.xdo("key --window %1 ctrl+Right"), 0);
  json step = run.next(is_frame);
  ASSERT_FALSE(step.is_null()) << run.err();
  EXPECT_EQ(step["frame"], last["frame"].get<int>() + 1);
  EXPECT_NEAR(step["time"].get<double>(), last["time"].get<double>() + 1.0 / 60.0, 1e-5);

  // Screenshot of that frame: the bytes `toyrun render` gives at the same time and size.
  ASSERT_EQ(run.xdo("key --window %1 F12"), 0);
  json shot;
  auto img = run.next_screenshot(1, &shot);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(shot["reason"], "control");
  EXPECT_EQ(shot["frame"], step["frame"]);
  char time_text[64];
  std::snprintf(time_text, sizeof time_text, "%.9g", shot["time"].get<double>());
  CommandResult r = run_toyrun(
      "render ctl.glsl -o r.png --size 64x48 --time " + std::string(time_text), tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto want = read_image(tmp.file("r.png"), ReadAs::kRGBA8);
  ASSERT_TRUE(want);
  EXPECT_TRUE(img->bytes == want->bytes) << "screenshot at iTime " << time_text;

  // Restart while paused: one frame at iTime 0, iFrame 0.
  ASSERT_EQ(run.xdo("key --window %1 ctrl+r"), 0);
  json restarted = run.next(is_frame);
  ASSERT_FALSE(restarted.is_null()) << run.err();
  EXPECT_EQ(restarted["frame"], 0);
  EXPECT_EQ(restarted["time"], 0.0);

  // xdotool itself may fail here: the window is gone before it sends the key releases.
  run.xdo("key --window %1 ctrl+q");
  EXPECT_EQ(run.process().wait(std::chrono::seconds(30)), 0) << run.err();
  json exit = run.next_event("exit");
  ASSERT_FALSE(exit.is_null());
  EXPECT_EQ(exit["code"], 0);
}

TEST(ViewerControls, MouseSignsAndKeyboardTextureReachTheShader) {
  TempDir tmp;
  // Not animated (no iTime): frames are drawn only when the mouse or a key changes something.
  // Blue encodes iMouse's signs and the 'A' key: z > 0: 64, z < 0: 128; w > 0: 32, w < 0: 16;
  // 'A' down: 8, 'A' toggled: 4. Integers over 255 come back as those bytes exactly.
  std::string shader = tmp.write(
      "input.glsl",
      "#iChannel1 \"keyboard\"\n"
      "void mainImage(out vec4 c, in vec2 f) {\n"
      "  float z = iMouse.z > 0.0 ? 64.0 : (iMouse.z < 0.0 ? 128.0 : 0.0);\n"
      "  float w = iMouse.w > 0.0 ? 32.0 : (iMouse.w < 0.0 ? 16.0 : 0.0);\n"
      "  float a = texelFetch(iChannel1, ivec2(65, 0), 0).r;\n"
      "  float t = texelFetch(iChannel1, ivec2(65, 2), 0).r;\n"
      "  c = vec4(iMouse.x / 255.0, iMouse.y / 255.0, (z + w + 8.0 * a + 4.0 * t) / 255.0, 1.0);\n"
      "}\n");
  ASSERT_XDOTOOL();
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  auto first = run.next_screenshot(1);
  ASSERT_TRUE(first) << first.error().message;
  EXPECT_EQ(pixel(*first, 5, 5), (Rgba{0, 0, 0, 255}));

  // Press at window (10, 20), top-left origin: Shadertoy's pixel is (10, floor(48 - 20)) = (10,
  // 28), bottom-left origin. The click frame has z > 0 and w > 0, the next frame w < 0.
  ASSERT_EQ(run.xdo("mousemove --window %1 10 20 mousedown 1"), 0);
  json click = run.next(is_frame);
  ASSERT_FALSE(click.is_null()) << run.err();
  EXPECT_EQ(click["mouse"], json({10.0, 28.0, 10.0, 28.0}));
  json held = run.next(is_frame);
  ASSERT_FALSE(held.is_null()) << run.err();
  EXPECT_EQ(held["mouse"], json({10.0, 28.0, 10.0, -28.0}));
  ASSERT_EQ(run.xdo("key --window %1 F12"), 0);
  auto img = run.next_screenshot(1);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(pixel(*img, 5, 5), (Rgba{10, 28, 64 + 16, 255}));

  ASSERT_EQ(run.xdo("mouseup 1"), 0);
  json released = run.next(is_frame);
  ASSERT_FALSE(released.is_null()) << run.err();
  EXPECT_EQ(released["mouse"], json({10.0, 28.0, -10.0, -28.0}));

  // 'A' down: a frame with row 1 (pressed) set, then one more as that row clears.
  ASSERT_EQ(run.xdo("keydown --window %1 a"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("key --window %1 F12"), 0);
  img = run.next_screenshot(1);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(pixel(*img, 5, 5), (Rgba{10, 28, 128 + 16 + 8 + 4, 255}));

  ASSERT_EQ(run.xdo("keyup --window %1 a"), 0);
  ASSERT_FALSE(run.next(is_frame).is_null()) << run.err();
  ASSERT_EQ(run.xdo("key --window %1 F12"), 0);
  img = run.next_screenshot(1);
  ASSERT_TRUE(img) << img.error().message;
  EXPECT_EQ(pixel(*img, 5, 5), (Rgba{10, 28, 128 + 16 + 4, 255}));  // up, still toggled
}

}  // namespace
}  // namespace toyrun::testing
