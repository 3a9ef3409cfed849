// Wraps user code the way shadertoy.com does: version, precision, HW_PERFORMANCE, the uniforms
// in the site's order, the channel samplers (samplerCube for cube maps, sampler3D for volumes,
// sampler2D otherwise), the mainImage prototype and main() itself, then `#line 1` and the user's
// code (Common first). Because main() is compiled before the user's code, user macros cannot break
// the wrapper.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "toyrun/channel.hpp"
#include "toyrun/source.hpp"

namespace toyrun {

enum class PassKind { kImage, kBuffer, kCubeMap };
const char* to_string(PassKind kind);

struct Define {
  std::string name;
  std::string value;  // empty: `#define NAME`
};

struct PreludeOptions {
  PassKind pass = PassKind::kImage;
  std::array<ChannelType, kChannelCount> channel_types{};  // kNone declares sampler2D
  std::vector<Define> defines;  // -D NAME=VALUE, emitted before `#line 1` so they stay out of
                                // the user's line numbers
};

// The prelude's last line: the user's region starts right after it.
inline constexpr std::string_view kUserLineDirective = "#line 1\n";

// Where the user's region of a shader text starts, known to whoever made the text (wrap_source,
// and each stage after it that keeps or moves it), so that no stage has to search for it.
// {0, 1}: the whole text is the user's (no prelude).
struct UserStart {
  size_t offset = 0;  // of the user's first character, right after the prelude's `#line 1` line
  int line = 1;       // the line of the text holding the user's line 1
  bool after_prelude() const { return offset >= kUserLineDirective.size() + 1; }
  // The offset of the prelude's `#line 1` line (after_prelude() only).
  size_t line_directive() const { return offset - kUserLineDirective.size(); }
};

struct WrappedSource {
  std::string text;     // the full fragment shader, starting with "#version 300 es"
  int user_first_line;  // line of `text` holding the user's line 1 (right after `#line 1`)
  size_t user_offset = 0;  // of the user's first character in `text`
  LineMap line_map;        // the user's region: line i after `#line 1` -> file/line
  UserStart user_start() const { return {user_offset, user_first_line}; }
};

// `common` may be empty. The user's region is common's lines followed by code's lines.
WrappedSource wrap_source(const LoadedSource& code, const LoadedSource* common,
                          const PreludeOptions& options);

// The builtins a perturbation scales (`toyrun stress`'s chaos check): the transcendental ones
// whose results differ between GPUs, each with its argument count.
struct PerturbedBuiltin {
  const char* name;
  int args;
};
extern const std::array<PerturbedBuiltin, 10> kPerturbedBuiltins;

// Function-like macros `#define sin(x) (sin(x) * TOYRUN_PERTURB_SCALE)` (a function-like macro is
// not expanded again inside its own replacement, so the builtin is still called, for its scalar
// and vector forms alike) with `#define TOYRUN_PERTURB_SCALE 1.0000001` (1 + perturb as a float
// literal, so that constant expressions stay constant). A name the user's code #defines or
// #undefs itself is left out (a second #define would be an error). Empty when perturb is 0.
// They go into the prelude right before `#line 1`, after the WebGL2 rewrite
// (compile_pipeline.hpp, apply_perturbation): the rewrite leaves what it finds inside a macro's
// arguments alone, and a perturbed shader must differ from its base in nothing but the scale.
std::string perturbation_macros(double perturb, const std::string& user_code);

// The vertex shader that draws the full-screen triangle (no attributes, gl_VertexID).
const char* fullscreen_vertex_shader();

// Parses "NAME=VALUE" or "NAME" (a -D flag). Names must be GLSL identifiers; then check_define.
Result<Define> parse_define(const std::string& flag);

// The one check of a define that becomes a `#define NAME VALUE` line of the prelude, wherever it
// comes from (-D, a golden manifest's defines, bench --reference, bench and stress --sweep
// values): NAME a GLSL identifier, VALUE without a line break (CR or LF: it would start a
// directive of its own) and not ending in a backslash (it would splice the prelude's next line
// into the macro). ErrorKind::kUsage, "WHAT: the value may not contain a line break (CR or LF)",
// `what` naming where the define came from ("-D K", "--sweep K value 2").
Status check_define(const Define& d, const std::string& what);

}  // namespace toyrun
