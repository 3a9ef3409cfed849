// report merge: a `toyrun test --json` report (each field's type, the cases, the shard) merged
// alone, with itself and with a fixed report, then the merged report merged again and its
// review page read.
#include "fuzz_support.hpp"
#include "toyrun/harness/report_merge.hpp"
#include "toyrun/harness/review_page.hpp"

namespace {

// A shard-less report (an older toyrun's: taken as 1/1) whose one case no seed names.
constexpr const char* kFixed = R"({"toyrun_version": "0.1", "exit_code": 0,
  "summary": {"wall_ms": 5}, "manifest_errors": [], "devices": {},
  "cases": [{"name": "fixed/8x8/t0/egl", "result": "pass", "time_ms": 1,
             "checks": [{"metric": "rmse", "channel": "all", "max": 0.01, "value": 0,
                         "ok": true, "budget_used": 0}]}]})";

void merge(const std::vector<toyrun::ReportInput>& inputs) {
  auto merged = toyrun::merge_reports(inputs);
  if (!merged) {
    if (merged.error().message.empty()) __builtin_trap();
    return;
  }
  (void)toyrun::merge_summary(*merged);
  (void)toyrun::junit_xml(merged->suite);
  // What the merge writes is a report it reads: merging it again cannot fail.
  auto again = toyrun::merge_reports({{"merged.json", merged->json}});
  if (!again) __builtin_trap();
  auto page = toyrun::review_from_report_json(merged->json, "merged.json");
  if (!page) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = std::string(toyrun_fuzz::kVirtualDir) + "/shard.json";
  const toyrun::ReportInput fuzzed{path, toyrun_fuzz::as_text(data, size)};
  merge({fuzzed});
  merge({fuzzed, fuzzed});
  merge({fuzzed, {"fixed.json", kFixed}});
  auto page = toyrun::review_from_report_json(fuzzed.text, path);
  if (!page && page.error().message.empty()) __builtin_trap();
  return 0;
}
