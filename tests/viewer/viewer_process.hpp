// What the viewer tests need around `toyrun view`: their own X server (Xvfb on a display number
// it picks itself, -displayfd), the viewer as a child process, and its event log.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace toyrun::testing {

// Xvfb on a free display; stopped with the object.
class Xvfb {
 public:
  Xvfb();
  ~Xvfb();
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
  bool ok() const { return !display_.empty(); }
  const std::string& display() const { return display_; }  // ":N"
  const std::string& error() const { return error_; }

 private:
  pid_t pid_ = -1;
  std::string display_, error_;
};

// A child process with DISPLAY set (or unset when display is empty), stdout and stderr to files.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::string& cwd,
               const std::string& display, const std::string& out_path,
               const std::string& err_path);
  ~ChildProcess();  // SIGTERM if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  bool running();
  // The exit code once it has ended (128 + signal for a signal), or -1 if it has not within
  // `limit`.
  int wait(std::chrono::seconds limit);
  void terminate();
  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  bool reaped_ = false;
};

// The complete lines of a JSON-lines file (a partly written last line is left out).
std::vector<nlohmann::json> read_events(const std::string& path);

// Re-reads the log until `match` holds for an event at index >= `from`; returns its index or -1
// after `limit` (or once `alive` says the viewer has gone).
int wait_for_event(const std::string& path, size_t from,
                   const std::function<bool(const nlohmann::json&)>& match,
                   const std::function<bool()>& alive,
                   std::chrono::seconds limit = std::chrono::seconds(60));

// Runs a command (shell) with DISPLAY set; returns its exit status.
int run_with_display(const std::string& display, const std::string& command);

}  // namespace toyrun::testing
