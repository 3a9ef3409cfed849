// Accepted baselines, --retries and the manifest's flaky and skip lists through the CLI.
// The flaky cases are made deterministic with the test hook TOYRUN_TEST_FAIL_ATTEMPTS
// (docs/golden.md): the first N attempts of a case fail after their render (or, with ":crash",
// kill their worker).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Two constant colours far apart: each fails max_abs <= 0 against the other's golden.
std::string shader(const char* rgb) {
  return std::string("void mainImage(out vec4 c, in vec2 f) { c = vec4(") + rgb + ", 1.0); }\n";
}
constexpr const char* kCase = "k/16x16/t0/egl";
constexpr const char* kGolden = "golden/k/16x16/t0.png";
constexpr const char* kIndex = "golden/k/16x16/t0.baselines.json";

void write_manifest(const TempDir& tmp, const json& extra = json::object()) {
  json manifest = {{"golden_dir", "golden"},
                   {"cases",
                    {{{"name", "k"},
                      {"shader", "k.glsl"},
                      {"size", "16x16"},
                      {"backend", "egl"},
                      {"checks", {{{"metric", "max_abs"}, {"max", 0}}}}}}}};
  for (const auto& [key, v] : extra.items()) manifest[key] = v;
  tmp.write("m.golden.json", manifest.dump(2));
}

json run_json(const TempDir& tmp, const std::string& args, int expected_exit,
              const std::string& env = "") {
  CommandResult r = run_toyrun("test m.golden.json --json r.json " + args, tmp.path(), env);
  EXPECT_EQ(r.exit_code, expected_exit) << args << "\n" << r.err;
  json report = json::parse(read_file(tmp.file("r.json")), nullptr, false);
  EXPECT_FALSE(report.is_discarded()) << r.err;
  return report;
}

TEST(GoldenBaselines, AnAcceptedBaselinePassesWhereThePrimaryFailsAndTheReportNamesIt) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  const std::string primary = read_file(tmp.file(kGolden));
  ASSERT_FALSE(primary.empty());
  // The primary's record names the machine as an accepted baseline's entry does.
  const json record = json::parse(read_file(tmp.file("golden/k/16x16/t0.json")));
  EXPECT_FALSE(record["cpu_vendor"].get<std::string>().empty());
  EXPECT_TRUE(
      std::regex_match(record["accepted"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\d)")));

  // "Another machine": the render now differs from the primary golden.
  tmp.write("k.glsl", shader("0.8, 0.1, 0.3"));
  json failed = run_json(tmp, "", 1);
  EXPECT_EQ(failed["cases"][0]["result"], "fail");
  EXPECT_FALSE(failed["cases"][0].contains("baseline"));

  json added = run_json(tmp, "--update --add-baseline", 0);
  EXPECT_EQ(added["cases"][0]["result"], "updated");
  EXPECT_EQ(read_file(tmp.file(kGolden)), primary);  // the primary is untouched
  const json index = json::parse(read_file(tmp.file(kIndex)), nullptr, false);
  ASSERT_FALSE(index.is_discarded());
  ASSERT_EQ(index["baselines"].size(), 1u);
  const json& b = index["baselines"][0];
  const std::string file = b["file"];
  EXPECT_TRUE(std::regex_match(file, std::regex(R"(t0\.[a-z0-9-]+\.[a-z0-9-]+\.png)"))) << file;
  EXPECT_TRUE(fs::exists(tmp.file("golden/k/16x16/" + file)));
  EXPECT_EQ(b["renderer"], added["devices"]["egl"]["renderer"]);
  EXPECT_FALSE(b["cpu_vendor"].get<std::string>().empty());
  EXPECT_TRUE(std::regex_match(b["accepted"].get<std::string>(), std::regex(R"(\d{4}-\d\d-\d\d)")));
  EXPECT_EQ(b["backend"], "egl");

  // The render passes against the accepted baseline; JSON, JUnit and the table say which.
  CommandResult r = run_toyrun("test m.golden.json --json r.json --junit j.xml", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  json passed = json::parse(read_file(tmp.file("r.json")));
  const json& c = passed["cases"][0];
  EXPECT_EQ(c["result"], "pass");
  EXPECT_EQ(c["baseline"]["kind"], "accepted");
  EXPECT_EQ(c["baseline"]["file"], "golden/k/16x16/" + file) << c.dump(2);
  EXPECT_EQ(c["baseline"]["cpu_vendor"], b["cpu_vendor"]);
  ASSERT_FALSE(c["messages"].empty());
  EXPECT_EQ(c["messages"][0].get<std::string>().rfind(
                "passed against the accepted baseline " + file + " (", 0),
            0u)
      << c["messages"][0];
  EXPECT_NE(r.err.find("(accepted baseline " + file + ")"), std::string::npos) << r.err;
  const std::string junit = read_file(tmp.file("j.xml"));
  EXPECT_NE(junit.find("<property name=\"baseline\" value=\"golden/k/16x16/" + file + "\"/>"),
            std::string::npos)
      << junit;

  // The first machine's render still passes, against the primary.
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  json back = run_json(tmp, "", 0);
  EXPECT_EQ(back["cases"][0]["baseline"]["kind"], "primary");
  EXPECT_EQ(back["cases"][0]["baseline"]["file"], kGolden);
  // A third image matches neither: the failure lists the primary's check and the baseline's.
  tmp.write("k.glsl", shader("0.5, 0.5, 0.0"));
  json neither = run_json(tmp, "", 1);
  const json& m = neither["cases"][0]["messages"];
  ASSERT_EQ(m.size(), 2u) << m.dump(2);
  EXPECT_EQ(m[0].get<std::string>().rfind("max_abs ", 0), 0u) << m[0];
  EXPECT_EQ(m[1].get<std::string>().rfind("accepted baseline " + file + " (", 0), 0u) << m[1];
}

TEST(GoldenBaselines, AddBaselineReplacesThisMachinesEntryAndSkipsARenderThatPasses) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  // A render that passes the primary adds nothing.
  json same = run_json(tmp, "--update --add-baseline", 0);
  EXPECT_EQ(same["cases"][0]["result"], "pass");
  EXPECT_EQ(
      same["cases"][0]["messages"][0],
      std::string("no baseline added: the render passes against the primary golden ") + kGolden);
  EXPECT_FALSE(fs::exists(tmp.file(kIndex)));

  tmp.write("k.glsl", shader("0.8, 0.1, 0.3"));
  ASSERT_EQ(run_json(tmp, "--update --add-baseline", 0)["cases"][0]["result"], "updated");
  const std::string file = json::parse(read_file(tmp.file(kIndex)))["baselines"][0]["file"];
  // The same machine again with another image: its entry is replaced, not added.
  tmp.write("k.glsl", shader("0.0, 0.9, 0.9"));
  json again = run_json(tmp, "--update --add-baseline", 0);
  EXPECT_EQ(again["cases"][0]["messages"][0].get<std::string>().rfind(
                "replaced the accepted baseline " + file, 0),
            0u)
      << again["cases"][0]["messages"][0];
  const json index = json::parse(read_file(tmp.file(kIndex)));
  ASSERT_EQ(index["baselines"].size(), 1u);
  EXPECT_EQ(index["baselines"][0]["file"], file);
  EXPECT_EQ(run_toyrun("test m.golden.json", tmp.path()).exit_code, 0);

  // Plain --update replaces the primary and removes the accepted baselines it outdates.
  tmp.write("k.glsl", shader("0.3, 0.3, 0.3"));
  json replaced = run_json(tmp, "--update", 0);
  const json& msgs = replaced["cases"][0]["messages"];
  ASSERT_EQ(msgs.size(), 2u) << msgs.dump(2);
  EXPECT_EQ(msgs[0], std::string("wrote ") + kGolden);
  EXPECT_EQ(msgs[1], std::string("removed 1 accepted baseline and ") + kIndex +
                         " (they showed the old image; add them again with --add-baseline)");
  EXPECT_FALSE(fs::exists(tmp.file(kIndex)));
  EXPECT_FALSE(fs::exists(tmp.file("golden/k/16x16/" + file)));
  EXPECT_EQ(run_toyrun("test m.golden.json", tmp.path()).exit_code, 0);
}

// A golden and its record are one unit: when the record cannot be written (here a folder holds
// its name; a full disk fails the same way), neither is, so the next run finds the golden
// missing instead of passing against an unrecorded one.
TEST(GoldenUpdate, AGoldenIsNotWrittenWithoutItsRecord) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  const std::string record = "golden/k/16x16/t0.json";
  fs::create_directories(tmp.file(record));
  json failed = run_json(tmp, "--update", 1);
  EXPECT_EQ(failed["cases"][0]["result"], "error");
  EXPECT_EQ(failed["cases"][0]["messages"].back(),
            "cannot write '" + std::string(record) + "': Is a directory");
  EXPECT_EQ(failed["summary"]["updated"], 0);
  EXPECT_FALSE(fs::exists(tmp.file(kGolden)));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(tmp.file("golden/k/16x16"))) {
    left.push_back(e.path().filename().string());
  }
  EXPECT_EQ(left, std::vector<std::string>{"t0.json"});  // no temporary file either
  fs::remove(tmp.file(record));
  json next = run_json(tmp, "", 1);
  EXPECT_EQ(next["cases"][0]["result"], "fail");
  EXPECT_NE(next["cases"][0]["messages"][0].get<std::string>().find("missing golden"),
            std::string::npos);
  // An existing golden stays as it was when its record cannot be replaced.
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  const std::string before = read_file(tmp.file(kGolden));
  tmp.write("k.glsl", shader("0.8, 0.1, 0.3"));
  fs::remove(tmp.file(record));
  fs::create_directories(tmp.file(record));
  run_json(tmp, "--update", 1);
  EXPECT_EQ(read_file(tmp.file(kGolden)), before);
}

TEST(GoldenBaselines, AnUnusableIndexIsAnErrorNamingItsField) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  tmp.write(kIndex, R"({"baselines": [{"file": "../x.png"}]})");
  // A render that passes the primary never reads the index...
  EXPECT_EQ(run_toyrun("test m.golden.json", tmp.path()).exit_code, 0);
  // ...one that fails it does, and the bad index is an error.
  tmp.write("k.glsl", shader("0.8, 0.1, 0.3"));
  json r = run_json(tmp, "", 1);
  EXPECT_EQ(r["cases"][0]["result"], "error");
  EXPECT_EQ(r["cases"][0]["messages"].back(),
            std::string(kIndex) + ": baselines[0].renderer: missing or not a non-empty string");
}

TEST(GoldenRetries, APassOnARetryIsFlakyAndDoesNotFailTheRun) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  const std::string hook = "TOYRUN_TEST_FAIL_ATTEMPTS=1";
  // Without retries the hook's failure fails the run: the hook works.
  json plain = run_json(tmp, "", 1, hook);
  EXPECT_EQ(plain["cases"][0]["messages"][0],
            "failed by the test hook TOYRUN_TEST_FAIL_ATTEMPTS on attempt 1");

  for (const char* mode : {"", "--no-isolate"}) {
    CommandResult r = run_toyrun(
        std::string("test m.golden.json --retries 2 --json r.json --junit j.xml ") + mode,
        tmp.path(), hook);
    EXPECT_EQ(r.exit_code, 0) << mode << r.err;
    const json report = json::parse(read_file(tmp.file("r.json")));
    const json& c = report["cases"][0];
    EXPECT_EQ(c["result"], "flaky") << mode;
    EXPECT_EQ(c["attempts"], 2);
    EXPECT_EQ(c["retry_notes"][0],
              "attempt 1: fail: failed by the test hook TOYRUN_TEST_FAIL_ATTEMPTS on attempt 1");
    EXPECT_EQ(report["summary"]["flaky"], 1);
    EXPECT_EQ(report["summary"]["passed"], 0);
    EXPECT_EQ(report["exit_code"], 0);
    EXPECT_NE(r.err.find("1 flaky (passed on a retry), 0 skipped"), std::string::npos) << r.err;
    const std::string junit = read_file(tmp.file("j.xml"));
    EXPECT_NE(junit.find("tests=\"1\" failures=\"0\" errors=\"0\""), std::string::npos) << junit;
    EXPECT_NE(junit.find("<property name=\"flaky\" value=\"true\"/>"), std::string::npos) << junit;
    EXPECT_NE(junit.find("<system-out>flaky: passed on attempt 2 of at most 3"), std::string::npos)
        << junit;
  }
  // Fewer retries than failing attempts: the case fails after all of them.
  json out = run_json(tmp, "--retries 1", 1, "TOYRUN_TEST_FAIL_ATTEMPTS=2");
  EXPECT_EQ(out["cases"][0]["result"], "fail");
  EXPECT_EQ(out["cases"][0]["attempts"], 2);
}

TEST(GoldenRetries, ACrashedWorkerIsRetriedInAFreshOne) {
  TempDir tmp;
  write_manifest(tmp);
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  json r = run_json(tmp, "--retries 1", 0, "TOYRUN_TEST_FAIL_ATTEMPTS=1:crash");
  const json& c = r["cases"][0];
  EXPECT_EQ(c["result"], "flaky");
  EXPECT_EQ(c["retry_notes"][0].get<std::string>().rfind("attempt 1: error: crash: signal 9", 0),
            0u)
      << c["retry_notes"][0];
}

TEST(GoldenManifestLists, SkippedAndKnownFlakyCases) {
  TempDir tmp;
  tmp.write("k.glsl", shader("0.2, 0.4, 0.6"));
  write_manifest(tmp, {{"skip", {{{"case", "k"}, {"reason", "needs a GPU"}}}}});
  // A skipped case is not rendered (no golden needed) and does not fail the run.
  CommandResult r = run_toyrun("test m.golden.json --json r.json --junit j.xml", tmp.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json skipped = json::parse(read_file(tmp.file("r.json")));
  EXPECT_EQ(skipped["cases"][0]["result"], "skipped");
  EXPECT_EQ(skipped["cases"][0]["messages"][0], "skipped: needs a GPU");
  EXPECT_EQ(skipped["summary"]["skipped"], 1);
  const std::string junit = read_file(tmp.file("j.xml"));
  EXPECT_NE(junit.find("skipped=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("<skipped message=\"skipped: needs a GPU\"/>"), std::string::npos) << junit;
  EXPECT_FALSE(fs::exists(tmp.file(kGolden)));

  // A known flaky case gets retries without --retries, and says so.
  write_manifest(tmp, {{"flaky", {{{"case", "k/*"}, {"reason", "rcpps"}, {"retries", 1}}}}});
  ASSERT_EQ(run_toyrun("test m.golden.json --update", tmp.path()).exit_code, 0);
  json flaky = run_json(tmp, "", 0, "TOYRUN_TEST_FAIL_ATTEMPTS=1");
  EXPECT_EQ(flaky["cases"][0]["result"], "flaky");
  EXPECT_EQ(flaky["cases"][0]["known_flaky"], "rcpps");
  // Its one retry is not enough for two failing attempts: a known flaky case can still fail.
  EXPECT_EQ(run_json(tmp, "", 1, "TOYRUN_TEST_FAIL_ATTEMPTS=2")["cases"][0]["result"], "fail");
}

TEST(GoldenBaselines, AddBaselineNeedsUpdate) {
  TempDir tmp;
  write_manifest(tmp);
  CommandResult r = run_toyrun("test m.golden.json --add-baseline", tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "toyrun: --add-baseline adds an accepted baseline while writing goldens: give it "
            "with --update\n");
}

}  // namespace
}  // namespace toyrun::testing
