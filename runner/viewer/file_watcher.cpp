#include "toyrun_viewer/file_watcher.hpp"

#include <sys/inotify.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace toyrun::viewer {
namespace fs = std::filesystem;

namespace {

// Completed writes only: a file re-created empty and then written reports once it is closed,
// so a reload never sees a half-written file.
constexpr uint32_t kMask = IN_CLOSE_WRITE | IN_MOVED_TO | IN_ONLYDIR;

std::string normalized(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) p = path;
  return p.lexically_normal().string();
}

}  // namespace

Result<std::unique_ptr<FileWatcher>> FileWatcher::create() {
  int fd = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd < 0) {
    return make_error(ErrorKind::kRender,
                      std::string("inotify_init1 failed: ") + std::strerror(errno));
  }
  return std::unique_ptr<FileWatcher>(new FileWatcher(fd));
}

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) close(fd_);
}

std::vector<std::string> FileWatcher::watch(const std::vector<std::string>& paths) {
  std::vector<std::string> warnings;
  entries_.clear();
  for (const std::string& given : paths) {
    Entry e;
    e.given = given;
    e.absolute = normalized(given);
    e.pattern = fs::path(e.absolute).filename().string().find("{}") != std::string::npos;
    std::error_code ec;
    e.folder = !e.pattern && fs::is_directory(e.absolute, ec);
    std::string dir = e.folder ? e.absolute : fs::path(e.absolute).parent_path().string();
    bool known =
        std::any_of(dirs_.begin(), dirs_.end(), [&](const auto& d) { return d.second == dir; });
    if (!known) {
      int wd = inotify_add_watch(fd_, dir.c_str(), kMask);
      if (wd < 0) {
        warnings.push_back("cannot watch " + dir + ": " + std::strerror(errno));
        continue;
      }
      dirs_.emplace_back(wd, dir);
    }
    entries_.push_back(std::move(e));
  }
  return warnings;
}

bool FileWatcher::matches(const Entry& e, const std::string& path) const {
  if (e.folder) return fs::path(path).parent_path().string() == e.absolute;
  if (!e.pattern) return path == e.absolute;
  size_t brace = e.absolute.rfind("{}");
  std::string prefix = e.absolute.substr(0, brace), suffix = e.absolute.substr(brace + 2);
  return path.size() > prefix.size() + suffix.size() &&
         path.compare(0, prefix.size(), prefix) == 0 &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0 &&
         path.find('/', prefix.size()) == std::string::npos;
}

std::vector<std::string> FileWatcher::poll() {
  std::vector<std::string> changed;
  alignas(inotify_event) char buffer[16 * 1024];
  for (;;) {
    ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;  // EAGAIN: nothing more queued
    for (char* p = buffer; p < buffer + n;) {
      const auto* ev = reinterpret_cast<const inotify_event*>(p);
      p += sizeof(inotify_event) + ev->len;
      if (ev->len == 0) continue;
      auto dir = std::find_if(dirs_.begin(), dirs_.end(),
                              [&](const auto& d) { return d.first == ev->wd; });
      if (dir == dirs_.end()) continue;
      std::string path = dir->second + "/" + ev->name;
      for (const Entry& e : entries_) {
        if (matches(e, path) &&
            std::find(changed.begin(), changed.end(), e.given) == changed.end()) {
          changed.push_back(e.given);
        }
      }
    }
  }
  return changed;
}

}  // namespace toyrun::viewer
