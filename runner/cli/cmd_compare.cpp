// toyrun compare: placeholder until the subcommand lands.
#include <iostream>

#include "cli_common.hpp"

namespace toyrun::cli {

void register_compare(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("compare", "Compare two images with the golden metrics (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "toyrun compare: not implemented yet\n";
    exit_code = static_cast<int>(ExitCode::kUsage);
  });
}

}  // namespace toyrun::cli
