#include "toyrun/knobs.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

TEST(FindKnobs, ReadsIfndefDefinePairsWithTheirDefaults) {
  const std::string code =
      "#ifndef MAX_STEPS\n"
      "#define MAX_STEPS 255      // ray-march iterations\n"
      "#endif\n"
      "#ifndef HIT_EPS\n"
      "\n"
      "  #  define HIT_EPS 0.001 /* hit */\n"
      "#endif\n"
      "#ifndef LIGHT_POS\n"
      "#define LIGHT_POS vec3(-2, 2, 1.0)\n"
      "#endif\n";
  std::vector<Knob> k = find_knobs(code);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[0].name, "MAX_STEPS");
  EXPECT_EQ(k[0].value, "255");
  EXPECT_TRUE(k[0].numeric);
  EXPECT_TRUE(k[0].integer);
  EXPECT_EQ(k[0].where.line, 2);
  EXPECT_EQ(k[1].name, "HIT_EPS");
  EXPECT_EQ(k[1].value, "0.001");
  EXPECT_TRUE(k[1].numeric);
  EXPECT_FALSE(k[1].integer);
  EXPECT_EQ(k[1].where.line, 6);
  EXPECT_EQ(k[2].value, "vec3(-2, 2, 1.0)");
  EXPECT_FALSE(k[2].numeric);
}

TEST(FindKnobs, IgnoresGuardsFunctionMacrosAndMismatchedNames) {
  const std::string code =
      "#ifndef COMMON_GLSL\n#define COMMON_GLSL\n#endif\n"  // include guard: empty value
      "#ifndef SQ\n#define SQ(x) ((x)*(x))\n#endif\n"       // function-like
      "#ifndef A\n#define B 3\n#endif\n"                    // different name
      "#define C 4\n"                                       // no #ifndef
      "#ifndef K\n#define K 2.5e-3\n#endif\n";
  std::vector<Knob> k = find_knobs(code);
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0].name, "COMMON_GLSL");
  EXPECT_FALSE(k[0].numeric);
  EXPECT_EQ(k[1].name, "K");
  EXPECT_TRUE(k[1].numeric);
  EXPECT_FALSE(k[1].integer);
}

TEST(SplitTopLevel, KeepsCommasInsideParentheses) {
  auto parts = split_top_level("vec3(0, 1, 0), 2 ,f(a,(b,c))");
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0], "vec3(0, 1, 0)");
  EXPECT_EQ(parts[1], "2");
  EXPECT_EQ(parts[2], "f(a,(b,c))");
}

TEST(ParseDefineList, SplitsAtTopLevelCommas) {
  auto d = parse_define_list("MAX_STEPS=1024,LIGHT_POS=vec3(0,1,0),FAST");
  ASSERT_TRUE(d.ok());
  ASSERT_EQ(d->size(), 3u);
  EXPECT_EQ((*d)[1].value, "vec3(0,1,0)");
  EXPECT_EQ((*d)[2].name, "FAST");
  EXPECT_EQ((*d)[2].value, "");
  EXPECT_TRUE(parse_define_list("").value().empty());
  EXPECT_FALSE(parse_define_list("A=1,2B=3").ok());
}

}  // namespace
}  // namespace toyrun
