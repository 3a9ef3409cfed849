// Flags shared by the subcommands and the reporting every subcommand does the same way.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "toyrun/render_job.hpp"
#include "toyrun/result.hpp"
#include "toyrun/session.hpp"
#include "toyrun/terminal_text.hpp"

namespace toyrun {
struct ReviewPage;  // toyrun/harness/review_page.hpp
}

namespace toyrun::cli {

// Raw flag values as CLI11 fills them; `resolve` turns them into core types.
struct SceneFlags {
  std::vector<std::string> defines;
  std::array<std::string, kChannelCount> channels;
  std::vector<std::string> media_dirs;  // --media-dir
  std::string missing_media = "error";  // --missing-media
  std::string webcam, mic;              // --webcam, --mic
  std::vector<std::string> media_map;   // --media-map URL=FILE
  std::string backend = "egl";
  std::string size = "800x450";
  std::string precision = "webgl";
  bool driver_semantics = false;
};

void add_scene_flags(CLI::App& app, SceneFlags& flags, bool with_size = true);
// Only what makes up the scene (--max-file-mb, -D, --channelN, --media-dir): no backend, size or
// semantics (`toyrun export`).
void add_scene_content_flags(CLI::App& app, SceneFlags& flags);
// --max-file-mb N: raises the per-file input limits (toyrun/input_file.hpp) to N MiB for this
// process and its workers. Part of the scene flags; test and compare add it themselves.
void add_max_file_flag(CLI::App& app);
Result<SceneOptions> resolve_scene_options(const SceneFlags& flags);

// Strict checks for a flag's value (toyrun/strict_number.hpp): CLI11 alone takes "nan", "inf"
// and "1e-300" as doubles and wraps large integers. A bad value is a usage error (exit 2),
// printed by main as "toyrun: --fps: '0': expected a number from 0.001 to 10000".
CLI::Validator real_in(double min, double max);
CLI::Validator integer_in(int64_t min, int64_t max);
// An empty string given explicitly (--mouse "") is an error, not "flag not given".
CLI::Validator not_empty(const std::string& expected);

// A core error names the value; the front end adds the flag it came from:
// "9x: expected WxH" -> "--size 9x: expected WxH".
Error flag_error(Error error, const std::string& flag);
template <typename T>
Result<T> from_flag(Result<T> result, const std::string& flag) {
  if (!result) return flag_error(std::move(result).error(), flag);
  return result;
}

// The shader and its scene flags (defines, channels, backend, size) as a spec; the frame fields
// keep their defaults for the subcommand to set.
Result<RenderSpec> resolve_spec(const std::string& shader, const SceneFlags& flags);

// --opt of bench, test and view (render's own is in render_once): how the driver compiles.
void add_opt_flag(CLI::App& cmd, std::string& value, const char* what_auto_does);
// An --opt value resolved for a workload before the first context (plan_compile); errors name
// the flag. Prints the decision on stderr unless `quiet`.
// `probe` tries the optimised compile of a long run within its budget (probe_full_compile).
Result<CompileDecision> plan_opt(const std::string& value, const Workload& workload,
                                 const FullCompileProbe& probe, bool quiet);

// A spec's scene loaded (first: a missing file costs no GL start-up) and a session to render it.
// With `opt`, the compile is planned for `workload` between the two (Scene::no_unroll set).
struct OpenedSpec {
  Scene scene;
  Session session;
};
Result<OpenedSpec> open_spec(const RenderSpec& spec, const std::string& opt = "full",
                             const Workload& workload = {}, bool quiet = true);

// The core's messages name a request's fields (`RenderJob.pass`, `SceneOptions.media_dirs`),
// never a flag; every text the CLI prints from the core goes through these, which name the
// flags that set those fields instead (`--pass`, `--media-dir`), from one table.
std::string with_flag_names(std::string message);
Diagnostic with_flag_names(Diagnostic d);
Error with_flag_names(Error e);

nlohmann::json to_json(const Diagnostic& d);
nlohmann::json to_json(const std::vector<Diagnostic>& ds);
nlohmann::json to_json(const ShaderUsage& u);
nlohmann::json to_json(const DeviceInfo& d);

using toyrun::terminal_safe;  // toyrun/terminal_text.hpp: every message printed goes through it

// Prints warnings (stderr) and returns the error's exit code after printing it; with `json`, the
// error goes to stdout as {"ok": false, ...}.
int report_error(const Error& error, bool json);
void print_warnings(const std::vector<Diagnostic>& warnings);

// Makes a timeout end the process (exit code 6) with the core's message: a hung GPU frame or
// driver compile cannot be interrupted in-process. `before_exit`, when set, runs first (the
// golden runner writes its report so far there).
void install_timeout_exit();
// SIGINT, SIGTERM and SIGHUP (where nothing handles them yet) remove the temporary files being
// written (an output appears only complete, by rename) and then end the process by the signal.
void install_signal_cleanup();
void set_before_timeout_exit(std::function<void()> before_exit);

// One subcommand: registers its flags; the callback runs it and stores the exit code.
using Register = void (*)(CLI::App& app, int& exit_code);
void register_render(CLI::App& app, int& exit_code);    // cmd_render.cpp
void register_validate(CLI::App& app, int& exit_code);  // cmd_validate.cpp
void register_info(CLI::App& app, int& exit_code);      // cmd_info.cpp
void register_test(CLI::App& app, int& exit_code);      // cmd_test.cpp
void register_compare(CLI::App& app, int& exit_code);   // cmd_compare.cpp
void register_view(CLI::App& app, int& exit_code);      // cmd_view.cpp
void register_bench(CLI::App& app, int& exit_code);     // cmd_bench.cpp
void register_stress(CLI::App& app, int& exit_code);    // cmd_stress.cpp
void register_report(CLI::App& app, int& exit_code);    // cmd_report.cpp: report merge
void register_export(CLI::App& app, int& exit_code);    // cmd_export.cpp
// `toyrun report html` under the `report` command (cmd_report_html.cpp), and the review page
// writer test --html and compare --html share: 0, or the exit code of the error it printed.
void add_report_html(CLI::App& report, int& exit_code);
int write_review(const ReviewPage& page, const std::string& dir);

}  // namespace toyrun::cli
