// A pool of worker processes (worker.hpp): what `toyrun render` with several shaders (batch.hpp)
// and `toyrun test` (golden_isolated.cpp) share to run jobs where a hang or a crash cannot take
// the caller along.
//
// The parent sends each job to an idle worker as one request line and waits for its answer line;
// a worker that dies without answering, answers what the caller cannot read or says nothing for
// longer than the job's limit is stopped and its job reported lost; the next job gets a fresh
// worker, so the rest of the jobs run. In the worker, serve_requests() answers the requests one
// at a time and, when a frame passes its watchdog's limit, answers for the job and ends.
#pragma once

#include <signal.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "toyrun/clock.hpp"
#include "toyrun/harness/worker.hpp"
#include "toyrun/watchdog.hpp"

namespace toyrun::harness {

// ---- In the worker process.

// What a worker does with a request "INDEX[ REST]" (INDEX names one of `jobs` jobs).
struct WorkerService {
  size_t jobs = 0;
  // The answer line (no '\n') for the request of job `index`, the whole request line with it.
  std::function<std::string(int index, const std::string& request)> answer;
  // The answer for the job running when a frame passed its limit (called on the watchdog's
  // thread); the worker ends after writing it.
  std::function<std::string(int index, const TimeoutEvent& event)> timeout_answer;
};

// Reads requests from `in_fd` and writes one answer line each to `out_fd` until the end of its
// input or a request naming no job; then, or after a timeout's answer, ends the process (_exit:
// no library teardown, as main() does).
[[noreturn]] void serve_requests(int in_fd, int out_fd, const WorkerService& service);

// ---- In the parent.

struct PoolJob {
  std::string request;        // the line sent to the worker (without '\n')
  double limit_s = 0;         // how long the parent waits for its answer; 0: no limit
  bool fresh_worker = false;  // run it in a worker started for it (a retry: nothing stays)
};

// How a job ended without an answer.
enum class JobLoss {
  kNoWorker,    // no worker process could be started (pipe or fork failed: `error` is errno)
  kEnded,       // the worker ended (died, or left) without answering
  kUnreadable,  // its answer was unreadable (on_answer said kUnreadable); the worker was stopped
  kDeadline,    // no answer within the job's limit; the worker was stopped
};

struct LostJob {
  JobLoss loss = JobLoss::kEnded;
  int wait_status = 0;      // kEnded, kUnreadable: the stopped worker's wait status
  std::string stderr_tail;  // kEnded, kUnreadable: its last stderr (WorkerStderr kForward, kKeep)
  int error = 0;            // kNoWorker: errno
  double limit_s = 0;       // the job's limit
  Clock::time_point sent;   // when the job was sent (kNoWorker: when that failed)
};

// What an answer line is to the caller.
enum class AnswerUse {
  kDone,            // the job's answer
  kDoneWorkerEnds,  // the job's answer, and its worker ends (it is stopped)
  kIgnored,         // not an answer: the job waits on
  kUnreadable,      // a bad answer: the job is lost (kUnreadable)
};

struct PoolCallbacks {
  // An answer line from the worker running job `job` (an index into run()'s list), `sent` when
  // the job was sent.
  std::function<AnswerUse(size_t job, const std::string& line, Clock::time_point sent)> on_answer;
  std::function<void(size_t job, const LostJob& lost)> on_lost;
};

struct PoolOptions {
  int parallelism = 1;  // workers running side by side (at least 1)
  WorkerStderr stderr_mode = WorkerStderr::kForward;
  // At the pool's end, idle workers are stopped with SIGKILL (true) or by closing their input.
  bool kill_at_end = false;
};

class WorkerPool {
 public:
  // `serve` runs in each worker (as WorkerProcess's). While the pool lives, a write to a worker
  // that just died does not end this process (SIGPIPE is ignored, and restored after).
  WorkerPool(WorkerProcess::Serve serve, PoolOptions options);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Runs `jobs`, in their order, on up to `parallelism` workers (started as needed; workers
  // stay for the next run()), and returns when each job is answered or lost. The callbacks run
  // in this process, one at a time.
  void run(const std::vector<PoolJob>& jobs, const PoolCallbacks& callbacks);

 private:
  struct Slot;
  struct Run;
  void dispatch(Run& run);
  void wait(Run& run);
  void read_answers(Slot& slot, Run& run);
  void lose(Slot& slot, JobLoss loss, Run& run);

  std::vector<std::unique_ptr<Slot>> slots_;
  PoolOptions options_;
  struct sigaction old_sigpipe_ {};
};

}  // namespace toyrun::harness
