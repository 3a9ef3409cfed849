// toyrun validate: glslang only, no GL context.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/diagnostics.hpp"
#include "toyrun/validate.hpp"

namespace toyrun::cli {
namespace {

struct ValidateFlags {
  std::string shader;
  SceneFlags scene;
  bool json = false;
};

int run(const ValidateFlags& f) {
  auto options = resolve_scene_options(f.scene);
  if (!options) return report_error(options.error(), f.json);
  auto scene = load_scene(f.shader, *options);
  if (!scene) return report_error(scene.error(), f.json);
  std::vector<Diagnostic> all = scene->warnings;
  bool ok = true;
  for (const PassDesc& pass : scene->passes) {
    PreludeOptions opt;
    opt.pass = pass.kind;
    opt.channel_types = scene->sampler_types(pass);
    opt.defines = scene->defines;
    const LoadedSource* common = scene->common ? &*scene->common : nullptr;
    WrappedSource wrapped = wrap_source(pass.source, common, opt);
    ValidationResult vr = validate_fragment(wrapped.text);
    std::string user_text = (common ? common->code : std::string()) + pass.source.code;
    for (Diagnostic& d : map_diagnostics(vr.raw, wrapped.line_map, user_text, "glslang")) {
      if (d.file.empty()) d.file = f.shader;
      all.push_back(std::move(d));
    }
    ok = ok && vr.ok;
  }
  for (const Diagnostic& d : all) std::cerr << d.format() << "\n";
  if (f.json) {
    nlohmann::json j = {{"ok", ok}, {"diagnostics", to_json(all)}};
    std::cout << j.dump(2) << "\n";
  }
  return ok ? 0 : static_cast<int>(ExitCode::kCompile);
}

}  // namespace

void register_validate(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ValidateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a shader with glslang (ES 3.00, as WebGL2) without a GL context");
  cmd->add_option("shader", flags->shader, "Shadertoy-style shader")->required();
  add_scene_flags(*cmd, flags->scene, false);
  cmd->add_flag("--json", flags->json, "Print the diagnostics as JSON");
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
