#include "toyrun/glsl_scan.hpp"

#include <gtest/gtest.h>

namespace toyrun::glsl {
namespace {

// The active tokens, space separated.
std::string active(std::string_view text) {
  Scan s = scan(text);
  EXPECT_TRUE(s.conditionals_ok) << s.problem;
  std::string out;
  for (const Token& t : s.tokens) {
    if (!t.active) continue;
    if (!out.empty()) out += ' ';
    out += token_text(text, t);
  }
  return out;
}

TEST(GlslScan, TokensAndPositions) {
  const std::string text = "float x=1.5e-3;\n\tx <<= 2; // c\n/* a\nb */ y++;";
  Scan s = scan(text);
  ASSERT_EQ(s.tokens.size(), 12u);
  EXPECT_EQ(token_text(text, s.tokens[3]), "1.5e-3");
  EXPECT_EQ(token_text(text, s.tokens[6]), "<<=");
  EXPECT_EQ(s.tokens[5].line, 2);
  EXPECT_EQ(s.tokens[5].column, 2);  // after a tab: columns count bytes
  EXPECT_EQ(token_text(text, s.tokens[9]), "y");
  EXPECT_EQ(s.tokens[9].line, 4);
  EXPECT_EQ(s.tokens[9].column, 6);
  EXPECT_EQ(token_text(text, s.tokens[10]), "++");
}

// Edge cases the loop rewrite's and the loader's own lexers once handled for themselves.
TEST(GlslScan, LexerEdgeCases) {
  // Numbers: a fraction without digits after the point, an exponent's sign, hex with a suffix.
  EXPECT_EQ(active("a=1.e-3+0x1Fu-2E+1f*.5;"), "a = 1.e-3 + 0x1Fu - 2E+1f * .5 ;");
  EXPECT_EQ(active("0xE+1"), "0xE + 1");  // no exponent in a hex number
  // A comment inside what would be one token splits it; a comment is no token.
  EXPECT_EQ(active("fo/**/r i/* x */=0;// for\n"), "fo r i = 0 ;");
  // A backslash-newline between tokens is a blank, and lines still count it.
  const std::string cont = "a \\\n b\n#define X \\\r\n 1\nc";
  Scan s = scan(cont);
  ASSERT_EQ(s.tokens.size(), 3u);
  EXPECT_EQ(s.tokens[1].line, 2);
  EXPECT_EQ(token_text(cont, s.tokens[2]), "c");
  EXPECT_EQ(s.tokens[2].line, 5);
  ASSERT_EQ(s.macros.size(), 1u);
  ASSERT_EQ(s.macros[0].body.size(), 1u);
  // `#if 0` blocks: inactive tokens, nested conditionals inside them not evaluated.
  EXPECT_EQ(active("#if 0\n#if garbage(\nx\n#endif\n#else\ny\n#endif\nz"), "y z");
  // A directive is a '#' first on its line, after blanks or a comment.
  EXPECT_EQ(active("  #define A 1\n/* c */ #define B 2\nA B x # y"), "A B x # y");
  EXPECT_EQ(scan("  #define A 1\n/* c */ #define B 2\n").macros.size(), 2u);
}

TEST(GlslScan, Conditionals) {
  EXPECT_EQ(active("#define A 2\n#if A > 1\nx\n#elif 1\ny\n#else\nz\n#endif\nw"), "x w");
  EXPECT_EQ(active("#ifdef B\nx\n#elif defined(GL_ES) && __VERSION__ >= 300\ny\n#endif"), "y");
  EXPECT_EQ(active("#ifndef B\n#if 0\nx\n#else\ny\n#endif\n#else\nz\n#endif"), "y");
  EXPECT_EQ(active("#if 0\n#if 1\nx\n#endif\n#else\nz\n#endif"), "z");
  EXPECT_EQ(active("#define F(a, b) ((a) * (b) + 1)\n#if F(2, 3) == 7 && !defined(Q)\nx\n#endif"),
            "x");
  EXPECT_EQ(active("#define A B\n#define B 3\n#if A == 3 && (0x10 >> 4) == 1 && -1 < 0\nx\n#endif"),
            "x");
  EXPECT_EQ(active("#define A 1\n#undef A\n#ifdef A\nx\n#endif\ny"), "y");
  EXPECT_EQ(active("#if UNDEFINED_NAME\nx\n#endif\ny"), "y");
  EXPECT_EQ(active("#define M \\\n  1\n#if M\nx\n#endif"), "x");
}

// Overflow in a condition wraps around in 64 bits instead of being undefined (UBSan, which the
// sanitizer leg runs this under, reports the old `v * base`; the fuzzer found it): a literal too
// large, a sum, a product, a negated minimum and the minimum divided by -1.
TEST(GlslScan, ConditionArithmeticWrapsInsteadOfOverflowing) {
  EXPECT_EQ(active("#if 0x7fffffffffffffff + 1 < 0\nx\n#endif\ny"), "x y");
  EXPECT_EQ(active("#if 3037000500 * 3037000500 < 0\nx\n#endif\ny"), "x y");
  EXPECT_EQ(active("#if 55555555555555555555555555555 * 10 || 1\nx\n#endif"), "x");
  EXPECT_EQ(active("#if -(-0x7fffffffffffffff - 1) < 0\nx\n#endif\ny"), "x y");
  EXPECT_EQ(active("#if (-0x7fffffffffffffff - 1) / -1 < 0 && (-0x7fffffffffffffff - 1) % -1 == 0"
                   "\nx\n#endif\ny"),
            "x y");
  EXPECT_EQ(active("#if 1 << 62 > 0 && (1 << 62) * 2 < 0\nx\n#endif\ny"), "x y");
}

TEST(GlslScan, UnreadableConditionIsReported) {
  Scan s = scan("#if 1 +\nx\n#endif\n");
  EXPECT_FALSE(s.conditionals_ok);
  EXPECT_NE(s.problem.find("line 1"), std::string::npos);
}

TEST(GlslScan, Macros) {
  const std::string text = "#define V vec3\n#define F(x) { x\n#define G(x) F(x) }\nV a;\n";
  Scan s = scan(text);
  ASSERT_EQ(s.macros.size(), 3u);
  EXPECT_FALSE(s.macros[0].function_like);
  EXPECT_TRUE(s.macros[1].function_like);
  EXPECT_EQ(s.macros[1].params, std::vector<std::string>{"x"});
  EXPECT_FALSE(s.macros[0].unbalanced_braces);
  EXPECT_TRUE(s.macros[1].unbalanced_braces);
  EXPECT_TRUE(s.macros[2].unbalanced_braces);  // through F
  ASSERT_FALSE(s.tokens.empty());
  EXPECT_EQ(s.tokens[0].macro, 0);  // V
  EXPECT_EQ(s.tokens[1].macro, -1);
}

// A chain of macros naming each other used to be followed from every macro, recursively, each
// step looking through every macro (cubic: 16,384 macros took hours, and the recursion could
// overflow the stack). An unbalanced brace at the end of the chain still reaches its start.
TEST(GlslScan, LongMacroChains) {
  std::string text = "#define M0 {\n";
  for (int i = 1; i < 20000; ++i) {
    text += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + "\n";
  }
  text += "#define B x\nM19999 B\n";
  Scan s = scan(text);
  ASSERT_EQ(s.macros.size(), 20001u);
  EXPECT_TRUE(s.macros[0].unbalanced_braces);
  EXPECT_TRUE(s.macros[19999].unbalanced_braces);  // through 19,999 others
  EXPECT_FALSE(s.macros[20000].unbalanced_braces);
  ASSERT_EQ(s.tokens.size(), 2u);
  EXPECT_EQ(s.tokens[0].macro, 19999);
}

// #if conditions are evaluated with bounds: macros doubling each other (2^60 tokens) and deeply
// nested parentheses make the condition unreadable (the rest of the file is still scanned)
// instead of exhausting memory or the stack.
TEST(GlslScan, HostileConditionsAreUnreadable) {
  std::string text = "#define E0 1\n";
  for (int i = 1; i <= 60; ++i) {
    text += "#define E" + std::to_string(i) + " (E" + std::to_string(i - 1) + "+E" +
            std::to_string(i - 1) + ")\n";
  }
  text += "#if E60\nx\n#endif\ny\n";
  Scan s = scan(text);
  EXPECT_FALSE(s.conditionals_ok);
  EXPECT_NE(s.problem.find("cannot evaluate the #if condition"), std::string::npos) << s.problem;
  ASSERT_FALSE(s.tokens.empty());
  EXPECT_EQ(token_text(text, s.tokens.back()), "y");

  const std::string parens =
      "#if " + std::string(100000, '(') + "1" + std::string(100000, ')') + "\nx\n#endif\n";
  EXPECT_FALSE(scan(parens).conditionals_ok);
  EXPECT_EQ(active("#if " + std::string(200, '(') + "1" + std::string(200, ')') + "\nx\n#endif"),
            "x");
}

TEST(GlslScan, DeclaresFunction) {
  EXPECT_TRUE(declares_function("void mainCubemap (out vec4 c, in vec2 f, in vec3 o, in vec3 d) {}",
                                "void", "mainCubemap"));
  EXPECT_TRUE(declares_function("vec2 mainSound(int s, float t);", "vec2", "mainSound"));
  EXPECT_FALSE(declares_function("// void mainCubemap(\nvoid mainImage(out vec4 c, vec2 f) {}",
                                 "void", "mainCubemap"));
  EXPECT_FALSE(declares_function("#if 0\nvoid mainCubemap(\n#endif\n", "void", "mainCubemap"));
  EXPECT_FALSE(declares_function("float mainCubemap(", "void", "mainCubemap"));
  EXPECT_FALSE(declares_function("void mainCubemapX(", "void", "mainCubemap"));
}

TEST(GlslScan, Words) {
  EXPECT_TRUE(is_builtin_type("mat2x3"));
  EXPECT_TRUE(is_opaque_type("usampler2DArray"));
  EXPECT_FALSE(is_opaque_type("vec3"));
  EXPECT_TRUE(is_keyword("return"));
  EXPECT_FALSE(is_keyword("fragColor"));
  EXPECT_FALSE(is_keyword(""));
}

}  // namespace
}  // namespace toyrun::glsl
