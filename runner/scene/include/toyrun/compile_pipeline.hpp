// The stages every compile of a pass goes through, shared by `toyrun validate` (glslang only, no
// context) and the renderer (which adds the driver):
//   wrap      the site's prelude around Common + the pass's code (prelude.hpp)
//   limits    WebGL's own limits on the wrapped text (webgl_limits.hpp): what WebGL refuses is a
//             compile error here, before glslang or the driver (whose compilers can crash or
//             exhaust memory on it) see the text
//   expand    the user's macros expanded by glslang's preprocessor (preprocess.hpp), as ANGLE
//             expands them before it translates: after the limits (which bound what an expansion
//             may grow to), before the rewrite (which then sees the declarations and statements a
//             macro supplies: ANGLE zero-initialises `T n;` from DECL(T, n) too) and before the
//             no_unroll rewrite and the perturbation macros (which then see the loops and the
//             builtin calls macros hide; the perturbation macros are toyrun's own and must reach
//             the driver as macros, so they are added after the expansion)
//   front end one glslang parse of the expanded text: the WebGL2 rewrite, validation, reflection
//             (webgl_semantics.hpp); validation that fails on an expanded text is redone on the
//             unexpanded one, so that errors keep the user's columns
//   compile   the GL driver on the rewritten text (Renderer, renderer_compile.cpp), with
//             Scene::no_unroll's and Scene::perturb's changes
//   diagnose  raw messages of either mapped back to the user's file:line:col
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "toyrun/diagnostics.hpp"
#include "toyrun/prelude.hpp"
#include "toyrun/preprocess.hpp"
#include "toyrun/scene.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {

struct WrappedPass {
  WrappedSource wrapped;
  std::string user_text;  // Common's code then the pass's: what the line map indexes
  std::string main_file;  // the pass's file (or its name), for messages without a file
};

// Stage 1: the text the front end and the driver see.
WrappedPass wrap_pass(const Scene& scene, const PassDesc& pass);

// Stage 1b: WebGL's limits on the wrapped pass, as the user's diagnostics (origin "webgl");
// empty when the pass is within them.
std::vector<Diagnostic> webgl_limit_diagnostics(const WrappedPass& pass);
// The compile error (ErrorKind::kCompile, exit 4) for those diagnostics:
// "FILE: compile failed (WebGL's limits)".
Error webgl_limits_error(const WrappedPass& pass, std::vector<Diagnostic> diagnostics);

// Stage 4: raw messages about the wrapped text as the user's diagnostics (a message without a
// file is about the pass's main file).
std::vector<Diagnostic> user_diagnostics(const std::vector<RawDiagnostic>& raw,
                                         const WrappedPass& pass, std::string_view origin);

// A text of a stage after the wrap, with where its user's region starts (kept by each stage, so
// that none has to search the text for the prelude's `#line 1`).
struct StageText {
  std::string text;
  UserStart user;
};

// Stage 2b (Scene::no_unroll): the user's loops in a wrapped text rewritten so that nothing
// unrolls, and the uniform they read declared in the prelude; the user's lines keep their
// numbers. `loops`, when given, receives how many loops were rewritten. A text without a prelude
// comes back as it is.
StageText apply_no_unroll(const StageText& wrapped, int* loops = nullptr);

// Stage 3's input with Scene::perturb: the macros scaling the transcendental builtins
// (perturbation_macros) inserted before the prelude's `#line 1` of a wrapped (and rewritten)
// text; the user's lines keep their numbers. Applied after the WebGL2 rewrite, which would leave
// alone what it finds inside the macros' arguments. `wrapped` as it is when perturb is 0.
StageText apply_perturbation(const StageText& wrapped, double perturb);

// The stages before the driver, for one pass.
struct PassFrontEnd {
  WrappedPass pass;  // wrap
  // limits: WebGL's refusal as the user's diagnostics (webgl_limit_diagnostics); when not empty
  // nothing after it ran (the expansion and `front` are empty).
  std::vector<Diagnostic> limits;
  MacroExpansion expansion;  // expand: of pass.wrapped.text
  // front end: the rewrite of the expansion's text; validation and reflection (a validation that
  // fails on an expanded text is the unexpanded text's, so that errors keep the user's columns).
  FrontEnd front;
};

// Every stage before the driver: wrap, WebGL's limits, macro expansion, the WebGL2 rewrite
// (Scene::webgl), validation and reflection. What the renderer, `toyrun validate`, `toyrun info`
// and anything else that compiles a pass goes through. `on_ready`, when given, is called once, on
// the calling thread, as soon as the limits refused the pass or the rewrite is ready (before
// glslang links and reflects; `front.validation` is not filled in yet), so that the driver can
// start compiling.
PassFrontEnd front_end(const Scene& scene, const PassDesc& pass,
                       const std::function<void(const PassFrontEnd&)>& on_ready = {});

struct PassValidation {
  bool ok = false;
  std::vector<Diagnostic> diagnostics;
};
// front_end without a driver (`toyrun validate`): glslang on the pass as the renderer would hand
// it over, unless WebGL's limits refuse it first.
PassValidation validate_pass(const Scene& scene, const PassDesc& pass);

}  // namespace toyrun
