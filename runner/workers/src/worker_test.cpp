// The worker-process machinery without GL: answers, a crash with its signal and stderr tail, a
// silent worker stopped at the deadline, a restart; and the golden case answer's round trip.
#include "toyrun/harness/worker.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "toyrun/harness/golden.hpp"

namespace toyrun::harness {
namespace {

// Answers "N*2" for N, crashes (SIGSEGV, after a line on stderr) on 7, never answers 9.
[[noreturn]] void serve_numbers(int in_fd, int out_fd) {
  LineReader in(in_fd);
  while (auto line = in.next_blocking()) {
    const int n = std::atoi(line->c_str());
    if (n == 7) {
      std::fprintf(stderr, "driver: something went wrong\n");
      std::fflush(stderr);
      signal(SIGSEGV, SIG_DFL);  // die of the signal, as a driver crash does (not ASan's report)
      raise(SIGSEGV);
    }
    if (n == 9) pause();
    write_all(out_fd, std::to_string(n * 2) + "\n");
  }
  _exit(0);
}

TEST(WorkerProcess, AnswersCrashesAndDeadlines) {
  WorkerProcess w(serve_numbers, /*forward_stderr=*/false);
  ASSERT_TRUE(w.start());
  std::string line;
  w.send("3");
  ASSERT_EQ(w.wait_line(line, 10000), WorkerProcess::Wait::kLine);
  EXPECT_EQ(line, "6");
  w.send("7");
  EXPECT_EQ(w.wait_line(line, 10000), WorkerProcess::Wait::kEnded);
  const int status = w.stop(true);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGSEGV);
  EXPECT_EQ(w.stderr_tail(), "driver: something went wrong");
  EXPECT_EQ(crash_message(status, w.stderr_tail()),
            "crash: signal 11 (SIGSEGV, Segmentation fault) while running the case; stderr "
            "tail: driver: something went wrong");
  EXPECT_FALSE(w.alive());

  // A fresh worker goes on; one that never answers is found at the deadline and stopped.
  ASSERT_TRUE(w.start());
  w.send("9");
  EXPECT_EQ(w.wait_line(line, 200), WorkerProcess::Wait::kDeadline);
  const int killed = w.stop(true);
  ASSERT_TRUE(WIFSIGNALED(killed));
  EXPECT_EQ(WTERMSIG(killed), SIGKILL);
  EXPECT_EQ(w.stderr_tail(), "");
  ASSERT_TRUE(w.start());
  w.send("21");
  ASSERT_EQ(w.wait_line(line, 10000), WorkerProcess::Wait::kLine);
  EXPECT_EQ(line, "42");
  EXPECT_EQ(WEXITSTATUS(w.stop(false)), 0);  // an idle worker leaves at the end of its input
}

TEST(WorkerProcess, DescribesEnds) {
  EXPECT_EQ(signal_name(SIGABRT), "SIGABRT");
  EXPECT_EQ(signal_name(63), "SIG63");
  EXPECT_EQ(describe_wait_status(3 << 8), "exit status 3");  // WEXITSTATUS layout on Linux
  EXPECT_EQ(crash_message(3 << 8, ""), "crash: exit status 3 while running the case; no stderr");
}

TEST(TailBuffer, KeepsTheLastWholeLines) {
  TailBuffer t(16);
  t.append("first line\n", 11);
  t.append("second line\nthird\n", 18);
  EXPECT_EQ(t.text(), "third");  // "second line\nthird\n" is 18 > 16 bytes: its cut line goes
  TailBuffer small(64);
  small.append("a\nb\n", 4);
  EXPECT_EQ(small.text(), "a\nb");
}

TEST(CaseAnswer, RoundTripsEveryFieldAndNonFiniteNumbers) {
  CaseReport r;
  r.name = "sdf/16x8/t0/egl";
  r.manifest = "m.golden.json";
  r.golden = "golden/sdf/16x8/t0.png";
  r.backend = "egl";
  r.renderer = "llvmpipe";
  r.result = CaseResult::kFail;
  r.messages = {"max_abs 0.5 > max 0", "quote \" and \x01 byte"};
  CheckOutcome o;
  o.check.metric = Metric::kPsnr;
  o.check.channel = CheckChannel::kG;
  o.check.bound = 40;
  o.value = std::numeric_limits<double>::infinity();
  o.ok = true;
  r.checks = {o};
  Comparison m;
  m.max_abs = 0.5;
  m.psnr = std::numeric_limits<double>::infinity();
  m.mean_diff = {0.1, -0.2, 0.3, 0};
  m.worst_x = 3;
  m.worst_y = 4;
  r.comparison = m;
  r.artifacts = {"art/x/actual.png"};
  r.warnings = {"chaotic"};
  r.reused = true;
  r.time_ms = 12.5;
  r.compile_ms = 3;
  r.draw_ms = 4;
  r.simulate_ms = 5;
  r.frames_simulated = 6;
  DeviceInfo d;
  d.renderer = "llvmpipe (LLVM 15)";
  d.max_width = 16384;
  std::map<std::string, DeviceInfo> devices{{"egl", d}};

  const std::string line = encode_case_answer(r, devices);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  std::map<std::string, DeviceInfo> got_devices;
  auto got = decode_case_answer(line, &got_devices);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->name, r.name);
  EXPECT_EQ(got->golden, r.golden);
  EXPECT_EQ(got->result, CaseResult::kFail);
  EXPECT_EQ(got->messages, r.messages);
  ASSERT_EQ(got->checks.size(), 1u);
  EXPECT_EQ(got->checks[0].check.metric, Metric::kPsnr);
  EXPECT_EQ(got->checks[0].check.channel, CheckChannel::kG);
  EXPECT_EQ(got->checks[0].check.bound, 40);
  EXPECT_TRUE(std::isinf(got->checks[0].value));
  ASSERT_TRUE(got->comparison);
  EXPECT_TRUE(std::isinf(got->comparison->psnr));
  EXPECT_EQ(got->comparison->mean_diff[1], -0.2);
  EXPECT_EQ(got->comparison->worst_y, 4);
  EXPECT_EQ(got->artifacts, r.artifacts);
  EXPECT_EQ(got->warnings, r.warnings);
  EXPECT_TRUE(got->reused);
  EXPECT_EQ(got->time_ms, 12.5);
  EXPECT_EQ(got->simulate_ms, 5);
  EXPECT_EQ(got->frames_simulated, 6);
  EXPECT_EQ(got_devices["egl"].renderer, d.renderer);
  EXPECT_EQ(got_devices["egl"].max_width, 16384);

  EXPECT_FALSE(decode_case_answer("not json", nullptr));
  EXPECT_FALSE(decode_case_answer("{\"name\": \"x\"}", nullptr));  // fields missing
}

}  // namespace
}  // namespace toyrun::harness
