// A shader's quality knobs (`#ifndef X` / `#define X value`) and the -D define lists that
// override them. Pure CPU code over the source text.
#pragma once

#include <string>
#include <vector>

#include "toyrun/prelude.hpp"
#include "toyrun/result.hpp"
#include "toyrun/source.hpp"

namespace toyrun {

// A macro the shader lets the user override: `#ifndef NAME` directly followed by
// `#define NAME VALUE` (blank lines and comments between them allowed).
struct Knob {
  std::string name;
  std::string value;     // the default, comments stripped ("255", "0.001", "vec3(-2, 2, 1.0)")
  bool numeric = false;  // VALUE is one number
  bool integer = false;  // ... without a '.' or exponent
  SourceLocation where;  // the #define line
};

// In order of appearance; a name defined twice is listed once (the first).
std::vector<Knob> find_knobs(const std::string& code, const LineMap* line_map = nullptr);
std::vector<Knob> find_knobs(const LoadedSource& source);

// Splits at commas outside parentheses: "vec3(0,1,0),2" -> {"vec3(0,1,0)", "2"}. Trims spaces.
std::vector<std::string> split_top_level(const std::string& text);

// "A=1,B=vec3(0,1,0)" -> defines (a bare "A" defines A empty). Empty text: none.
Result<std::vector<Define>> parse_define_list(const std::string& text);

// Replaces the value of a define of the same name or appends it.
void set_define(std::vector<Define>& defines, const Define& d);

}  // namespace toyrun
