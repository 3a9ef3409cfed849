// Live reload: which of a set of files changed, from inotify. The parent directory of every
// watched file is watched, not the file itself, so a file that an editor deletes and re-creates
// (or replaces by a rename) keeps being watched. No thread: poll() reads the non-blocking
// descriptor once per frame of the viewer's loop.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "toyrun/result.hpp"

namespace toyrun::viewer {

class FileWatcher {
 public:
  static Result<std::unique_ptr<FileWatcher>> create();
  ~FileWatcher();
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;

  // Replaces the set of watched paths. Each is a file, a folder (any file in it counts) or a
  // cube-map pattern holding "{}" (any file of that name with something in place of {}).
  // Relative paths resolve against the working directory. A path whose folder does not exist
  // is skipped (a warning in the result's list).
  std::vector<std::string> watch(const std::vector<std::string>& paths);

  // Drains what inotify has queued without blocking: the watched paths (as given to watch())
  // whose file was written and closed, created by a rename, or re-created since the last call.
  std::vector<std::string> poll();

  int fd() const { return fd_; }

 private:
  explicit FileWatcher(int fd) : fd_(fd) {}
  struct Entry {
    std::string given;     // as passed to watch()
    std::string absolute;  // normalized absolute path (pattern or folder included)
    bool folder = false;
    bool pattern = false;
  };
  bool matches(const Entry& entry, const std::string& path) const;
  int fd_ = -1;
  std::vector<Entry> entries_;
  std::vector<std::pair<int, std::string>> dirs_;  // inotify watch descriptor -> folder
};

}  // namespace toyrun::viewer
