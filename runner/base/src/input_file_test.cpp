#include "toyrun/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace toyrun {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("toyrun_input_file_" + std::to_string(getpid()));
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
};

std::string reason(const Result<std::string>& r) {
  EXPECT_FALSE(r.ok());
  if (r.ok()) return "";
  EXPECT_EQ(r.error().kind, ErrorKind::kInput);
  return r.error().message;
}

TEST(InputFile, ReadsARegularFileWhole) {
  Scratch s;
  const std::string text = std::string("a\0b\n", 4) + std::string(200000, 'x');
  auto r = read_input_file(s.write("a.glsl", text), kMaxSourceFileBytes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(*r, text);
}

TEST(InputFile, RefusesFoldersFifosAndDevicesWithoutBlocking) {
  Scratch s;
  EXPECT_EQ(reason(read_input_file(s.dir.string(), kMaxSourceFileBytes)), "is a folder");
  const std::string fifo = (s.dir / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // Would block forever if opened for reading without a writer.
  EXPECT_EQ(reason(read_input_file(fifo, kMaxSourceFileBytes)), "is a FIFO, not a regular file");
  EXPECT_EQ(reason(read_input_file("/dev/zero", kMaxSourceFileBytes)),
            "is a device, not a regular file");
  EXPECT_EQ(reason(read_input_file("/dev/urandom", kMaxSourceFileBytes)),
            "is a device, not a regular file");
  EXPECT_EQ(reason(read_input_file((s.dir / "missing").string(), kMaxSourceFileBytes)),
            "no such file");
}

TEST(InputFile, RefusesFilesPastTheLimitBeforeReading) {
  Scratch s;
  const std::string big = s.write("big.glsl", std::string(1025, 'x'));
  EXPECT_EQ(reason(read_input_file(big, 1024)),
            "is 1025 bytes; at most 1024 (1024 bytes) are read");
  EXPECT_TRUE(read_input_file(big, 1025).ok());
  const Status st = check_input_file(big, kMiB);
  EXPECT_TRUE(st.ok());
  EXPECT_EQ(describe_bytes(4 * kMiB), "4 MiB");
}

TEST(InputFile, ASymlinkToARegularFileIsRead) {
  Scratch s;
  const std::string target = s.write("t.glsl", "hello");
  fs::create_symlink(target, s.dir / "link.glsl");
  auto r = read_input_file((s.dir / "link.glsl").string(), 100);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, "hello");
}

}  // namespace
}  // namespace toyrun
