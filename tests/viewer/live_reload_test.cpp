// `toyrun view` for real: each test starts its own Xvfb, runs the viewer on a temporary shader,
// edits files the way editors do and checks the viewer's own output (its --event-log and the
// screenshots --screenshot-on-reload writes) for what it runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"
#include "viewer_run.hpp"

namespace toyrun::testing {
namespace {

using nlohmann::json;

// Expect every pixel of the screenshot to be `want` (the shaders below are solid colours).
void expect_solid(const Result<Image>& img, Rgba want) {
  ASSERT_TRUE(img) << img.error().message;
  ASSERT_EQ(img->width, 64);
  ASSERT_EQ(img->height, 48);
  EXPECT_EQ(pixel(*img, 0, 0), want);
  EXPECT_EQ(pixel(*img, 63, 47), want);
  EXPECT_EQ(pixel(*img, 31, 20), want);
}

TEST(ViewerLiveReload, RewriteBreakFixAndEditorStyleSaves) {
  TempDir tmp;
  std::string shader = tmp.write("live.glsl", solid("1.0, 0.0, 0.0"));
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);

  json start = run.next_event("start");
  ASSERT_FALSE(start.is_null()) << run.err();
  expect_solid(run.next_screenshot(1), {255, 0, 0, 255});

  // 1. A plain rewrite of the file: the new program runs.
  write_in_place(shader, solid("0.0, 1.0, 0.0"));
  expect_solid(run.next_screenshot(2), {0, 255, 0, 255});

  // 2. A broken save: `nope` is undeclared on line 3.
  write_in_place(shader,
                 "void mainImage(out vec4 c, in vec2 f) {\n"
                 "  // line 2\n"
                 "  c = vec4(0.0, 0.0, 1.0, 1.0) + nope;\n"
                 "}\n");
  json failed = run.next([](const json& e) { return e["event"] == "load" && e["ok"] == false; });
  ASSERT_FALSE(failed.is_null()) << run.err();
  EXPECT_EQ(failed["kind"], "compile error");
  ASSERT_GE(failed["diagnostics"].size(), 1u) << failed.dump();
  const json& d = failed["diagnostics"][0];
  EXPECT_EQ(std::filesystem::path(d["file"].get<std::string>()).filename(), "live.glsl");
  EXPECT_EQ(d["line"], 3) << failed.dump();
  EXPECT_NE(d["message"].get<std::string>().find("nope"), std::string::npos) << failed.dump();
  // The old (green) program keeps running: the next frame is still generation 2 and green.
  expect_solid(run.next_screenshot(2), {0, 255, 0, 255});
  // The same diagnostic on stderr, in the CLI's file:line:col form.
  EXPECT_NE(run.err().find("live.glsl:3:"), std::string::npos) << run.err();

  // 3. The next good save recovers.
  write_in_place(shader, solid("0.0, 0.0, 1.0"));
  expect_solid(run.next_screenshot(3), {0, 0, 255, 255});

  // 4. Editor style: delete the file, then create it again. The directory watch survives.
  std::filesystem::remove(shader);
  write_in_place(shader, solid("1.0, 1.0, 0.0"));
  expect_solid(run.next_screenshot(4), {255, 255, 0, 255});

  // 5. Editor style: write a temporary file and rename it over the shader.
  write_in_place(tmp.file(".live.glsl.tmp"), solid("1.0, 0.0, 1.0"));
  std::filesystem::rename(tmp.file(".live.glsl.tmp"), shader);
  expect_solid(run.next_screenshot(5), {255, 0, 255, 255});

  EXPECT_TRUE(run.process().running()) << run.err();
}

TEST(ViewerLiveReload, IncludesAndChannelImagesAreWatched) {
  TempDir tmp;
  auto write_texture = [&](uint8_t green) {
    Image img = Image::make(1, 1, PixelFormat::kRGBA8);
    img.bytes = {0, green, 0, 255};
    return write_image(tmp.file("tex/green.png"), img);
  };
  std::filesystem::create_directories(tmp.file("tex"));
  ASSERT_TRUE(write_texture(128));
  tmp.write("lib/tint.glsl", "float tint() { return 1.0; }\n");
  std::string shader = tmp.write("main.glsl",
                                 "#include \"lib/tint.glsl\"\n"
                                 "#iChannel0 \"file://tex/green.png\"\n"
                                 "void mainImage(out vec4 c, in vec2 f) {\n"
                                 "  c = vec4(tint(), texture(iChannel0, vec2(0.5)).g, 0.0, 1.0);\n"
                                 "}\n");
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  // A 1x1 texture samples as its one texel: green 128 passes through unchanged.
  expect_solid(run.next_screenshot(1), {255, 128, 0, 255});

  tmp.write("lib/tint.glsl", "float tint() { return 0.0; }\n");  // the include changes
  expect_solid(run.next_screenshot(2), {0, 128, 0, 255});

  ASSERT_TRUE(write_texture(255));  // the image changes (write_image renames a temp file over it)
  json e;
  expect_solid(run.next_screenshot(3, &e), {0, 255, 0, 255});
}

TEST(ViewerLiveReload, BufferPassFilesAreWatched) {
  TempDir tmp;
  tmp.write("buf.glsl", solid("0.0, 0.0, 1.0"));
  std::string shader = tmp.write("image.glsl",
                                 "#iChannel0 \"file://buf.glsl\"\n"
                                 "void mainImage(out vec4 c, in vec2 f) {\n"
                                 "  c = texelFetch(iChannel0, ivec2(f), 0);\n"
                                 "}\n");
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  json load = run.next_event("load");
  ASSERT_EQ(load["ok"], true) << load.dump() << run.err();
  // The buffer reads nothing that changes between frames: drawn once and kept, so the scene is
  // static (drawn for its load and for each reload only).
  EXPECT_EQ(load["continuous"], false);
  expect_solid(run.next_screenshot(1), {0, 0, 255, 255});
  tmp.write("buf.glsl", solid("1.0, 1.0, 1.0"));
  expect_solid(run.next_screenshot(2), {255, 255, 255, 255});
}

TEST(ViewerLiveReload, StaticShaderIsDrawnOnceAnimatedOneKeepsDrawing) {
  // With --exit-after the viewer quits by itself; a shader that reads no time input is drawn for
  // its load only, while one that reads iTime is drawn frame after frame in the same window time.
  auto frames_of = [](const std::string& text) {
    TempDir tmp;
    std::string shader = tmp.write("s.glsl", text);
    Xvfb xvfb;
    EXPECT_TRUE(xvfb.ok()) << xvfb.error();
    ChildProcess p({TOYRUN_BINARY, "view", shader, "--size", "32x24", "--event-log",
                    tmp.file("ev.jsonl"), "--no-vsync", "--exit-after", "1.5"},
                   tmp.path(), xvfb.display(), tmp.file("out.txt"), tmp.file("err.txt"));
    EXPECT_EQ(p.wait(std::chrono::seconds(60)), 0) << read_file(tmp.file("err.txt"));
    int frames = 0;
    for (const json& ev : read_events(tmp.file("ev.jsonl"))) frames += ev["event"] == "frame";
    return frames;
  };
  EXPECT_EQ(frames_of(solid("0.2, 0.4, 0.6")), 1);
  EXPECT_GT(frames_of("void mainImage(out vec4 c, in vec2 f) { c = vec4(fract(iTime)); }\n"), 2);
}

// --max-frames counts drawn frames; a static shader is drawn once and then waits for a reload,
// so the run ends after that frame instead of never.
TEST(ViewerLiveReload, MaxFramesEndsAStaticShadersRunAfterItsOneFrame) {
  TempDir tmp;
  std::string shader = tmp.write("s.glsl", solid("0.2, 0.4, 0.6"));
  Xvfb xvfb;
  ASSERT_TRUE(xvfb.ok()) << xvfb.error();
  ChildProcess p({TOYRUN_BINARY, "view", shader, "--size", "32x24", "--event-log",
                  tmp.file("ev.jsonl"), "--no-vsync", "--max-frames", "5"},
                 tmp.path(), xvfb.display(), tmp.file("out.txt"), tmp.file("err.txt"));
  EXPECT_EQ(p.wait(std::chrono::seconds(30)), 0) << read_file(tmp.file("err.txt"));
  int frames = 0;
  for (const json& ev : read_events(tmp.file("ev.jsonl"))) frames += ev["event"] == "frame";
  EXPECT_EQ(frames, 1);
}

TEST(ViewerLiveReload, ScreenshotHasTheSamePixelsAsRenderAtThatTime) {
  TempDir tmp;
  std::string shader = tmp.write("anim.glsl",
                                 "void mainImage(out vec4 c, in vec2 f) {\n"
                                 "  vec2 uv = f / iResolution.xy;\n"
                                 "  c = vec4(uv, 0.5 + 0.5 * sin(iTime * 3.0 + uv.x * 6.0), 1.0);\n"
                                 "}\n");
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  json shot;
  auto img = run.next_screenshot(1, &shot);
  ASSERT_TRUE(img) << img.error().message;
  // The event's time is the float iTime the frame used; %.9g gives the same float back.
  char time_text[64];
  std::snprintf(time_text, sizeof time_text, "%.9g", shot["time"].get<double>());
  CommandResult r = run_toyrun(
      "render anim.glsl -o r.png --size 64x48 --time " + std::string(time_text), tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto want = read_image(tmp.file("r.png"), ReadAs::kRGBA8);
  ASSERT_TRUE(want);
  ASSERT_EQ(img->bytes.size(), want->bytes.size());
  EXPECT_TRUE(img->bytes == want->bytes)
      << "screenshot at iTime " << time_text << " differs from toyrun render";
}

TEST(ViewerLiveReload, ResizeAndResolutionScaleChangeTheTarget) {
  TempDir tmp;
  std::string shader = tmp.write("size.glsl", solid("0.0, 0.5, 1.0"));
  ViewerRun run(tmp, shader);
  ASSERT_STARTED(run);
  auto is_frame = [](const json& e) { return e["event"] == "frame"; };
  json first = run.next(is_frame);
  ASSERT_FALSE(first.is_null()) << run.err();
  EXPECT_EQ(first["size"], json({64, 48}));
  // Ctrl+- steps the scale from 1 to 0.75: the target is 48x36 and the static shader is drawn
  // again for the new size.
  ASSERT_EQ(run.xdo("key --window %1 ctrl+minus"), 0);
  json scaled = run.next(is_frame);
  ASSERT_FALSE(scaled.is_null()) << run.err();
  EXPECT_EQ(scaled["size"], json({48, 36}));
  // A window resized to 40x20 (no window manager under Xvfb: it takes the size as asked).
  ASSERT_EQ(run.xdo("windowsize %1 40 20"), 0);
  json resized = run.next(is_frame);
  ASSERT_FALSE(resized.is_null()) << run.err();
  EXPECT_EQ(resized["size"], json({30, 15}));  // 40x20 at scale 0.75
}

TEST(ViewerLiveReload, HangingFrameIsStoppedByTheTimeout) {
  TempDir tmp;
  // As in the render CLI test: tens of seconds per frame at 512x512 on llvmpipe.
  std::string shader =
      tmp.write("hang.glsl",
                "void mainImage(out vec4 c, in vec2 f) {\n"
                "  float x = f.x;\n"
                "  for (;;) { x = sin(x) * 1.0001 + cos(x * 1.3); if (x > 1e30) break; }\n"
                "  c = vec4(x);\n"
                "}\n");
  Xvfb xvfb;
  ASSERT_TRUE(xvfb.ok()) << xvfb.error();
  ChildProcess p({TOYRUN_BINARY, "view", shader, "--size", "512x512", "--timeout", "1"}, tmp.path(),
                 xvfb.display(), tmp.file("out.txt"), tmp.file("err.txt"));
  EXPECT_EQ(p.wait(std::chrono::seconds(90)), 6);
  std::string err = read_file(tmp.file("err.txt"));
  EXPECT_NE(err.find("did not finish a frame within 1 s"), std::string::npos) << err;
}

TEST(ViewerLiveReload, NoDisplayIsAClearErrorSuggestingRender) {
  TempDir tmp;
  std::string shader = tmp.write("s.glsl", solid("1.0, 0.0, 0.0"));
  ChildProcess p({TOYRUN_BINARY, "view", shader}, tmp.path(), "", tmp.file("out.txt"),
                 tmp.file("err.txt"));
  EXPECT_EQ(p.wait(std::chrono::seconds(30)), 5);
  std::string err = read_file(tmp.file("err.txt"));
  EXPECT_NE(err.find("no display"), std::string::npos) << err;
  EXPECT_NE(err.find("toyrun render"), std::string::npos) << err;
}

}  // namespace
}  // namespace toyrun::testing
