// Private to glsl_scan.cpp: the evaluation of an #if/#elif condition (defined, macros expanded,
// integer arithmetic), kept apart from the scanner.
#pragma once

#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "toyrun/glsl_scan.hpp"

namespace toyrun::glsl {

inline bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
inline bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
inline bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The value of the condition `tokens` (of `text`, a directive on line `line`) with the macros
// `defined` (name -> index into `macros`) in force; nullopt when it cannot be evaluated.
std::optional<long long> evaluate_condition(const std::map<std::string, int, std::less<>>& defined,
                                            const std::vector<MacroDef>& macros,
                                            std::string_view text, int line,
                                            const std::vector<Token>& tokens);

}  // namespace toyrun::glsl
