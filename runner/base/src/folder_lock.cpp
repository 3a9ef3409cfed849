#include "toyrun/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace toyrun {
namespace {

Result<int> open_folder(const std::string& folder) {
  const int fd = open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) {
    return make_error(ErrorKind::kInput,
                      folder + ": cannot lock the folder: " + std::strerror(errno));
  }
  return fd;
}

int lock(int fd, int how) {
  int r;
  do {
    r = flock(fd, how);
  } while (r != 0 && errno == EINTR);
  return r;
}

}  // namespace

Result<std::optional<FolderLock>> FolderLock::try_acquire(const std::string& folder) {
  auto fd = open_folder(folder);
  if (!fd) return std::move(fd).error();
  if (lock(*fd, LOCK_EX | LOCK_NB) == 0) return std::optional<FolderLock>(FolderLock(*fd));
  const int err = errno;
  close(*fd);
  if (err == EWOULDBLOCK) return std::optional<FolderLock>();
  return make_error(ErrorKind::kInput, folder + ": cannot lock the folder: " + std::strerror(err));
}

Result<FolderLock> FolderLock::acquire(const std::string& folder,
                                       const std::function<void()>& on_wait) {
  auto now = try_acquire(folder);
  if (!now) return std::move(now).error();
  if (*now) return std::move(**now);
  if (on_wait) on_wait();
  auto fd = open_folder(folder);
  if (!fd) return std::move(fd).error();
  if (lock(*fd, LOCK_EX) != 0) {
    const int err = errno;
    close(*fd);
    return make_error(ErrorKind::kInput, folder + ": cannot lock the folder: " + std::strerror(err));
  }
  return FolderLock(*fd);
}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) close(fd_);
    fd_ = other.fd_;
    other.fd_ = -1;
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) close(fd_);  // closing the last descriptor releases the flock
}

}  // namespace toyrun
