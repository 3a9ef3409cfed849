// `toyrun report merge`: the JSON reports of a suite's shards (`toyrun test --shard K/N --json`)
// joined into one report, as if one run had run every case. The reports' "shard" objects
// (golden.hpp, ShardInfo) say which shard each is; the merge checks that they are shards of one
// suite and that no case is in two of them, and tells which shards have no report.
#pragma once

#include <string>
#include <vector>

#include "toyrun/harness/golden.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

// A report's file name (for messages) and its text.
struct ReportInput {
  std::string path;
  std::string text;
};

struct MergedReport {
  // Every case (name, result, messages, warnings, time) in shard order, for the summary and
  // junit_xml; manifest_errors holds the inputs' (once each) and one line per missing shard or
  // missing case count, so that exit_code() and the JUnit file both show them.
  SuiteReport suite;
  int shard_count = 1;
  std::vector<int> shards;          // the shards merged, ascending
  std::vector<int> missing_shards;  // 1..shard_count without a report
  std::string json;                 // the merged report (the --json schema of toyrun test, plus
                                    // "merged"; docs/ci.md)

  // 3 when a shard or a manifest is missing, else 1 when a case failed or errored, else 0: the
  // codes of toyrun test.
  int exit_code() const { return suite.exit_code(); }
};

// Errors (ErrorKind::kInput), each naming the file: not JSON, not a toyrun test report (no
// "cases" list, a case without "name" or "result"), reports of different shard counts or
// suites, one shard given twice, a case name in two reports.
Result<MergedReport> merge_reports(const std::vector<ReportInput>& inputs);

// The files read (an unreadable one is an error naming it), then merge_reports.
Result<MergedReport> merge_report_files(const std::vector<std::string>& paths);

// The one-line summary: "merged 3 of 3 shards: 1000 cases: 998 passed, 1 failed, 1 errors,
// 0 goldens written".
std::string merge_summary(const MergedReport& merged);

}  // namespace toyrun
