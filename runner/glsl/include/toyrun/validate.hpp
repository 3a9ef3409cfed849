// glslang front end: validation (ES 3.00 fragment shader, as WebGL2), diagnostics and
// reflection of the inputs the shader really uses. No GL context needed. glslang's verdict
// never blocks a shader on its own: the renderer lets the driver decide and reports glslang's
// objections as warnings when the driver accepts the shader.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "toyrun/diagnostics.hpp"

namespace toyrun {

struct Reflection {
  std::set<std::string> uniforms;  // active uniforms, e.g. "iTime", "iChannel0", "iMouse"
  bool uses(const std::string& name) const { return uniforms.count(name) != 0; }
};

struct ValidationResult {
  bool ok = false;                 // compiled and linked
  std::vector<RawDiagnostic> raw;  // as parsed from glslang's info log
  std::string info_log;            // glslang's log, verbatim
  Reflection reflection;           // filled only when ok
};

// `wrapped` is a full fragment shader from wrap_source(). Thread-safe (glslang's process
// initialisation is done once).
ValidationResult validate_fragment(const std::string& wrapped);

// Does glslang's one-time set-up (process init and the ES 3.00 fragment symbol tables, ~20 ms)
// now, so that a later validate_fragment takes ~1 ms. Thread-safe; run it on an idle core while
// something else (context creation) keeps the first one busy.
void warm_up_validator();

}  // namespace toyrun
