// toyrun info: placeholder until the subcommand lands.
#include <iostream>

#include "cli_common.hpp"

namespace toyrun::cli {

void register_info(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("info", "Show which inputs a shader really reads (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "toyrun info: not implemented yet\n";
    exit_code = static_cast<int>(ExitCode::kUsage);
  });
}

}  // namespace toyrun::cli
