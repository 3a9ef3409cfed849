// The atomic writer's temporary files: created beside the output, tracked for a front end's
// signal handler, renamed over the output when complete, and the leftovers of dead writers
// removed.
#include "temp_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

std::string quoted(const std::string& path) { return "'" + path + "'"; }

Error input_error(std::string message) { return make_error(ErrorKind::kInput, std::move(message)); }

std::string errno_text(int error) { return std::strerror(error); }

// The temporary files being written, for a front end's SIGINT/SIGTERM/SIGHUP handler to remove
// (remove_pending_temp_files): a sequence stopped by Ctrl+C leaves no `.NAME.tmp.PID.RAND`
// behind (no final file is ever partial: it appears only by rename). The handler may only use
// async-signal-safe calls, so
// the paths live in static buffers and each slot's state is a lock-free atomic:
// 0 free, 1 being filled or emptied, 2 holds a path the handler may unlink.
constexpr int kTempSlots = 16;
struct TempSlot {
  std::atomic<int> state{0};
  char path[4096] = {};
};
TempSlot g_temp_slots[kTempSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads these");

// The slot now holding `path` (-1: none free or the path is too long; the file is then only
// not cleaned up on a signal).
int track_temp(const std::string& path) {
  if (path.size() >= sizeof(TempSlot::path)) return -1;
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = 0;
    if (g_temp_slots[i].state.compare_exchange_strong(expected, 1)) {
      std::memcpy(g_temp_slots[i].path, path.c_str(), path.size() + 1);
      g_temp_slots[i].state.store(2);
      return i;
    }
  }
  return -1;
}

void untrack_temp(int slot) {
  if (slot >= 0) g_temp_slots[slot].state.store(0);
}

// The PID of a `.NAME.tmp.PID.XXXXXXXX` file name, or -1 when the name has another form.
long temp_file_pid(const std::string& name) {
  if (name.size() < 16 || name[0] != '.') return -1;
  const size_t dot = name.size() - 9;  // before the 8 hex digits
  if (name[dot] != '.') return -1;
  for (size_t i = dot + 1; i < name.size(); ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(name[i]))) return -1;
  }
  const size_t tmp = name.rfind(".tmp.", dot - 1);
  if (tmp == std::string::npos || tmp == 0 || tmp + 5 >= dot) return -1;
  long pid = 0;
  for (size_t i = tmp + 5; i < dot; ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 1000000000) return -1;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid > 0 ? pid : -1;
}

// Once per folder and process (a sequence of 10000 frames scans its folder once).
void remove_stale_temps_once(const std::string& dir) {
  static std::mutex mutex;
  static std::vector<std::string> done;
  const std::string key = dir.empty() ? "." : dir;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (const std::string& d : done) {
      if (d == key) return;
    }
    done.push_back(key);
  }
  remove_stale_temps(key);
}

}  // namespace

// Creates `.<name>.tmp.<pid>.<random>` beside `path`, exclusively.
Result<TempFile> create_temp_beside(const std::string& path) {
  size_t slash = path.find_last_of('/');
  std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty()) return input_error("cannot write " + quoted(path) + ": not a file name");
  remove_stale_temps_once(dir);
  uint64_t seed =
      static_cast<uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
      reinterpret_cast<uintptr_t>(&seed);
  for (int attempt = 0; attempt < 32; ++attempt) {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;  // PCG step
    char suffix[64];
    std::snprintf(suffix, sizeof suffix, ".tmp.%ld.%08x", static_cast<long>(getpid()),
                  static_cast<unsigned>(seed >> 32));
    TempFile temp{dir + "." + name + suffix, -1, -1};
    temp.fd = open(temp.path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (temp.fd >= 0) {
      temp.slot = track_temp(temp.path);
      return temp;
    }
    if (errno != EEXIST) {
      return input_error("cannot write " + quoted(path) + ": " + errno_text(errno));
    }
  }
  return input_error("cannot write " + quoted(path) + ": cannot create a unique temporary file");
}

void remove_temp(const TempFile& temp) {
  unlink(temp.path.c_str());
  untrack_temp(temp.slot);
}

// Renames `temp` over `path`; removes `temp` when that fails. A file replaced keeps its mode
// (a 600 file stays 600); a new one gets the umask's.
Status commit_temp(const TempFile& temp, const std::string& path) {
  struct stat old {};
  if (stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    chmod(temp.path.c_str(), old.st_mode & 07777);
  }
  if (std::rename(temp.path.c_str(), path.c_str()) != 0) {
    int error = errno;
    remove_temp(temp);
    return input_error("cannot write " + quoted(path) + ": " + errno_text(error));
  }
  untrack_temp(temp.slot);
  return Status::success();
}

int remove_stale_temps(const std::string& dir, double min_age_s) {
  std::error_code ec;
  std::filesystem::directory_iterator it(dir.empty() ? "." : dir, ec);
  if (ec) return 0;
  const auto now = std::filesystem::file_time_type::clock::now();
  int removed = 0;
  for (; it != std::filesystem::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::filesystem::directory_entry& entry = *it;
    const std::string name = entry.path().filename().string();
    const long pid = temp_file_pid(name);
    if (pid < 0 || !entry.is_regular_file(ec)) continue;
    if (pid == static_cast<long>(getpid())) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours
    const auto mtime = std::filesystem::last_write_time(entry.path(), ec);
    if (ec || std::chrono::duration<double>(now - mtime).count() < min_age_s) continue;
    if (std::filesystem::remove(entry.path(), ec)) ++removed;
  }
  return removed;
}

// `data` in a temporary file beside `path` (commit_temp renames it over `path`).
Result<TempFile> stage_bytes(const std::string& path, const void* data, size_t size) {
  Result<TempFile> temp = create_temp_beside(path);
  if (!temp) return std::move(temp).error();
  const char* p = static_cast<const char*>(data);
  size_t left = size;
  int error = 0;
  while (left > 0) {
    ssize_t n = write(temp->fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (close(temp->fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    remove_temp(*temp);
    return input_error("cannot write " + quoted(path) + ": " + errno_text(error));
  }
  return temp;
}

Status write_bytes_atomic(const std::string& path, const void* data, size_t size) {
  Result<TempFile> temp = stage_bytes(path, data, size);
  if (!temp) return std::move(temp).error();
  return commit_temp(*temp, path);
}

void remove_pending_temp_files() {
  for (TempSlot& slot : g_temp_slots) {
    if (slot.state.load() == 2) unlink(slot.path);
  }
}

}  // namespace toyrun
