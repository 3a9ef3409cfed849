// Compiler logs -> Diagnostics in the user's files. Both glslang's log
// ("ERROR: 0:50: 'hxx' : unknown swizzle selection") and Mesa's
// ("0:50(2): error: invalid swizzle / mask 'hxx'") are parsed; line numbers are those after the
// prelude's `#line 1` and are mapped through the LineMap to the file (or included file) and line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "toyrun/result.hpp"
#include "toyrun/source.hpp"

namespace toyrun {

// A message as the compiler wrote it, before mapping. line/column 0 = unknown.
struct RawDiagnostic {
  Severity severity = Severity::kError;
  int source_string = 0;
  int line = 0;
  int column = 0;
  std::string message;
};

std::vector<RawDiagnostic> parse_glslang_log(std::string_view log);
std::vector<RawDiagnostic> parse_mesa_log(std::string_view log);
// NVIDIA's GL driver: "0(12) : error C1008: undefined variable \"x\"" (no column).
std::vector<RawDiagnostic> parse_nvidia_log(std::string_view log);
// The parser of the driver that wrote `log`, by GL_VENDOR (Mesa's otherwise). A line in no
// known form is kept whole as a note without a location, never dropped.
std::vector<RawDiagnostic> parse_driver_log(std::string_view vendor, std::string_view log);

// Maps raw messages to user locations. Lines outside the map (the prelude) keep file
// "<prelude>". Where the compiler gave no column, the column of the first quoted token of the
// message ('hxx') in that source line is used when it can be found. `expanded_code` is the
// user's region text (LoadedSource::code, Common first) used to look up those columns.
std::vector<Diagnostic> map_diagnostics(const std::vector<RawDiagnostic>& raw, const LineMap& map,
                                        std::string_view expanded_code, std::string_view origin);

// Merges glslang's and the driver's diagnostics for the same compile: glslang's come first; a
// driver message on a line glslang already reported only lends its column when glslang had
// none. Knock-on driver errors on other lines are kept.
std::vector<Diagnostic> merge_diagnostics(std::vector<Diagnostic> glslang,
                                          std::vector<Diagnostic> driver);

}  // namespace toyrun
