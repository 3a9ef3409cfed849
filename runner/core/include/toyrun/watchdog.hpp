// A time limit for work that cannot be interrupted (a GPU frame that never finishes): when the
// limit passes, the process prints `message` and exits with ExitCode::kTimeout. One waiting
// thread, woken by a condition variable; no polling.
#pragma once

#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace toyrun {

class Watchdog {
 public:
  Watchdog();
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  void arm(double seconds, std::string message);
  void disarm();

 private:
  void run();
  std::mutex mutex_;
  std::condition_variable cv_;
  bool armed_ = false;
  bool stop_ = false;
  unsigned generation_ = 0;
  double seconds_ = 0;
  std::string message_;
  std::thread thread_;
};

}  // namespace toyrun
