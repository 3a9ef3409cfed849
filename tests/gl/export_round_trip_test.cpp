// Every course scene (shaders/export/scenes.txt) exported as shadertoy.com JSON and loaded back
// with load_shadertoy_json renders the same bytes as the .glsl it came from, frame by frame,
// through one session. The export's code differs from what toyrun compiles for the .glsl (the
// -D lines are in the code, the prelude's defines are gone), so a pass whose code, channel,
// sampler or order the export got wrong shows up here as different pixels.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "toyrun/scene_export.hpp"

namespace toyrun::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90, kFrames = 3;

std::vector<std::string> course_scenes() {
  std::vector<std::string> names;
  std::ifstream in(source_path("shaders/export/scenes.txt"));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') names.push_back(line);
  }
  return names;
}

// Frames 0..kFrames-1 in order (a buffer's feedback is a history), each read back.
Result<std::vector<Image>> render_frames(Renderer& renderer, const Scene& scene) {
  auto report = renderer.load(scene);
  if (!report) return std::move(report).error();
  if (Status s = renderer.set_target({kWidth, kHeight, false}); !s) return std::move(s).error();
  std::vector<Image> frames;
  for (int f = 0; f < kFrames; ++f) {
    FrameInput input;
    input.timing = fixed_timestep(f, std::nullopt, 60.0);
    if (Status s = renderer.draw(input, 60.0); !s) return std::move(s).error();
    auto image = renderer.read_pixels(PixelFormat::kRGBA8);
    if (!image) return std::move(image).error();
    frames.push_back(std::move(image).value());
  }
  return frames;
}

// Exports shaders/NAME.glsl with `options`, loads the export back and renders both.
void expect_round_trip(const std::string& name, const SceneOptions& options) {
  auto scene = load_scene(source_path("shaders/" + name + ".glsl"), options);
  ASSERT_TRUE(scene.ok()) << scene.error().format();
  auto exported = export_shadertoy_json(*scene);
  ASSERT_TRUE(exported.ok()) << exported.error().format();
  // Media resolve beside the committed export, where the JSON would sit.
  auto back =
      shadertoy_json_from_string(exported->json, source_path("shaders/export/" + name + ".json"));
  ASSERT_TRUE(back.ok()) << back.error().format();
  ASSERT_EQ(back->passes.size(), scene->passes.size());

  GlFixture gl = make_gl();
  ASSERT_NE(gl.renderer, nullptr) << gl.error;
  auto want = render_frames(*gl.renderer, *scene);
  ASSERT_TRUE(want.ok()) << want.error().format();
  auto got = render_frames(*gl.renderer, *back);
  ASSERT_TRUE(got.ok()) << got.error().format();
  for (int f = 0; f < kFrames; ++f) {
    const Image &a = (*want)[f], &b = (*got)[f];
    ASSERT_EQ(a.bytes.size(), b.bytes.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.bytes.size(); ++i) differing += a.bytes[i] != b.bytes[i];
    EXPECT_EQ(differing, 0u) << name << " frame " << f << ": " << differing << " of "
                             << a.bytes.size() << " bytes differ";
  }
  // Not blank: the scene is lit somewhere (a wrong channel binding can render black twice).
  int brightest = 0;
  for (size_t i = 0; i < (*want)[0].bytes.size(); ++i) {
    if ((i & 3) != 3) brightest = std::max<int>(brightest, (*want)[0].bytes[i]);
  }
  EXPECT_GT(brightest, 128) << name;
}

class ExportRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(ExportRoundTrip, RendersTheSameBytesAsTheGlsl) { expect_round_trip(GetParam(), {}); }

// -D defines become #define lines of the exported code: the knobs still take effect (pcf's
// PCF_TAPS picks its grid with #if; envmap's REFLECTIVITY is a value).
TEST(ExportRoundTripDefines, TheKnobsStillTakeEffect) {
  SceneOptions pcf;
  pcf.defines = {{"PCF_TAPS", "4"}, {"PCF_RADIUS", "0.5"}};
  expect_round_trip("pcf", pcf);
  SceneOptions envmap;
  envmap.defines = {{"REFLECTIVITY", "0.9"}};
  expect_round_trip("envmap", envmap);
}

INSTANTIATE_TEST_SUITE_P(Course, ExportRoundTrip, ::testing::ValuesIn(course_scenes()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace toyrun::testing
