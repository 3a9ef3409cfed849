// Issue 14, through the binary: golden cache keys that cannot collide, outputs that keep their
// mode, missing output folders, and no temporary files left by a signal.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "test_support.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

int red_at_origin(const std::string& path) {
  auto img = read_image(path, ReadAs::kRGBA8);
  EXPECT_TRUE(img.ok()) << path << ": " << (img.ok() ? "" : img.error().message);
  return img.ok() ? img->bytes[0] : -1;
}

TEST(RobustCli, TimesThatPercentGMergedAreTwoRendersAndTwoGoldens) {
  TempDir tmp;
  // iTime is a float: 1000000 and 1000001 are both exact, so the red channel is 0 and 1.
  tmp.write("t.glsl",
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(iTime - 1000000.0, 0, 0, 1); }\n");
  const json manifest = {{"golden_dir", "golden"},
                         {"cases",
                          {{{"name", "t"},
                            {"shader", "t.glsl"},
                            {"size", "4x4"},
                            {"times", {1000000, 1000001}},
                            {"checks", {{{"metric", "max_abs"}, {"max", 0}}}}}}}};
  tmp.write("t.golden.json", manifest.dump(2));
  CommandResult r = run_toyrun("test t.golden.json --update", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(red_at_origin(tmp.file("golden/t/4x4/t1e+06.png")), 0);
  EXPECT_EQ(red_at_origin(tmp.file("golden/t/4x4/t1000001.png")), 255);
}

TEST(RobustCli, CasesDatedApartAreRenderedApart) {
  TempDir tmp;
  // iDate.y is the month 0-11: January 0, June 5 (5/11 -> 116 of 255).
  tmp.write("d.glsl",
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(iDate.y / 11.0, 0, 0, 1); }\n");
  json entry = {{"shader", "d.glsl"},
                {"size", "4x4"},
                {"time", 1},
                {"checks", {{{"metric", "max_abs"}, {"max", 0}}}}};
  json jan = entry, jun = entry;
  jan["name"] = "jan";
  jan["date"] = "2025-01-01";
  jun["name"] = "jun";
  jun["date"] = "2025-06-15";
  tmp.write("d.golden.json", json{{"golden_dir", "golden"}, {"cases", {jan, jun}}}.dump(2));
  CommandResult r = run_toyrun("test d.golden.json --update", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(red_at_origin(tmp.file("golden/jan/4x4/t1.png")), 0);
  EXPECT_EQ(red_at_origin(tmp.file("golden/jun/4x4/t1.png")), 116);
}

TEST(RobustCli, ReplacingAnOutputKeepsItsMode) {
  TempDir tmp;
  tmp.write("ok.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  ASSERT_EQ(run_toyrun("render ok.glsl -o x.png --size 4x4", tmp.path()).exit_code, 0);
  ASSERT_EQ(chmod(tmp.file("x.png").c_str(), 0600), 0);
  CommandResult r = run_toyrun("render ok.glsl -o x.png --size 4x4", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  struct stat st {};
  ASSERT_EQ(stat(tmp.file("x.png").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(RobustCli, MissingOutputFoldersAreCreated) {
  TempDir tmp;
  tmp.write("ok.glsl", "void mainImage(out vec4 c, in vec2 p) { c = vec4(1); }\n");
  CommandResult r = run_toyrun("render ok.glsl -o a/b/c.png --size 4x4", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(tmp.file("a/b/c.png")));
}

// A long float sequence (EXR encoding dominates), stopped by SIGINT or SIGTERM at several
// points: no `.f0001.exr.tmp.PID.RAND` may be left, and the process dies of the signal. (A
// background job of a non-interactive shell ignores SIGINT: env restores its default first.)
TEST(RobustCli, ASignalDuringASequenceLeavesNoTemporaryFiles) {
  TempDir tmp;
  tmp.write("anim.glsl",
            "void mainImage(out vec4 c, in vec2 p) { c = vec4(sin(p.x * 0.1 + iTime), "
            "cos(p.y * 0.07 - iTime), fract(p.x * p.y * 1e-4 + iTime), 1); }\n");
  int runs = 0;
  for (const char* sig : {"INT", "TERM"}) {
    for (const char* delay : {"0.8", "1.3", "1.9"}) {
      const std::string dir = tmp.file(std::string(sig) + delay);
      fs::create_directories(dir);
      const std::string cmd = "cd '" + dir + "' && (env --default-signal=INT '" +
                              std::string(TOYRUN_BINARY) +
                              "' render ../anim.glsl -o f%04d.exr --float --size 1024x1024 "
                              "--frames 0:400 >/dev/null 2>&1 & pid=$!; sleep " +
                              delay + "; kill -" + sig + " $pid; wait $pid; echo $? > rc)";
      ASSERT_EQ(std::system(cmd.c_str()), 0);
      ++runs;
      const std::string rc = read_file(dir + "/rc");
      EXPECT_EQ(std::atoi(rc.c_str()), 128 + (std::string(sig) == "INT" ? 2 : 15)) << rc;
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(name.find(".tmp."), std::string::npos)
            << sig << " after " << delay << " s: " << name;
      }
    }
  }
  EXPECT_EQ(runs, 6);
}

}  // namespace
}  // namespace toyrun::testing
