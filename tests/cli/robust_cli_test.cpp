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

// Every report a person reads on the terminal escapes control bytes: a case's messages in
// `toyrun test` (a shader file name carrying an escape sequence fails to compile), and CLI11's
// own parse errors, which quote the argument given.
TEST(RobustCli, ControlBytesInTestReportsAndParseErrorsAreEscaped) {
  TempDir tmp;
  const std::string name = "e\x1b[2J\x07.glsl";
  tmp.write(name, "void mainImage(out vec4 c, in vec2 f) { c = vec4(undefined_name); }\n");
  const json manifest = {{"golden_dir", "golden"},
                         {"cases",
                          {{{"name", "esc"},
                            {"shader", name},
                            {"size", "8x8"},
                            {"backend", "egl"},
                            {"checks", {{{"metric", "max_abs"}, {"max", 0.0}}}}}}}};
  tmp.write("m.golden.json", manifest.dump());
  CommandResult r = run_toyrun("test m.golden.json", tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x07'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("e\\x1b[2J\\x07.glsl"), std::string::npos) << r.err;

  CommandResult p = run_toyrun("render ok.glsl -o x.png '--\x1b]0;owned\x07'", tmp.path());
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_EQ(p.err.find('\x1b'), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("--\\x1b]0;owned\\x07"), std::string::npos) << p.err;
}

#if defined(__SANITIZE_ADDRESS__)
#define TOYRUN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TOYRUN_ASAN 1
#endif
#endif

// A frame larger than the memory the process may take is a usage error before anything of
// that size is allocated (without the check, the driver's allocation fails or the process is
// killed). `ulimit -v` gives the process 2 GB of address space (about 1.3 GB left when the
// check runs); an 8192x8192 RGBA32F frame needs 2.25 GiB (the target and its read-back, 1 GiB
// each, and the read-back's RGBA8 copy) on llvmpipe.
TEST(RobustCli, AFrameLargerThanTheMemoryAvailableIsRefusedBeforeAllocating) {
#ifdef TOYRUN_ASAN
  GTEST_SKIP() << "ASan reserves terabytes of address space: ulimit -v cannot be used";
#else
  TempDir tmp;
  tmp.write("ok.glsl", "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n");
  const std::string cmd = "cd '" + tmp.path() + "' && ulimit -v 2000000 && '" +
                          std::string(TOYRUN_BINARY) +
                          "' render ok.glsl -o out.exr --float --size 8192x8192 2>err";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_file(tmp.file("err"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("toyrun: target size 8192x8192: the frame needs 2.2 GiB (RGBA32F target, "
                       "read-back and RGBA8 copy, in the software rasterizer's memory), more "
                       "than the "),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp.file("out.exr")));
#endif
}

// --max-file-mb raises the per-file limit for the one run that needs it.
TEST(RobustCli, MaxFileMbReadsAShaderPastTheDefaultLimit) {
  TempDir tmp;
  std::string text = "void mainImage(out vec4 c, in vec2 f) { c = vec4(1); }\n";
  text += "// " + std::string(5 * 1024 * 1024, 'x') + "\n";  // 5 MiB of comment
  tmp.write("big.glsl", text);
  CommandResult without = run_toyrun("render big.glsl -o a.png --size 8x8", tmp.path());
  EXPECT_EQ(without.exit_code, 3) << without.err;
  EXPECT_NE(without.err.find("at most 4194304 (4 MiB) are read"), std::string::npos) << without.err;
  CommandResult with =
      run_toyrun("render big.glsl -o a.png --size 8x8 --max-file-mb 8", tmp.path());
  EXPECT_EQ(with.exit_code, 0) << with.err;
  EXPECT_TRUE(fs::exists(tmp.file("a.png")));
  CommandResult bad = run_toyrun("render big.glsl -o a.png --max-file-mb 0", tmp.path());
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--max-file-mb"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace toyrun::testing
