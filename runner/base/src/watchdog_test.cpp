// The watchdog's contract: a limit that passes while armed calls the process's handler once,
// with the message and limit given, and disarm() says it expired; disarmed in time, nothing is
// called. Thread-safe under rearming from the caller (the ThreadSanitizer leg runs these).
#include "toyrun/watchdog.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace toyrun {
namespace {

struct HandlerProbe {
  std::atomic<int> calls{0};
  std::mutex mutex;
  TimeoutEvent last;
  HandlerProbe() {
    set_timeout_handler([this](const TimeoutEvent& e) {
      std::lock_guard<std::mutex> lock(mutex);
      last = e;
      ++calls;
    });
  }
  ~HandlerProbe() { set_timeout_handler(nullptr); }
};

// Waits (up to 10 s: no speed is asserted) until the handler has run `n` times.
bool wait_for_calls(const HandlerProbe& probe, int n) {
  for (int i = 0; i < 1000 && probe.calls.load() < n; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return probe.calls.load() >= n;
}

TEST(Watchdog, ALimitThatPassesCallsTheHandlerOnceAndDisarmSaysSo) {
  HandlerProbe probe;
  Watchdog dog;
  dog.arm(0.01, "a.glsl: the shader did not finish a frame within 0.01 s");
  ASSERT_TRUE(wait_for_calls(probe, 1));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(probe.calls.load(), 1);  // once, not again while still armed
  {
    std::lock_guard<std::mutex> lock(probe.mutex);
    EXPECT_EQ(probe.last.message, "a.glsl: the shader did not finish a frame within 0.01 s");
    EXPECT_DOUBLE_EQ(probe.last.limit_s, 0.01);
  }
  EXPECT_TRUE(dog.disarm());
  EXPECT_FALSE(dog.disarm());  // the expiry was reported once
}

TEST(Watchdog, DisarmedInTimeNothingIsCalled) {
  HandlerProbe probe;
  Watchdog dog;
  for (int i = 0; i < 100; ++i) {
    dog.arm(60.0, "never");
    EXPECT_FALSE(dog.disarm());
  }
  EXPECT_EQ(probe.calls.load(), 0);
}

TEST(Watchdog, RearmingFromAnotherThreadAfterAnExpiryWorks) {
  HandlerProbe probe;
  Watchdog dog;
  std::thread caller([&] {
    for (int i = 1; i <= 3; ++i) {
      dog.arm(0.005, "frame " + std::to_string(i));
      ASSERT_TRUE(wait_for_calls(probe, i));
      EXPECT_TRUE(dog.disarm());
    }
  });
  caller.join();
  EXPECT_EQ(probe.calls.load(), 3);
  std::lock_guard<std::mutex> lock(probe.mutex);
  EXPECT_EQ(probe.last.message, "frame 3");
}

}  // namespace
}  // namespace toyrun
