// The review page from the command line: `toyrun test --html`, `toyrun report html` and the
// report fields it relies on (artifacts relative to the report, the update command, which must
// really update the golden). The page in a browser: tests/review.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// 16x8, blue 0.5; the run checks it against a golden made with blue 0.5, then renders 0.6.
const char* kBlue50 =
    R"(void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1); })";
const char* kBlue60 =
    R"(void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.6, 1); })";

void write_suite(const TempDir& tmp) {
  json entry = {{"name", "g"},
                {"shader", "s.glsl"},
                {"size", "16x8"},
                {"backend", "egl"},
                {"checks", {{{"metric", "max_abs"}, {"max", 0.0}}}}};
  json same = entry;
  same["name"] = "same";
  same["shader"] = "t.glsl";
  tmp.write("m.golden.json", json({{"golden_dir", "golden"}, {"cases", {entry, same}}}).dump());
  tmp.write("s.glsl", kBlue50);
  tmp.write("t.glsl", kBlue50);
}

TEST(ReviewCli, TestHtmlWritesThePageAndItsUpdateCommandWorks) {
  TempDir tmp;
  write_suite(tmp);
  ASSERT_EQ(run_toyrun("test m.golden.json --update -q", tmp.path()).exit_code, 0);
  tmp.write("s.glsl", kBlue60);
  CommandResult r =
      run_toyrun("test m.golden.json -q --artifacts art --json r.json --html rev", tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the suite's code: g failed
  EXPECT_NE(r.err.find("review page rev/index.html (2 cases, 3 images)"), std::string::npos)
      << r.err;
  const std::string html = read_file(tmp.file("rev/index.html"));
  // g failed: row 0 with its images, copied byte for byte; `same` passed and has none.
  EXPECT_LT(html.find("data-name=\"g/16x8/t0/egl\""), html.find("data-name=\"same/16x8/t0/egl\""));
  for (const char* f : {"actual.png", "golden.png", "diff.png"}) {
    EXPECT_EQ(read_file(tmp.file(std::string("rev/img/0/") + f)),
              read_file(tmp.file(std::string("art/g/16x8/t0/egl/") + f)))
        << f;
  }
  EXPECT_FALSE(fs::exists(tmp.file("rev/img/1")));
  EXPECT_TRUE(fs::exists(tmp.file("rev/img/0/pixels.js")));
  EXPECT_TRUE(fs::exists(tmp.file("rev/review.js")));
  EXPECT_NE(html.find("max_abs 0.09804 &gt; max 0"), std::string::npos);

  // Both reports locate the artifacts from their own folder.
  const json saved = json::parse(read_file(tmp.file("r.json")));
  EXPECT_EQ(saved["cases"][0]["artifacts_relative"]["actual"], "art/g/16x8/t0/egl/actual.png");
  const json beside = json::parse(read_file(tmp.file("rev/report.json")));
  EXPECT_EQ(beside["cases"][0]["artifacts_relative"]["diff"], "../art/g/16x8/t0/egl/diff.png");

  // The page from the saved report, in another folder: the same images.
  CommandResult again = run_toyrun("report html r.json -o rev2", tmp.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file(tmp.file("rev2/img/0/golden.png")),
            read_file(tmp.file("art/g/16x8/t0/egl/golden.png")));

  // The command the page shows updates that golden (and only that one): the run then passes.
  const std::string update = saved["cases"][0]["update_command"];
  ASSERT_EQ(update, "toyrun test m.golden.json --update --case g/16x8/t0/egl");
  EXPECT_FALSE(saved["cases"][1].contains("update_command"));  // a pass has none
  EXPECT_EQ(run_toyrun(update.substr(std::string("toyrun ").size()), tmp.path()).exit_code, 0);
  EXPECT_EQ(run_toyrun("test m.golden.json -q", tmp.path()).exit_code, 0);
}

TEST(ReviewCli, ReportHtmlErrors) {
  TempDir tmp;
  CommandResult missing = run_toyrun("report html missing.json -o out", tmp.path());
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_EQ(missing.err, "toyrun: missing.json: no such report file\n");
  tmp.write("bad.json", "{\"cases\": [{\"name\": \"a\", \"result\": 3}]}");
  CommandResult bad = run_toyrun("report html bad.json -o out", tmp.path());
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_EQ(bad.err, "toyrun: bad.json: cases[0].result: expected a string\n");
  tmp.write("r.json", "{\"cases\": []}");
  tmp.write("file", "");
  CommandResult blocked = run_toyrun("report html r.json -o file", tmp.path());
  EXPECT_EQ(blocked.exit_code, 3);
  EXPECT_NE(blocked.err.find("--html file: cannot create the folder"), std::string::npos)
      << blocked.err;
  EXPECT_EQ(run_toyrun("report html r.json", tmp.path()).exit_code, 2);  // -o is required
  EXPECT_EQ(run_toyrun("report html r.json -o out", tmp.path()).exit_code, 0);
  EXPECT_TRUE(fs::exists(tmp.file("out/index.html")));
}

// `report merge --html`: the page of the merged suite holds every shard's cases, each with the
// images its own shard's report points at (shard reports in different folders).
TEST(ReviewCli, MergedShardsMakeOnePageWithEachShardsImages) {
  TempDir tmp;
  write_suite(tmp);
  ASSERT_EQ(run_toyrun("test m.golden.json --update -q", tmp.path()).exit_code, 0);
  tmp.write("s.glsl", kBlue60);  // g fails, same passes
  // Two shards: which case lands in which depends on the name hash, so run both.
  for (int k = 1; k <= 2; ++k) {
    const std::string dir = "shard" + std::to_string(k);
    fs::create_directories(tmp.file(dir));
    run_toyrun("test ../m.golden.json -q --shard " + std::to_string(k) +
                   "/2 --artifacts art --json r.json",
               tmp.file(dir));
  }
  CommandResult r = run_toyrun(
      "report merge shard1/r.json shard2/r.json --json merged.json --html page -q", tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the merged suite's code: g failed
  const std::string html = read_file(tmp.file("page/index.html"));
  EXPECT_NE(html.find("data-name=\"g/16x8/t0/egl\""), std::string::npos) << html.substr(0, 400);
  EXPECT_NE(html.find("data-name=\"same/16x8/t0/egl\""), std::string::npos);
  // g's actual image, copied from the shard that ran it.
  const json merged = json::parse(read_file(tmp.file("merged.json")));
  std::string actual;
  for (const json& c : merged["cases"]) {
    if (c["name"] == "g/16x8/t0/egl") actual = c["artifacts"][0];
  }
  ASSERT_FALSE(actual.empty());
  std::string shard;  // the shard folder whose artifacts hold g
  for (const char* dir : {"shard1", "shard2"}) {
    if (fs::exists(tmp.file(std::string(dir) + "/art/g/16x8/t0/egl/actual.png"))) shard = dir;
  }
  ASSERT_FALSE(shard.empty());
  for (const char* f : {"actual.png", "golden.png", "diff.png"}) {
    const std::string copied = read_file(tmp.file(std::string("page/img/0/") + f));
    EXPECT_FALSE(copied.empty()) << f;
    EXPECT_EQ(copied, read_file(tmp.file(shard + "/art/g/16x8/t0/egl/" + f))) << f;
  }
}

}  // namespace
}  // namespace toyrun::testing
