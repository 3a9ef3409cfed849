// Numbers parsed strictly, for every flag and manifest value: decimal text only (an optional
// sign, digits, a fraction, an exponent), nothing before or after, finite (no nan, inf or
// overflow to infinity) and within a stated range. The errors (ErrorKind::kUsage) name the text
// and the range; the caller adds where the text came from (the flag, the manifest field).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "toyrun/result.hpp"

namespace toyrun {

// "'nan': expected a number from 0 to 1000000".
Result<double> parse_real(std::string_view text, double min, double max);

// "'1.5': expected an integer from 0 to 10000000".
Result<int64_t> parse_integer(std::string_view text, int64_t min, int64_t max);

// "from 0.001 to 10000": the wording both parsers use for their range (integers in full,
// reals in the shortest form that reads back as the same double).
std::string describe_range(double min, double max);
std::string describe_range(int64_t min, int64_t max);

// The shortest text that reads back as exactly `value` ("1.5", "1e+06", "1000001"): two
// different doubles never give the same text. For names and keys that must not collide.
std::string exact_number(double value);

}  // namespace toyrun
