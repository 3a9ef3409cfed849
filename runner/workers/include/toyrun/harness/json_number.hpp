// Numbers in toyrun's JSON reports. JSON has no NaN or infinity: the reports of toyrun test,
// its worker protocol and toyrun compare write them as the strings "nan", "inf" and "-inf";
// the bench and stress reports write them as null.
#pragma once

#include <nlohmann/json.hpp>

namespace toyrun {

// A finite value as a JSON number; NaN, +Inf and -Inf as "nan", "inf", "-inf".
nlohmann::json json_number(double v);
// The reverse: a JSON number, or one of those strings; anything else (null too) is NaN.
double number_from_json(const nlohmann::json& j);
// A finite value as a JSON number; NaN, +Inf and -Inf as null (the bench and stress reports:
// the PSNR of identical images, a figure that could not be computed).
nlohmann::json json_number_or_null(double v);

}  // namespace toyrun
