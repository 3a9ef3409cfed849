// Two `toyrun test --update` of one golden folder at once: the second waits for the first (it
// says so) instead of interleaving their goldens and records, then writes whole goldens that
// the next run passes against.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "test_support.hpp"
#include "toyrun/folder_lock.hpp"

namespace toyrun::testing {
namespace {

TEST(GoldenUpdateLock, ASecondUpdateOfTheFolderWaitsForTheFirst) {
  TempDir tmp;
  tmp.write("good.glsl",
            "void mainImage(out vec4 c, in vec2 f) { c = vec4(f / iResolution.xy, 0.5, 1.0); }\n");
  const nlohmann::json manifest = {
      {"golden_dir", "golden"},
      {"cases",
       {{{"name", "a"}, {"shader", "good.glsl"}, {"size", "16x16"}, {"backend", "egl"},
         {"checks", {{{"metric", "max_abs"}, {"max", 0}}}}}}}};
  tmp.write("m.golden.json", manifest.dump(2));
  std::filesystem::create_directories(tmp.file("golden"));

  // This process holds the folder as a first update would.
  auto held = FolderLock::acquire(tmp.file("golden"));
  ASSERT_TRUE(held.ok()) << held.error().format();
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string cmd = "cd '" + tmp.path() + "' && '" + TOYRUN_BINARY +
                            "' test m.golden.json --update > out.txt 2> err.txt";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  bool waiting = false;
  for (int i = 0; i < 600 && !waiting; ++i) {  // up to 60 s: no speed is asserted
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    waiting = read_file(tmp.file("err.txt")).find("toyrun: waiting for another toyrun test "
                                                  "--update of ") != std::string::npos;
  }
  ASSERT_TRUE(waiting) << read_file(tmp.file("err.txt"));
  EXPECT_FALSE(std::filesystem::exists(tmp.file("golden/a")));  // nothing written while it waits
  *held = FolderLock::acquire(tmp.path()).value();  // releases the golden folder

  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << read_file(tmp.file("err.txt"));
  CommandResult again = run_toyrun("test m.golden.json", tmp.path());
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

}  // namespace
}  // namespace toyrun::testing
