// toyrun bench: placeholder until the subcommand lands.
#include <iostream>

#include "cli_common.hpp"

namespace toyrun::cli {

void register_bench(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand("bench", "Benchmark run time against error over -D sweeps (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    std::cerr << "toyrun bench: not implemented yet\n";
    exit_code = static_cast<int>(ExitCode::kUsage);
  });
}

}  // namespace toyrun::cli
