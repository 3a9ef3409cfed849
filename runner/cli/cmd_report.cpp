// toyrun report: work on the JSON reports of `toyrun test`. `report merge` joins the reports of
// a suite's shards (docs/ci.md) into one JSON report and one JUnit file.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/harness/report_merge.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::cli {
namespace {

struct MergeFlags {
  std::vector<std::string> reports;
  std::string json, junit;
  bool quiet = false;
};

int merge(const MergeFlags& f) {
  auto merged = merge_report_files(f.reports);
  if (!merged) return report_error(merged.error(), false);
  if (!f.quiet) {
    for (const CaseReport& c : merged->suite.cases) {
      if (c.result != CaseResult::kFail && c.result != CaseResult::kError) continue;
      std::cerr << to_string(c.result) << "  " << terminal_safe(c.name);
      if (!c.messages.empty()) std::cerr << ": " << terminal_safe(c.messages.front());
      std::cerr << "\n";
    }
  }
  for (const std::string& e : merged->suite.manifest_errors) {
    std::cerr << "toyrun: " << terminal_safe(e) << "\n";
  }
  std::cerr << merge_summary(*merged);
  if (!f.json.empty()) {
    if (Status s = write_file_atomic(f.json, merged->json); !s)
      return report_error(s.error(), false);
  }
  if (!f.junit.empty()) {
    if (Status s = write_file_atomic(f.junit, junit_xml(merged->suite)); !s) {
      return report_error(s.error(), false);
    }
  }
  return merged->exit_code();
}

void add_report_merge(CLI::App& report, int& exit_code) {
  auto flags = std::make_shared<MergeFlags>();
  CLI::App* cmd = report.add_subcommand(
      "merge", "Join the --json reports of a suite's shards (toyrun test --shard) into one");
  cmd->add_option("reports", flags->reports, "The shards' JSON reports")->required();
  cmd->add_option("--json", flags->json, "Write the merged JSON report to this file");
  cmd->add_option("--junit", flags->junit, "Write the merged JUnit XML report to this file");
  cmd->add_flag("-q,--quiet", flags->quiet, "Print only the summary, not each failed case");
  cmd->callback([flags, &exit_code] { exit_code = merge(*flags); });
}

}  // namespace

void register_report(CLI::App& app, int& exit_code) {
  CLI::App* report = app.add_subcommand("report", "Work on the JSON reports of toyrun test");
  report->require_subcommand(1);
  add_report_merge(*report, exit_code);
  // `report html` (cmd_report_html.cpp) registers here: add_report_html(*report, exit_code);
}

}  // namespace toyrun::cli
