// toyrun validate: glslang only, no GL context.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/compile_pipeline.hpp"
#include "toyrun/diagnostics.hpp"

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
    PassValidation v = validate_pass(*scene, pass);
    all.insert(all.end(), v.diagnostics.begin(), v.diagnostics.end());
    ok = ok && v.ok;
  }
  for (const Diagnostic& d : all) std::cerr << terminal_safe(d.format()) << "\n";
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
