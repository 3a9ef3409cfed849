// WebGL's limits at the command line: shapes WebGL refuses (docs/webgl-semantics.md, "WebGL's
// limits") are compile errors (exit 4) with ANGLE's message at the user's line, in render,
// validate and info alike, never a signal. Before the limits, the 20,000-term sum crashed
// render and info (SIGSEGV in Mesa's GLSL compiler) and validate accepted it; the argument
// nested 2^14 macro calls deep grew glslang's preprocessor until it was killed; a 65,536-element
// array made render time out in the driver's compile. 20,000 constants in a sum, which WebGL
// folds and accepts, crashed render in Mesa's compiler too: refused as toyrun's own limit.
#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

std::string repeat(const std::string& s, int n, const std::string& sep = "") {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? sep : "") + s;
  return out;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// mainImage with `float x = EXPR;` on line 3 (after `prefix`'s lines).
std::string with_expr(const std::string& expr, const std::string& prefix = "") {
  return prefix +
         "void mainImage(out vec4 c, in vec2 f) {\n  float a = f.x * 0.001;\n  float x = " + expr +
         ";\n  c = vec4(x);\n}\n";
}

struct Shape {
  const char* name;
  std::string code;
  std::string message;  // the first line of stderr
};

std::vector<Shape> hostile_shapes() {
  std::string calls = "float f0(float x) { return x; }\n";
  for (int i = 1; i < 300; ++i) {
    calls += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) +
             "(x) + 1.0; }\n";
  }
  return {
      {"sum", with_expr(repeat("a", 20000, " + ")),
       "sum.glsl:3:3: error: Expression too complex. (WebGL: ANGLE refuses a shader whose "
       "syntax tree is deeper than 256 levels; here it is at least 20004)"},
      {"macro_nesting",
       with_expr(repeat("I(", 16384) + "a" + repeat(")", 16384), "#define I(x) x\n"),
       "macro_nesting.glsl:4:48165: error: ')' : macro invocation chain too deep (WebGL: ANGLE's "
       "preprocessor expands a macro's arguments first, and refuses more than 1000 macro calls "
       "nested in arguments)"},
      {"macro_size", with_expr(repeat("D(", 14) + "a" + repeat(")", 14), "#define D(x) x+x\n"),
       "macro_size.glsl:4:13: error: '+' : out of memory (WebGL: ANGLE's preprocessor refuses a "
       "macro call whose arguments or replacement expand to more than 10000 tokens)"},
      {"local_array",
       "void mainImage(out vec4 c, in vec2 f) {\n  float big[65536];\n  big[int(f.x)] = 1.0;\n"
       "  c = vec4(big[int(f.y)]);\n}\n",
       "local_array.glsl:2:9: error: 'big' : Size of declared private variable exceeds "
       "implementation-defined limit (262144 bytes; WebGL refuses a local, global, const or "
       "parameter of 65536 bytes or more)"},
      {"global_array",
       "float big[65536];\nvoid mainImage(out vec4 c, in vec2 f) {\n  big[int(f.x)] = 1.0;\n"
       "  c = vec4(big[int(f.y)]);\n}\n",
       "global_array.glsl:1:7: error: 'big' : Size of declared private variable exceeds "
       "implementation-defined limit (262144 bytes; WebGL refuses a local, global, const or "
       "parameter of 65536 bytes or more)"},
      {"calls", calls + "void mainImage(out vec4 c, in vec2 f) { c = vec4(f299(f.x)); }\n",
       "calls.glsl:257:7: error: Call stack too deep (larger than 256) in function: f256 (WebGL: "
       "ANGLE refuses chains of more than 256 nested function calls, the site's main() "
       "included)"},
      {"constants", with_expr(repeat("1.0", 20000, " + ")),
       "constants.glsl:3:3: error: expression too long for the GL driver here: more than 10000 "
       "operators in a chain (toyrun's limit, not WebGL's: ANGLE folds a chain of constants, "
       "Mesa's GLSL compiler recurses once per operator and crashes near 20000)"},
      {"long_name", with_expr("a", "float " + std::string(2000, 'n') + ";\n"),
       "long_name.glsl:1:7: error: 'nnnnnnnnnnnnnnnnnnnnnnnnnnnnnnnn...' : token too long (2000 "
       "characters; WebGL2 allows 1024)"},
  };
}

TEST(WebglLimitsCli, RefusedShapesAreCompileErrors) {
  TempDir tmp;
  for (const Shape& s : hostile_shapes()) {
    const std::string file = std::string(s.name) + ".glsl";
    tmp.write(file, s.code);
    for (const std::string& cmd : {"render " + file + " -o x.png --size 8x8 --timeout 5",
                                   "validate " + file, "info " + file}) {
      CommandResult r = run_toyrun(cmd, tmp.path());
      EXPECT_EQ(r.exit_code, 4) << cmd << "\n" << r.err.substr(0, 500);
      EXPECT_EQ(first_line(r.err), s.message) << cmd;
      if (cmd.rfind("validate", 0) != 0) {
        EXPECT_NE(r.err.find("toyrun: " + file + ": compile failed (WebGL's limits)\n"),
                  std::string::npos)
            << cmd << "\n"
            << r.err.substr(0, 500);
      }
    }
    EXPECT_FALSE(std::filesystem::exists(tmp.file("x.png"))) << s.name;
  }
}

// A JSON export's passes go through the same front end: a Buffer over the limits is refused by
// name, before the Image pass compiles.
TEST(WebglLimitsCli, BufferPassOfAnExport) {
  TempDir tmp;
  const std::string buffer = with_expr(repeat("a", 300, " + "));
  std::string escaped;
  for (char c : buffer) escaped += c == '\n' ? std::string("\\n") : std::string(1, c);
  tmp.write("scene.json",
            "{\"Shader\": {\"info\": {\"name\": \"x\"}, \"renderpass\": [{\"name\": \"Buffer A\", "
            "\"type\": \"buffer\", \"code\": \"" +
                escaped +
                "\", \"inputs\": [], \"outputs\": [{\"id\": \"4dXGR8\", \"channel\": 0}]}, "
                "{\"name\": \"Image\", \"type\": \"image\", \"code\": \"void mainImage(out vec4 "
                "c, in vec2 f) { c = texture(iChannel0, f); }\", \"inputs\": [{\"id\": "
                "\"4dXGR8\", \"type\": \"buffer\", \"channel\": 0}], \"outputs\": []}]}}");
  for (const std::string& cmd :
       {std::string("render scene.json -o x.png --size 8x8"), std::string("validate scene.json")}) {
    CommandResult r = run_toyrun(cmd, tmp.path());
    EXPECT_EQ(r.exit_code, 4) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(": error: Expression too complex. (WebGL: ANGLE refuses a shader whose "
                         "syntax tree is deeper than 256 levels; here it is at least 304)"),
              std::string::npos)
        << cmd << "\n"
        << r.err;
  }
}

// What WebGL accepts still renders: the boundary shapes on the accepted side, 10,000 constants
// in a sum, and 16,384 object-like macros naming each other (the scanner used to take hours).
TEST(WebglLimitsCli, AcceptedShapesRender) {
  TempDir tmp;
  std::string chain = "#define M0 a\n";
  for (int i = 1; i < 16384; ++i) {
    chain += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + "\n";
  }
  const std::vector<std::pair<std::string, std::string>> shapes = {
      {"sum251", with_expr(repeat("a", 252, " + "))},
      {"consts", with_expr(repeat("1.0", 10000, " + "))},
      {"nest1000", with_expr(repeat("I(", 1000) + "a" + repeat(")", 1000), "#define I(x) x\n")},
      {"array16383",
       "void mainImage(out vec4 c, in vec2 f) {\n  float big[16383];\n  big[int(f.x)] = 1.0;\n"
       "  c = vec4(big[int(f.y)]);\n}\n"},
      {"chain", with_expr("M16383", chain)},
  };
  for (const auto& [name, code] : shapes) {
    tmp.write(name + ".glsl", code);
    CommandResult v = run_toyrun("validate " + name + ".glsl", tmp.path());
    EXPECT_EQ(v.exit_code, 0) << name << "\n" << v.err.substr(0, 500);
  }
  for (const char* name : {"sum251", "consts", "chain"}) {
    CommandResult r =
        run_toyrun(std::string("render ") + name + ".glsl -o x.png --size 8x8", tmp.path());
    EXPECT_EQ(r.exit_code, 0) << name << "\n" << r.err.substr(0, 500);
  }
}

}  // namespace
}  // namespace toyrun::testing
