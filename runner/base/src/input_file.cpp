#include "toyrun/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace toyrun {
namespace {

Error input_error(const std::string& why) { return make_error(ErrorKind::kInput, why); }

// What a stat says about a path that cannot be read as a regular file (empty: it can).
std::string kind_problem(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "is a folder";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a regular file";
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

std::string too_large(uint64_t size, uint64_t max_bytes) {
  return "is " + std::to_string(size) + " bytes; at most " + std::to_string(max_bytes) + " (" +
         describe_bytes(max_bytes) + ") are read";
}

Status stat_problem(int error) {
  if (error == ENOENT || error == ENOTDIR) return Status(input_error("no such file"));
  if (error == EACCES) return Status(input_error("cannot be read"));
  return Status(input_error(std::strerror(error)));
}

}  // namespace

std::string describe_bytes(uint64_t bytes) {
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

Status check_input_file(const std::string& path, uint64_t max_bytes) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0) return stat_problem(errno);
  if (std::string why = kind_problem(st); !why.empty()) return Status(input_error(why));
  if (static_cast<uint64_t>(st.st_size) > max_bytes) {
    return Status(input_error(too_large(static_cast<uint64_t>(st.st_size), max_bytes)));
  }
  return Status::success();
}

Result<std::string> read_input_file(const std::string& path, uint64_t max_bytes) {
  if (Status s = check_input_file(path, max_bytes); !s) return std::move(s).error();
  // O_NONBLOCK: should the path have become a FIFO since the stat, open does not wait for a
  // writer; the fstat below then refuses it.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    if (error == EACCES) return input_error("cannot be read");
    return stat_problem(error).error();
  }
  struct stat st {};
  std::string why;
  if (fstat(fd, &st) != 0) {
    why = std::strerror(errno);
  } else {
    why = kind_problem(st);
  }
  std::string text;
  if (why.empty()) {
    text.reserve(static_cast<size_t>(st.st_size));
    char buffer[1 << 16];
    while (true) {
      const ssize_t n = read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        why = std::string("read failed: ") + std::strerror(errno);
        break;
      }
      if (n == 0) break;
      if (text.size() + static_cast<size_t>(n) > max_bytes) {
        why = too_large(text.size() + static_cast<size_t>(n), max_bytes);
        break;
      }
      text.append(buffer, static_cast<size_t>(n));
    }
  }
  close(fd);
  if (!why.empty()) return input_error(why);
  return text;
}

namespace {
InputLimits g_input_limits;
}  // namespace

const InputLimits& input_limits() { return g_input_limits; }

void set_input_limits(const InputLimits& limits) { g_input_limits = limits; }

InputLimits input_limits_of_at_least(uint64_t mib) {
  const uint64_t bytes = mib * kMiB;
  InputLimits l;
  l.source_file = std::max(l.source_file, bytes);
  l.source_total = std::max(l.source_total, 4 * bytes);
  l.manifest = std::max(l.manifest, bytes);
  l.image_file = std::max(l.image_file, bytes);
  return l;
}

}  // namespace toyrun
