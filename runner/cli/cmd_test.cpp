// toyrun test: render the cases of golden manifests and check them against their goldens.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/golden.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::cli {
namespace {

struct TestFlags {
  std::vector<std::string> paths;
  std::vector<std::string> filters, cases;
  std::string shard, artifacts = "artifacts/golden", json, junit, require_renderer;
  bool update = false, list = false, quiet = false;
};

void print_case(const CaseReport& c, bool quiet) {
  if (c.result == CaseResult::kPass && quiet) return;
  std::fprintf(stderr, "%-7s %s (%.0f ms)\n", to_string(c.result), c.name.c_str(), c.time_ms);
  for (const std::string& m : c.messages) std::fprintf(stderr, "        %s\n", m.c_str());
  if (!c.artifacts.empty()) {
    std::fprintf(stderr, "        artifacts: %s\n",
                 std::filesystem::path(c.artifacts.front()).parent_path().c_str());
  }
}

int run(const TestFlags& f) {
  CaseSelection selection;
  selection.filters = f.filters;
  selection.exact = f.cases;
  if (!f.shard.empty()) {
    auto shard = parse_shard(f.shard);
    if (!shard) return report_error(shard.error(), false);
    selection.shard_index = shard->first;
    selection.shard_count = shard->second;
  }
  auto files = find_manifests(f.paths.empty() ? std::vector<std::string>{"tests/golden"} : f.paths);
  if (!files) return report_error(files.error(), false);

  SuiteReport suite;
  std::vector<GoldenCase> cases;
  for (const std::string& file : *files) {
    auto manifest = load_manifest(file);
    if (!manifest) {
      std::cerr << "toyrun: " << manifest.error().message << "\n";
      suite.manifest_errors.push_back(manifest.error().message);
      continue;
    }
    for (GoldenCase& c : manifest->cases) {
      if (is_selected(c, selection)) cases.push_back(std::move(c));
    }
  }
  if (f.list) {
    for (const GoldenCase& c : cases) std::cout << c.name << "\n";
    return suite.manifest_errors.empty() ? 0 : static_cast<int>(ExitCode::kInput);
  }
  if (cases.empty() && suite.manifest_errors.empty()) {
    std::cerr << "toyrun: no case matches the selection\n";
    return static_cast<int>(ExitCode::kUsage);
  }
  SuiteOptions options;
  options.update = f.update;
  options.artifacts_dir = f.artifacts;
  options.require_renderer = f.require_renderer;
  options.version = TOYRUN_VERSION_STRING;
  const bool quiet = f.quiet;
  options.on_case = [quiet](const CaseReport& c) { print_case(c, quiet); };
  SuiteReport run = run_golden_suite(cases, options);
  run.manifest_errors = suite.manifest_errors;
  std::cerr << "\n" << summary_table(run);
  int code = run.exit_code();
  if (!f.json.empty()) {
    if (Status s = write_file_atomic(f.json, report_json(run)); !s) {
      code = report_error(s.error(), false);
    }
  }
  if (!f.junit.empty()) {
    if (Status s = write_file_atomic(f.junit, junit_xml(run)); !s) {
      code = report_error(s.error(), false);
    }
  }
  return code;
}

}  // namespace

void register_test(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<TestFlags>();
  CLI::App* cmd = app.add_subcommand("test", "Check renders against golden images");
  cmd->add_option("manifests", flags->paths,
                  "Manifest files, or folders holding *.golden.json (default: tests/golden)");
  cmd->add_option("-f,--filter", flags->filters,
                  "Run the cases whose name contains this, or matches it as a glob (* ? [...]); "
                  "repeatable, any may match");
  cmd->add_option("--case", flags->cases, "Run the case with exactly this name (repeatable)");
  cmd->add_option("--shard", flags->shard,
                  "Run the K-th of N stable parts (K/N, by a hash of the case name)");
  cmd->add_flag("--update", flags->update,
                "Write the goldens of the selected cases from this run's renders");
  cmd->add_flag("--list", flags->list, "Print the selected case names and exit");
  cmd->add_option("--artifacts", flags->artifacts,
                  "Folder for the actual, golden and heatmap images of failed cases")
      ->capture_default_str();
  cmd->add_option("--json", flags->json, "Write a JSON report to this file");
  cmd->add_option("--junit", flags->junit, "Write a JUnit XML report to this file");
  cmd->add_option("--require-renderer", flags->require_renderer,
                  "Fail the cases unless GL_RENDERER contains this (e.g. softpipe)");
  cmd->add_flag("-q,--quiet", flags->quiet, "Print only cases that did not pass");
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
