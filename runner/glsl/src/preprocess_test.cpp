#include "toyrun/preprocess.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace toyrun {
namespace {

// A prelude as wrap_source writes it (lines 1-5), then the user's region from line 6 (user line 1).
constexpr const char* kPrelude =
    "#version 300 es\n"
    "#extension GL_EXT_shader_texture_lod : enable\n"
    "precision highp float;\n"
    "#pragma optimize(off)\n"
    "#line 1\n";
// Where its user region starts, as wrap_source would say.
const UserStart kUser{std::string_view(kPrelude).size(), 6};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool operator_char(char c) { return std::strchr("+-*/%=<>&|^!", c) != nullptr && c != '\0'; }

// A line without the spaces glslang chooses between tokens: a space is kept only where it
// separates two tokens that would otherwise read as one (`float f`, `- -1`, `+ =`).
std::string squash(const std::string& line) {
  std::string out;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c != ' ' && c != '\t') {
      out += c;
      continue;
    }
    size_t next = i;
    while (next < line.size() && (line[next] == ' ' || line[next] == '\t')) ++next;
    if (!out.empty() && next < line.size()) {
      const char a = out.back(), b = line[next];
      if ((word_char(a) && word_char(b)) || (operator_char(a) && operator_char(b))) out += ' ';
    }
    i = next - 1;
  }
  return out;
}

// The user's line `n` (1-based) of an expanded wrapped text, squashed.
std::string user_line(const MacroExpansion& e, int n) {
  const std::vector<std::string> all = lines(e.text);
  const int at = 5 + n - 1;  // kPrelude has 5 lines
  return at < static_cast<int>(all.size()) ? squash(all[at])
                                           : "<no line " + std::to_string(n) + ">";
}

MacroExpansion expand(const std::string& user) { return expand_macros(kPrelude + user, kUser); }

TEST(ExpandMacros, TextWithoutDefineIsLeftAsItIs) {
  const std::string text = std::string(kPrelude) + "float f() { return 1.0; } // define\n";
  const MacroExpansion e = expand_macros(text, kUser);
  EXPECT_FALSE(e.expanded);
  EXPECT_EQ(e.text, text);
}

TEST(ExpandMacros, EmptyArgumentsDeclarationSemicolonFromTheMacro) {
  const MacroExpansion e = expand(
      "#define DECL(T, n) T n;\n"
      "#define ADD(a, v) col += a v;\n"
      "void f() {\n"
      "  DECL(vec3, col)\n"
      "  ADD(, 0.25) ADD(, 0.5)\n"
      "  ADD(-, 1.0)\n"
      "}\n");
  ASSERT_TRUE(e.expanded) << e.problem;
  EXPECT_EQ(user_line(e, 1), "");  // the #define lines stay, blank
  EXPECT_EQ(user_line(e, 2), "");
  EXPECT_EQ(user_line(e, 4), "vec3 col;");
  EXPECT_EQ(user_line(e, 5), "col+=0.25;col+=0.5;");
  EXPECT_EQ(user_line(e, 6), "col+= -1.0;");  // `+=` and `-` stay apart
  EXPECT_EQ(user_line(e, 7), "}");
}

TEST(ExpandMacros, NestedMacrosExpandFully) {
  const MacroExpansion e = expand(
      "#define SQ(x) ((x) * (x))\n"
      "#define LEN2(v) (SQ(v.x) + SQ(v.y))\n"
      "#define SCALE 2.0\n"
      "float f(vec2 p) { return LEN2(p) * SCALE; }\n");
  ASSERT_TRUE(e.expanded) << e.problem;
  EXPECT_EQ(user_line(e, 4), "float f(vec2 p){return(((p.x)*(p.x))+((p.y)*(p.y)))*2.0;}");
}

TEST(ExpandMacros, MultiLineMacrosAndCallsKeepLineNumbers) {
  const MacroExpansion e = expand(
      "#define MIX(a, b) \\\n"
      "  mix(a, \\\n"
      "      b, 0.5)\n"
      "float f() {\n"
      "  return MIX(1.0,\n"
      "             2.0);\n"
      "}\n"
      "float g() { return 3.0; }\n");
  ASSERT_TRUE(e.expanded) << e.problem;
  EXPECT_EQ(lines(e.text).size(), lines(std::string(kPrelude) + "1\n2\n3\n4\n5\n6\n7\n8\n").size());
  EXPECT_EQ(user_line(e, 4), "float f(){");
  // A call spanning lines ends up on its last line; the lines after keep their numbers.
  EXPECT_EQ(user_line(e, 5), "return");
  EXPECT_EQ(user_line(e, 6), "mix(1.0,2.0,0.5);");
  EXPECT_EQ(user_line(e, 8), "float g(){return 3.0;}");
}

TEST(ExpandMacros, KeepsVersionExtensionPragmaAndLineDirectives) {
  const MacroExpansion e = expand(
      "#define ONE 1.0\n"
      "#pragma debug(on)\n"
      "#line 40\n"
      "float f() { return ONE; }\n");
  ASSERT_TRUE(e.expanded) << e.problem;
  const std::vector<std::string> all = lines(e.text);
  ASSERT_GE(all.size(), 9u);
  EXPECT_EQ(all[0], "#version 300 es");
  EXPECT_EQ(all[1], "#extension GL_EXT_shader_texture_lod : enable");
  EXPECT_EQ(all[3], "#pragma optimize(off)");
  EXPECT_EQ(all[4], "#line 1");  // the user's region is found by it
  EXPECT_EQ(squash(all[6]), "#pragma debug(on)");
  EXPECT_EQ(squash(all[7]), "#line 40");  // the user's own mapping is the driver's too
  EXPECT_EQ(squash(all[8]), "float f(){return 1.0;}");
}

TEST(ExpandMacros, EveryUserLineKeepsItsNumber) {
  // Each line says its own number; after the expansion user line n still holds "n".
  std::string user = "#define L(n) float v##n = float(n);\n";
  for (int n = 2; n <= 31; ++n) {  // (glslang drops trailing blank lines: the last is code)
    user += n % 3 == 0 ? "// comment\n" : "L(" + std::to_string(n) + ")\n";
  }
  const MacroExpansion e = expand(user);
  ASSERT_TRUE(e.expanded) << e.problem;
  for (int n = 2; n <= 31; ++n) {
    const std::string want =
        n % 3 == 0 ? "" : "float v" + std::to_string(n) + "=float(" + std::to_string(n) + ");";
    EXPECT_EQ(user_line(e, n), want) << "user line " << n;
  }
}

TEST(ExpandMacros, KeepsNumberSpellings) {
  const MacroExpansion e = expand(
      "#define K(x) x\n"
      "float a = K(1.50f) + K(1e3) + K(.5) + K(2.) + K(1.0E-02);\n"
      "uint b = K(0x1Fu) + K(017u) + K(10U);\n");
  ASSERT_TRUE(e.expanded) << e.problem;
  EXPECT_EQ(user_line(e, 2), "float a=1.50f+1e3+.5+2.+1.0E-02;");
  EXPECT_EQ(user_line(e, 3), "uint b=0x1Fu+017u+10U;");
}

TEST(ExpandMacros, EmptyArgumentToAOneParameterMacro) {
  // glslang alone refuses F() for a one-parameter F ("Too few args in Macro"); ANGLE, glcpp and
  // C give the parameter an empty argument. Calls in code and in other macros' bodies.
  const std::string user =
      "#define F(a) a 1.0\n"
      "#define G(x) (x + F())\n"
      "float f() { return F() + G(2.0) + F( ); }\n"
      "float g() { return F(3.0); }\n";
  const MacroExpansion e = expand(user);
  ASSERT_TRUE(e.expanded) << e.problem;
  EXPECT_EQ(lines(e.text).size(), lines(std::string(kPrelude) + user).size());
  EXPECT_EQ(lines(e.text)[4], "#line 1");
  EXPECT_EQ(user_line(e, 3), "float f(){return 1.0+(2.0+1.0)+1.0;}");
  EXPECT_EQ(user_line(e, 4), "float g(){return 3.0 1.0;}");
  // The user's region of the expanded text starts on the same line, after the placeholder's
  // line is taken out again.
  EXPECT_EQ(e.user.line, kUser.line);
  ASSERT_GT(e.user.offset, 0u);
  EXPECT_EQ(e.text.substr(e.user.offset - kUserLineDirective.size(), kUserLineDirective.size()),
            kUserLineDirective);
  EXPECT_EQ(e.text.substr(0, e.user.offset).find("toyrun_empty_argument"), std::string::npos);
  EXPECT_EQ(e.text.find("toyrun_empty_argument"), std::string::npos);
}

TEST(ExpandMacros, PreprocessorErrorLeavesTheTextUnchanged) {
  // An error of glslang's preprocessor: the input goes on unexpanded, glslang's validation
  // reports it.
  for (const char* user :
       {"#define X 1\n#error stop here\n", "#define F(a, b) a b\nfloat f() { return F(1.0); }\n"}) {
    const std::string text = std::string(kPrelude) + user;
    const MacroExpansion e = expand_macros(text, kUser);
    EXPECT_FALSE(e.expanded) << user;
    EXPECT_EQ(e.text, text);
    EXPECT_NE(e.problem.find("glslang's preprocessor failed"), std::string::npos) << e.problem;
  }
}

}  // namespace
}  // namespace toyrun
