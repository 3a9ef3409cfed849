// Scene::perturb through the driver and the stress battery's chaos check: a sin hash moves when
// its builtins change by a few ulps (chaotic), a smooth shader does not (stable), the check
// reaches every pass, and a perturbed shader's errors keep the user's own line:col.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "toyrun/harness/golden_check.hpp"
#include "toyrun/harness/stress.hpp"

namespace toyrun::testing {
namespace {

const char* kHash =
    "float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }\n"
    "void mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(hash(floor(f))), 1.0); }\n";
// sin and pow of slowly varying arguments: scaling their results by 1e-4 moves a channel by at
// most 1e-4, far under 1/255.
const char* kSmooth =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  vec2 uv = f / iResolution.xy;\n"
    "  c = vec4(0.5 + 0.4 * sin(6.2831 * uv.x), pow(uv.y, 2.0), sqrt(uv.x * uv.y), 1.0);\n"
    "}\n";

double figure(const StressRow& row, const std::string& name) {
  for (const auto& [k, v] : row.figures) {
    if (k == name) return v;
  }
  ADD_FAILURE() << "no figure " << name << " in " << row.label;
  return -1;
}

class Chaos : public ::testing::Test {
 protected:
  void SetUp() override {
    gl_ = make_gl();
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  Image render(const std::string& text, double perturb) {
    SceneOptions o;
    o.perturb = perturb;
    auto img = render_text(*gl_.renderer, text, 64, 32, true, {}, "chaos.glsl", o);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
    return img.ok() ? std::move(img).value() : Image{};
  }
  StressCheck chaos_of(const std::string& text) {
    auto scene = scene_from_string(text, "chaos.glsl");
    EXPECT_TRUE(scene.ok());
    StressOptions o;
    o.spec.target = {64, 32, false};
    o.auto_knobs = false;
    o.times = {0};
    auto report = run_stress(*gl_.session, *scene, o);
    EXPECT_TRUE(report.ok()) << (report.ok() ? "" : report.error().format());
    if (report.ok()) {
      for (const StressCheck& c : report->checks) {
        if (c.name == "chaos") return c;
      }
    }
    ADD_FAILURE() << "no chaos check in the report";
    return {};
  }
  GlFixture gl_;
};

TEST_F(Chaos, ThePerturbationMovesASinHash) {
  const Image base = render(kHash, 0), again = render(kHash, 0), moved = render(kHash, 1e-6);
  // Unperturbed renders agree with each other exactly; the perturbed one moves most pixels.
  EXPECT_EQ(fraction_over(again, base, 0, CheckChannel::kAll), 0);
  EXPECT_GT(fraction_over(moved, base, 1.0 / 255, CheckChannel::kAll), 0.5);
}

TEST_F(Chaos, ASinHashIsChaotic) {
  StressCheck c = chaos_of(kHash);
  EXPECT_EQ(c.classification, "chaotic") << c.summary;
  EXPECT_EQ(c.verdict, Verdict::kWarn);
  ASSERT_EQ(c.rows.size(), 4u);                                   // e = 1e-7, 1e-6, 1e-5, 1e-4
  EXPECT_GT(figure(c.rows[1], "moved"), 0.5) << c.rows[1].label;  // 8-bit, at 1e-6
  EXPECT_FALSE(c.heatmap.empty());
}

TEST_F(Chaos, ASmoothShaderIsStable) {
  StressCheck c = chaos_of(kSmooth);
  EXPECT_EQ(c.classification, "stable") << c.summary;
  EXPECT_EQ(c.verdict, Verdict::kPass);
  for (const StressRow& row : c.rows) {
    EXPECT_EQ(figure(row, "moved"), 0) << row.label;       // 8-bit
    EXPECT_LT(figure(row, "max_abs"), 2e-4) << row.label;  // about e
  }
  // Yet the perturbation reached it: at 1e-4 the float output is not the same.
  EXPECT_GT(fraction_over(render(kSmooth, 1e-4), render(kSmooth, 0), 0, CheckChannel::kAll), 0.1);
}

TEST_F(Chaos, EveryPassIsPerturbedCommonAndBuffersToo) {
  // The hash lives in a buffer pass that the image only displays.
  TempDir tmp;
  tmp.write("buf.glsl",
            "float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); "
            "}\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(vec3(hash(floor(f))), 1.0); }\n");
  const std::string image =
      "#iChannel0 \"file://buf.glsl\"\n"
      "void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }\n";
  const std::string path = tmp.write("image.glsl", image);
  auto draw = [&](double e) {
    SceneOptions o;
    o.perturb = e;
    auto img = render_text(*gl_.renderer, image, 32, 16, true, {}, path, o);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
    return img.ok() ? std::move(img).value() : Image{};
  };
  EXPECT_GT(fraction_over(draw(1e-6), draw(0), 1.0 / 255, CheckChannel::kAll), 0.5);
}

TEST_F(Chaos, PerturbedErrorsKeepTheUsersLineAndColumn) {
  const std::string text =
      "void mainImage(out vec4 c, in vec2 f) {\n"
      "  float a = sin(f.x);\n"
      "  c = vec4(pow(a, 2.0) + undefinedThing);\n"
      "}\n";
  auto first_error = [&](double e) {
    SceneOptions o;
    o.perturb = e;
    auto scene = scene_from_string(text, "broken.glsl", o);
    EXPECT_TRUE(scene.ok());
    auto loaded = gl_.renderer->load(*scene);
    EXPECT_FALSE(loaded.ok());
    if (!loaded.ok()) {
      for (const Diagnostic& d : loaded.error().diagnostics) {
        if (d.severity == Severity::kError) return d;
      }
    }
    return Diagnostic{};
  };
  const Diagnostic plain = first_error(0), perturbed = first_error(1e-5);
  EXPECT_EQ(plain.file, "broken.glsl");
  EXPECT_EQ(plain.line, 3);
  EXPECT_EQ(perturbed.format(), plain.format());
}

}  // namespace
}  // namespace toyrun::testing
