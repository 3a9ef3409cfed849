// An exclusive lock on a folder between processes (flock on the folder itself: no lock file is
// left behind), held while the lock object lives. `toyrun test --update` holds one on each
// golden folder it writes, so two updates of one folder run one after the other instead of
// interleaving their goldens and records. Move-only; released on destruction (or when the
// process ends, however it ends).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

class FolderLock {
 public:
  // Waits until no other process holds `folder`'s lock. `on_wait` is called once, before
  // waiting, when another process holds it (to say so). An input error when the folder cannot
  // be opened.
  static Result<FolderLock> acquire(const std::string& folder,
                                    const std::function<void()>& on_wait = {});
  // Without waiting: an unset result (no error) when another process holds it.
  static Result<std::optional<FolderLock>> try_acquire(const std::string& folder);

  FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace toyrun
