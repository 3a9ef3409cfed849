#include "toyrun/webgl_semantics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "toyrun/prelude.hpp"
#include "toyrun/scene.hpp"
#include "toyrun/validate.hpp"

namespace toyrun {
namespace {

std::string wrapped(const std::string& code, const std::string* common = nullptr) {
  auto src = load_source_from_string(code, "a.glsl");
  EXPECT_TRUE(src.ok());
  if (!src.ok()) return "";
  if (common == nullptr) return wrap_source(*src, nullptr, {}).text;
  auto c = load_source_from_string(*common, "common.glsl");
  EXPECT_TRUE(c.ok());
  return wrap_source(*src, &*c, {}).text;
}

// Where a wrapped text's user region starts, found the way the tests know it (the library is
// told it by whoever wrapped the text).
UserStart user_start_in(const std::string& text) {
  const size_t pos = text.find("\n#line 1\n");
  if (pos == std::string::npos) return {};
  const size_t offset = pos + 9;
  return {offset, static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n')) + 1};
}

Rewrite semantics(const std::string& text, const WebglOptions& options) {
  return apply_webgl_semantics(text, user_start_in(text), options);
}

FrontEnd front_end_of(const std::string& text, const WebglOptions& options,
                      const std::function<void(const Rewrite&)>& on_rewrite = {}) {
  return rewrite_and_validate(text, user_start_in(text), options, on_rewrite);
}

std::string user_part(const std::string& text) {
  size_t pos = text.find("\n#line 1\n");
  return pos == std::string::npos ? text : text.substr(pos + 9);
}

// The user's region of the rewritten shader.
std::string rewrite(const std::string& code, const WebglOptions& options = {}) {
  return user_part(semantics(wrapped(code), options).text);
}

std::string notes(const Rewrite& r) {
  std::string s;
  for (const RewriteNote& n : r.notes) {
    s += std::to_string(n.line) + ":" + std::to_string(n.column) + " " + to_string(n.kind) + " " +
         n.message + "\n";
  }
  return s;
}

WebglOptions only_zero_init() {
  WebglOptions o;
  o.clamp_indices = o.implicit_return = false;
  o.precision = PrecisionMode::kDriver;
  return o;
}
WebglOptions only_clamp() {
  WebglOptions o;
  o.zero_init = o.implicit_return = false;
  o.precision = PrecisionMode::kDriver;
  return o;
}
WebglOptions only_return() {
  WebglOptions o;
  o.zero_init = o.clamp_indices = false;
  o.precision = PrecisionMode::kDriver;
  return o;
}
WebglOptions only_precision() {
  WebglOptions o;
  o.zero_init = o.clamp_indices = o.implicit_return = false;
  return o;
}

const char* kMain = "void mainImage(out vec4 c, in vec2 f) { c = vec4(0); }\n";

TEST(WebglSemantics, Locals) {
  EXPECT_EQ(
      rewrite("float g() {\n  float x;\n  vec3 v;\n  ivec2 i; uvec4 u; bvec3 b;\n"
              "  mat3 m; mat2x3 n; bool t; int k; uint w;\n"
              "  return x + v.x + m[0][0] + n[0][0];\n}\n",
              only_zero_init()),
      "float g() {\n  float x = 0.0;\n  vec3 v = vec3(0.0);\n"
      "  ivec2 i = ivec2(0); uvec4 u = uvec4(0u); bvec3 b = bvec3(false);\n"
      "  mat3 m = mat3(0.0); mat2x3 n = mat2x3(0.0); bool t = false; int k = 0; uint w = 0u;\n"
      "  return x + v.x + m[0][0] + n[0][0];\n}\n");
}

TEST(WebglSemantics, InitialisedAndConstDeclarationsStay) {
  const std::string code =
      "float g() {\n  float x = 1.0;\n  const float y = 2.0;\n  vec2 v = vec2(x, y), w = v;\n"
      "  return x + v.x + w.y;\n}\n";
  EXPECT_EQ(rewrite(code, only_zero_init()), code);
}

TEST(WebglSemantics, MultipleDeclarators) {
  EXPECT_EQ(rewrite("float g() { float a, b = 1., c; return a + b + c; }\n", only_zero_init()),
            "float g() { float a = 0.0, b = 1., c = 0.0; return a + b + c; }\n");
}

TEST(WebglSemantics, LoopCounters) {
  EXPECT_EQ(rewrite("float g() { float s = 0.; for (float i; i < 4.; i++) s += i;\n"
                    "  for (int k = 0; k < 2; k++) s += 1.; return s; }\n",
                    only_zero_init()),
            "float g() { float s = 0.; for (float i = 0.0; i < 4.; i++) s += i;\n"
            "  for (int k = 0; k < 2; k++) s += 1.; return s; }\n");
}

TEST(WebglSemantics, Arrays) {
  EXPECT_EQ(rewrite("const int N = 3;\nfloat g() { float a[4]; vec2[2] b; int c[N];\n"
                    "  return a[0] + b[1].x + float(c[2]); }\n",
                    only_zero_init()),
            "const int N = 3;\nfloat g() { float a[4] = float[4](0.0, 0.0, 0.0, 0.0); "
            "vec2[2] b = vec2[2](vec2(0.0), vec2(0.0)); int c[N] = int[3](0, 0, 0);\n"
            "  return a[0] + b[1].x + float(c[2]); }\n");
}

TEST(WebglSemantics, Structs) {
  EXPECT_EQ(rewrite("struct Ray { vec3 o; float t[2]; };\nstruct Hit { Ray r; bool ok; };\n"
                    "float g() { Hit h; return h.r.t[1]; }\n",
                    only_zero_init()),
            "struct Ray { vec3 o; float t[2]; };\nstruct Hit { Ray r; bool ok; };\n"
            "float g() { Hit h = Hit(Ray(vec3(0.0), float[2](0.0, 0.0)), false); "
            "return h.r.t[1]; }\n");
}

TEST(WebglSemantics, LocalStructDefinitionWithDeclarator) {
  EXPECT_EQ(rewrite("float g() { struct P { float a; } p; return p.a; }\n", only_zero_init()),
            "float g() { struct P { float a; } p = P(0.0); return p.a; }\n");
}

TEST(WebglSemantics, Globals) {
  EXPECT_EQ(rewrite("float g1;\nvec3 g2, g3 = vec3(1);\nconst float k = 1.;\n"
                    "uniform float u;\nstruct S { int i; } s;\nfloat arr[2];\n"
                    "float g() { return g1 + g2.x + g3.x + k + u + float(s.i) + arr[1]; }\n",
                    only_zero_init()),
            "float g1 = 0.0;\nvec3 g2 = vec3(0.0), g3 = vec3(1);\nconst float k = 1.;\n"
            "uniform float u;\nstruct S { int i; } s = S(0);\nfloat arr[2] = float[2](0.0, 0.0);\n"
            "float g() { return g1 + g2.x + g3.x + k + u + float(s.i) + arr[1]; }\n");
}

TEST(WebglSemantics, OutParameters) {
  EXPECT_EQ(rewrite("void f(out vec4 c, inout float x, out float a[2], in int k) {\n"
                    "  c += vec4(1); a[0] += x; }\n",
                    only_zero_init()),
            "void f(out vec4 c, inout float x, out float a[2], in int k) { c = vec4(0.0); "
            "a = float[2](0.0, 0.0);\n  c += vec4(1); a[0] += x; }\n");
  // mainImage's fragColor too: ANGLE zeroes every out parameter, the site's included.
  EXPECT_EQ(rewrite("void mainImage(out vec4 fragColor, in vec2 fragCoord)\n{\n"
                    "  fragColor += vec4(0.5);\n}\n",
                    only_zero_init()),
            "void mainImage(out vec4 fragColor, in vec2 fragCoord)\n{ fragColor = vec4(0.0);\n"
            "  fragColor += vec4(0.5);\n}\n");
}

TEST(WebglSemantics, DynamicIndices) {
  EXPECT_EQ(
      rewrite("uniform int u;\nfloat g(int i, uint j) {\n  vec3 v = vec3(1); mat3 m = mat3(1);"
              " float a[5] = float[5](1., 2., 3., 4., 5.);\n"
              "  v[i] = 1.; m[i][i + 1] = 2.; a[i]++;\n"
              "  return v[j] + a[u] + a[2] + a[a.length() - 1] + a[int(v[i])];\n}\n",
              only_clamp()),
      "uniform int u;\nfloat g(int i, uint j) {\n  vec3 v = vec3(1); mat3 m = mat3(1);"
      " float a[5] = float[5](1., 2., 3., 4., 5.);\n"
      "  v[clamp(i, 0, 2)] = 1.; m[clamp(i, 0, 2)][clamp(i + 1, 0, 2)] = 2.; "
      "a[clamp(i, 0, 4)]++;\n"
      "  return v[min(j, 2u)] + a[clamp(u, 0, 4)] + a[2] + a[a.length() - 1] + "
      "a[clamp(int(v[clamp(i, 0, 2)]), 0, 4)];\n}\n");
}

TEST(WebglSemantics, UniformArraysAreClampedSamplersAreNot) {
  EXPECT_EQ(rewrite("float g(int i) { return iChannelResolution[i].x + texture(iChannel0, "
                    "vec2(0))[i]; }\n",
                    only_clamp()),
            "float g(int i) { return iChannelResolution[clamp(i, 0, 3)].x + texture(iChannel0, "
            "vec2(0))[clamp(i, 0, 3)]; }\n");
}

TEST(WebglSemantics, MissingReturns) {
  EXPECT_EQ(rewrite("bool f(float x) { if (x > 1e9) return true; }\n"
                    "int i(int x) { if (x > 1) return 1; }\n"
                    "float g(float x) { if (x > 1.) return 1.; }\n"
                    "vec2 v(float x) { if (x > 1.) { return vec2(x); } }\n"
                    "struct S { float a; ivec2 b; };\n"
                    "S s(float x) { if (x > 1.) return S(x, ivec2(1)); }\n"
                    "float done(float x) { return x; }\n"
                    "void nothing() { }\n",
                    only_return()),
            "bool f(float x) { if (x > 1e9) return true; return false; }\n"
            "int i(int x) { if (x > 1) return 1; return 0; }\n"
            "float g(float x) { if (x > 1.) return 1.; return 0.0; }\n"
            "vec2 v(float x) { if (x > 1.) { return vec2(x); } return vec2(0.0); }\n"
            "struct S { float a; ivec2 b; };\n"
            "S s(float x) { if (x > 1.) return S(x, ivec2(1)); return S(0.0, ivec2(0)); }\n"
            "float done(float x) { return x; }\n"
            "void nothing() { }\n");
}

TEST(WebglSemantics, Precision) {
  EXPECT_EQ(rewrite("precision mediump float;\nprecision lowp int;\n"
                    "precision mediump sampler2D;\nuniform lowp sampler2D s;\n"
                    "mediump vec3 f(lowp  float x) { lowp vec2 v = vec2(x); return v.xyy; }\n",
                    only_precision()),
            "precision highp   float;\nprecision highp int;\n"
            "precision mediump sampler2D;\nuniform lowp sampler2D s;\n"
            "highp   vec3 f(highp float x) { highp vec2 v = vec2(x); return v.xyy; }\n");
  // The prelude's own `precision mediump sampler3D;` is not the user's.
  std::string full = semantics(wrapped(kMain), {}).text;
  EXPECT_NE(full.find("precision mediump sampler3D;"), std::string::npos);
}

TEST(WebglSemantics, PrecisionInMacrosAndNotInComments) {
  EXPECT_EQ(rewrite("#define P mediump\n// mediump here stays\n/* lowp\n lowp */ P float x;\n",
                    only_precision()),
            "#define P highp  \n// mediump here stays\n/* lowp\n lowp */ P float x;\n");
}

TEST(WebglSemantics, DriverPrecisionKeepsQualifiers) {
  WebglOptions o;
  o.precision = PrecisionMode::kDriver;
  const std::string code = "precision mediump float;\nfloat f(float x) { return x; }\n";
  EXPECT_EQ(rewrite(code, o), code);
}

TEST(WebglSemantics, MediumpMainImageStillParses) {
  // glslang rejects a mediump mainImage against the prelude's highp prototype; the analysis
  // parses the precision-rewritten text, so the rest of the rewrite still applies.
  WebglOptions o;
  o.precision = PrecisionMode::kDriver;
  EXPECT_EQ(
      rewrite("precision mediump float;\nvoid mainImage(out vec4 c, in vec2 f) { c += 1.; }\n", o),
      "precision mediump float;\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(0.0); "
      "c += 1.; }\n");
}

TEST(WebglSemantics, CommentsUntouched) {
  EXPECT_EQ(rewrite("float g(int i) {\n  // float x; v[i]\n  /* float y; */ vec3 v = vec3(1);\n"
                    "  float z; // a comment with float w;\n  return v[i] + z;\n}\n",
                    {}),
            "float g(int i) {\n  // float x; v[i]\n  /* float y; */ vec3 v = vec3(1);\n"
            "  float z = 0.0; // a comment with float w;\n  return v[clamp(i, 0, 2)] + z;\n}\n");
}

TEST(WebglSemantics, MacroTypesAndMacroDeclarations) {
  // A macro that means a type: the declaration is still one. A declaration made by a macro is
  // not seen in the text: left alone, with a note.
  const std::string code =
      "#define V vec3\n#define DECL(n) float n\nfloat g() {\n  V a;\n  DECL(b);\n  return a.x + "
      "b;\n}\n";
  Rewrite r = semantics(wrapped(code), only_zero_init());
  EXPECT_EQ(user_part(r.text),
            "#define V vec3\n#define DECL(n) float n\nfloat g() {\n  V a = vec3(0.0);\n  DECL(b);\n"
            "  return a.x + b;\n}\n");
  EXPECT_NE(notes(r).find("b is declared where toyrun cannot see it"), std::string::npos)
      << notes(r);
  // A macro that is not a type in a type's place: no declaration.
  const std::string ret = "#define R return\nfloat g(float x) {\n  R x;\n}\n";
  EXPECT_EQ(rewrite(ret, only_zero_init()), ret);
}

TEST(WebglSemantics, MacrosWithBraces) {
  // Balanced braces in a macro hide nothing the rewrite needs; unbalanced ones hide the
  // structure: nothing structural is rewritten then.
  EXPECT_EQ(rewrite("#define SWAP(a, b) { float t = a; a = b; b = t; }\n"
                    "float f(float x, float y) { SWAP(x, y) float z; return z + x; }\n",
                    only_zero_init()),
            "#define SWAP(a, b) { float t = a; a = b; b = t; }\n"
            "float f(float x, float y) { SWAP(x, y) float z = 0.0; return z + x; }\n");
  const std::string code =
      "#define BEGIN {\n#define END }\nfloat g(float x) BEGIN float z; return z + x; END\n";
  Rewrite r = semantics(wrapped(code), {});
  EXPECT_EQ(user_part(r.text), code);
  EXPECT_NE(notes(r).find("the macro BEGIN has unbalanced braces"), std::string::npos) << notes(r);
}

TEST(WebglSemantics, ScopesSwitchCasesAndForDeclarators) {
  EXPECT_EQ(rewrite("float g(int i) {\n  vec3 col;\n  { vec2 col; col.x = 1.; }\n"
                    "  for (int k = 0, j; k < 2; k++) col.x += float(j);\n"
                    "  switch (i) { case 0: float s; col.y += s; break; default: break; }\n"
                    "  return col.x;\n}\n",
                    only_zero_init()),
            "float g(int i) {\n  vec3 col = vec3(0.0);\n  { vec2 col = vec2(0.0); col.x = 1.; }\n"
            "  for (int k = 0, j = 0; k < 2; k++) col.x += float(j);\n"
            "  switch (i) { case 0: float s = 0.0; col.y += s; break; default: break; }\n"
            "  return col.x;\n}\n");
}

TEST(WebglSemantics, IndexInsideAMacroIsLeftAlone) {
  const std::string code =
      "#define AT(a, i) a[i]\nfloat g(int k) { vec3 v = vec3(1); return AT(v, k); }\n";
  Rewrite r = semantics(wrapped(code), only_clamp());
  EXPECT_EQ(user_part(r.text), code);
  EXPECT_NE(notes(r).find("skipped a dynamic index inside a macro is not clamped"),
            std::string::npos)
      << notes(r);
}

TEST(WebglSemantics, InactiveBranchesAreNotRewritten) {
  EXPECT_EQ(
      rewrite("#define AA 1\nfloat g() {\n#if AA > 1\n  float x;\n  for (int i = 0; i < 2; i++) {\n"
              "#else\n  float y;\n  {\n#endif\n  }\n  return y;\n}\n",
              only_zero_init()),
      "#define AA 1\nfloat g() {\n#if AA > 1\n  float x;\n  for (int i = 0; i < 2; i++) {\n"
      "#else\n  float y = 0.0;\n  {\n#endif\n  }\n  return y;\n}\n");
  EXPECT_EQ(rewrite("float g() {\n#ifndef GL_ES\n  float x;\n#elif __VERSION__ == 300 && "
                    "defined(HW_PERFORMANCE)\n  float y;\n#endif\n  return y; }\n",
                    only_zero_init()),
            "float g() {\n#ifndef GL_ES\n  float x;\n#elif __VERSION__ == 300 && "
            "defined(HW_PERFORMANCE)\n  float y = 0.0;\n#endif\n  return y; }\n");
}

TEST(WebglSemantics, CommonIsRewrittenPreludeIsNot) {
  const std::string common = "float h() { float c; return c; }\n";
  Rewrite r = semantics(wrapped(kMain, &common), {});
  EXPECT_EQ(user_part(r.text),
            "float h() { float c = 0.0; return c; }\n"
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.0); c = vec4(0); }\n");
  // The prelude is byte for byte the same.
  std::string before = wrapped(kMain, &common);
  EXPECT_EQ(r.text.substr(0, before.find("\n#line 1\n")),
            before.substr(0, before.find("\n#line 1\n")));
}

TEST(WebglSemantics, ParseFailureLeavesTheTextAsItIs) {
  const std::string code = "void mainImage(out vec4 c, in vec2 f) { float x; c = vec4(y); }\n";
  Rewrite r = semantics(wrapped(code), {});
  EXPECT_EQ(user_part(r.text), code);
  EXPECT_FALSE(r.changed());
  EXPECT_NE(notes(r).find("glslang could not parse"), std::string::npos);
  // ... but for the precision rewrite, which is a plain token substitution.
  const std::string lowp = "lowp float g;\n" + code;
  EXPECT_EQ(rewrite(lowp), "highp float g;\n" + code);
}

TEST(WebglSemantics, UserLineDirectivesStopTheStructuralRewrite) {
  // The loader rejects #line (source.cpp); a source built in memory may still hold one.
  const std::string code = "#line 10\nfloat g() { float x; return x; }\n";
  LoadedSource src;
  src.code = code;
  src.line_map.push({"a.glsl", 1});
  src.line_map.push({"a.glsl", 2});
  Rewrite r = semantics(wrap_source(src, nullptr, {}).text, {});
  EXPECT_EQ(user_part(r.text), code);
  EXPECT_NE(notes(r).find("#line"), std::string::npos);
}

TEST(WebglSemantics, NotesHaveUserLinesAndColumns) {
  Rewrite r = semantics(
      wrapped(
          "precision mediump float;\nfloat g(int i) {\n  vec3 v;\n  if (i > 0) return v[i];\n}\n"),
      {});
  EXPECT_EQ(notes(r),
            "1:11 precision mediump -> highp\n"
            "3:9 zero-init v = vec3(0.0)\n"
            "4:23 index-clamp index clamped to [0, 2]\n"
            "5:1 implicit-return g returns 0.0 at its end\n")
      << notes(r);
  EXPECT_EQ(r.summary(), "1 zero-initialised, 1 index clamp, 1 return, 1 precision");
}

TEST(WebglSemantics, OriginalColumnsOfTheRewrittenText) {
  const std::string code = "lowp float g(int i) { vec3 v; return v[i] + v.y; }\n";
  Rewrite r = semantics(wrapped(code), {});
  ASSERT_TRUE(r.changed());
  const std::string out = user_part(r.text);
  EXPECT_EQ(out.substr(0, out.find('\n')),
            "highp float g(int i) { vec3 v = vec3(0.0); return v[clamp(i, 0, 2)] + v.y; }");
  const int y_now = static_cast<int>(out.find("v.y")) + 1;
  const int y_then = static_cast<int>(code.find("v.y")) + 1;
  EXPECT_EQ(r.original_column(1, y_now), y_then);
  EXPECT_EQ(r.original_column(1, 1), 1);
  EXPECT_EQ(r.original_column(1, 7), 6);    // "float" moved right by one
  EXPECT_EQ(r.original_column(1, 31), 29);  // inside the inserted " = vec3(0.0)": where it goes
  EXPECT_EQ(r.original_column(2, 7), 7);    // other lines are untouched
}

// Every line keeps its number and every token of the input stays on its line, in order.
TEST(WebglSemantics, LinesAndTokensStay) {
  const std::string code =
      "precision mediump float;\nstruct S { float a; };\nS s; float g[3];\n"
      "float f(out float o, int i) {\n  float a, b;\n  vec3 v;\n"
      "  for (float k; k < 2.; k++) { v[i] += k; }\n  if (a > b) return v[i];\n}\n"
      "void mainImage(out vec4 c, in vec2 p) {\n  float o;\n  c += vec4(f(o, int(p.x)) + "
      "g[int(p.y)]);\n}\n";
  const std::string in = wrapped(code);
  Rewrite r = semantics(in, {});
  EXPECT_GT(r.count(RewriteKind::kZeroInit), 5);
  EXPECT_EQ(std::count(in.begin(), in.end(), '\n'), std::count(r.text.begin(), r.text.end(), '\n'));
  const std::regex token(R"([A-Za-z_][A-Za-z0-9_]*|[0-9][0-9.]*|\S)");
  std::istringstream a(in), b(r.text);
  std::string la, lb;
  int line = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    ++line;
    // The input line's tokens are a subsequence of the output line's.
    std::vector<std::string> out;
    for (std::sregex_iterator it(lb.begin(), lb.end(), token), end; it != end; ++it) {
      out.push_back(it->str());
    }
    size_t at = 0;
    for (std::sregex_iterator it(la.begin(), la.end(), token), end; it != end; ++it) {
      std::string w = it->str();
      while (at < out.size() && out[at] != w &&
             !(out[at] == "highp" && (w == "mediump" || w == "lowp"))) {
        ++at;
      }
      ASSERT_LT(at, out.size()) << "line " << line << ": '" << w << "' of '" << la << "' in '" << lb
                                << "'";
      ++at;
    }
  }
}

TEST(WebglSemantics, AllOffIsTheIdentity) {
  WebglOptions off;
  off.zero_init = off.clamp_indices = off.implicit_return = false;
  off.precision = PrecisionMode::kDriver;
  const std::string in =
      wrapped("precision mediump float;\nfloat g(int i) { vec3 v; return v[i]; }\n");
  Rewrite r = semantics(in, off);
  EXPECT_EQ(r.text, in);
  EXPECT_FALSE(r.changed());
  EXPECT_TRUE(r.notes.empty());
}

TEST(WebglSemantics, RewriteAndValidateIsOneParse) {
  int calls = 0;
  std::string seen;
  FrontEnd fe =
      front_end_of(wrapped("void mainImage(out vec4 c, in vec2 f) { float x; c = vec4(x); }\n"), {},
                   [&](const Rewrite& r) {
                     ++calls;
                     seen = r.text;
                   });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen, fe.rewrite.text);
  EXPECT_TRUE(fe.validation.ok) << fe.validation.info_log;
  EXPECT_NE(fe.rewrite.text.find("float x = 0.0;"), std::string::npos);
  EXPECT_TRUE(fe.validation.reflection.uses("iResolution") == false);

  FrontEnd bad = front_end_of(wrapped("void mainImage(out vec4 c, in vec2 f) { c = y; }\n"), {},
                              [&](const Rewrite&) { ++calls; });
  EXPECT_EQ(calls, 2);
  EXPECT_FALSE(bad.validation.ok);
  ASSERT_FALSE(bad.validation.raw.empty());
  EXPECT_EQ(bad.validation.raw[0].line, 1);  // the user's line
}

TEST(WebglSemantics, PrecisionModeNames) {
  EXPECT_EQ(*parse_precision_mode("webgl"), PrecisionMode::kWebgl);
  EXPECT_EQ(*parse_precision_mode("driver"), PrecisionMode::kDriver);
  EXPECT_FALSE(parse_precision_mode("fp16").ok());
  EXPECT_EQ(WebglOptions{}.key(), "zcr-webgl");
  EXPECT_NE(only_clamp().key(), WebglOptions{}.key());
}

double cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec / 1e3;
}

// The least CPU time of this thread per call over a few batches (the machine is shared).
template <typename F>
double cpu_us_per_call(F&& f) {
  f();  // warm
  constexpr int kRuns = 20;
  double best = 1e30;
  for (int batch = 0; batch < 5; ++batch) {
    double t0 = cpu_us();
    for (int i = 0; i < kRuns; ++i) f();
    best = std::min(best, (cpu_us() - t0) / kRuns);
  }
  return best;
}

// The course scenes are well defined: the rewrite only zeroes out parameters and locals that
// are written before they are read, and clamps no index. Prints what it costs (CPU time of this
// thread): glslang's validation alone, and validation plus rewrite from the same parse, as the
// renderer runs them.
TEST(WebglSemantics, CourseScenes) {
  for (const char* name : {"raymarch", "hard_shadow", "soft_shadow", "envmap"}) {
    auto scene = load_scene(std::string(TOYRUN_TEST_DATA_DIR) + "/../../shaders/" + name + ".glsl");
    ASSERT_TRUE(scene.ok()) << name;
    PreludeOptions po;
    po.channel_types = scene->sampler_types(scene->passes.back());
    const std::string in = wrap_source(scene->passes.back().source, nullptr, po).text;
    Rewrite r = semantics(in, {});
    EXPECT_EQ(r.count(RewriteKind::kIndexClamp), 0) << name;
    EXPECT_EQ(r.count(RewriteKind::kImplicitReturn), 0) << name;
    EXPECT_EQ(r.count(RewriteKind::kSkipped), 0) << name << "\n" << notes(r);
    EXPECT_EQ(r.count(RewriteKind::kOutParam), 2) << name;  // cameraRay's ro, mainImage's colour
    const double validate = cpu_us_per_call([&] { (void)validate_fragment(in); });
    const double both = cpu_us_per_call([&] { (void)front_end_of(in, {}); });
    std::printf("%-12s validate %5.0f us, validate + rewrite %5.0f us (rewrite %+.0f us): %s\n",
                name, validate, both, both - validate, r.summary().c_str());
  }
}

}  // namespace
}  // namespace toyrun
