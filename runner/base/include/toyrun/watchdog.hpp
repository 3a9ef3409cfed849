// A time limit for work that cannot be interrupted (a GPU frame that never finishes, a driver
// compile inside the first draw). The library never ends the process: when a limit passes, the
// watchdog calls the process's timeout handler, if the front end installed one (the CLI's writes
// what it must, e.g. the golden report so far, then exits with ExitCode::kTimeout). Without a
// handler the work runs to its end and the caller gets ErrorKind::kTimeout. One waiting thread,
// woken by a condition variable; no polling.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace toyrun {

struct TimeoutEvent {
  std::string message;  // "FILE: frame 0 (compile and first draw) did not finish within 10 s"
  double limit_s = 0;
};
using TimeoutHandler = std::function<void(const TimeoutEvent&)>;

// Process-wide; called on the watchdog's thread while the timed-out work is still running.
void set_timeout_handler(TimeoutHandler handler);

class Watchdog {
 public:
  Watchdog();
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void arm(double seconds, std::string message);
  // Stops the clock; true when the limit passed while armed.
  bool disarm();

 private:
  void run();
  std::mutex mutex_;
  std::condition_variable cv_;
  bool armed_ = false;
  bool stop_ = false;
  bool expired_ = false;
  unsigned generation_ = 0;
  double seconds_ = 0;
  std::string message_;
  std::thread thread_;
};

}  // namespace toyrun
