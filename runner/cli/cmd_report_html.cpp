// toyrun report html: the review page (review_page.hpp) of a saved `toyrun test --json` report.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_common.hpp"
#include "toyrun/harness/review_page.hpp"

namespace toyrun::cli {
namespace {

struct ReportHtmlFlags {
  std::string report, out;
};

// The page of `page` in `out`, its warnings and one line saying where it is; 0 or the error's
// exit code. Shared by test --html, compare --html and report html.
int run(const ReportHtmlFlags& f) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(f.report, ec)) {
    return report_error(make_error(ErrorKind::kInput, f.report + ": no such report file"), false);
  }
  std::ifstream in(f.report, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) return report_error(make_error(ErrorKind::kInput, f.report + ": cannot be read"), false);
  auto page = review_from_report_json(text.str(), f.report);
  if (!page) return report_error(page.error(), false);
  return write_review(*page, f.out);
}

}  // namespace

int write_review(const ReviewPage& page, const std::string& dir) {
  auto written = write_review_page(page, dir);
  if (!written) return report_error(flag_error(written.error(), "--html"), false);
  for (const std::string& w : written->warnings) {
    std::cerr << "toyrun: warning: " << terminal_safe(w) << "\n";
  }
  std::cerr << "toyrun: review page " << terminal_safe(dir) << "/index.html (" << written->cases
            << " cases, " << written->images << " images)\n";
  return 0;
}

void add_report_html(CLI::App& report, int& exit_code) {
  auto flags = std::make_shared<ReportHtmlFlags>();
  CLI::App* cmd = report.add_subcommand(
      "html", "Write the review page (static HTML, opens from file://) of a saved JSON report");
  cmd->add_option("report", flags->report, "A report written by toyrun test --json")->required();
  cmd->add_option("-o,--html", flags->out,
                  "Folder for index.html, its CSS/JS and copies of the images")
      ->required()
      ->check(not_empty("a folder"));
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
