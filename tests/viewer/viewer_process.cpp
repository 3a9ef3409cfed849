#include "viewer_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

namespace toyrun::testing {
namespace {

using Clock = std::chrono::steady_clock;

void redirect(int fd, const std::string& path) {
  int f = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (f >= 0) {
    dup2(f, fd);
    close(f);
  }
}

}  // namespace

Xvfb::Xvfb() {
  int fds[2];
  if (pipe(fds) != 0) {
    error_ = "pipe failed";
    return;
  }
  pid_ = fork();
  if (pid_ == 0) {
    close(fds[0]);
    redirect(STDOUT_FILENO, "/dev/null");
    redirect(STDERR_FILENO, "/dev/null");
    std::string fd = std::to_string(fds[1]);
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "640x480x24", "-nolisten",
           "tcp", "-noreset", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  // Xvfb writes the display number it chose once it accepts connections.
  std::string text;
  auto deadline = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < deadline && text.find('\n') == std::string::npos) {
    pollfd p{fds[0], POLLIN, 0};
    if (::poll(&p, 1, 200) > 0) {
      char buf[32];
      ssize_t n = read(fds[0], buf, sizeof buf);
      if (n <= 0) break;  // Xvfb ended (not installed: exec failed)
      text.append(buf, static_cast<size_t>(n));
    }
  }
  close(fds[0]);
  if (text.find('\n') == std::string::npos) {
    error_ = "Xvfb did not start (is the xvfb package installed?)";
    return;
  }
  display_ = ":" + text.substr(0, text.find('\n'));
}

Xvfb::~Xvfb() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::string& cwd,
                           const std::string& display, const std::string& out_path,
                           const std::string& err_path) {
  pid_ = fork();
  if (pid_ == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    if (display.empty()) {
      unsetenv("DISPLAY");
      unsetenv("WAYLAND_DISPLAY");
    } else {
      setenv("DISPLAY", display.c_str(), 1);
      unsetenv("WAYLAND_DISPLAY");
    }
    redirect(STDOUT_FILENO, out_path);
    redirect(STDERR_FILENO, err_path);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
}

ChildProcess::~ChildProcess() {
  terminate();
  wait(std::chrono::seconds(10));
  if (!reaped_ && pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

bool ChildProcess::running() {
  if (reaped_ || pid_ <= 0) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

int ChildProcess::wait(std::chrono::seconds limit) {
  auto deadline = Clock::now() + limit;
  while (running() && Clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!reaped_) return -1;
  if (WIFEXITED(status_)) return WEXITSTATUS(status_);
  if (WIFSIGNALED(status_)) return 128 + WTERMSIG(status_);
  return -1;
}

void ChildProcess::terminate() {
  if (running()) kill(pid_, SIGTERM);
}

std::vector<nlohmann::json> read_events(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  std::vector<nlohmann::json> events;
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    auto j = nlohmann::json::parse(text.substr(start, nl - start), nullptr, false);
    if (!j.is_discarded()) events.push_back(std::move(j));
  }
  return events;
}

int wait_for_event(const std::string& path, size_t from,
                   const std::function<bool(const nlohmann::json&)>& match,
                   const std::function<bool()>& alive, std::chrono::seconds limit) {
  auto deadline = Clock::now() + limit;
  for (;;) {
    bool was_alive = alive();
    std::vector<nlohmann::json> events = read_events(path);
    for (size_t i = from; i < events.size(); ++i) {
      if (match(events[i])) return static_cast<int>(i);
    }
    if (!was_alive || Clock::now() > deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int run_with_display(const std::string& display, const std::string& command) {
  std::string cmd = "DISPLAY=" + display + " " + command;
  int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace toyrun::testing
