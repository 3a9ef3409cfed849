#include "toyrun/strict_number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace toyrun {
namespace {

// "'text'" built piecewise (GCC 12's -Wrestrict misfires on "'" + s + "'").
std::string q(const std::string& text) {
  std::string out = "'";
  out += text;
  out += "'";
  return out;
}

std::string real_error(const std::string& text, double min, double max) {
  auto r = parse_real(text, min, max);
  EXPECT_FALSE(r.ok()) << text;
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::kUsage);
  return r.error().message;
}

TEST(StrictNumber, RealsInRangeParse) {
  EXPECT_DOUBLE_EQ(*parse_real("1.5", 0, 10), 1.5);
  EXPECT_DOUBLE_EQ(*parse_real("+2", 0, 10), 2.0);
  EXPECT_DOUBLE_EQ(*parse_real("-0.25", -1, 1), -0.25);
  EXPECT_DOUBLE_EQ(*parse_real("1e3", 0, 1e4), 1000.0);
  EXPECT_DOUBLE_EQ(*parse_real(".5", 0, 1), 0.5);
  EXPECT_DOUBLE_EQ(*parse_real("5.", 0, 10), 5.0);
  EXPECT_DOUBLE_EQ(*parse_real("0.001", 0.001, 10), 0.001);  // bounds are inclusive
}

TEST(StrictNumber, RealsRejectWordsBlanksTrailingTextAndNonFinite) {
  for (const char* text : {"nan", "NaN", "inf", "-inf", "infinity", "", " 1", "1 ", "1x", "0x10",
                           "1e", "e5", ".", "+", "-", "1e999", "--1", "+-1", "1,5"}) {
    EXPECT_EQ(real_error(text, -1e300, 1e300),
              q(text) + ": expected a number from -1e+300 to 1e+300");
  }
}

TEST(StrictNumber, RealsOutOfRangeNameTheRange) {
  EXPECT_EQ(real_error("1e-300", 0.001, 10000), "'1e-300': expected a number from 0.001 to 10000");
  EXPECT_EQ(real_error("0", 0.001, 10000), "'0': expected a number from 0.001 to 10000");
  EXPECT_EQ(real_error("-1", 0, 1), "'-1': expected a number from 0 to 1");
  // An underflow to zero is not what was written either.
  EXPECT_FALSE(parse_real("1e-999", -1, 1).ok());
}

TEST(StrictNumber, IntegersParseExactlyAndRejectTheRest) {
  EXPECT_EQ(*parse_integer("0", 0, 10), 0);
  EXPECT_EQ(*parse_integer("+7", 0, 10), 7);
  EXPECT_EQ(*parse_integer("-5", -10, 10), -5);
  EXPECT_EQ(*parse_integer("9223372036854775807", 0, std::numeric_limits<int64_t>::max()),
            std::numeric_limits<int64_t>::max());
  for (const char* text : {"", "1.0", "1e3", " 1", "1 ", "-", "+", "--1", "+-1", "nan", "0x1",
                           "99999999999999999999"}) {
    auto r = parse_integer(text, 0, 100);
    ASSERT_FALSE(r.ok()) << text;
    EXPECT_EQ(r.error().message, q(text) + ": expected an integer from 0 to 100");
  }
  auto low = parse_integer("-5", 0, 100);
  ASSERT_FALSE(low.ok());
  EXPECT_EQ(low.error().message, "'-5': expected an integer from 0 to 100");
}

TEST(StrictNumber, ExactNumberRoundTripsAndDistinguishesNeighbours) {
  EXPECT_EQ(exact_number(1.5), "1.5");
  EXPECT_EQ(exact_number(0), "0");
  EXPECT_EQ(exact_number(0.1), "0.1");
  // %g gives "1e+06" for both of these; the exact form must not.
  EXPECT_NE(exact_number(1000000), exact_number(1000001));
  EXPECT_EQ(exact_number(1000001), "1000001");
  const double a = 0.1, b = std::nextafter(0.1, 1.0);
  EXPECT_NE(exact_number(a), exact_number(b));
  EXPECT_DOUBLE_EQ(std::stod(exact_number(b)), b);
}

}  // namespace
}  // namespace toyrun
