#include "toyrun/compile_pipeline.hpp"

#include "toyrun/compile_policy.hpp"
#include "toyrun/validate.hpp"
#include "toyrun/webgl_limits.hpp"
#include "toyrun/webgl_semantics.hpp"

namespace toyrun {

WrappedPass wrap_pass(const Scene& scene, const PassDesc& pass) {
  PreludeOptions opt;
  opt.pass = pass.kind;
  opt.channel_types = scene.sampler_types(pass);
  opt.defines = scene.defines;
  const LoadedSource* common = scene.common ? &*scene.common : nullptr;
  WrappedPass w;
  w.wrapped = wrap_source(pass.source, common, opt);
  w.user_text = (common ? common->code : std::string()) + pass.source.code;
  w.main_file = pass.source.files.empty() ? pass.name : pass.source.files[0];
  return w;
}

std::vector<Diagnostic> user_diagnostics(const std::vector<RawDiagnostic>& raw,
                                         const WrappedPass& pass, std::string_view origin) {
  std::vector<Diagnostic> out = map_diagnostics(raw, pass.wrapped.line_map, pass.user_text, origin);
  for (Diagnostic& d : out) {
    if (d.file.empty()) d.file = pass.main_file;
  }
  return out;
}

std::vector<Diagnostic> webgl_limit_diagnostics(const WrappedPass& pass) {
  return user_diagnostics(check_webgl_limits(pass.wrapped.text, pass.wrapped.user_first_line), pass,
                          "webgl");
}

Error webgl_limits_error(const WrappedPass& pass, std::vector<Diagnostic> diagnostics) {
  Error e = make_error(ErrorKind::kCompile, pass.main_file + ": compile failed (WebGL's limits)");
  e.diagnostics = std::move(diagnostics);
  return e;
}

StageText apply_no_unroll(const StageText& wrapped, int* loops) {
  if (!wrapped.user.after_prelude()) return wrapped;
  const size_t directive = wrapped.user.line_directive();
  UnrollDefeat d = defeat_unrolling(wrapped.text.substr(wrapped.user.offset));
  if (loops) *loops = d.loops;
  StageText out;
  out.text = wrapped.text.substr(0, directive) + kZeroUniformDeclaration + "\n" +
             std::string(kUserLineDirective);
  out.user = {out.text.size(), wrapped.user.line};
  out.text += d.code;
  return out;
}

StageText apply_perturbation(const StageText& wrapped, double perturb) {
  if (perturb == 0 || !wrapped.user.after_prelude()) return wrapped;
  const size_t directive = wrapped.user.line_directive();
  const std::string macros = perturbation_macros(perturb, wrapped.text.substr(wrapped.user.offset));
  return {wrapped.text.substr(0, directive) + macros + wrapped.text.substr(directive),
          {wrapped.user.offset + macros.size(), wrapped.user.line}};
}

PassFrontEnd front_end(const Scene& scene, const PassDesc& pass,
                       const std::function<void(const PassFrontEnd&)>& on_ready) {
  PassFrontEnd out;
  out.pass = wrap_pass(scene, pass);
  const WrappedSource& wrapped = out.pass.wrapped;
  // What WebGL refuses never reaches glslang or the driver (their compilers can crash on it).
  out.limits = webgl_limit_diagnostics(out.pass);
  if (!out.limits.empty()) {
    if (on_ready) on_ready(out);
    return out;
  }
  out.expansion = expand_macros(wrapped.text, wrapped.user_start());
  out.front = rewrite_and_validate(out.expansion.text, out.expansion.user, scene.webgl,
                                   [&](const Rewrite& r) {
                                     out.front.rewrite = r;
                                     if (on_ready) on_ready(out);
                                   });
  if (out.expansion.expanded && !out.front.validation.ok) {
    out.front.validation = validate_fragment(wrapped.text);
  }
  return out;
}

PassValidation validate_pass(const Scene& scene, const PassDesc& pass) {
  PassFrontEnd f = front_end(scene, pass);
  if (!f.limits.empty()) return {false, std::move(f.limits)};
  return {f.front.validation.ok, user_diagnostics(f.front.validation.raw, f.pass, "glslang")};
}

}  // namespace toyrun
