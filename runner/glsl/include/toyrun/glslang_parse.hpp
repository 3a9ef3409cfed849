// glslang's parse of a fragment shader, shared by validation (validate.cpp) and the WebGL2
// rewrite (runner/webgl, webgl_semantics.cpp) so that one parse serves both.
#pragma once

#include <functional>
#include <string>

#include "toyrun/validate.hpp"

namespace glslang {
class TShader;
}

namespace toyrun {

// glslang's process-wide set-up, done once (call before creating a TShader).
void ensure_glslang_initialised();

// Called with the shader right after glslang parsed it (`parsed`: without errors), before the
// link, on the thread that parses.
using ParseHook = std::function<void(glslang::TShader& shader, bool parsed)>;

// validate_fragment(wrapped), calling `after_parse` between the parse and the link.
ValidationResult validate_fragment(const std::string& wrapped, const ParseHook& after_parse);

// The parse alone (ES 3.00 fragment shader, as validate_fragment does it). `shader` must be a
// fresh EShLangFragment TShader (created after ensure_glslang_initialised()); `wrapped` must
// outlive it.
bool parse_fragment(glslang::TShader& shader, const std::string& wrapped);

}  // namespace toyrun
