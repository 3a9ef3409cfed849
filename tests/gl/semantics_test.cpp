// Shadertoy's uniform and coordinate semantics, checked on exact pixels of small float renders.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

class Semantics : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    gl_ = make_gl(GetParam());
    ASSERT_TRUE(gl_.renderer) << gl_.error;
  }
  Image render(const std::string& body, int w, int h, const FrameInput& in = {}) {
    std::string text = "void mainImage(out vec4 fragColor, in vec2 fragCoord) {\n" + body + "\n}\n";
    auto img = render_text(*gl_.renderer, text, w, h, true, in);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().format());
    return img.ok() ? std::move(img).value() : Image{};
  }
  GlFixture gl_;
};

TEST_P(Semantics, FragCoordIsAtPixelCentresWithYUp) {
  Image img = render("fragColor = vec4(fragCoord, fract(fragCoord));", 4, 3);
  ASSERT_EQ(img.width, 4);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) {
      // Row 0 of the image is the top row; fragCoord.y grows upwards from the bottom row.
      EXPECT_EQ(img.at(x, y, 0), x + 0.5f) << x << "," << y;
      EXPECT_EQ(img.at(x, y, 1), (2 - y) + 0.5f) << x << "," << y;
      EXPECT_EQ(img.at(x, y, 2), 0.5f);
    }
  }
}

TEST_P(Semantics, ImagePassForcesAlphaToOne) {
  Image img = render("fragColor = vec4(0.25, 0.5, 0.75, 0.125);", 2, 2);
  EXPECT_EQ(img.at(1, 1, 0), 0.25f);
  EXPECT_EQ(img.at(1, 1, 3), 1.0f);
}

TEST_P(Semantics, ResolutionHasPixelAspectOne) {
  Image img = render("fragColor = vec4(iResolution, 0.0);", 7, 5);
  EXPECT_EQ(img.at(0, 0, 0), 7.0f);
  EXPECT_EQ(img.at(0, 0, 1), 5.0f);
  EXPECT_EQ(img.at(0, 0, 2), 1.0f);
}

TEST_P(Semantics, MouseIsPassedThroughExactly) {
  FrameInput in;
  in.mouse = Mouse{10.5f, 20.0f, -3.0f, -4.0f};  // released after a click at (3, 4)
  Image img = render("fragColor = iMouse;", 1, 1, in);
  // alpha is forced to 1, so w goes through the green channel of a second render
  EXPECT_EQ(img.at(0, 0, 0), 10.5f);
  EXPECT_EQ(img.at(0, 0, 1), 20.0f);
  EXPECT_EQ(img.at(0, 0, 2), -3.0f);
  Image w = render("fragColor = vec4(iMouse.w);", 1, 1, in);
  EXPECT_EQ(w.at(0, 0, 0), -4.0f);
}

TEST_P(Semantics, TimeFrameAndRates) {
  FrameInput in;
  in.timing = fixed_timestep(90, std::nullopt, 60.0);  // frame 90 at 60 fps: 1.5 s
  Image a = render("fragColor = vec4(iTime, float(iFrame), iTimeDelta, 0);", 1, 1, in);
  EXPECT_EQ(a.at(0, 0, 0), 1.5f);
  EXPECT_EQ(a.at(0, 0, 1), 90.0f);
  EXPECT_FLOAT_EQ(a.at(0, 0, 2), 1.0f / 60.0f);
  Image b = render("fragColor = vec4(iFrameRate, iSampleRate, iChannelTime[2], 0);", 1, 1, in);
  EXPECT_EQ(b.at(0, 0, 0), 60.0f);
  EXPECT_EQ(b.at(0, 0, 1), 44100.0f);
  EXPECT_EQ(b.at(0, 0, 2), 0.0f);
}

TEST_P(Semantics, DateHasYearMonthDaySeconds) {
  FrameInput in;
  in.date = Date{2024.0f, 1.0f, 29.0f, 45296.25f};
  Image img = render("fragColor = iDate;", 1, 1, in);
  EXPECT_EQ(img.at(0, 0, 0), 2024.0f);
  EXPECT_EQ(img.at(0, 0, 1), 1.0f);
  EXPECT_EQ(img.at(0, 0, 2), 29.0f);
}

TEST_P(Semantics, EmptyChannelHasZeroResolution) {
  Image img = render("fragColor = vec4(iChannelResolution[1], 0);", 1, 1);
  EXPECT_EQ(img.at(0, 0, 0), 0.0f);
  EXPECT_EQ(img.at(0, 0, 2), 0.0f);
}

TEST_P(Semantics, UserMacrosCannotBreakTheWrapper) {
  // main() is compiled before the user's code, as on the site.
  Image img = render(
      "fragColor = vec4(0.5);\n}\n#define main() nope\n#define color nope\nvoid f() {", 1, 1);
  EXPECT_EQ(img.at(0, 0, 0), 0.5f);
}

TEST_P(Semantics, NanAndInfSurviveAFloatTarget) {
  Image img = render(
      "int z = int(iTime);\n"
      "fragColor = vec4(intBitsToFloat(0x7fc00000 + z), intBitsToFloat(0x7f800000 + z),\n"
      "                 intBitsToFloat(int(0xff800000u) + z), 1);",
      1, 1);
  EXPECT_TRUE(std::isnan(img.at(0, 0, 0)));
  EXPECT_EQ(img.at(0, 0, 1), INFINITY);
  EXPECT_EQ(img.at(0, 0, 2), -INFINITY);
}

INSTANTIATE_TEST_SUITE_P(Backends, Semantics, ::testing::Values(Backend::kEgl, Backend::kOsmesa),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace toyrun::testing
