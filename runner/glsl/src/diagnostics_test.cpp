#include "toyrun/diagnostics.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace toyrun {
namespace {

std::string read_data(const std::string& name) {
  std::ifstream in(std::string(TOYRUN_TEST_DATA_DIR) + "/diagnostics/" + name, std::ios::binary);
  EXPECT_TRUE(in.good()) << name;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The user region of tests/data/diagnostics/swizzle.frag (the lines after `#line 1`).
constexpr const char* kSwizzleUserCode =
    "void main() {\n"
    "  vec3 e = vec3(iTime);\n"
    "  float q = e.hxx;\n"
    "  o = vec4(q);\n"
    "}\n";

LineMap straight_map(const std::string& file, int lines) {
  LineMap map;
  for (int i = 1; i <= lines; ++i) map.push({file, i});
  return map;
}

TEST(GlslangLog, ParsesRealSwizzleLogAndSkipsSummaries) {
  std::vector<RawDiagnostic> raw = parse_glslang_log(read_data("glslang_swizzle.log"));
  // The log has two real errors, "'' : compilation terminated" and the summary line.
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0].severity, Severity::kError);
  EXPECT_EQ(raw[0].source_string, 0);
  EXPECT_EQ(raw[0].line, 3);
  EXPECT_EQ(raw[0].column, 0);
  EXPECT_EQ(raw[0].message, "'hxx' : unknown swizzle selection");
  EXPECT_EQ(raw[1].line, 3);
  EXPECT_EQ(raw[1].message, "'hxx' : vector swizzle selectors not from the same set");
}

TEST(GlslangLog, ParsesWarningsColumnsAndOtherSourceStrings) {
  std::vector<RawDiagnostic> raw = parse_glslang_log(
      "WARNING: 0:3: 'iFoo' : something odd \n"
      "ERROR: 2:17:9: 'y' : bad thing\n"
      "NOTE: 0:4: 'z' : fyi\n");
  ASSERT_EQ(raw.size(), 3u);
  EXPECT_EQ(raw[0].severity, Severity::kWarning);
  EXPECT_EQ(raw[0].line, 3);
  EXPECT_EQ(raw[0].message, "'iFoo' : something odd");
  EXPECT_EQ(raw[1].severity, Severity::kError);
  EXPECT_EQ(raw[1].source_string, 2);
  EXPECT_EQ(raw[1].line, 17);
  EXPECT_EQ(raw[1].column, 9);
  EXPECT_EQ(raw[1].message, "'y' : bad thing");
  EXPECT_EQ(raw[2].severity, Severity::kNote);
}

TEST(GlslangLog, KeepsLocationlessLinkErrors) {
  std::vector<RawDiagnostic> raw = parse_glslang_log(
      "ERROR: Linking fragment stage: Missing entry point: Each stage requires one entry "
      "point\n"
      "ERROR: 1 compilation errors.  No code generated.\n"
      "WARNING: 2 compilation warnings.\n");
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].line, 0);
  EXPECT_EQ(raw[0].column, 0);
  EXPECT_EQ(raw[0].message,
            "Linking fragment stage: Missing entry point: Each stage requires one entry point");
}

TEST(GlslangLog, JoinsIndentedContinuationLines) {
  std::vector<RawDiagnostic> raw = parse_glslang_log(
      "ERROR: Linking fragment stage: No function definition (body) found: \n"
      "    mainImage(vf4;vf2;\n"
      "\n"
      "ERROR: 1 compilation errors.  No code generated.\n"
      "    not part of anything\n");
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].message,
            "Linking fragment stage: No function definition (body) found: mainImage(vf4;vf2;");
}

TEST(GlslangLog, IgnoresLinesThatAreNotDiagnostics) {
  EXPECT_TRUE(parse_glslang_log("").empty());
  EXPECT_TRUE(parse_glslang_log("shader.frag\n\n   \nsome text\n").empty());
}

TEST(MesaLog, ParsesRealSwizzleLogWithKnockOnErrors) {
  std::vector<RawDiagnostic> raw = parse_mesa_log(read_data("mesa_swizzle.log"));
  ASSERT_EQ(raw.size(), 3u);
  EXPECT_EQ(raw[0].severity, Severity::kError);
  EXPECT_EQ(raw[0].line, 3);
  EXPECT_EQ(raw[0].column, 12);
  EXPECT_EQ(raw[0].message, "invalid swizzle / mask `hxx'");
  EXPECT_EQ(raw[1].line, 3);
  EXPECT_EQ(raw[1].message, "type mismatch");
  EXPECT_EQ(raw[2].severity, Severity::kWarning);
  EXPECT_EQ(raw[2].line, 4);
  EXPECT_EQ(raw[2].column, 11);
  EXPECT_EQ(raw[2].message, "`q' used uninitialized");
}

TEST(MesaLog, ParsesPreprocessorErrors) {
  // preprocessor.frag has `#warning hi` on line 4 and `#error boom` on line 5.
  std::vector<RawDiagnostic> raw = parse_mesa_log(read_data("mesa_preprocessor.log"));
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0].severity, Severity::kError);
  EXPECT_EQ(raw[0].line, 4);
  EXPECT_EQ(raw[0].column, 1);
  EXPECT_EQ(raw[0].message, "Illegal non-directive after #");
  EXPECT_EQ(raw[1].line, 5);
  EXPECT_EQ(raw[1].message, "#error boom");
}

TEST(MesaLog, ParsesLocationlessLinkErrorAndWarnings) {
  std::vector<RawDiagnostic> raw = parse_mesa_log(read_data("mesa_link.log"));
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].severity, Severity::kError);
  EXPECT_EQ(raw[0].line, 0);
  EXPECT_EQ(raw[0].message, "fragment shader lacks `main'");

  raw = parse_mesa_log("0:2(5): preprocessor warning: odd\r\nnot a diagnostic\n");
  ASSERT_EQ(raw.size(), 2u);
  EXPECT_EQ(raw[0].severity, Severity::kWarning);
  EXPECT_EQ(raw[0].line, 2);
  EXPECT_EQ(raw[0].column, 5);
  EXPECT_EQ(raw[0].message, "odd");
  // A line in no known form is kept as a note, not dropped.
  EXPECT_EQ(raw[1].severity, Severity::kNote);
  EXPECT_EQ(raw[1].line, 0);
  EXPECT_EQ(raw[1].message, "not a diagnostic");
}

TEST(DriverLog, NvidiaFormatByVendor) {
  const std::string log =
      "0(12) : error C1008: undefined variable \"iTme\"\n"
      "0(3) : warning C7050: \"q\" might be used before being initialized\n"
      "(0) : fatal: something else\n";
  std::vector<RawDiagnostic> raw = parse_driver_log("NVIDIA Corporation", log);
  ASSERT_EQ(raw.size(), 3u);
  EXPECT_EQ(raw[0].severity, Severity::kError);
  EXPECT_EQ(raw[0].line, 12);
  EXPECT_EQ(raw[0].column, 0);
  EXPECT_EQ(raw[0].message, "undefined variable \"iTme\"");
  EXPECT_EQ(raw[1].severity, Severity::kWarning);
  EXPECT_EQ(raw[1].line, 3);
  EXPECT_EQ(raw[2].severity, Severity::kNote);
  EXPECT_EQ(raw[2].message, "(0) : fatal: something else");
  // Mesa's vendor string gets Mesa's parser.
  raw = parse_driver_log("Mesa", "0:3(12): error: invalid swizzle\n");
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_EQ(raw[0].column, 12);
}

TEST(DiagnosticsMap, MapsLinesThroughIncludesAndFindsTokenColumn) {
  // Expanded lines 1-2 come from common.glsl, line 3 from an include, lines 4-5 from main.
  LineMap map;
  map.push({"common.glsl", 1});
  map.push({"common.glsl", 2});
  map.push({"lib/inc.glsl", 7});
  map.push({"main.glsl", 1});
  map.push({"main.glsl", 2});
  const std::string code =
      "float k = 1.0;\n"
      "\n"
      "  float q = e.hxx;\n"
      "  vec2 px = x;\n"
      "}\n";
  std::vector<RawDiagnostic> raw = {
      {Severity::kError, 0, 3, 0, "  'hxx' : unknown swizzle selection  "},
      {Severity::kError, 0, 4, 0, "'x' : undeclared identifier"},
      {Severity::kWarning, 0, 1, 0, "no token here"},
  };
  std::vector<Diagnostic> out = map_diagnostics(raw, map, code, "glslang");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].file, "lib/inc.glsl");
  EXPECT_EQ(out[0].line, 7);
  // "  float q = e.hxx;": two spaces, "float" (3-7), ' ', 'q' 9, ' ', '=' 11, ' ', 'e' 13,
  // '.' 14, 'h' 15.
  EXPECT_EQ(out[0].column, 15);
  EXPECT_EQ(out[0].message, "'hxx' : unknown swizzle selection");
  EXPECT_EQ(out[0].origin, "glslang");
  EXPECT_EQ(out[0].severity, Severity::kError);
  // "  vec2 px = x;": the x inside "px" (column 9) is not the identifier; the one at 13 is.
  EXPECT_EQ(out[1].file, "main.glsl");
  EXPECT_EQ(out[1].line, 1);
  EXPECT_EQ(out[1].column, 13);
  EXPECT_EQ(out[2].file, "common.glsl");
  EXPECT_EQ(out[2].line, 1);
  EXPECT_EQ(out[2].column, 0);
  EXPECT_EQ(out[2].severity, Severity::kWarning);
}

TEST(DiagnosticsMap, KeepsDriverColumnAndFindsBacktickTokens) {
  LineMap map = straight_map("a.glsl", 3);
  std::vector<RawDiagnostic> raw = parse_mesa_log(
      "0:3(12): error: invalid swizzle / mask `hxx'\n"
      "0:2(0): error: `iTme' undeclared\n");
  std::vector<Diagnostic> out =
      map_diagnostics(raw, map, "void main() {\n  o = iTme;\n  float q = e.hxx;\n", "driver");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].line, 3);
  EXPECT_EQ(out[0].column, 12);  // the driver's own column is kept
  EXPECT_EQ(out[1].line, 2);
  EXPECT_EQ(out[1].column, 7);  // "  o = iTme;": 'i' is the 7th character
  EXPECT_EQ(out[1].origin, "driver");
}

TEST(DiagnosticsMap, LinesOutsideTheMapAreThePrelude) {
  LineMap map = straight_map("a.glsl", 2);
  std::vector<RawDiagnostic> raw = parse_glslang_log(
      "ERROR: 0:0: 'x' : at line zero\n"
      "ERROR: 0:9: 'y' : past the end\n"
      "ERROR: Linking fragment stage: Missing entry point: Each stage requires one entry "
      "point\n");
  std::vector<Diagnostic> out = map_diagnostics(raw, map, "x;\ny;\n", "glslang");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].file, "<prelude>");
  EXPECT_EQ(out[0].line, 0);
  EXPECT_EQ(out[0].column, 0);
  EXPECT_EQ(out[1].file, "<prelude>");
  EXPECT_EQ(out[1].line, 9);
  EXPECT_EQ(out[1].column, 0);
  // No location at all: no file, no line.
  EXPECT_EQ(out[2].file, "");
  EXPECT_EQ(out[2].line, 0);
  EXPECT_EQ(out[2].format(),
            "error: Linking fragment stage: Missing entry point: Each stage requires one entry "
            "point");
}

TEST(MergeDiagnostics, GlslangFirstDriverLendsColumnKnockOnsKept) {
  auto diag = [](const char* file, int line, int column, const char* message, const char* origin,
                 Severity severity = Severity::kError) {
    return Diagnostic{severity, file, line, column, message, origin};
  };
  std::vector<Diagnostic> glslang = {
      diag("a.glsl", 3, 0, "'hxx' : unknown swizzle selection", "glslang"),
      diag("a.glsl", 3, 0, "'hxx' : unknown swizzle selection", "glslang"),  // duplicate
      diag("a.glsl", 8, 4, "'y' : something", "glslang"),
  };
  std::vector<Diagnostic> driver = {
      diag("a.glsl", 3, 12, "invalid swizzle / mask `hxx'", "driver"),
      diag("a.glsl", 8, 2, "other view of line 8", "driver"),
      diag("b.glsl", 3, 5, "same line number, other file", "driver"),
      diag("a.glsl", 4, 11, "`q' used uninitialized", "driver", Severity::kWarning),
      diag("a.glsl", 4, 11, "`q' used uninitialized", "driver", Severity::kWarning),
      diag("", 0, 0, "fragment shader lacks `main'", "driver"),
  };
  std::vector<Diagnostic> out = merge_diagnostics(glslang, driver);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_EQ(out[0].origin, "glslang");
  EXPECT_EQ(out[0].line, 3);
  EXPECT_EQ(out[0].column, 12);  // lent by the driver
  EXPECT_EQ(out[1].line, 8);
  EXPECT_EQ(out[1].column, 4);  // glslang had one; not replaced
  EXPECT_EQ(out[2].file, "b.glsl");
  EXPECT_EQ(out[3].message, "`q' used uninitialized");
  EXPECT_EQ(out[3].severity, Severity::kWarning);
  EXPECT_EQ(out[4].message, "fragment shader lacks `main'");
}

TEST(DiagnosticsPipeline, RealLogsOfOneCompileMergeIntoUserLocations) {
  LineMap map = straight_map("swizzle.glsl", 5);
  std::vector<Diagnostic> glslang = map_diagnostics(
      parse_glslang_log(read_data("glslang_swizzle.log")), map, kSwizzleUserCode, "glslang");
  std::vector<Diagnostic> driver = map_diagnostics(parse_mesa_log(read_data("mesa_swizzle.log")),
                                                   map, kSwizzleUserCode, "driver");
  std::vector<Diagnostic> out = merge_diagnostics(glslang, driver);
  // glslang's two errors on line 3, then the driver's warning on line 4; the driver's two
  // errors on line 3 are already covered.
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].format(), "swizzle.glsl:3:15: error: 'hxx' : unknown swizzle selection");
  EXPECT_EQ(out[1].origin, "glslang");
  EXPECT_EQ(out[2].format(), "swizzle.glsl:4:11: warning: `q' used uninitialized");
  EXPECT_EQ(out[2].origin, "driver");
}

}  // namespace
}  // namespace toyrun
