// WebGL2's defined behaviour, not the driver's. Every browser compiles WebGL2 shaders through
// ANGLE's translator, which defines what GLSL ES leaves undefined; the driver toyrun runs on
// (Mesa) does not. This module rewrites the source toyrun hands the driver so that it behaves as
// on the site:
//   - uninitialised locals (loop counters included), globals and `out` parameters start at zero;
//   - a dynamic index into a vector, matrix or array is clamped to [0, size-1];
//   - a non-void function that runs off its end returns zero (false for bool);
//   - mediump and lowp compute at 32 bits (highp), as on desktop GPUs; Precision::kDriver keeps
//     the driver's own precision (llvmpipe computes mediump in fp16, as mobile GPUs do).
// The rewrite only touches the user's region (after the prelude's `#line 1`; Common is in it),
// keeps the number of lines and every token on its line, and mostly inserts text (the columns of
// later tokens on a line with an insertion move right; Rewrite::original_column maps them back).
// Where it cannot be sure of a construct (macros, preprocessor tricks) it leaves it alone and
// says so in a note. No GL is involved; glslang supplies the types and the AST.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "toyrun/prelude.hpp"
#include "toyrun/result.hpp"
#include "toyrun/validate.hpp"

namespace toyrun {

enum class PrecisionMode {
  kWebgl,   // mediump/lowp compute as highp (desktop GPUs, SwiftShader: what WebGL2 users see)
  kDriver,  // as the driver does (llvmpipe: mediump is fp16, as on mobile GPUs)
};
const char* to_string(PrecisionMode mode);
// "webgl" or "driver" (for --precision).
Result<PrecisionMode> parse_precision_mode(const std::string& text);

struct WebglOptions {
  bool zero_init = true;        // locals, loop counters, globals, out parameters
  bool clamp_indices = true;    // dynamic indices into vectors, matrices, arrays
  bool implicit_return = true;  // non-void functions that run off their end return zero
  PrecisionMode precision = PrecisionMode::kWebgl;

  bool operator==(const WebglOptions&) const = default;
  // A short stable text naming the options, e.g. "zclr-webgl" (for cache keys).
  std::string key() const;
};

enum class RewriteKind {
  kZeroInit,        // a declaration without initialiser got one
  kOutParam,        // an out parameter is zeroed at the top of its function
  kIndexClamp,      // a dynamic index is clamped
  kImplicitReturn,  // a return was added at the end of a function
  kPrecision,       // mediump/lowp -> highp
  kSkipped,         // something the rewrite would have changed but left alone, and why
};
const char* to_string(RewriteKind kind);

struct RewriteNote {
  RewriteKind kind = RewriteKind::kSkipped;
  int line = 0;    // in the user's region: line 1 is the line after `#line 1` (Common first)
  int column = 0;  // 1-based, in the input text; 0 for notes about the whole shader
  std::string message;
};

struct TextEdit {
  size_t offset = 0;  // in the input text
  size_t length = 0;  // bytes replaced; 0 for an insertion
  std::string text;   // never contains a newline
  int line = 0;       // user line and column of `offset`, as in RewriteNote
  int column = 0;
};

struct Rewrite {
  std::string text;                // the input with `edits` applied: same number of lines
  std::vector<TextEdit> edits;     // sorted by offset, never overlapping
  std::vector<RewriteNote> notes;  // what changed and what was left alone, in source order
  int user_first_line = 1;         // line of the text holding user line 1
  size_t user_offset = 0;          // of the user's first character: the input's (edits come after)
  UserStart user_start() const { return {user_offset, user_first_line}; }

  bool changed() const { return !edits.empty(); }
  // Maps a column of the rewritten text on user line `line` back to the input's column (for
  // driver messages about the rewritten text). Columns inside inserted text map to the
  // insertion point.
  int original_column(int line, int column) const;
  int count(RewriteKind kind) const;
  // "3 zero-initialised, 1 out parameter, 2 index clamps, 1 return, 4 precision" (empty parts
  // left out; "unchanged" when nothing changed).
  std::string summary() const;
};

// Rewrites a wrapped fragment shader (wrap_source's text, or the expansion of it; any ES 3.00
// fragment shader works, with `user` {0, 1} when all of it is the user's). `user` says where the
// user's region starts (WrappedSource::user_start, MacroExpansion::user). Never fails: what it
// cannot rewrite safely it leaves as it is, with a note. When glslang cannot parse the shader only
// the precision rewrite (a token substitution) is done: the driver's and glslang's messages about
// the original are what the user needs then.
Rewrite apply_webgl_semantics(const std::string& wrapped_text, const UserStart& user,
                              const WebglOptions& options);

// The renderer's front end: one glslang parse serves both the rewrite and validation plus
// reflection (validate_fragment's result). glslang parses the text with mediump/lowp already
// made highp, whatever the precision option (a mediump mainImage no longer clashes with the
// prelude's prototype); lines are unchanged, so its messages are the user's lines.
// `on_rewrite` is called once, on the calling thread, as soon as the rewrite is ready (before
// linking and reflection), so that the driver can start compiling it.
struct FrontEnd {
  Rewrite rewrite;
  ValidationResult validation;
};
FrontEnd rewrite_and_validate(const std::string& wrapped_text, const UserStart& user,
                              const WebglOptions& options,
                              const std::function<void(const Rewrite&)>& on_rewrite = {});

}  // namespace toyrun
