// json_number and number_from_json: every class of double survives the round trip (NaN as
// NaN), and what is neither a number nor one of the three strings reads as NaN.
#include "toyrun/harness/json_number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace toyrun {
namespace {

TEST(JsonNumber, NonFiniteValuesAreStringsAndComeBack) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(json_number(0.5), nlohmann::json(0.5));
  EXPECT_EQ(json_number(inf), nlohmann::json("inf"));
  EXPECT_EQ(json_number(-inf), nlohmann::json("-inf"));
  EXPECT_EQ(json_number(std::nan("")), nlohmann::json("nan"));
  for (double v : {0.0, -2.5, 1e300, inf, -inf}) {
    EXPECT_EQ(number_from_json(nlohmann::json::parse(json_number(v).dump())), v) << v;
  }
  EXPECT_TRUE(std::isnan(number_from_json(json_number(std::nan("")))));
}

TEST(JsonNumber, OrNullWritesNonFiniteValuesAsNull) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(json_number_or_null(0.5), nlohmann::json(0.5));
  EXPECT_EQ(json_number_or_null(-1e300), nlohmann::json(-1e300));
  for (double v : {inf, -inf, std::nan("")}) {
    EXPECT_TRUE(json_number_or_null(v).is_null()) << v;
  }
}

TEST(JsonNumber, AnythingElseIsNaN) {
  for (const char* text : {"null", "\"infinity\"", "true", "[1]", "{}"}) {
    EXPECT_TRUE(std::isnan(number_from_json(nlohmann::json::parse(text)))) << text;
  }
}

}  // namespace
}  // namespace toyrun
