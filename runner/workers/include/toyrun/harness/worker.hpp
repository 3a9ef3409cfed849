// Worker processes: the machinery `toyrun render` (several shaders, batch.hpp) and `toyrun test`
// (golden_isolated.cpp) share to run work where a hang or a crash cannot take the caller along.
//
// A hung GL draw cannot be interrupted inside its process (watchdog.hpp) and a driver crash ends
// the process it happens in, so the parent never creates a GL context: it forks a worker before
// any context exists (Mesa's threads do not survive a fork), sends it item indices over a pipe,
// one per line, and reads one answer line per item. The worker's stderr comes through a pipe: the
// parent copies it to its own stderr and keeps the last few KB, the "stderr tail" of a crash.
#pragma once

#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>

#include "toyrun/clock.hpp"

namespace toyrun::harness {

// Writes all of `data` (EINTR retried); stops quietly when the other end is gone.
void write_all(int fd, const std::string& data);

// Reads '\n'-terminated lines from a descriptor.
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}
  std::optional<std::string> take();  // one complete buffered line, without reading
  bool fill();                        // one read(); false at end of file or on an error
  std::optional<std::string> next_blocking();

 private:
  int fd_;
  std::string buf_;
};

// "SIGSEGV" for 11, "SIG37" for a number without a name here.
std::string signal_name(int sig);
// How a worker that gave no answer ended, from its wait status: "signal 11 (SIGSEGV,
// Segmentation fault)", "exit status 3" or "an unknown end".
std::string describe_wait_status(int status);

// The error text of an item whose worker ended without answering: "crash: signal 11 (SIGSEGV,
// Segmentation fault) while running the case; stderr tail: <tail>" ("; no stderr" without one).
std::string crash_message(int wait_status, const std::string& stderr_tail);

// The last `keep` bytes of a stream, from the start of a line where one begins inside it.
class TailBuffer {
 public:
  explicit TailBuffer(size_t keep = 2048) : keep_(keep) {}
  void append(const char* data, size_t n);
  std::string text() const;  // trailing newlines removed; "" when nothing came
  void clear() { buf_.clear(); }

 private:
  size_t keep_;
  std::string buf_;
};

// Where a worker's stderr goes: through a pipe, kept for stderr_tail() and copied to this
// process's stderr (kForward) or only kept (kKeep); or straight to this process's (kInherit: no
// tail).
enum class WorkerStderr { kForward, kKeep, kInherit };

// One worker process. `serve(in_fd, out_fd)` runs in the child (its stderr already on the pipe)
// and must not return normally without _exit; start() returns false when pipe() or fork() fails.
class WorkerProcess {
 public:
  using Serve = std::function<void(int in_fd, int out_fd)>;
  WorkerProcess(Serve serve, WorkerStderr stderr_mode)
      : serve_(std::move(serve)), stderr_mode_(stderr_mode) {}
  explicit WorkerProcess(Serve serve, bool forward_stderr = true)
      : WorkerProcess(std::move(serve),
                      forward_stderr ? WorkerStderr::kForward : WorkerStderr::kKeep) {}
  ~WorkerProcess() { stop(true); }
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  bool start();
  bool alive() const { return pid_ > 0; }
  void send(const std::string& line);  // a '\n' is added

  enum class Wait { kLine, kEnded, kDeadline };
  // Waits for the next answer line for at most `limit_ms` (< 0: no limit), copying the worker's
  // stderr meanwhile. kEnded: the answer pipe closed (the worker died or left).
  Wait wait_line(std::string& line, double limit_ms);
  // Ends the worker (SIGKILL when `kill_it`, else by closing its input) and returns its wait
  // status; what it wrote to stderr before is in stderr_tail().
  int stop(bool kill_it);
  std::string stderr_tail() const { return tail_.text(); }

  // For a caller that polls several workers at once (WorkerPool): the answer pipe and the
  // stderr pipe to poll (-1 when closed or not a pipe), and what to do when they are ready.
  int answer_fd() const { return from_; }
  int stderr_fd() const { return err_; }
  // One answer line already read, without reading.
  std::optional<std::string> take_line() { return reader_ ? reader_->take() : std::nullopt; }
  bool read_answers();  // one read() of the answer pipe; false at its end of file
  void read_stderr() { drain_stderr(false); }
  // In a child forked by another worker's start(): closes this worker's pipe ends, so that the
  // copies do not hide their end of file from this worker and from the parent.
  void close_in_child();

 private:
  void drain_stderr(bool until_eof);

  Serve serve_;
  WorkerStderr stderr_mode_;
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1, err_ = -1;
  std::optional<LineReader> reader_;
  TailBuffer tail_;
};

}  // namespace toyrun::harness
