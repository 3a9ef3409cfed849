#include "toyrun/result.hpp"

#include <gtest/gtest.h>

namespace toyrun {
namespace {

TEST(Diagnostic, FormatsFileLineColumn) {
  Diagnostic d{Severity::kError, "broken.glsl", 50, 14, "'hxx' : unknown swizzle selection", ""};
  EXPECT_EQ(d.format(), "broken.glsl:50:14: error: 'hxx' : unknown swizzle selection");
  d.column = 0;
  EXPECT_EQ(d.format(), "broken.glsl:50: error: 'hxx' : unknown swizzle selection");
  d.severity = Severity::kWarning;
  d.file.clear();
  EXPECT_EQ(d.format(), "warning: 'hxx' : unknown swizzle selection");
}

TEST(ExitCode, EachKindHasItsOwnCode) {
  EXPECT_EQ(exit_code_for(ErrorKind::kUsage), ExitCode::kUsage);
  EXPECT_EQ(exit_code_for(ErrorKind::kInput), ExitCode::kInput);
  EXPECT_EQ(exit_code_for(ErrorKind::kCompile), ExitCode::kCompile);
  EXPECT_EQ(exit_code_for(ErrorKind::kRender), ExitCode::kRender);
  EXPECT_EQ(exit_code_for(ErrorKind::kTimeout), ExitCode::kTimeout);
  EXPECT_EQ(static_cast<int>(ExitCode::kTimeout), 6);
}

TEST(Result, HoldsValueOrError) {
  Result<int> good = 3;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  Result<int> bad = make_error(ErrorKind::kCompile, "nope");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind, ErrorKind::kCompile);
  EXPECT_EQ(bad.error().format(), "nope");
}

}  // namespace
}  // namespace toyrun
