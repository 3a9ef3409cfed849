// Frame N of a scene whose buffers read their last frame is what frames 0..N give (as on the
// site): the frames before it are simulated, buffers only; a scene without feedback is not.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

// Buffer A adds 1/255 per frame to what it held; the Image pass shows it.
constexpr const char* kCounter =
    "#iChannel0 \"self\"\n"
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  c = texelFetch(iChannel0, ivec2(f), 0) + vec4(1.0 / 255.0, 0.0, 0.0, 0.0);\n"
    "}\n";
constexpr const char* kShowA =
    "#iChannel0 \"file://a.glsl\"\n"
    "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }\n";

class StatefulFrames : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    gl_ = make_gl(GetParam());
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  // Loads image.glsl from tmp_, simulates the frames before `spec`'s and draws it.
  Result<Image> render(RenderSpec spec, int* simulated) {
    auto scene = load_scene(tmp_.file("image.glsl"));
    if (!scene) return std::move(scene).error();
    auto report = gl_.renderer->load(*scene);
    if (!report) return std::move(report).error();
    if (Status s = gl_.renderer->set_target({2, 2, true}); !s) return std::move(s).error();
    auto n = simulate_frames_before(*gl_.renderer, spec);
    if (!n) return std::move(n).error();
    *simulated = *n;
    if (Status s = gl_.renderer->draw(frame_input(spec, std::nullopt), 30.0); !s) {
      return std::move(s).error();
    }
    return gl_.renderer->read_pixels(PixelFormat::kRGBA32F);
  }
  GlFixture gl_;
  TempDir tmp_;
};

TEST_P(StatefulFrames, FrameNOfAFeedbackBufferIsNPlusOneFramesOfAccumulation) {
  tmp_.write("a.glsl", kCounter);
  tmp_.write("image.glsl", kShowA);
  RenderSpec spec;
  spec.frame = 10;
  int simulated = -1;
  auto img = render(spec, &simulated);
  ASSERT_TRUE(img.ok()) << img.error().format();
  EXPECT_EQ(simulated, 10);
  // Frame 0 reads the cleared buffer and writes 1/255; frame 10 writes 11/255.
  EXPECT_NEAR(img->at(0, 0, 0), 11.0f / 255.0f, 1e-6f);
}

TEST_P(StatefulFrames, ATimeIsItsFrameOfTheFixedTimestep) {
  tmp_.write("a.glsl", kCounter);
  tmp_.write("image.glsl", kShowA);
  RenderSpec spec;
  spec.time = 0.5;  // frame 30 at 60 fps
  int simulated = -1;
  auto img = render(spec, &simulated);
  ASSERT_TRUE(img.ok()) << img.error().format();
  EXPECT_EQ(simulated, 30);
  EXPECT_NEAR(img->at(0, 0, 0), 31.0f / 255.0f, 1e-6f);
}

TEST_P(StatefulFrames, BuffersWithoutFeedbackNeedNoWarmUp) {
  // A reads iFrame but not itself: frame 10 depends on frame 10's inputs alone.
  tmp_.write("a.glsl",
             "void mainImage(out vec4 c, in vec2 f) { c = vec4(float(iFrame) / 255.0); }\n");
  tmp_.write("image.glsl", kShowA);
  RenderSpec spec;
  spec.frame = 10;
  int simulated = -1;
  auto img = render(spec, &simulated);
  ASSERT_TRUE(img.ok()) << img.error().format();
  EXPECT_EQ(simulated, 0);
  EXPECT_NEAR(img->at(0, 0, 0), 10.0f / 255.0f, 1e-6f);
}

// A buffer pass that discards keeps what its render target held: with the site's ping-pong,
// the texture written two frames before (zeros until then). Buffer A writes red at frame 0 and
// discards afterwards: frame 2 writes into frame 0's texture and shows red, frames 1 and 3
// black (as WebGL2 draws it), so a render of frame N runs the frames before it.
TEST_P(StatefulFrames, ADiscardingBufferKeepsTheTextureOfTwoFramesBefore) {
  tmp_.write("a.glsl",
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  if (iFrame > 0) discard;\n"
             "  c = vec4(1, 0, 0, 1);\n"
             "}\n");
  tmp_.write("image.glsl", kShowA);
  for (int frame : {0, 1, 2, 3}) {
    RenderSpec spec;
    spec.frame = frame;
    int simulated = -1;
    auto img = render(spec, &simulated);
    ASSERT_TRUE(img.ok()) << img.error().format();
    EXPECT_EQ(simulated, frame);
    EXPECT_EQ(img->at(0, 0, 0), frame % 2 == 0 ? 1.0f : 0.0f) << "frame " << frame;
  }
}

// A buffer that discards but reads nothing that changes is drawn once: the cleared target
// where it discards, every frame, with nothing to simulate.
TEST_P(StatefulFrames, ADiscardingBufferDrawnOnceNeedsNoWarmUp) {
  tmp_.write("a.glsl",
             "void mainImage(out vec4 c, in vec2 f) {\n"
             "  if (f.x < 1.0) discard;\n"
             "  c = vec4(1, 0, 0, 1);\n"
             "}\n");
  tmp_.write("image.glsl", kShowA);
  RenderSpec spec;
  spec.frame = 5;
  int simulated = -1;
  auto img = render(spec, &simulated);
  ASSERT_TRUE(img.ok()) << img.error().format();
  EXPECT_EQ(simulated, 0);
  EXPECT_EQ(img->at(0, 0, 0), 0.0f);
  EXPECT_EQ(img->at(1, 0, 0), 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Backends, StatefulFrames,
                         ::testing::Values(Backend::kEgl, Backend::kOsmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace toyrun::testing
