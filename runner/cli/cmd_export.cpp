// toyrun export: a scene as shadertoy.com's JSON export (toyrun/scene_export.hpp).
#include <filesystem>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/scene_export.hpp"

namespace toyrun::cli {
namespace {

struct ExportFlags {
  std::string shader, output, name, description;
  SceneFlags scene;
};

int run(const ExportFlags& f) {
  if (std::filesystem::path(f.output).extension() != ".json") {
    return report_error(
        make_error(ErrorKind::kUsage, "-o " + f.output +
                                          ": an export is a .json file (toyrun reads a .json file "
                                          "as an export)"),
        false);
  }
  auto options = resolve_scene_options(f.scene);
  if (!options) return report_error(options.error(), false);
  auto scene = load_scene(f.shader, *options);
  if (!scene) return report_error(scene.error(), false);
  print_warnings(scene->warnings);
  auto exported = export_shadertoy_json(*scene, {f.name, f.description});
  if (!exported) return report_error(exported.error(), false);
  print_warnings(exported->warnings);
  if (Status s = write_file_atomic(f.output, exported->json); !s) {
    return report_error(s.error(), false);
  }
  return 0;
}

}  // namespace

void register_export(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<ExportFlags>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write a scene as shadertoy.com's JSON export (code self-contained, the site's "
      "input ids and samplers; media the site lacks are named and warned about)");
  cmd->add_option("shader", flags->shader, "Shadertoy-style shader (.glsl) or export (.json)")
      ->required();
  cmd->add_option("-o,--output", flags->output, "The export to write (.json), atomically")
      ->required();
  cmd->add_option("--name", flags->name,
                  "The shader's name on the site (default: the file's stem)");
  cmd->add_option("--description", flags->description, "The shader's description on the site");
  add_scene_content_flags(*cmd, flags->scene);
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
