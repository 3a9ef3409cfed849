#include "toyrun/harness/worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace toyrun::harness {

void write_all(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

std::optional<std::string> LineReader::take() {
  size_t nl = buf_.find('\n');
  if (nl == std::string::npos) return std::nullopt;
  std::string line = buf_.substr(0, nl);
  buf_.erase(0, nl + 1);
  return line;
}

bool LineReader::fill() {
  char chunk[65536];
  for (;;) {
    ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buf_.append(chunk, static_cast<size_t>(n));
    return true;
  }
}

std::optional<std::string> LineReader::next_blocking() {
  for (;;) {
    if (auto line = take()) return line;
    if (!fill()) return std::nullopt;
  }
}

std::string signal_name(int sig) {
  struct Named {
    int sig;
    const char* name;
  };
  static const Named kNames[] = {{SIGHUP, "SIGHUP"},   {SIGINT, "SIGINT"},   {SIGQUIT, "SIGQUIT"},
                                 {SIGILL, "SIGILL"},   {SIGTRAP, "SIGTRAP"}, {SIGABRT, "SIGABRT"},
                                 {SIGBUS, "SIGBUS"},   {SIGFPE, "SIGFPE"},   {SIGKILL, "SIGKILL"},
                                 {SIGUSR1, "SIGUSR1"}, {SIGSEGV, "SIGSEGV"}, {SIGUSR2, "SIGUSR2"},
                                 {SIGPIPE, "SIGPIPE"}, {SIGALRM, "SIGALRM"}, {SIGTERM, "SIGTERM"},
                                 {SIGXCPU, "SIGXCPU"}, {SIGXFSZ, "SIGXFSZ"}, {SIGSYS, "SIGSYS"}};
  for (const Named& n : kNames) {
    if (n.sig == sig) return n.name;
  }
  return "SIG" + std::to_string(sig);
}

std::string describe_wait_status(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* text = strsignal(sig);
    return "signal " + std::to_string(sig) + " (" + signal_name(sig) +
           (text ? std::string(", ") + text : std::string()) + ")";
  }
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  return "an unknown end";
}

std::string crash_message(int wait_status, const std::string& stderr_tail) {
  return "crash: " + describe_wait_status(wait_status) + " while running the case" +
         (stderr_tail.empty() ? std::string("; no stderr") : "; stderr tail: " + stderr_tail);
}

void TailBuffer::append(const char* data, size_t n) {
  buf_.append(data, n);
  if (buf_.size() > 2 * keep_) buf_.erase(0, buf_.size() - keep_);
}

std::string TailBuffer::text() const {
  std::string out = buf_.size() > keep_ ? buf_.substr(buf_.size() - keep_) : buf_;
  if (buf_.size() > keep_) {
    size_t nl = out.find('\n');
    if (nl != std::string::npos && nl + 1 < out.size()) out.erase(0, nl + 1);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

namespace {

void close_all(std::initializer_list<int> fds) {
  for (int fd : fds) {
    if (fd >= 0) close(fd);
  }
}

}  // namespace

bool WorkerProcess::start() {
  stop(true);
  const bool piped_stderr = stderr_mode_ != WorkerStderr::kInherit;
  int to[2], from[2], err[2] = {-1, -1};
  if (pipe(to) != 0) return false;
  if (pipe(from) != 0) {
    close_all({to[0], to[1]});
    return false;
  }
  if (piped_stderr && pipe(err) != 0) {
    close_all({to[0], to[1], from[0], from[1]});
    return false;
  }
  std::fflush(nullptr);
  pid_t pid = fork();
  if (pid < 0) {
    close_all({to[0], to[1], from[0], from[1], err[0], err[1]});
    return false;
  }
  if (pid == 0) {
    close_all({to[1], from[0], err[0]});
    if (piped_stderr) {
      dup2(err[1], STDERR_FILENO);
      close(err[1]);
    }
    signal(SIGPIPE, SIG_DFL);
    serve_(to[0], from[1]);
    _exit(0);
  }
  close_all({to[0], from[1], err[1]});
  pid_ = pid;
  to_ = to[1];
  from_ = from[0];
  err_ = err[0];
  reader_.emplace(from_);
  tail_.clear();
  return true;
}

void WorkerProcess::close_in_child() {
  close_all({to_, from_, err_});
  to_ = from_ = err_ = -1;
  pid_ = -1;  // not this process's child: nothing to wait for
}

void WorkerProcess::send(const std::string& line) {
  if (to_ >= 0) write_all(to_, line + "\n");
}

bool WorkerProcess::read_answers() { return reader_ && reader_->fill(); }

void WorkerProcess::drain_stderr(bool until_eof) {
  if (err_ < 0) return;
  char chunk[4096];
  for (;;) {
    if (!until_eof) {
      pollfd p{err_, POLLIN, 0};
      if (poll(&p, 1, 0) <= 0 || !(p.revents & (POLLIN | POLLHUP | POLLERR))) return;
    }
    ssize_t n = ::read(err_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      close(err_);
      err_ = -1;
      return;
    }
    tail_.append(chunk, static_cast<size_t>(n));
    if (stderr_mode_ == WorkerStderr::kForward) {
      write_all(STDERR_FILENO, std::string(chunk, static_cast<size_t>(n)));
    }
  }
}

WorkerProcess::Wait WorkerProcess::wait_line(std::string& line, double limit_ms) {
  const auto t0 = Clock::now();
  for (;;) {
    if (auto l = take_line()) {
      line = std::move(*l);
      return Wait::kLine;
    }
    if (from_ < 0) return Wait::kEnded;
    int wait_ms = -1;
    if (limit_ms >= 0) {
      const double left = limit_ms - ms_since(t0);
      if (left <= 0) return Wait::kDeadline;
      // poll takes an int of milliseconds: a deadline past INT_MAX ms (24 days) waits in steps.
      wait_ms = static_cast<int>(std::min(std::ceil(left), 2147483647.0));
    }
    pollfd fds[2] = {{from_, POLLIN, 0}, {err_, POLLIN, 0}};
    const nfds_t count = err_ >= 0 ? 2 : 1;
    int n = poll(fds, count, wait_ms);
    if (n < 0 && errno != EINTR) return Wait::kEnded;
    if (n <= 0) continue;
    if (count == 2 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) drain_stderr(false);
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) && !read_answers()) {
      if (auto l = take_line()) {
        line = std::move(*l);
        return Wait::kLine;
      }
      return Wait::kEnded;
    }
  }
}

int WorkerProcess::stop(bool kill_it) {
  int status = 0;
  if (pid_ <= 0) return status;
  if (kill_it) ::kill(pid_, SIGKILL);
  if (to_ >= 0) close(to_);
  // End of file once the worker is gone (it holds the only write end): all it wrote is read, and
  // a worker leaving with a full stderr pipe is not left blocked.
  drain_stderr(true);
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  if (from_ >= 0) close(from_);
  pid_ = -1;
  to_ = from_ = -1;
  reader_.reset();
  return status;
}

}  // namespace toyrun::harness
