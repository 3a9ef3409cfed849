#include "toyrun/watchdog.hpp"

#include <algorithm>
#include <chrono>

namespace toyrun {
namespace {

std::mutex& handler_mutex() {
  static std::mutex m;
  return m;
}
TimeoutHandler& handler() {
  static TimeoutHandler h;
  return h;
}

}  // namespace

void set_timeout_handler(TimeoutHandler h) {
  std::lock_guard<std::mutex> lock(handler_mutex());
  handler() = std::move(h);
}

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
    expired_ = false;
    ++generation_;
    seconds_ = seconds;
    message_ = std::move(message);
  }
  cv_.notify_all();
}

bool Watchdog::disarm() {
  bool expired = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    expired = expired_;
    armed_ = false;
    expired_ = false;
    ++generation_;
  }
  cv_.notify_all();
  return expired;
}

void Watchdog::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (!armed_) {
      cv_.wait(lock, [this] { return stop_ || armed_; });
      continue;
    }
    const unsigned gen = generation_;
    // A limit past about 30 years is no limit (and would overflow the clock).
    const double seconds = std::min(seconds_, 1e9);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(seconds));
    const bool changed =
        cv_.wait_until(lock, deadline, [&] { return stop_ || generation_ != gen; });
    if (changed) continue;
    expired_ = true;
    armed_ = false;
    TimeoutEvent event{message_, seconds_};
    lock.unlock();
    {
      std::lock_guard<std::mutex> hl(handler_mutex());
      if (handler()) handler()(event);
    }
    lock.lock();
  }
}

}  // namespace toyrun
