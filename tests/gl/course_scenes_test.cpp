// The course's four scenes render on both backends, and the backends agree.
#include <gtest/gtest.h>

#include <cstdlib>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

constexpr const char* kScenes[] = {"raymarch", "hard_shadow", "soft_shadow", "envmap"};

Result<Image> render_scene(Backend backend, const std::string& name, int w, int h) {
  GlFixture gl = make_gl(backend);
  if (!gl.renderer) return make_error(ErrorKind::kRender, gl.error);
  auto scene = load_scene(source_path("shaders/" + name + ".glsl"));
  if (!scene) return std::move(scene).error();
  auto report = gl.renderer->load(*scene);
  if (!report) return std::move(report).error();
  if (Status s = gl.renderer->set_target({w, h, false}); !s) return std::move(s).error();
  if (Status s = gl.renderer->draw({}, 60.0); !s) return std::move(s).error();
  return gl.renderer->read_pixels(PixelFormat::kRGBA8);
}

class CourseScene : public ::testing::TestWithParam<const char*> {};

TEST_P(CourseScene, RendersOnBothBackendsAndTheyAgree) {
  auto egl = render_scene(Backend::kEgl, GetParam(), 160, 90);
  ASSERT_TRUE(egl.ok()) << egl.error().format();
  auto osm = render_scene(Backend::kOsmesa, GetParam(), 160, 90);
  ASSERT_TRUE(osm.ok()) << osm.error().format();
  ASSERT_EQ(egl->bytes.size(), osm->bytes.size());
  // The scene is not blank: the plane is lit (some pixel well above black).
  int brightest = 0, max_diff = 0;
  for (size_t i = 0; i < egl->bytes.size(); ++i) {
    brightest = std::max<int>(brightest, egl->bytes[i] * ((i & 3) != 3));
    max_diff = std::max(max_diff, std::abs(egl->bytes[i] - osm->bytes[i]));
  }
  EXPECT_GT(brightest, 128);
  // Both are llvmpipe behind different APIs; with highp samplers and seamless cube maps on the
  // desktop context they produce the same bytes (measured: identical at 160x90 and 800x450, in
  // RGBA8 and RGBA32F). A difference means one context samples or rounds differently.
  EXPECT_EQ(max_diff, 0) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Scenes, CourseScene, ::testing::ValuesIn(kScenes),
                         [](const auto& info) { return std::string(info.param); });

}  // namespace
}  // namespace toyrun::testing
