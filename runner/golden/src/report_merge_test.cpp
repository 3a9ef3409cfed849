#include "toyrun/harness/report_merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "toyrun/harness/golden.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

// The names of a synthetic suite of `n` cases.
std::vector<std::string> suite_names(int n) {
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) names.push_back("scene" + std::to_string(i) + "/8x8/t0/egl");
  return names;
}

// Shard k of `count` of the suite, as toyrun test writes it (report_json), every case passing
// except those named in `failing`.
ReportInput shard_report(const std::vector<std::string>& names, int k, int count,
                         const std::vector<std::string>& failing = {}) {
  SuiteReport r;
  r.shard = ShardInfo{k, count, names.size(), suite_id(names)};
  CaseSelection sel;
  sel.shard_index = k;
  sel.shard_count = count;
  for (const std::string& n : names) {
    GoldenCase gc;
    gc.name = n;
    if (!is_selected(gc, sel)) continue;
    CaseReport c;
    c.name = n;
    c.backend = "egl";
    c.time_ms = 10;
    c.result = std::find(failing.begin(), failing.end(), n) != failing.end() ? CaseResult::kFail
                                                                             : CaseResult::kPass;
    if (c.result == CaseResult::kFail) c.messages.push_back("rmse 0.5 > max 0.01");
    r.cases.push_back(c);
  }
  r.wall_ms = 100.0 * k;
  return {"shard" + std::to_string(k) + ".json", report_json(r)};
}

std::string merge_error(const std::vector<ReportInput>& inputs) {
  auto m = merge_reports(inputs);
  if (m) return "merged";
  EXPECT_EQ(m.error().kind, ErrorKind::kInput);
  return m.error().message;
}

TEST(ReportMerge, ShardsJoinIntoTheWholeSuite) {
  const auto names = suite_names(50);
  // Given out of order: the merge sorts by shard. names[7] fails, in whichever shard it is.
  const std::vector<std::string> failing = {names[7]};
  auto m = merge_reports({shard_report(names, 3, 3, failing), shard_report(names, 1, 3, failing),
                          shard_report(names, 2, 3, failing)});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->shards, (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(m->missing_shards.empty());
  ASSERT_EQ(m->suite.cases.size(), 50u);
  std::set<std::string> seen;
  for (const CaseReport& c : m->suite.cases) seen.insert(c.name);
  EXPECT_EQ(seen, std::set<std::string>(names.begin(), names.end()));
  EXPECT_EQ(m->suite.count(CaseResult::kFail), 1);
  EXPECT_EQ(m->suite.count(CaseResult::kPass), 49);
  EXPECT_EQ(m->exit_code(), 1);  // toyrun test's code for a failed case
  EXPECT_EQ(merge_summary(*m),
            "merged 3 of 3 shards: 50 cases: 49 passed, 1 failed, 0 errors, 0 goldens written\n");

  json j = json::parse(m->json);
  EXPECT_EQ(j["exit_code"], 1);
  EXPECT_EQ(j["summary"]["cases"], 50);
  EXPECT_EQ(j["summary"]["failed"], 1);
  EXPECT_EQ(j["summary"]["wall_ms"], 300.0);  // the slowest shard: they run side by side
  EXPECT_EQ(j["merged"]["shard_wall_ms_total"], 600.0);
  EXPECT_EQ(j["merged"]["shard_count"], 3);
  EXPECT_EQ(j["merged"]["shards"].size(), 3u);
  EXPECT_EQ(j["merged"]["shards"][0]["file"], "shard1.json");
  EXPECT_EQ(j["cases"].size(), 50u);
  // Entries are kept as the shard wrote them.
  bool found = false;
  for (const json& c : j["cases"]) {
    if (c["name"] == names[7]) {
      found = true;
      EXPECT_EQ(c["result"], "fail");
      EXPECT_EQ(c["messages"][0], "rmse 0.5 > max 0.01");
      EXPECT_EQ(c["backend"], "egl");
    }
  }
  EXPECT_TRUE(found);

  // The JUnit file is junit_xml's, over every shard's cases.
  const std::string xml = junit_xml(m->suite);
  EXPECT_NE(xml.find("tests=\"50\" failures=\"1\" errors=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<failure message=\"rmse 0.5 &gt; max 0.01\">"), std::string::npos);
}

TEST(ReportMerge, AllPassingIsExitZero) {
  const auto names = suite_names(20);
  auto m = merge_reports({shard_report(names, 1, 2), shard_report(names, 2, 2)});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->exit_code(), 0);
  EXPECT_EQ(json::parse(m->json)["exit_code"], 0);
}

TEST(ReportMerge, AMissingShardIsNamedAndFailsTheMerge) {
  const auto names = suite_names(40);
  auto m = merge_reports(
      {shard_report(names, 1, 4), shard_report(names, 2, 4), shard_report(names, 4, 4)});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->missing_shards, (std::vector<int>{3}));
  EXPECT_EQ(m->exit_code(), 3);  // as toyrun test with an unusable manifest: cases not run
  ASSERT_EQ(m->suite.manifest_errors.size(), 1u);
  EXPECT_EQ(m->suite.manifest_errors[0], "shard 3/4: no report among the merged files");
  json j = json::parse(m->json);
  EXPECT_EQ(j["merged"]["missing_shards"], json::array({3}));
  EXPECT_EQ(merge_summary(*m).substr(0, 22), "merged 3 of 4 shards: ");
  EXPECT_NE(junit_xml(m->suite).find("shard 3/4: no report"), std::string::npos);
}

TEST(ReportMerge, AShardShortOfItsCasesIsReported) {
  const auto names = suite_names(30);
  ReportInput one = shard_report(names, 1, 2);
  json j = json::parse(one.text);
  ASSERT_GT(j["cases"].size(), 1u);
  j["cases"].erase(j["cases"].begin());  // a --no-isolate shard stopped by a timeout
  one.text = j.dump();
  auto m = merge_reports({one, shard_report(names, 2, 2)});
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->exit_code(), 3);
  ASSERT_EQ(m->suite.manifest_errors.size(), 1u);
  EXPECT_EQ(m->suite.manifest_errors[0], "the shards report 29 cases of the suite's 30");
}

TEST(ReportMerge, ManifestErrorsOfEveryShardAreKeptOnce) {
  const auto names = suite_names(10);
  std::vector<ReportInput> in;
  for (int k = 1; k <= 2; ++k) {
    ReportInput r = shard_report(names, k, 2);
    json j = json::parse(r.text);
    j["manifest_errors"] = json::array({"bad.golden.json: JSON syntax error"});
    j["exit_code"] = 3;
    r.text = j.dump();
    in.push_back(r);
  }
  auto m = merge_reports(in);
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->suite.manifest_errors,
            (std::vector<std::string>{"bad.golden.json: JSON syntax error"}));
  EXPECT_EQ(m->exit_code(), 3);
}

TEST(ReportMerge, ReportsThatDoNotFitTogetherAreErrors) {
  const auto names = suite_names(30);
  EXPECT_EQ(merge_error({shard_report(names, 1, 3), shard_report(names, 2, 4)}),
            "shard count mismatch: shard1.json is shard 1/3, shard2.json is shard 2/4");
  EXPECT_EQ(merge_error({shard_report(names, 2, 3), shard_report(suite_names(31), 1, 3)}),
            "shard2.json and shard1.json are shards of different suites (30 and 31 cases in all "
            "shards; ids " +
                suite_id(names) + " and " + suite_id(suite_names(31)) +
                "): merge the reports of one run");
  ReportInput again = shard_report(names, 2, 3);
  again.path = "again.json";
  EXPECT_EQ(merge_error({shard_report(names, 2, 3), again}),
            "shard2.json and again.json are both shard 2/3");
}

TEST(ReportMerge, ACaseInTwoReportsIsAnError) {
  // Reports without "shard" (an older toyrun) are taken as 1/1; their cases still may not meet.
  const std::string a = R"({"toyrun_version": "0.1", "summary": {}, "cases": [
      {"name": "x/8x8/t0/egl", "result": "pass"}, {"name": "y/8x8/t0/egl", "result": "pass"}]})";
  const std::string b = R"({"toyrun_version": "0.1", "summary": {}, "cases": [
      {"name": "y/8x8/t0/egl", "result": "fail"}]})";
  EXPECT_EQ(merge_error({{"a.json", a}, {"b.json", b}}),
            "case y/8x8/t0/egl is in both a.json and b.json");
  const std::string twice = R"({"toyrun_version": "0.1", "summary": {}, "cases": [
      {"name": "y/8x8/t0/egl", "result": "pass"}, {"name": "y/8x8/t0/egl", "result": "pass"}]})";
  EXPECT_EQ(merge_error({{"t.json", twice}}), "case y/8x8/t0/egl is twice in t.json");
  auto one = merge_reports({{"a.json", a}});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->suite.cases.size(), 2u);
  EXPECT_EQ(one->shard_count, 1);
}

TEST(ReportMerge, AFileThatIsNotAReportIsAnError) {
  EXPECT_EQ(merge_error({{"x.json", "{\"cases\": ["}}).substr(0, 16), "x.json: not JSON");
  const std::string not_report =
      "x.json: not a toyrun test report (expected an object with toyrun_version, summary and a "
      "\"cases\" list, as `toyrun test --json` writes)";
  EXPECT_EQ(merge_error({{"x.json", "[]"}}), not_report);
  EXPECT_EQ(merge_error({{"x.json", R"({"name": "bench", "cases": []})"}}), not_report);
  EXPECT_EQ(merge_error(
                {{"x.json", R"({"toyrun_version": "1", "summary": {}, "cases": [{"name": 1}]})"}}),
            "x.json: case 0: not a toyrun test report case (expected an object with \"name\" and "
            "\"result\")");
  EXPECT_EQ(merge_error({{"x.json", R"({"toyrun_version": "1", "summary": {}, "cases": [
                {"name": "a", "result": "maybe"}]})"}}),
            "x.json: case 0 (a): result 'maybe' (expected pass, fail, error or updated)");
  EXPECT_EQ(merge_error({{"x.json", R"({"toyrun_version": "1", "summary": {}, "cases": [],
                "shard": {"index": 4, "count": 3}})"}}),
            "x.json: \"shard\": expected {\"index\": K, \"count\": N}, 1 <= K <= N");
  auto m = merge_report_files({"/nonexistent/shard1.json"});
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.rfind("/nonexistent/shard1.json: cannot read the report: ", 0), 0u)
      << m.error().message;
}

// A field of another type than toyrun test writes is an input error naming the file and the
// field, never an exception (a string "exit_code" used to abort the merge).
TEST(ReportMerge, FieldsOfAnotherTypeAreErrorsNamingTheField) {
  const auto names = suite_names(4);
  auto with = [&](const std::string& pointer, const json& value) {
    ReportInput r = shard_report(names, 1, 1, {names[0]});
    json j = json::parse(r.text);
    j[json::json_pointer(pointer)] = value;
    r.text = j.dump();
    return merge_error({r});
  };
  EXPECT_EQ(with("/exit_code", "1"),
            "shard1.json: \"exit_code\" is a string, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", nullptr),
            "shard1.json: \"exit_code\" is null, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", json::array({1})),
            "shard1.json: \"exit_code\" is an array, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", json::object()),
            "shard1.json: \"exit_code\" is an object, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", 1.5), "shard1.json: \"exit_code\" is 1.5, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", 256), "shard1.json: \"exit_code\" is 256, not an exit code 0-255");
  EXPECT_EQ(with("/exit_code", -1), "shard1.json: \"exit_code\" is -1, not an exit code 0-255");
  EXPECT_EQ(with("/summary", json::array()), "shard1.json: \"summary\" is an array, not an object");
  EXPECT_EQ(with("/summary/wall_ms", "fast"),
            "shard1.json: \"summary\": \"wall_ms\" is a string, not a number");
  EXPECT_EQ(with("/manifest_errors", "none"),
            "shard1.json: \"manifest_errors\" is a string, not an array");
  EXPECT_EQ(with("/manifest_errors", json::array({"a", 2})),
            "shard1.json: \"manifest_errors\"[1] is 2, not a string");
  EXPECT_EQ(with("/devices", json::array()), "shard1.json: \"devices\" is an array, not an object");
  EXPECT_EQ(with("/shard/suite_cases", "4"),
            "shard1.json: \"shard\": \"suite_cases\" is a string, not a case count");
  EXPECT_EQ(with("/shard/suite_id", 7), "shard1.json: \"shard\": \"suite_id\" is 7, not a string");
  const std::string c0 = "shard1.json: case 0 (" + names[0] + "): ";
  EXPECT_EQ(with("/cases/0/time_ms", "5"), c0 + "\"time_ms\" is a string, not a number");
  EXPECT_EQ(with("/cases/0/messages", "failed"), c0 + "\"messages\" is a string, not an array");
  EXPECT_EQ(with("/cases/0/messages/0", json::object()),
            c0 + "\"messages\"[0] is an object, not a string");
  EXPECT_EQ(with("/cases/0/backend", nullptr), c0 + "\"backend\" is null, not a string");
  EXPECT_EQ(with("/cases/0/checks", json::array({1})), c0 + "\"checks\"[0] is 1, not an object");
  EXPECT_EQ(with("/cases/0/checks", json::array({{{"ok", "yes"}}})),
            c0 + "\"checks\"[0]: \"ok\" is a string, not true or false");
  EXPECT_EQ(with("/cases/0/artifacts_relative", json({{"actual", 5}})),
            c0 + "\"artifacts_relative\"[\"actual\"] is 5, not a string");
  // What the writer itself writes for NaN and Inf stays readable: null times, "inf" figures.
  EXPECT_EQ(with("/cases/0/time_ms", nullptr), "merged");
  EXPECT_EQ(with("/cases/0/checks", json::array({{{"value", "inf"}, {"max", 0.01}}})), "merged");
  EXPECT_EQ(
      with("/cases/0/checks", json::array({{{"value", "big"}}})),
      c0 + "\"checks\"[0]: \"value\" is a string, not a number, \"inf\", \"-inf\" or \"nan\"");
}

TEST(ReportMerge, TheTestReportSaysWhichShardItIs) {
  SuiteReport r;
  r.shard = ShardInfo{2, 4, 54, "00000000000000ab"};
  json j = json::parse(report_json(r));
  EXPECT_EQ(
      j["shard"],
      json({{"index", 2}, {"count", 4}, {"suite_cases", 54}, {"suite_id", "00000000000000ab"}}));
  EXPECT_FALSE(json::parse(report_json(SuiteReport{})).contains("shard"));
}

TEST(ReportMerge, SuiteIdIgnoresOrderAndSeesEveryName) {
  EXPECT_EQ(suite_id({"a", "b"}), suite_id({"b", "a"}));
  EXPECT_NE(suite_id({"a", "b"}), suite_id({"a", "b", "c"}));
  EXPECT_NE(suite_id({"ab"}), suite_id({"a", "b"}));
  EXPECT_EQ(suite_id({}).size(), 16u);
}

}  // namespace
}  // namespace toyrun
