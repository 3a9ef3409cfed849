#include "toyrun/strict_number.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace toyrun {
namespace {

std::string quoted(std::string_view text) {
  std::string out(1, '\'');  // appended piecewise: GCC 12 warns (-Wrestrict) on "'" + s + "'"
  out.append(text);
  out += '\'';
  return out;
}

// Only what a person writes: [+-]digits[.digits][(e|E)[+-]digits] (no hex, no nan/inf words,
// no blanks). from_chars then does the conversion.
bool is_decimal(std::string_view t) {
  size_t i = 0;
  if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
  size_t digits = 0;
  while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
  if (i < t.size() && t[i] == '.') {
    ++i;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    size_t exp_digits = 0;
    while (i < t.size() && t[i] >= '0' && t[i] <= '9') ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == t.size();
}

}  // namespace

std::string exact_number(double value) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

std::string describe_range(double min, double max) {
  return "from " + exact_number(min) + " to " + exact_number(max);
}

std::string describe_range(int64_t min, int64_t max) {
  return "from " + std::to_string(min) + " to " + std::to_string(max);
}

Result<double> parse_real(std::string_view text, double min, double max) {
  const auto bad = [&] {
    return make_error(ErrorKind::kUsage,
                      quoted(text) + ": expected a number " + describe_range(min, max));
  };
  if (!is_decimal(text)) return bad();
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);  // from_chars takes no '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  // Out of range (ec == result_out_of_range) is 1e999 or 1e-999: neither is what was written.
  if (ec != std::errc() || end != digits.data() + digits.size() || !std::isfinite(v)) {
    return bad();
  }
  if (!(v >= min && v <= max)) return bad();
  return v;
}

Result<int64_t> parse_integer(std::string_view text, int64_t min, int64_t max) {
  const auto bad = [&] {
    return make_error(ErrorKind::kUsage,
                      quoted(text) + ": expected an integer " + describe_range(min, max));
  };
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  if (digits.empty() || digits.front() == '+') return bad();
  for (size_t i = 0; i < digits.size(); ++i) {
    const char c = digits[i];
    if (!(c >= '0' && c <= '9') && !(i == 0 && c == '-' && digits.size() > 1)) return bad();
  }
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (ec != std::errc() || end != digits.data() + digits.size() || v < min || v > max) {
    return bad();
  }
  return v;
}

}  // namespace toyrun
