// toyrun view: placeholder until the subcommand lands.
#include <iostream>

#include "cli_common.hpp"

namespace toyrun::cli {

void register_view(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("view", "Open a live-reload viewer window (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "toyrun view: not implemented yet\n";
    exit_code = static_cast<int>(ExitCode::kUsage);
  });
}

}  // namespace toyrun::cli
