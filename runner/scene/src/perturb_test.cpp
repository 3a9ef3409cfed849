// Scene::perturb: the macros that scale the transcendental builtins, where they go in the text
// the driver gets (after the WebGL2 rewrite), and what glslang makes of a perturbed shader.
#include <gtest/gtest.h>

#include "toyrun/compile_pipeline.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/scene.hpp"
#include "toyrun/validate.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {
namespace {

Scene scene_of(const std::string& code, double perturb) {
  SceneOptions o;
  o.perturb = perturb;
  auto s = scene_from_string(code, "p.glsl", o);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  return s.ok() ? std::move(s).value() : Scene{};
}

// The text the driver gets: the wrapped pass, the WebGL2 rewrite, then the macros.
std::string driver_text(const Scene& s) {
  const WrappedPass w = wrap_pass(s, s.passes.back());
  const Rewrite r = apply_webgl_semantics(w.wrapped.text, w.wrapped.user_start(), s.webgl);
  return apply_perturbation({r.text, r.user_start()}, s.perturb).text;
}

TEST(Perturb, OffMeansNoMacros) {
  EXPECT_EQ(perturbation_macros(0, ""), "");
  const Scene s = scene_of("void mainImage(out vec4 c, in vec2 f) { c = vec4(sin(f.x)); }\n", 0);
  const WrappedSource w = wrap_pass(s, s.passes.back()).wrapped;
  EXPECT_EQ(apply_perturbation({w.text, w.user_start()}, 0).text, w.text);
  EXPECT_EQ(driver_text(s).find("TOYRUN_PERTURB"), std::string::npos);
}

TEST(Perturb, EveryBuiltinIsAFunctionLikeMacroOverTheScale) {
  const std::string m = perturbation_macros(1e-6, "");
  // 1 + 1e-6 as a float literal (its float is the nearest to 1.000001, 8 ulps above 1).
  EXPECT_NE(m.find("#define TOYRUN_PERTURB_SCALE 1.000001\n"), std::string::npos) << m;
  EXPECT_NE(m.find("#define sin(x) (sin(x) * TOYRUN_PERTURB_SCALE)\n"), std::string::npos) << m;
  EXPECT_NE(m.find("#define pow(x, y) (pow(x, y) * TOYRUN_PERTURB_SCALE)\n"), std::string::npos);
  EXPECT_NE(m.find("#define inversesqrt(x) (inversesqrt(x) * TOYRUN_PERTURB_SCALE)\n"),
            std::string::npos);
  for (const PerturbedBuiltin& b : kPerturbedBuiltins) {
    EXPECT_NE(m.find("#define " + std::string(b.name) + "("), std::string::npos) << b.name;
  }
  // GLSL ES reserves macro names starting with GL_ or holding "__".
  EXPECT_EQ(m.find("GL_"), std::string::npos);
  EXPECT_EQ(m.find("__"), std::string::npos);
  EXPECT_NE(perturbation_macros(-1e-4, "").find("SCALE 0.9999\n"), std::string::npos);
  EXPECT_NE(perturbation_macros(1.0, "").find("SCALE 2.0\n"), std::string::npos);
}

TEST(Perturb, NamesTheUserDefinesAreLeftOut) {
  const std::string m = perturbation_macros(1e-6,
                                            "#define sin(a) cos(a)\n"
                                            "  #  undef  pow\n"
                                            "#define sqrtish 1\n"
                                            "#define logger(x) x\n");
  EXPECT_EQ(m.find("#define sin("), std::string::npos);
  EXPECT_EQ(m.find("#define pow("), std::string::npos);
  EXPECT_NE(m.find("#define sqrt(x)"), std::string::npos);  // sqrtish is another name
  EXPECT_NE(m.find("#define log(x)"), std::string::npos);   // so is logger
  EXPECT_NE(m.find("#define cos(x)"), std::string::npos);
}

TEST(Perturb, MacrosComeAfterMainAndBeforeTheUsersLineOneInEveryPass) {
  for (PassKind kind : {PassKind::kImage, PassKind::kBuffer, PassKind::kCubeMap}) {
    auto code = load_source_from_string("float f(float x) { return sin(x); }\n", "a.glsl");
    auto common = load_source_from_string("float g(float x) { return cos(x); }\n", "c.glsl");
    ASSERT_TRUE(code.ok() && common.ok());
    PreludeOptions opt;
    opt.pass = kind;
    const WrappedSource wrapped = wrap_source(*code, &*common, opt);
    const std::string& plain = wrapped.text;
    const StageText perturbed = apply_perturbation({plain, wrapped.user_start()}, 1e-5);
    const std::string& t = perturbed.text;
    // The user's region moved by the macros' length, on the same line.
    EXPECT_EQ(perturbed.user.offset, wrapped.user_offset + perturbation_macros(1e-5, "").size());
    EXPECT_EQ(t.substr(perturbed.user.offset), plain.substr(wrapped.user_offset));
    const size_t main = t.find("void main()"), macro = t.find("#define sin(x)"),
                 line1 = t.find("\n#line 1\n");
    ASSERT_NE(macro, std::string::npos) << to_string(kind);
    EXPECT_LT(main, macro);
    EXPECT_LT(macro, line1);
    // Everything from `#line 1` on (Common, then the pass) is the user's text as it was; before
    // it, only the macros were added.
    const size_t plain_line1 = plain.find("\n#line 1\n");
    EXPECT_EQ(t.substr(line1), plain.substr(plain_line1));
    EXPECT_EQ(t.substr(0, plain_line1 + 1), plain.substr(0, plain_line1 + 1));
    EXPECT_EQ(t.substr(plain_line1 + 1, line1 - plain_line1), perturbation_macros(1e-5, ""));
  }
}

// Every form the macros must survive: scalar and vector calls, two-argument pow, constant
// expressions (a global const and an array size), nested calls, and user names that look like
// builtins but are not called (a local `exp`, a struct member `log`, a function `sqrt2`).
constexpr const char* kAwkward =
    "struct S { float log; };\n"
    "const float kRoot = sqrt(2.0);\n"
    "float table[int(sqrt(16.0))];\n"
    "float sqrt2(float x) { return sqrt(x) * 1.41421356; }\n"
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  float exp = 2.0;\n"
    "  S s; s.log = log(3.0);\n"
    "  vec3 v = sin(vec3(f, 1.0)) + cos(f.xyx) + tan(vec3(0.1));\n"
    "  vec2 w = pow(abs(f), vec2(exp)) + exp2(f) + log2(f + 1.0) + inversesqrt(f + 1.0);\n"
    "  float h = fract(sin(dot(f, vec2(12.9898, 78.233))) * 43758.5453);\n"
    "  float n = pow(sin(f.x), pow(exp, 0.5)) + table[0] + kRoot + sqrt2(s.log);\n"
    "  c = vec4(v + vec3(w, h) + n, 1.0);\n"
    "}\n";

TEST(Perturb, GlslangAcceptsThePerturbedFormsAndUserNamesLikeBuiltins) {
  for (double e : {0.0, 1e-7, 1e-4}) {
    const Scene s = scene_of(kAwkward, e);
    const std::string text = driver_text(s);
    EXPECT_EQ(text.find("#define sin(x)") != std::string::npos, e != 0);
    ValidationResult v = validate_fragment(text);
    EXPECT_TRUE(v.ok) << "perturb " << e << ":\n" << v.info_log;
  }
}

TEST(Perturb, ErrorsKeepTheUsersLineAndColumn) {
  const std::string code =
      "void mainImage(out vec4 c, in vec2 f) {\n"
      "  float a = 1.0;\n"
      "  float b = sin(f.x) + pow(a, undefinedThing);\n"
      "  c = vec4(b);\n"
      "}\n";
  auto first_error = [&](double e) {
    const Scene s = scene_of(code, e);
    ValidationResult v = validate_fragment(driver_text(s));
    EXPECT_FALSE(v.ok);
    for (const Diagnostic& d : user_diagnostics(v.raw, wrap_pass(s, s.passes.back()), "glslang")) {
      if (d.severity == Severity::kError) return d;
    }
    return Diagnostic{};
  };
  const Diagnostic plain = first_error(0), perturbed = first_error(1e-6);
  EXPECT_EQ(plain.line, 3);
  EXPECT_EQ(perturbed.file, plain.file);
  EXPECT_EQ(perturbed.line, plain.line);
  EXPECT_EQ(perturbed.column, plain.column);
  EXPECT_NE(perturbed.message.find("undefinedThing"), std::string::npos) << perturbed.format();
}

TEST(Perturb, IndicesInsidePerturbedCallsAreStillClamped) {
  // Why the macros come after the WebGL2 rewrite: it leaves a macro's arguments alone, and the
  // perturbed shader must clamp its indices as its base does.
  const Scene s = scene_of(
      "float a[4];\n"
      "void mainImage(out vec4 c, in vec2 f) { int i = int(f.x); c = vec4(sin(a[i])); }\n",
      1e-6);
  const std::string text = driver_text(s);
  EXPECT_NE(text.find("sin(a[clamp(i, 0, 3)])"), std::string::npos) << text;
  EXPECT_NE(text.find("#define sin(x)"), std::string::npos);
}

}  // namespace
}  // namespace toyrun
