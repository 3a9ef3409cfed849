// toyrun: a Shadertoy-compatible GLSL runner. Each subcommand lives in its own cmd_*.cpp.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"

int main(int argc, char** argv) {
  CLI::App app{"toyrun: render, view and test Shadertoy-style GLSL shaders without a browser"};
  app.set_version_flag("--version", "toyrun " TOYRUN_VERSION_STRING);
  app.require_subcommand(1);
  toyrun::cli::install_timeout_exit();
  toyrun::cli::install_signal_cleanup();
  int exit_code = 0;
  toyrun::cli::register_render(app, exit_code);
  toyrun::cli::register_validate(app, exit_code);
  toyrun::cli::register_info(app, exit_code);
  toyrun::cli::register_test(app, exit_code);
  toyrun::cli::register_compare(app, exit_code);
  toyrun::cli::register_view(app, exit_code);
  toyrun::cli::register_bench(app, exit_code);
  toyrun::cli::register_stress(app, exit_code);
  toyrun::cli::register_report(app, exit_code);
  toyrun::cli::register_export(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {
    // A flag's value failed its check: the message names the flag and what it accepts.
    std::cerr << "toyrun: " << toyrun::terminal_safe(e.what()) << "\n";
    return static_cast<int>(toyrun::ExitCode::kUsage);
  } catch (const CLI::ParseError& e) {
    // The message and usage, which quote the arguments given: their control bytes escaped.
    std::ostringstream out, err;
    app.exit(e, out, err);
    std::cout << toyrun::terminal_safe(out.str());
    std::cerr << toyrun::terminal_safe(err.str());
    return static_cast<int>(toyrun::ExitCode::kUsage);
  }
  // Every output is written and closed by now. Skip the libraries' exit-time teardown (Mesa's
  // and LLVM's static destructors): it changes nothing on disk and costs a one-shot render time.
  std::fflush(nullptr);
  std::_Exit(exit_code);
}
