#include "toyrun/validate.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace toyrun {
namespace {

// Lines 1-8 of every test shader; user code starts on line 9.
constexpr const char* kHeader =
    "#version 300 es\n"
    "precision highp float;\n"
    "uniform float iTime;\n"
    "uniform vec3 iResolution;\n"
    "uniform sampler2D iChannel0;\n"
    "uniform sampler2D iChannel1;\n"
    "uniform vec3 iChannelResolution[4];\n"
    "out vec4 o;\n";

bool any_message_contains(const std::vector<RawDiagnostic>& raw, const std::string& text) {
  for (const RawDiagnostic& d : raw) {
    if (d.message.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(Validate, ValidShaderReflectsOnlyUsedUniforms) {
  ValidationResult r = validate_fragment(std::string(kHeader) +
                                         "void main() {\n"
                                         "  vec2 uv = gl_FragCoord.xy / iResolution.xy;\n"
                                         "  o = texture(iChannel0, uv) * sin(iTime)\n"
                                         "    + iChannelResolution[1].x;\n"
                                         "}\n");
  ASSERT_TRUE(r.ok) << r.info_log;
  EXPECT_TRUE(r.raw.empty()) << r.info_log;
  const std::set<std::string> expected = {"iTime", "iResolution", "iChannel0",
                                          "iChannelResolution"};
  EXPECT_EQ(r.reflection.uniforms, expected);
  EXPECT_TRUE(r.reflection.uses("iChannel0"));
  EXPECT_FALSE(r.reflection.uses("iChannel1"));  // declared but unused
}

TEST(Validate, ReflectsStructAndBlockMembers) {
  ValidationResult r = validate_fragment(
      "#version 300 es\n"
      "precision highp float;\n"
      "struct S { float a; float b; };\n"
      "uniform S s;\n"
      "uniform Params { float gain; vec2 unused_member; };\n"
      "out vec4 o;\n"
      "void main() { o = vec4(s.a * gain); }\n");
  ASSERT_TRUE(r.ok) << r.info_log;
  EXPECT_TRUE(r.reflection.uses("s"));
  EXPECT_TRUE(r.reflection.uses("s.a"));
  EXPECT_FALSE(r.reflection.uses("s.b"));
  EXPECT_TRUE(r.reflection.uses("gain"));
  EXPECT_TRUE(r.reflection.uses("Params"));
}

TEST(Validate, SwizzleErrorHasItsLine) {
  ValidationResult r = validate_fragment(std::string(kHeader) +
                                         "void main() {\n"            // line 9
                                         "  vec3 e = vec3(iTime);\n"  // line 10
                                         "  o = vec4(e.hxx, 1.0);\n"  // line 11
                                         "}\n");
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.raw.empty()) << r.info_log;
  EXPECT_EQ(r.raw[0].severity, Severity::kError);
  EXPECT_EQ(r.raw[0].line, 11);
  EXPECT_NE(r.raw[0].message.find("'hxx'"), std::string::npos) << r.raw[0].message;
  EXPECT_NE(r.info_log.find("hxx"), std::string::npos);
  EXPECT_TRUE(r.reflection.uniforms.empty());
}

TEST(Validate, LineDirectiveMakesLinesUserRelative) {
  ValidationResult r = validate_fragment(std::string(kHeader) +
                                         "void mainImage(out vec4 c, in vec2 p);\n"
                                         "void main() { mainImage(o, gl_FragCoord.xy); }\n"
                                         "#line 1\n"
                                         "void mainImage(out vec4 c, in vec2 p) {\n"  // 1
                                         "  vec2 uv = p / iResolution.xy;\n"          // 2
                                         "  c = vec4(undeclared_thing);\n"            // 3
                                         "}\n");
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.raw.empty()) << r.info_log;
  EXPECT_EQ(r.raw[0].line, 3);
  EXPECT_TRUE(any_message_contains(r.raw, "undeclared_thing")) << r.info_log;
}

TEST(Validate, MissingMainFailsAtLink) {
  ValidationResult r =
      validate_fragment(std::string(kHeader) + "void notMain() { o = vec4(iTime); }\n");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.info_log.find("Linking"), std::string::npos) << r.info_log;
  ASSERT_EQ(r.raw.size(), 1u) << r.info_log;
  EXPECT_EQ(r.raw[0].line, 0);
  EXPECT_NE(r.raw[0].message.find("entry point"), std::string::npos) << r.raw[0].message;
}

TEST(Validate, MissingMainImageBodyFailsAtLink) {
  // The wrapper declares and calls mainImage; a shader that never defines it parses fine.
  ValidationResult r =
      validate_fragment(std::string(kHeader) +
                        "void mainImage(out vec4 c, in vec2 p);\n"
                        "void main() { mainImage(o, gl_FragCoord.xy); }\n"
                        "#line 1\n"
                        "void mainimage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(any_message_contains(r.raw, "mainImage")) << r.info_log;
}

TEST(Validate, RejectsWhatWebGl2Rejects) {
  // ES 3.00 has no implicit int -> float conversion (desktop GLSL 3.30 would accept this).
  ValidationResult r =
      validate_fragment(std::string(kHeader) + "void main() { float x = 1; o = vec4(x); }\n");
  EXPECT_FALSE(r.ok);
  ASSERT_FALSE(r.raw.empty());
  EXPECT_EQ(r.raw[0].line, 9);
}

TEST(Validate, ConcurrentCallsAreIndependent) {
  const std::string good = std::string(kHeader) + "void main() { o = vec4(iTime); }\n";
  const std::string bad = std::string(kHeader) + "void main() { o = vec4(iTime).hxxx; }\n";
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20; ++i) {
        bool want_ok = (i + t) % 2 == 0;
        ValidationResult r = validate_fragment(want_ok ? good : bad);
        bool right =
            r.ok == want_ok && (want_ok ? r.reflection.uniforms == std::set<std::string>{"iTime"}
                                        : !r.raw.empty() && r.raw[0].line == 9);
        if (!right) ++failures;
      }
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
}

// Not a timing assertion: prints how long one validation of a ~100-line shader takes.
TEST(Validate, HundredLineShaderTiming) {
  std::string shader = std::string(kHeader) +
                       "void mainImage(out vec4 c, in vec2 p);\n"
                       "void main() { mainImage(o, gl_FragCoord.xy); }\n"
                       "#line 1\n";
  for (int i = 0; i < 20; ++i) {
    const std::string n = std::to_string(i);
    shader += "float sdf" + n +
              "(vec3 p) {\n"
              "  vec3 q = abs(p) - vec3(0.5 + 0.01 * " +
              n +
              ".0);\n"
              "  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);\n"
              "}\n";
  }
  shader +=
      "float map(vec3 p) {\n"
      "  float d = 1e9;\n";
  for (int i = 0; i < 20; ++i) shader += "  d = min(d, sdf" + std::to_string(i) + "(p));\n";
  shader +=
      "  return d;\n"
      "}\n"
      "void mainImage(out vec4 c, in vec2 p) {\n"
      "  vec2 uv = (2.0 * p - iResolution.xy) / iResolution.y;\n"
      "  vec3 ro = vec3(0.0, 0.0, -3.0 + sin(iTime));\n"
      "  vec3 rd = normalize(vec3(uv, 1.5));\n"
      "  float t = 0.0;\n"
      "  for (int i = 0; i < 128; ++i) { float d = map(ro + rd * t); if (d < 1e-3) break;"
      " t += d; }\n"
      "  c = vec4(vec3(exp(-0.2 * t)), 1.0) * texture(iChannel0, uv);\n"
      "}\n";
  int lines = 0;
  for (char ch : shader) lines += ch == '\n';
  ASSERT_GE(lines, 100);

  ValidationResult warmup = validate_fragment(shader);
  ASSERT_TRUE(warmup.ok) << warmup.info_log;
  constexpr int kRuns = 10;
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kRuns; ++i) {
    ValidationResult r = validate_fragment(shader);
    ASSERT_TRUE(r.ok);
  }
  double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      kRuns;
  std::cout << "validate_fragment, " << lines << "-line shader: " << ms << " ms per call\n";
  RecordProperty("validate_ms", std::to_string(ms));
}

}  // namespace
}  // namespace toyrun
