#include "toyrun/watchdog.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "toyrun/result.hpp"

namespace toyrun {

Watchdog::Watchdog() : thread_([this] { run(); }) {}

Watchdog::~Watchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void Watchdog::arm(double seconds, std::string message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    armed_ = true;
    ++generation_;
    seconds_ = seconds;
    message_ = std::move(message);
  }
  cv_.notify_all();
}

void Watchdog::disarm() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    armed_ = false;
    ++generation_;
  }
  cv_.notify_all();
}

void Watchdog::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!armed_) {
      cv_.wait(lock, [this] { return stop_ || armed_; });
      continue;
    }
    unsigned gen = generation_;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds_);
    bool changed = cv_.wait_until(lock, deadline, [&] { return stop_ || generation_ != gen; });
    if (!changed) {
      std::fprintf(stderr, "%s\n", message_.c_str());
      std::fflush(stderr);
      _exit(static_cast<int>(ExitCode::kTimeout));
    }
  }
}

}  // namespace toyrun
