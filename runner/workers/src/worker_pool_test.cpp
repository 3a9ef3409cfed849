// The worker pool without GL: jobs answered by several workers, a crashed worker replaced and
// the rest of the jobs run, a hung job stopped at its limit, a watchdog's timeout answered by
// the worker before it ends, unreadable and ignored answers, fresh workers for retries.
#include "toyrun/harness/worker_pool.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace toyrun::harness {
namespace {

// "N" is answered "2N PID"; 7 crashes (SIGSEGV, after a line on stderr), 9 never answers, 5
// passes a 50 ms watchdog (answered "timeout 5" by the timeout handler), 8 writes a note line
// and then "bad".
std::string answer(int, const std::string& request) {
  const int n = std::atoi(request.c_str());
  if (n == 7) {
    std::fprintf(stderr, "driver: something went wrong\n");
    std::fflush(stderr);
    signal(SIGSEGV, SIG_DFL);  // die of the signal, as a driver crash does (not ASan's report)
    raise(SIGSEGV);
  }
  if (n == 9) pause();
  if (n == 5) {
    Watchdog watchdog;
    watchdog.arm(0.05, "job 5");
    sleep(10);
  }
  if (n == 8) return std::string("# a note\nbad");
  return std::to_string(2 * n) + " " + std::to_string(getpid());
}

[[noreturn]] void serve(int in_fd, int out_fd) {
  WorkerService service;
  service.jobs = 100;
  service.answer = answer;
  service.timeout_answer = [](int index, const TimeoutEvent& e) {
    return "timeout " + std::to_string(index) + " " + e.message;
  };
  serve_requests(in_fd, out_fd, service);
}

// What the callbacks saw, by job.
struct Seen {
  std::map<size_t, std::string> answers;
  std::map<size_t, LostJob> lost;
  std::map<size_t, double> lost_after_ms;  // from its sending to its loss

  PoolCallbacks callbacks() {
    PoolCallbacks c;
    c.on_answer = [this](size_t job, const std::string& line, Clock::time_point) {
      if (line.rfind("#", 0) == 0) return AnswerUse::kIgnored;
      if (line == "bad") return AnswerUse::kUnreadable;
      EXPECT_FALSE(answers.count(job)) << job;
      answers[job] = line;
      return line.rfind("timeout", 0) == 0 ? AnswerUse::kDoneWorkerEnds : AnswerUse::kDone;
    };
    c.on_lost = [this](size_t job, const LostJob& l) {
      EXPECT_FALSE(lost.count(job)) << job;
      lost[job] = l;
      lost_after_ms[job] = ms_since(l.sent);
    };
    return c;
  }
};

std::vector<PoolJob> requests(std::initializer_list<int> numbers, double limit_s = 0) {
  std::vector<PoolJob> jobs;
  for (int n : numbers) jobs.push_back({std::to_string(n), limit_s, false});
  return jobs;
}

std::string value_of(const std::string& answer) { return answer.substr(0, answer.find(' ')); }
std::string pid_of(const std::string& answer) { return answer.substr(answer.find(' ') + 1); }

PoolOptions quiet(int parallelism) {
  PoolOptions o;
  o.parallelism = parallelism;
  o.stderr_mode = WorkerStderr::kKeep;
  return o;
}

TEST(WorkerPool, ACrashedWorkerIsReplacedAndTheRestOfTheJobsRun) {
  WorkerPool pool(serve, quiet(2));
  Seen seen;
  pool.run(requests({1, 7, 2, 3, 4, 7, 6}), seen.callbacks());
  ASSERT_EQ(seen.answers.size(), 5u);
  EXPECT_EQ(value_of(seen.answers[0]), "2");
  EXPECT_EQ(value_of(seen.answers[2]), "4");
  EXPECT_EQ(value_of(seen.answers[3]), "6");
  EXPECT_EQ(value_of(seen.answers[4]), "8");
  EXPECT_EQ(value_of(seen.answers[6]), "12");
  ASSERT_EQ(seen.lost.size(), 2u);
  for (size_t job : {1u, 5u}) {
    const LostJob& l = seen.lost[job];
    EXPECT_EQ(l.loss, JobLoss::kEnded);
    ASSERT_TRUE(WIFSIGNALED(l.wait_status));
    EXPECT_EQ(WTERMSIG(l.wait_status), SIGSEGV);
    EXPECT_EQ(l.stderr_tail, "driver: something went wrong");
  }
}

TEST(WorkerPool, AHungJobIsStoppedAtItsLimitAndAFreshWorkerGoesOn) {
  WorkerPool pool(serve, quiet(1));
  Seen seen;
  std::vector<PoolJob> jobs = requests({3});
  jobs.push_back({"9", 0.3, false});
  jobs.push_back({"4", 0, false});
  pool.run(jobs, seen.callbacks());
  ASSERT_EQ(seen.lost.size(), 1u);
  const LostJob& l = seen.lost[1];
  EXPECT_EQ(l.loss, JobLoss::kDeadline);
  EXPECT_EQ(l.limit_s, 0.3);
  EXPECT_GE(seen.lost_after_ms[1], 300.0);  // not before its limit
  ASSERT_TRUE(WIFSIGNALED(l.wait_status));
  EXPECT_EQ(WTERMSIG(l.wait_status), SIGKILL);
  ASSERT_EQ(seen.answers.size(), 2u);
  EXPECT_EQ(value_of(seen.answers[2]), "8");
  EXPECT_NE(pid_of(seen.answers[0]), pid_of(seen.answers[2]));  // the hung one was replaced
}

TEST(WorkerPool, AWatchdogTimeoutIsAnsweredAndItsWorkerEnds) {
  WorkerPool pool(serve, quiet(1));
  Seen seen;
  pool.run(requests({3, 5, 4}), seen.callbacks());
  EXPECT_TRUE(seen.lost.empty());
  ASSERT_EQ(seen.answers.size(), 3u);
  EXPECT_EQ(seen.answers[1], "timeout 5 job 5");  // the request's index, its message
  EXPECT_NE(pid_of(seen.answers[0]), pid_of(seen.answers[2]));
}

TEST(WorkerPool, IgnoredLinesWaitAndAnUnreadableAnswerLosesTheJob) {
  WorkerPool pool(serve, quiet(1));
  Seen seen;
  pool.run(requests({3, 8, 4}), seen.callbacks());
  ASSERT_EQ(seen.lost.size(), 1u);
  EXPECT_EQ(seen.lost[1].loss, JobLoss::kUnreadable);
  ASSERT_TRUE(WIFSIGNALED(seen.lost[1].wait_status));
  EXPECT_EQ(WTERMSIG(seen.lost[1].wait_status), SIGKILL);  // stopped by the pool
  ASSERT_EQ(seen.answers.size(), 2u);
  EXPECT_EQ(value_of(seen.answers[2]), "8");
  EXPECT_NE(pid_of(seen.answers[0]), pid_of(seen.answers[2]));
}

TEST(WorkerPool, WorkersStayBetweenRunsUnlessAJobAsksForAFreshOne) {
  WorkerPool pool(serve, quiet(1));
  Seen first, second, fresh;
  pool.run(requests({3}), first.callbacks());
  pool.run(requests({4}), second.callbacks());
  pool.run({{"2", 0, false}, {"6", 0, true}}, fresh.callbacks());
  ASSERT_EQ(first.answers.size(), 1u);
  ASSERT_EQ(second.answers.size(), 1u);
  EXPECT_EQ(pid_of(first.answers[0]), pid_of(second.answers[0]));
  ASSERT_EQ(fresh.answers.size(), 2u);
  EXPECT_EQ(pid_of(fresh.answers[0]), pid_of(second.answers[0]));
  EXPECT_EQ(value_of(fresh.answers[1]), "12");
  EXPECT_NE(pid_of(fresh.answers[0]), pid_of(fresh.answers[1]));
}

}  // namespace
}  // namespace toyrun::harness
