// toyrun test runs its cases in a worker process: a hung case is an error of its own, the cases
// after it run in a fresh worker, and the JSON and JUnit reports hold every case. --no-isolate
// keeps the in-process run, where a hang ends the run (exit 6) after writing the reports.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace toyrun::testing {
namespace {

using nlohmann::json;

constexpr const char* kGood =
    "void mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0.25, 1.0); }\n";
// As BatchCli's hang: tens of seconds at 512x512 on llvmpipe.
constexpr const char* kHang =
    "void mainImage(out vec4 c, in vec2 f) {\n"
    "  float x = f.x;\n"
    "  for (;;) { x = sin(x) * 1.0001 + cos(x * 1.3); if (x > 1e30) break; }\n"
    "  c = vec4(x);\n"
    "}\n";

json entry(const std::string& name, const std::string& shader, const std::string& size) {
  return {{"name", name}, {"shader", shader},
          {"size", size}, {"backend", "egl"},
          {"timeout", 1}, {"checks", {{{"metric", "max_abs"}, {"max", 0}}}}};
}

void write_suite(const TempDir& tmp) {
  tmp.write("good.glsl", kGood);
  tmp.write("hang.glsl", kHang);
  const json manifest = {{"golden_dir", "golden"},
                         {"cases",
                          {entry("a", "good.glsl", "64x64"), entry("h", "hang.glsl", "512x512"),
                           entry("b", "good.glsl", "32x32")}}};
  tmp.write("m.golden.json", manifest.dump(2));
}

TEST(GoldenIsolation, HungCaseIsAnErrorAndTheRestRun) {
  TempDir tmp;
  write_suite(tmp);
  ASSERT_EQ(run_toyrun("test m.golden.json --update --case a/64x64/t0/egl --case b/32x32/t0/egl",
                       tmp.path())
                .exit_code,
            0);
  CommandResult r = run_toyrun("test m.golden.json --json r.json --junit j.xml", tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;  // a case errored: the suite's failure code, not 6
  const json report = json::parse(read_file(tmp.file("r.json")), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  ASSERT_EQ(report["cases"].size(), 3u);
  EXPECT_EQ(report["cases"][0]["result"], "pass");
  EXPECT_EQ(report["cases"][1]["name"], "h/512x512/t0/egl");
  EXPECT_EQ(report["cases"][1]["result"], "error");
  EXPECT_EQ(report["cases"][1]["messages"][0],
            "timeout: hang.glsl: the shader did not finish a frame within 1 s (stage: compile and "
            "first draw)");
  EXPECT_EQ(report["cases"][2]["result"], "pass");  // rendered by the fresh worker
  EXPECT_EQ(report["exit_code"], 1);
  EXPECT_TRUE(report["devices"].contains("egl"));
  const std::string junit = read_file(tmp.file("j.xml"));
  EXPECT_NE(junit.find("tests=\"3\" failures=\"0\" errors=\"1\""), std::string::npos) << junit;
  EXPECT_NE(junit.find("name=\"b/32x32/t0/egl\""), std::string::npos) << junit;
}

TEST(GoldenIsolation, NoIsolateEndsTheRunAtTheHangWithItsReports) {
  TempDir tmp;
  write_suite(tmp);
  CommandResult r =
      run_toyrun("test m.golden.json --update --no-isolate --json r.json", tmp.path());
  EXPECT_EQ(r.exit_code, 6) << r.err;
  const json report = json::parse(read_file(tmp.file("r.json")), nullptr, false);
  ASSERT_FALSE(report.is_discarded());
  ASSERT_EQ(report["cases"].size(), 2u);  // b never ran
  EXPECT_EQ(report["cases"][0]["result"], "updated");
  EXPECT_EQ(report["cases"][1]["result"], "error");
}

}  // namespace
}  // namespace toyrun::testing
