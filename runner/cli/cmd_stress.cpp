// toyrun stress: placeholder until the subcommand lands.
#include <iostream>

#include "cli_common.hpp"

namespace toyrun::cli {

void register_stress(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("stress", "Stress-test a shader's numerical stability (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "toyrun stress: not implemented yet\n";
    exit_code = static_cast<int>(ExitCode::kUsage);
  });
}

}  // namespace toyrun::cli
