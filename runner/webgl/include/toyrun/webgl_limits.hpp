// WebGL's own shader limits: what ANGLE (the translator behind every browser's WebGL2) refuses
// with a message, checked on the text before glslang or the GL driver sees it, so that a shader
// WebGL refuses never crashes or exhausts toyrun (docs/webgl-semantics.md, "WebGL's limits").
//
//   token length    a token of more than 1024 characters ("token too long")
//   macro calls     a function-like macro call inside the arguments of 1000 others ("macro
//                   invocation chain too deep"); one call whose expanded arguments or
//                   replacement pass 10,000 tokens ("out of memory")
//   syntax tree     deeper than 256 levels ("Expression too complex."), as a lower bound
//                   computed from the tokens after macro expansion: a chain of n binary
//                   operators of one precedence is n levels (constant operands excepted: ANGLE
//                   folds them), calls, constructors and unary operators are one each, `?:` and
//                   assignments nest what follows them, braces and if/for/while bodies add the
//                   blocks ANGLE makes; parentheses and swizzles add nothing. The bound never
//                   exceeds ANGLE's depth, so nothing WebGL accepts is refused.
//   call stack      a chain of more than 256 user functions, main() included
//   private memory  a local, global, const or parameter of 64 KiB or more (what this machine's
//                   Chromium refuses; ANGLE's source says more than 64 KiB), or more than 16 MiB
//                   in all
// and toyrun's own: the whole macro expansion may take at most `max_expanded_tokens` tokens of
// work (reading and making), so that the check itself is bounded; and a chain of more than
// `max_constant_chain` binary operators of one precedence is refused even when its operands are
// constants (ANGLE folds `1.0 + 1.0 + ...`; Mesa's GLSL compiler recurses once per operator and
// crashed on 20,000 of them, 16,000 rendered).
//
// Everything is iterative and linear in the text and its (bounded) expansion.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "toyrun/diagnostics.hpp"

namespace toyrun {

struct WebglLimits {
  int max_tree_depth = 256;                   // ANGLE's MaxExpressionComplexity
  int max_call_depth = 256;                   // MaxCallStackDepth
  size_t max_private_bytes = 64 * 1024;       // refused from this size on
  size_t max_total_private_bytes = 16 << 20;  // refused above this sum
  int max_macro_nesting = 1000;               // maxMacroExpansionDepth
  size_t max_macro_call_tokens = 10000;       // kMaxContextTokens
  size_t max_token_length = 1024;             // WebGL2 (GetGlobalMaxTokenSize)
  size_t max_expanded_tokens = 4 << 20;       // toyrun's
  int max_constant_chain = 10000;             // toyrun's: binary operators of one level in a row
};

// Checks a complete fragment shader (wrap_source()'s text, the prelude's #defines included).
// The result's lines count `user_first_line` (WrappedSource::user_first_line) as line 1, as
// map_diagnostics expects; a place before it (the prelude) has no location (source_string -1).
// Empty when nothing is over a limit. When an #if cannot be evaluated (Scan::conditionals_ok),
// only token lengths are checked: which code is active is not known.
std::vector<RawDiagnostic> check_webgl_limits(std::string_view text, int user_first_line,
                                              const WebglLimits& limits = {});

}  // namespace toyrun
