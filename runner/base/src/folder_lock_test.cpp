// FolderLock: one holder at a time, across open file descriptions (and so across processes);
// released when the holder goes; a missing folder is an input error naming it.
#include "toyrun/folder_lock.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

namespace toyrun {
namespace {

std::string temp_folder() {
  char tmpl[] = "/tmp/toyrun-lock-XXXXXX";
  return mkdtemp(tmpl);
}

TEST(FolderLock, OneHolderAtATimeThenReleased) {
  const std::string dir = temp_folder();
  {
    auto held = FolderLock::acquire(dir);
    ASSERT_TRUE(held.ok()) << held.error().format();
    auto second = FolderLock::try_acquire(dir);
    ASSERT_TRUE(second.ok()) << second.error().format();
    EXPECT_FALSE(second->has_value());  // held by the first
    FolderLock moved = std::move(*held);  // still held after a move
    auto third = FolderLock::try_acquire(dir);
    ASSERT_TRUE(third.ok());
    EXPECT_FALSE(third->has_value());
  }
  auto after = FolderLock::try_acquire(dir);
  ASSERT_TRUE(after.ok());
  EXPECT_TRUE(after->has_value());  // released with its holder
  std::filesystem::remove_all(dir);
}

TEST(FolderLock, AnotherProcessWaitsForTheHolder) {
  const std::string dir = temp_folder();
  auto held = FolderLock::acquire(dir);
  ASSERT_TRUE(held.ok());
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // A forked child shares the parent's descriptors, and with them the parent's lock: close
    // them (another process holds its own), keeping the pipe.
    for (int fd = 3; fd < 1024; ++fd) {
      if (fd != pipe_fds[1]) close(fd);
    }
    // Busy while the parent holds it; acquire() says so once, then waits for the release.
    bool waited = false;
    auto lock = FolderLock::acquire(dir, [&] {
      waited = true;
      (void)!write(pipe_fds[1], "w", 1);
    });
    _exit(lock.ok() && waited ? 0 : 1);
  }
  char c = 0;
  ASSERT_EQ(read(pipe_fds[0], &c, 1), 1);  // the child is waiting
  EXPECT_EQ(c, 'w');
  *held = FolderLock::acquire(temp_folder()).value();  // releases dir's lock
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::filesystem::remove_all(dir);
}

TEST(FolderLock, AMissingFolderIsAnInputErrorNamingIt) {
  auto lock = FolderLock::acquire("/nonexistent/goldens");
  ASSERT_FALSE(lock.ok());
  EXPECT_EQ(lock.error().kind, ErrorKind::kInput);
  EXPECT_EQ(lock.error().message,
            "/nonexistent/goldens: cannot lock the folder: No such file or directory");
}

}  // namespace
}  // namespace toyrun
