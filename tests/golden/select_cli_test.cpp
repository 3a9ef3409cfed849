// toyrun test's case selection from the command line: shards (an empty one included), filters
// that match nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Two cases of one passing shader, their goldens written.
void write_suite(const TempDir& tmp) {
  tmp.write("s.glsl",
            R"(void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1); })");
  json a = {{"name", "a"},
            {"shader", "s.glsl"},
            {"size", "8x8"},
            {"backend", "egl"},
            {"checks", {{{"metric", "max_abs"}, {"max", 0.0}}}}};
  json b = a;
  b["name"] = "b";
  tmp.write("m.golden.json", json({{"golden_dir", "golden"}, {"cases", {a, b}}}).dump());
  ASSERT_EQ(run_toyrun("test m.golden.json --update -q", tmp.path()).exit_code, 0);
}

// 2 cases in 8 shards: at least 6 shards get none. Each passes with its (empty) JSON and JUnit
// reports, and the merge of all 8 passes: it used to exit 2 ("no case matches the selection")
// and write no report, so the merge of a run in which every case passed failed.
TEST(TestSelection, AnEmptyShardPassesWithEmptyReportsAndMerges) {
  TempDir tmp;
  write_suite(tmp);
  int empty = 0;
  for (int k = 1; k <= 8; ++k) {
    std::string r = "r", shard = "test m.golden.json --shard ";  // appends: GCC 12's -Wrestrict
    r.append(std::to_string(k));
    shard.append(std::to_string(k)).append("/8 --json ").append(r).append(".json --junit ");
    CommandResult run = run_toyrun(shard.append(r).append(".xml"), tmp.path());
    EXPECT_EQ(run.exit_code, 0) << k << ": " << run.err;
    ASSERT_TRUE(fs::exists(tmp.file(r + ".json"))) << k;
    ASSERT_TRUE(fs::exists(tmp.file(r + ".xml"))) << k;
    const json report = json::parse(read_file(tmp.file(r + ".json")));
    if (!report["cases"].empty()) continue;
    ++empty;
    EXPECT_EQ(report["exit_code"], 0);
    EXPECT_EQ(report["shard"]["suite_cases"], 2);
    std::string note = "toyrun: shard ";
    note.append(std::to_string(k)).append("/8 holds none of the suite's 2 cases\n");
    EXPECT_EQ(run.err.substr(0, run.err.find('\n') + 1), note);
    EXPECT_NE(read_file(tmp.file(r + ".xml")).find("tests=\"0\" failures=\"0\" errors=\"0\""),
              std::string::npos);
  }
  EXPECT_GE(empty, 6);
  CommandResult merged = run_toyrun(
      "report merge r1.json r2.json r3.json r4.json r5.json "
      "r6.json r7.json r8.json --json all.json",
      tmp.path());
  EXPECT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(merged.err,
            "merged 8 of 8 shards: 2 cases: 2 passed, 0 failed, 0 errors, 0 goldens "
            "written\n");
  // A filter that matches nothing stays an error, with or without --shard.
  for (const char* extra : {"", " --shard 1/8"}) {
    CommandResult none =
        run_toyrun(std::string("test m.golden.json -f nothing") + extra, tmp.path());
    EXPECT_EQ(none.exit_code, 2) << extra;
    EXPECT_EQ(none.err, "toyrun: no case matches the selection\n") << extra;
  }
}

}  // namespace
}  // namespace toyrun::testing
