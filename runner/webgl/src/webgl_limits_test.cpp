// WebGL's limits. The boundaries are what the Chromium 156 of the reference machine (ANGLE's AST
// path) does with the same code wrapped like the site's (docs/webgl-semantics.md, "WebGL's
// limits"): each "refused" case was refused there, each "accepted" one compiled.
#include "toyrun/webgl_limits.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "toyrun/compile_pipeline.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {
namespace {

std::vector<RawDiagnostic> check(const std::string& code) {
  auto src = load_source_from_string(code, "a.glsl");
  EXPECT_TRUE(src.ok());
  if (!src.ok()) return {};
  const WrappedSource w = wrap_source(*src, nullptr, {});
  return check_webgl_limits(w.text, w.user_first_line);
}

// The first message with its place: "3:5 Expression too complex. (...", or "" when none.
std::string first(const std::string& code) {
  std::vector<RawDiagnostic> d = check(code);
  if (d.empty()) return "";
  return std::to_string(d[0].line) + ":" + std::to_string(d[0].column) + " " + d[0].message;
}

bool starts(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string repeat(const std::string& s, int n, const std::string& sep = "") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? sep : "") + s;
  return out;
}

// mainImage with `float x = EXPR;` on line 3, column 3.
std::string with_expr(const std::string& expr) {
  return "void mainImage(out vec4 c, in vec2 f) {\n  float a = f.x * 0.001; vec2 v = f;\n"
         "  float x = " +
         expr + ";\n  c = vec4(x);\n}\n";
}

std::string body(const std::string& code) {
  return "void mainImage(out vec4 c, in vec2 f) {\n  c = vec4(0);\n" + code + "\n}\n";
}

TEST(WebglLimits, SumChains) {
  EXPECT_EQ(first(with_expr(repeat("a", 252, " + "))), "");  // 251 '+'
  EXPECT_EQ(first(with_expr(repeat("a", 253, " + "))),
            "3:3 Expression too complex. (WebGL: ANGLE refuses a shader whose syntax tree is "
            "deeper than 256 levels; here it is at least 257)");
  EXPECT_TRUE(starts(first(with_expr(repeat("a", 20000, " + "))), "3:3 Expression too complex."));
  // Constants fold while ANGLE parses: no depth at all. Mesa's compiler does not fold first: it
  // crashed on 20,000 of them (16,000 rendered), which toyrun refuses on its own account.
  EXPECT_EQ(first(with_expr(repeat("1.0", 10001, " + "))), "");
  EXPECT_EQ(first(with_expr(repeat("1.0", 10002, " + "))),
            "3:3 expression too long for the GL driver here: more than 10000 operators in a chain "
            "(toyrun's limit, not WebGL's: ANGLE folds a chain of constants, Mesa's GLSL compiler "
            "recurses once per operator and crashes near 20000)");
  EXPECT_EQ(first("const float k = 2.0;\n" + with_expr(repeat("k", 300, " + "))), "");
  EXPECT_EQ(first("const float k = " + repeat("1.0", 300, " + ") + ";\n" + with_expr("a + k")), "");
  EXPECT_NE(first(with_expr(repeat("a*a", 300, " + "))), "");
  // An assignment statement and a return take one more.
  EXPECT_EQ(first(body("float a = f.x; float x; x = " + repeat("a", 253, " + ") + ";")), "");
  EXPECT_NE(first(body("float a = f.x; float x; x = " + repeat("a", 254, " + ") + ";")), "");
  EXPECT_EQ(
      first("float r(float a) { return " + repeat("a", 253, " + ") + "; }\n" + with_expr("r(a)")),
      "");
  EXPECT_TRUE(starts(
      first("float r(float a) { return " + repeat("a", 254, " + ") + "; }\n" + with_expr("r(a)")),
      "1:20 Expression too complex."));
}

TEST(WebglLimits, NestedExpressions) {
  for (const std::string& deep :
       {repeat("- ", 300) + "a", repeat("-(", 300) + "a" + repeat(")", 300),
        repeat("sin(", 300) + "a" + repeat(")", 300),
        repeat("float(", 300) + "a" + repeat(")", 300),
        "vec2(" + repeat("vec2(", 299) + "v" + repeat(")", 300) + ".x",
        repeat(" a > 0.5 ? a : ", 300) + "a", "(" + repeat(" a = ", 300) + "a)"}) {
    EXPECT_TRUE(starts(first(with_expr(deep)), "3:3 Expression too complex."))
        << deep.substr(0, 20);
  }
  EXPECT_TRUE(starts(first("float g(float y) { return y; }\n" +
                           with_expr(repeat("g(", 300) + "a" + repeat(")", 300))),
                     "4:3 Expression too complex."));
  // No node: parentheses, swizzles of swizzles; ?: with a constant condition folds.
  EXPECT_EQ(first(with_expr(repeat("(", 9000) + "a" + repeat(")", 9000))), "");
  EXPECT_EQ(first(with_expr("v" + repeat(".xy", 300) + ".x")), "");
  EXPECT_EQ(first(with_expr(repeat(" a > 0.5 ? a : true ? a : ", 200) + "a")), "");
}

TEST(WebglLimits, NestedStatements) {
  auto blocks = [](int n, const std::string& inside) {
    return "void mainImage(out vec4 c, in vec2 f) {\n" + repeat("{", n) + inside + repeat("}", n) +
           "\nc = vec4(1); }\n";
  };
  EXPECT_EQ(first(blocks(254, "")), "");
  EXPECT_EQ(first(blocks(255, "")).substr(0, 45), "2:255 Expression too complex. (WebGL: ANGLE r");
  EXPECT_EQ(first(blocks(251, "c = vec4(1);")), "");
  EXPECT_TRUE(starts(first(blocks(255, "c = vec4(1);")), "2:"));
  EXPECT_NE(first(body(repeat("if (f.x > 0.0) {", 130) + "c = vec4(1);" + repeat("}", 130))), "");
  EXPECT_NE(
      first(body(repeat("for (int i = 0; i < 2; i++) {", 127) + "c.x += 1.0;" + repeat("}", 127))),
      "");
  const std::string elif = "if (f.x < 0.0) c.x = 1.0;";
  EXPECT_EQ(first(body(elif + repeat(" else if (f.x < 1.0) { c.x = 1.0; }", 100))), "");
  EXPECT_NE(first(body(elif + repeat(" else if (f.x < 1.0) { c.x = 1.0; }", 130))), "");
  // A struct's braces are no block.
  EXPECT_EQ(first(blocks(250, "struct S { float a; }; S s = S(1.0); c = vec4(s.a);")), "");
}

std::string call_chain(int n, const std::string& top_call) {
  std::string fs = "float f0(float x) { return x; }\n";
  for (int i = 1; i < n; ++i) {
    fs += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) +
          "(x) + 1.0; }\n";
  }
  return fs + "void mainImage(out vec4 c, in vec2 f) { c = vec4(" + top_call + "(f.x)); }\n";
}

TEST(WebglLimits, CallDepth) {
  EXPECT_EQ(first(call_chain(254, "f253")), "");
  // main() (the prelude's) is one too deep: the message names it, the place is mainImage.
  EXPECT_EQ(first(call_chain(255, "f254")),
            "256:6 Call stack too deep (larger than 256) in function: main (WebGL: ANGLE refuses "
            "chains of more than 256 nested function calls, the site's main() included)");
  EXPECT_TRUE(starts(first(call_chain(256, "f255")),
                     "257:6 Call stack too deep (larger than 256) in function: mainImage"));
  EXPECT_TRUE(starts(first(call_chain(300, "f299")),
                     "257:7 Call stack too deep (larger than 256) in function: f256 "));
}

std::string local_array(const std::string& decl) {
  return "void mainImage(out vec4 c, in vec2 f) {\n  " + decl + "\n  c = vec4(0);\n}\n";
}

TEST(WebglLimits, PrivateVariables) {
  EXPECT_EQ(first(local_array("float big[16383];")), "");
  EXPECT_EQ(first(local_array("float big[16384];")),
            "2:9 'big' : Size of declared private variable exceeds implementation-defined limit "
            "(65536 bytes; WebGL refuses a local, global, const or parameter of 65536 bytes or "
            "more)");
  EXPECT_TRUE(starts(first(local_array("float big[65536];")), "2:9 'big' : Size of declared"));
  EXPECT_EQ(first(local_array("vec3 big[5461];")), "");
  EXPECT_NE(first(local_array("vec3 big[5462];")), "");
  EXPECT_EQ(first(local_array("mat2x3 big[2730];")), "");
  EXPECT_NE(first(local_array("mat2x3 big[2731];")), "");
  EXPECT_NE(first(local_array("bool big[16384];")), "");
  EXPECT_NE(first("struct S { vec3 p; float r; };\n" + local_array("S big[4097];")), "");
  EXPECT_EQ(first("struct S { vec3 p; float r; };\n" + local_array("S big[4095];")), "");
  EXPECT_TRUE(starts(first("const int N = 128 * 128;\nfloat a, big[N];\n" + local_array("")),
                     "2:10 'big' :"));
  EXPECT_TRUE(
      starts(first("float g(float p[16384]) { return p[0]; }\n" + local_array("")), "1:15 'p' :"));
  EXPECT_EQ(first("uniform float big[16385];\n" + local_array("")), "");
  EXPECT_EQ(first("uniform B { vec4 big[8192]; };\n" + local_array("")), "");
  EXPECT_TRUE(starts(
      first("const float t[] = float[](" + repeat("1.0", 16384, ",") + ");\n" + local_array("")),
      "1:13 't' :"));
  std::string globals;
  for (int i = 0; i < 255; ++i) globals += "float g" + std::to_string(i) + "[16383];\n";
  EXPECT_EQ(first(globals + local_array("")), "");
  for (int i = 255; i < 260; ++i) globals += "float g" + std::to_string(i) + "[16383];\n";
  // 257 x 65532 bytes and the prelude's `vec4 color` in main().
  EXPECT_EQ(first(globals + local_array("")),
            "257:7 '' : Total size of declared private variables exceeds implementation-defined "
            "limit (16841740 bytes with 'g256'; WebGL refuses more than 16777216 bytes in all)");
}

TEST(WebglLimits, Macros) {
  const std::string d = "#define D(x) x+x\n";
  EXPECT_EQ(first(d + with_expr(repeat("D(", 14) + "a" + repeat(")", 14))),
            "4:13 '+' : out of memory (WebGL: ANGLE's preprocessor refuses a macro call whose "
            "arguments or replacement expand to more than 10000 tokens)");
  EXPECT_TRUE(starts(first(d + with_expr(repeat("D(", 13) + "a" + repeat(")", 13))),
                     "4:3 Expression too complex."));
  const std::string i = "#define I(x) x\n";
  EXPECT_EQ(first(i + with_expr(repeat("I(", 1000) + "a" + repeat(")", 1000))), "");
  const std::string deep = first(i + with_expr(repeat("I(", 1001) + "a" + repeat(")", 1001)));
  EXPECT_EQ(deep,
            "4:2016 ')' : macro invocation chain too deep (WebGL: ANGLE's preprocessor "
            "expands a macro's arguments first, and refuses more than 1000 macro calls "
            "nested in arguments)");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(starts(first(i + with_expr(repeat("I(", 16384) + "a" + repeat(")", 16384))), "4:"));
  std::printf(
      "16384 nested macro calls: %.0f ms\n",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_EQ(first("#define B(x) " + repeat("x", 11000, " + ") + "\n" + with_expr("B(a)")),
            "4:13 'a' : out of memory (WebGL: ANGLE's preprocessor refuses a macro call whose "
            "arguments or replacement expand to more than 10000 tokens)");
  // Object-like macros have no limit of their own; the expression they make does.
  std::string doubling = "#define E0 a\n";
  for (int k = 1; k <= 14; ++k) {
    doubling += "#define E" + std::to_string(k) + " E" + std::to_string(k - 1) + "+E" +
                std::to_string(k - 1) + "\n";
  }
  EXPECT_TRUE(starts(first(doubling + with_expr("E14")), "18:3 Expression too complex."));
  std::string chain = "#define M0 a\n";
  for (int k = 1; k < 5000; ++k) {
    chain += "#define M" + std::to_string(k) + " M" + std::to_string(k - 1) + "\n";
  }
  EXPECT_EQ(first(chain + with_expr("M4999")), "");
  // toyrun's own bound on the expansion: 2^40 tokens are not made.
  for (int k = 15; k <= 40; ++k) {
    doubling += "#define E" + std::to_string(k) + " (E" + std::to_string(k - 1) + ",E" +
                std::to_string(k - 1) + ")\n";
  }
  EXPECT_EQ(first(doubling + "float g() { return E40; }\n" + with_expr("a")),
            "42:20 macro expansion too large: more than 4194304 tokens (toyrun's limit, not "
            "WebGL's: toyrun stops expanding this shader's macros there, before glslang and the "
            "driver)");
}

TEST(WebglLimits, TokenLength) {
  EXPECT_EQ(first("float " + std::string(1024, 'v') + " = 1.0;\n" + with_expr("a")), "");
  EXPECT_EQ(first("float " + std::string(1025, 'v') + " = 1.0;\n" + with_expr("a")),
            "1:7 'vvvvvvvvvvvvvvvvvvvvvvvvvvvvvvvv...' : token too long (1025 characters; WebGL2 "
            "allows 1024)");
  EXPECT_TRUE(starts(first(with_expr("a + 0." + std::string(1023, '1'))), "3:17 '0.11111"));
  EXPECT_TRUE(
      starts(first("#if 0\nfloat " + std::string(1025, 'v') + ";\n#endif\n" + with_expr("a")),
             "2:7 'vvv"));
  EXPECT_TRUE(
      starts(first("#define L " + std::string(1025, 'v') + "\n" + with_expr("a")), "1:11 'vvv"));
  EXPECT_EQ(first("// " + std::string(2000, 'v') + "\n" + with_expr("a")), "");
}

// Every shader of the repository's shaders/ (the course, the heavy shapes, exports) is within
// WebGL's limits: nothing legal is refused.
TEST(WebglLimits, RealShadersPass) {
  const std::filesystem::path root = std::filesystem::path(TOYRUN_TEST_DATA_DIR) / "../../shaders";
  int checked = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (entry.path().parent_path().filename() == "lib" || (ext != ".glsl" && ext != ".json")) {
      continue;
    }
    auto scene = load_scene(entry.path().string());
    if (!scene.ok()) continue;  // a Buffer's file, loaded through its scene
    for (const PassDesc& pass : scene->passes) {
      const WrappedPass w = wrap_pass(*scene, pass);
      const auto d = check_webgl_limits(w.wrapped.text, w.wrapped.user_first_line);
      EXPECT_TRUE(d.empty()) << entry.path() << ": " << d[0].message;
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace toyrun
