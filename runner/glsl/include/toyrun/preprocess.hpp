// The user's macros expanded before translation, as WebGL does it. ANGLE (every browser's WebGL2)
// runs its own GLSL ES preprocessor and hands the driver macro-free text; toyrun does the same
// with glslang's preprocessor (TShader::preprocess, what `glslangValidator -E` prints), which
// follows the GLSL ES 3.00 rules. What it keeps: #version, #extension and #pragma lines, each
// token on its line (a line count equal to the input's, `#line` directives included, so the
// user's line numbers still hold), number spellings, leading indentation. What changes: comments
// and #define/#undef/#if lines become blank, a macro call spanning lines is put on its last
// line, spaces between some tokens change (columns on a line with a macro move).
#pragma once

#include <string>

#include "toyrun/prelude.hpp"

namespace toyrun {

struct MacroExpansion {
  bool expanded = false;  // `text` is the expanded text; false: the input as it was
  std::string text;
  UserStart user;       // where the user's region of `text` starts (on the input's line)
  std::string problem;  // why nothing was expanded, when glslang's preprocessor failed
};

// The wrapped text (wrap_source's; `start` its WrappedSource::user_start()) with its macros
// expanded. Only a text whose user region (after the prelude's `#line 1`) has a `#define` is
// preprocessed: the prelude's own macros (HW_PERFORMANCE, -D) mean the same to every
// preprocessor. F() for a one-parameter F, which
// glslang alone refuses, gets an argument that expands to nothing. When glslang's preprocessor
// fails (an #error, a malformed #if, a wrong argument count) the input comes back unchanged:
// glslang's validation of that input reports the same error.
MacroExpansion expand_macros(const std::string& wrapped_text, const UserStart& start);

}  // namespace toyrun
