// Accepted baselines (the index beside a golden), the manifest's flaky and skip lists, and the
// retry policy with a fake runner; no GL.
#include "toyrun/harness/golden_baselines.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "toyrun/harness/golden.hpp"
#include "toyrun/harness/golden_manifest.hpp"

namespace toyrun {
namespace {

const char* kGolden = "/g/wave/64x64/t0.png";
const char* kIndex = "/g/wave/64x64/t0.baselines.json";

std::string index_error(const std::string& text) {
  auto index = parse_baseline_index(text, kIndex, kGolden);
  EXPECT_FALSE(index.ok());
  return index.ok() ? "" : index.error().message;
}

TEST(BaselineIndex, PathsAndTagsSitBesideThePrimaryGolden) {
  EXPECT_EQ(baseline_index_path(kGolden), kIndex);
  EXPECT_EQ(baseline_index_path("/g/f/8x8/f12.exr"), "/g/f/8x8/f12.baselines.json");
  EXPECT_EQ(baseline_tag("llvmpipe (LLVM 15.0.6, 256 bits)", "AuthenticAMD"),
            "llvmpipe-llvm-15-0-6-256-bits.authenticamd");
  EXPECT_EQ(baseline_tag("", "?"), "unknown.unknown");
  EXPECT_EQ(baseline_file_name(kGolden, "a.b"), "t0.a.b.png");
  EXPECT_EQ(baseline_file_name("/g/x/4x4/t1.5.exr", "nv.intel"), "t1.5.nv.intel.exr");
  // Each part at most 40 characters: file names stay short.
  EXPECT_EQ(baseline_tag(std::string(100, 'x'), "v").size(), 40u + 2u);
}

TEST(BaselineIndex, ParsesEntriesInOrderAndRoundTrips) {
  auto index = parse_baseline_index(R"J({"comment": "c", "baselines": [
      {"file": "t0.llvmpipe.amd.png", "renderer": "llvmpipe (LLVM 15)", "cpu_vendor": "AuthenticAMD",
       "accepted": "2026-12-18", "backend": "egl"},
      {"file": "t0.nv.png", "renderer": "NVIDIA H100", "cpu_vendor": "GenuineIntel",
       "accepted": "2026-01-02", "comment": "the CI GPU"}]})J",
                                    kIndex, kGolden);
  ASSERT_TRUE(index.ok()) << index.error().message;
  ASSERT_EQ(index->baselines.size(), 2u);
  EXPECT_EQ(index->baselines[0].file, "t0.llvmpipe.amd.png");
  EXPECT_EQ(index->baselines[0].backend, "egl");
  EXPECT_EQ(index->baselines[1].renderer, "NVIDIA H100");
  EXPECT_EQ(index->baselines[1].backend, "");
  EXPECT_EQ(index->baselines[1].describe(),
            "t0.nv.png (NVIDIA H100 on GenuineIntel, accepted 2026-01-02)");
  EXPECT_EQ(find_machine_baseline(*index, "NVIDIA H100", "GenuineIntel"), 1);
  EXPECT_EQ(find_machine_baseline(*index, "NVIDIA H100", "AuthenticAMD"), -1);
  auto again = parse_baseline_index(baseline_index_json(*index), kIndex, kGolden);
  ASSERT_TRUE(again.ok()) << again.error().message;
  ASSERT_EQ(again->baselines.size(), 2u);
  EXPECT_EQ(again->baselines[0].cpu_vendor, "AuthenticAMD");
  EXPECT_EQ(again->baselines[1].accepted, "2026-01-02");
}

TEST(BaselineIndex, StrictErrorsNameTheFileAndField) {
  const std::string ok_entry = R"("renderer": "r", "cpu_vendor": "v", "accepted": "2026-12-18")";
  EXPECT_EQ(index_error("[]"), std::string(kIndex) + ": expected an object with \"baselines\"");
  EXPECT_EQ(index_error("{"), std::string(kIndex) + ": JSON syntax error");
  EXPECT_EQ(index_error(R"({"baselines": [], "extra": 1})"),
            std::string(kIndex) + ": extra: unknown field (expected baselines or comment)");
  EXPECT_EQ(index_error(R"({"comment": "no list"})"),
            std::string(kIndex) + ": baselines: missing or not an array");
  EXPECT_EQ(index_error(R"({"baselines": [{"file": "t0.a.png", )" + ok_entry + R"(, "gpu": 1}]})"),
            std::string(kIndex) +
                ": baselines[0].gpu: unknown field (expected file, renderer, cpu_vendor, "
                "accepted, backend or comment)");
  EXPECT_EQ(index_error(R"({"baselines": [{"file": "t0.a.png", "renderer": "r",
                                           "accepted": "2026-12-18"}]})"),
            std::string(kIndex) + ": baselines[0].cpu_vendor: missing or not a non-empty string");
  // The file must be <stem>.<tag><ext> beside the golden: no folder, not the primary itself.
  for (const char* file : {"../t0.a.png", "t0.png", "t1.a.png", "t0.a.exr", "sub/t0.a.png"}) {
    EXPECT_EQ(
        index_error(R"({"baselines": [{"file": ")" + std::string(file) + "\", " + ok_entry + "}]}"),
        std::string(kIndex) + ": baselines[0].file: '" + file +
            "' is not a file name t0.<tag>.png beside the golden (letters, digits, _ - .)")
        << file;
  }
  EXPECT_EQ(index_error(R"({"baselines": [{"file": "t0.a.png", )" + ok_entry +
                        R"(}, {"file": "t0.a.png", )" + ok_entry + "}]}"),
            std::string(kIndex) + ": baselines[1].file: 't0.a.png' is listed twice");
  EXPECT_EQ(index_error(R"({"baselines": [{"file": "t0.a.png", "renderer": "r",
                            "cpu_vendor": "v", "accepted": "2026-13-01"}]})"),
            std::string(kIndex) + ": baselines[0].accepted: '2026-13-01' is not a date YYYY-MM-DD");
}

TEST(BaselineIndex, AGoldenWithoutAnIndexHasNoBaselines) {
  auto index = load_baseline_index("/nonexistent/golden/t0.png");
  ASSERT_TRUE(index.ok()) << index.error().message;
  EXPECT_TRUE(index->baselines.empty());
}

TEST(BaselineMachine, CpuVendorAndDate) {
  EXPECT_EQ(
      cpu_vendor_from_cpuinfo("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\n"),
      "AuthenticAMD");
  EXPECT_EQ(cpu_vendor_from_cpuinfo("processor : 0\nBogoMIPS : 50\n"), "");
  EXPECT_FALSE(cpu_vendor().empty());
  EXPECT_TRUE(std::regex_match(utc_date_today(), std::regex(R"(20\d\d-[01]\d-[0-3]\d)")))
      << utc_date_today();
}

// The manifest's "flaky" and "skip" lists.
const char* kManifest = "/m/tests/golden/a.golden.json";

std::string manifest_with(const std::string& lists) {
  return R"({"defaults": {"checks": [{"metric": "max_abs", "max": 0}], "sizes": ["8x8", "4x4"]},
             "cases": [{"name": "wave", "shader": "w.glsl"}, {"name": "flat", "shader": "f.glsl"}])" +
         lists + "}";
}

std::string manifest_error(const std::string& lists) {
  auto m = parse_manifest(manifest_with(lists), kManifest);
  EXPECT_FALSE(m.ok());
  return m.ok() ? "" : m.error().message;
}

TEST(ManifestLists, FlakyAndSkipMatchEntryNamesCaseNamesAndGlobs) {
  auto m = parse_manifest(manifest_with(R"(,
      "flaky": [{"case": "wave", "reason": "noise differs", "retries": 4},
                {"case": "flat/4x4/t0/egl", "reason": "one size"}],
      "skip": [{"case": "*/8x8/*", "reason": "too small"}])"),
                          kManifest);
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->cases.size(), 4u);  // wave 8x8, wave 4x4, flat 8x8, flat 4x4
  EXPECT_EQ(m->cases[0].skip_reason, "too small");
  EXPECT_EQ(m->cases[1].skip_reason, "");
  EXPECT_EQ(m->cases[1].flaky_reason, "noise differs");
  EXPECT_EQ(m->cases[1].flaky_retries, 4);
  EXPECT_EQ(m->cases[2].skip_reason, "too small");
  EXPECT_EQ(m->cases[2].flaky_reason, "");
  EXPECT_EQ(m->cases[3].flaky_reason, "one size");
  EXPECT_EQ(m->cases[3].flaky_retries, kDefaultFlakyRetries);
}

TEST(ManifestLists, StrictErrors) {
  const std::string p = std::string(kManifest) + ": ";
  EXPECT_EQ(manifest_error(R"(, "flaky": "wave")"),
            p + "field 'flaky': expected an array of {case, reason[, retries]}");
  EXPECT_EQ(manifest_error(R"(, "skip": ["wave"])"),
            p + "field 'skip[0]': expected an object {case, reason}");
  EXPECT_EQ(manifest_error(R"(, "skip": [{"case": "wave", "reason": "r", "retries": 2}])"),
            p + "field 'skip[0].retries': unknown field (expected case, reason or comment)");
  EXPECT_EQ(manifest_error(R"(, "flaky": [{"case": "wave"}])"),
            p + "field 'flaky[0].reason': missing or not a non-empty string");
  EXPECT_EQ(manifest_error(R"(, "flaky": [{"case": "wave", "reason": "r", "retries": 0}])"),
            p + "field 'flaky[0].retries': expected an integer from 1 to 10");
  EXPECT_EQ(manifest_error(R"(, "flaky": [{"case": "wvae", "reason": "r"}])"),
            p + "field 'flaky[0].case': 'wvae' matches no case of this manifest (an entry name, "
                "a case name or a glob over case names)");
  EXPECT_EQ(manifest_error(R"(, "flakey": [])"),
            p + "unknown top-level field 'flakey' (expected golden_dir, defaults, cases, flaky, "
                "skip or comment)");
}

// The retry policy, with a fake runner whose first `fail_first` attempts fail.
struct FakeRunner {
  int fail_first = 0;
  CaseResult failure = CaseResult::kFail;
  int calls = 0;
  CaseReport operator()(int attempt) {
    EXPECT_EQ(attempt, calls);  // attempts are numbered 0, 1, 2... in order
    ++calls;
    CaseReport r;
    r.time_ms = 10;
    if (attempt < fail_first) {
      r.result = failure;
      r.messages.push_back("rmse 0.5 > max 0.01 (try " + std::to_string(attempt + 1) + ")");
    } else {
      r.result = CaseResult::kPass;
    }
    return r;
  }
};

CaseReport run_fake(FakeRunner& fake, const GoldenCase& c, const SuiteOptions& options) {
  return run_with_retries(c, options, [&fake](int attempt) { return fake(attempt); });
}

TEST(RetryPolicy, APassOnARetryIsFlakyWithItsHistory) {
  GoldenCase c;
  SuiteOptions options;
  options.retries = 3;
  FakeRunner fake{2};
  CaseReport r = run_fake(fake, c, options);
  EXPECT_EQ(fake.calls, 3);
  EXPECT_EQ(r.result, CaseResult::kFlaky);
  EXPECT_EQ(r.attempts, 3);
  EXPECT_DOUBLE_EQ(r.time_ms, 30);
  ASSERT_EQ(r.retry_notes.size(), 2u);
  EXPECT_EQ(r.retry_notes[1], "attempt 2: fail: rmse 0.5 > max 0.01 (try 2)");
  ASSERT_FALSE(r.messages.empty());
  EXPECT_EQ(
      r.messages[0],
      "flaky: passed on attempt 3 of at most 4; attempt 1: fail: rmse 0.5 > max 0.01 (try 1); "
      "attempt 2: fail: rmse 0.5 > max 0.01 (try 2)");
  SuiteReport suite;
  suite.cases = {r};
  EXPECT_EQ(suite.exit_code(), 0);  // a flaky pass does not fail the run...
  EXPECT_EQ(suite.count(CaseResult::kFlaky), 1);
  EXPECT_EQ(suite.count(CaseResult::kPass), 0);  // ...but is not counted as a pass
}

TEST(RetryPolicy, RetriesRunOutAndTheLastFailureStands) {
  GoldenCase c;
  SuiteOptions options;
  options.retries = 2;
  FakeRunner fake{99, CaseResult::kError};  // e.g. a timeout or crash every time
  CaseReport r = run_fake(fake, c, options);
  EXPECT_EQ(fake.calls, 3);
  EXPECT_EQ(r.result, CaseResult::kError);
  EXPECT_EQ(r.attempts, 3);
  ASSERT_EQ(r.messages.size(), 2u);
  EXPECT_EQ(r.messages[0], "rmse 0.5 > max 0.01 (try 3)");  // the last failure first
  EXPECT_EQ(r.messages[1],
            "failed 3 attempts; earlier: attempt 1: error: rmse 0.5 > max 0.01 (try 1) (and 1 "
            "more)");
  SuiteReport suite;
  suite.cases = {r};
  EXPECT_EQ(suite.exit_code(), 1);
}

TEST(RetryPolicy, NoRetriesByDefaultForUpdateSkipsAndBadEntries) {
  GoldenCase c;
  SuiteOptions options;
  FakeRunner fake{1};
  CaseReport r = run_fake(fake, c, options);
  EXPECT_EQ(fake.calls, 1);
  EXPECT_EQ(r.result, CaseResult::kFail);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_EQ(r.messages.size(), 1u);  // nothing added without retries

  options.retries = 5;
  options.update = true;
  EXPECT_EQ(allowed_retries(c, options), 0);
  options.update = false;
  EXPECT_EQ(allowed_retries(c, options), 5);
  options.retries = 99;
  EXPECT_EQ(allowed_retries(c, options), kMaxRetries);
  options.retries = 5;
  GoldenCase bad = c;
  bad.error = "a.golden.json: case 'x': field 'size': ...";
  EXPECT_EQ(allowed_retries(bad, options), 0);
  GoldenCase skipped = c;
  skipped.skip_reason = "r";
  EXPECT_EQ(allowed_retries(skipped, options), 0);
}

TEST(RetryPolicy, KnownFlakyCasesGetTheirRetriesAndSayWhy) {
  GoldenCase c;
  c.flaky_reason = "AMD rcpps";
  c.flaky_retries = 2;
  SuiteOptions options;  // no --retries
  EXPECT_EQ(allowed_retries(c, options), 2);
  options.retries = 4;
  EXPECT_EQ(allowed_retries(c, options), 4);  // the larger of the two
  options.retries = 0;
  FakeRunner fake{1};
  CaseReport r = run_fake(fake, c, options);
  EXPECT_EQ(r.result, CaseResult::kFlaky);
  EXPECT_EQ(r.known_flaky, "AMD rcpps");
  ASSERT_EQ(r.messages.size(), 2u);
  EXPECT_EQ(r.messages[1], "known flaky (manifest): AMD rcpps");
  // A known flaky case that fails every attempt still fails: the list excuses no real break.
  FakeRunner always{99};
  CaseReport f = run_fake(always, c, options);
  EXPECT_EQ(always.calls, 3);
  EXPECT_EQ(f.result, CaseResult::kFail);
}

TEST(RetryPolicy, FailHookParsing) {
  EXPECT_EQ(parse_fail_hook(nullptr).attempts, 0);
  EXPECT_EQ(parse_fail_hook("").attempts, 0);
  EXPECT_EQ(parse_fail_hook("2").attempts, 2);
  EXPECT_FALSE(parse_fail_hook("2").crash);
  EXPECT_TRUE(parse_fail_hook("1:crash").crash);
  EXPECT_EQ(parse_fail_hook("1:crash").attempts, 1);
  EXPECT_EQ(parse_fail_hook("1:fail").attempts, 1);
  EXPECT_EQ(parse_fail_hook("x").attempts, 0);
  EXPECT_EQ(parse_fail_hook("1:boom").attempts, 0);
  EXPECT_EQ(parse_fail_hook("-1").attempts, 0);
}

// The worker's answer keeps the matched baseline and the new results.
TEST(BaselineReports, WorkerAnswerKeepsTheMatchedBaseline) {
  CaseReport r;
  r.name = "k/16x16/t0/egl";
  r.result = CaseResult::kSkipped;
  r.baseline_file = "golden/k/16x16/t0.nv.intel.png";
  r.accepted = Baseline{"t0.nv.intel.png", "NVIDIA H100", "GenuineIntel", "2026-12-18", "egl"};
  auto back = decode_case_answer(encode_case_answer(r, {}), nullptr);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->result, CaseResult::kSkipped);
  EXPECT_EQ(back->baseline_file, r.baseline_file);
  ASSERT_TRUE(back->accepted.has_value());
  EXPECT_EQ(back->accepted->renderer, "NVIDIA H100");
  EXPECT_EQ(back->accepted->accepted, "2026-12-18");
  r.accepted.reset();
  r.result = CaseResult::kFlaky;
  back = decode_case_answer(encode_case_answer(r, {}), nullptr);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->result, CaseResult::kFlaky);
  EXPECT_FALSE(back->accepted.has_value());
}

TEST(BaselineReports, FlakySkippedAndAcceptedInJsonJunitAndTable) {
  SuiteReport suite;
  CaseReport flaky;
  flaky.name = "a/8x8/t0/egl";
  flaky.result = CaseResult::kFlaky;
  flaky.attempts = 2;
  flaky.retry_notes = {"attempt 1: fail: x"};
  flaky.messages = {"flaky: passed on attempt 2 of at most 3; attempt 1: fail: x"};
  flaky.baseline_file = "golden/a/8x8/t0.png";
  CaseReport skipped;
  skipped.name = "b/8x8/t0/egl";
  skipped.result = CaseResult::kSkipped;
  skipped.messages = {"skipped: needs a GPU"};
  CaseReport accepted;
  accepted.name = "c/8x8/t0/egl";
  accepted.result = CaseResult::kPass;
  accepted.baseline_file = "golden/c/8x8/t0.r.v.png";
  accepted.accepted = Baseline{"t0.r.v.png", "R", "V", "2026-12-18", "egl"};
  suite.cases = {flaky, skipped, accepted};
  EXPECT_EQ(suite.exit_code(), 0);

  const nlohmann::json j = nlohmann::json::parse(report_json(suite));
  EXPECT_EQ(j["summary"]["flaky"], 1);
  EXPECT_EQ(j["summary"]["skipped"], 1);
  EXPECT_EQ(j["summary"]["passed"], 1);
  EXPECT_EQ(j["cases"][0]["result"], "flaky");
  EXPECT_EQ(j["cases"][0]["attempts"], 2);
  EXPECT_EQ(j["cases"][0]["baseline"]["kind"], "primary");
  EXPECT_FALSE(j["cases"][1].contains("baseline"));
  EXPECT_EQ(j["cases"][2]["baseline"]["kind"], "accepted");
  EXPECT_EQ(j["cases"][2]["baseline"]["renderer"], "R");
  EXPECT_EQ(j["cases"][2]["baseline"]["accepted"], "2026-12-18");

  const std::string junit = junit_xml(suite);
  EXPECT_NE(junit.find("tests=\"3\" failures=\"0\" errors=\"0\" skipped=\"1\""), std::string::npos)
      << junit;
  EXPECT_NE(junit.find("<property name=\"flaky\" value=\"true\"/>"), std::string::npos);
  EXPECT_NE(junit.find("<property name=\"attempts\" value=\"2\"/>"), std::string::npos);
  EXPECT_NE(junit.find("<skipped message=\"skipped: needs a GPU\"/>"), std::string::npos);
  EXPECT_NE(junit.find("<property name=\"baseline\" value=\"golden/c/8x8/t0.r.v.png\"/>"),
            std::string::npos);

  const std::string table = summary_table(suite);
  EXPECT_NE(table.find("1 flaky (passed on a retry), 1 skipped"), std::string::npos) << table;
  EXPECT_NE(table.find("(passed on attempt 2)"), std::string::npos) << table;
  EXPECT_NE(table.find("(accepted baseline t0.r.v.png)"), std::string::npos) << table;
  // A suite without either keeps its old summary: no extra line.
  SuiteReport plain;
  plain.cases = {accepted};
  EXPECT_EQ(summary_table(plain).find("flaky"), std::string::npos);
  EXPECT_EQ(junit_xml(plain).find("skipped="), std::string::npos);
}

}  // namespace
}  // namespace toyrun
