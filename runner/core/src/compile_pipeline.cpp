#include "toyrun/compile_pipeline.hpp"

#include "toyrun/validate.hpp"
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

PassValidation validate_pass(const Scene& scene, const PassDesc& pass) {
  const WrappedPass w = wrap_pass(scene, pass);
  const FrontEnd front = rewrite_and_validate(w.wrapped.text, scene.webgl, {});
  return {front.validation.ok, user_diagnostics(front.validation.raw, w, "glslang")};
}

}  // namespace toyrun
