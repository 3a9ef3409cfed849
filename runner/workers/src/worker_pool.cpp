#include "toyrun/harness/worker_pool.hpp"

#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>

#include "toyrun/result.hpp"

namespace toyrun::harness {

[[noreturn]] void serve_requests(int in_fd, int out_fd, const WorkerService& service) {
  // The job running, for the timeout handler (the watchdog's thread); this frame lives until
  // the process ends.
  std::atomic<int> running{-1};
  // A frame past its limit cannot be interrupted: answer for the job, then end the process.
  set_timeout_handler([&running, &service, out_fd](const TimeoutEvent& e) {
    const int index = running.load();
    if (index >= 0 && service.timeout_answer) {
      write_all(out_fd, service.timeout_answer(index, e) + "\n");
    }
    _exit(static_cast<int>(ExitCode::kTimeout));
  });
  LineReader in(in_fd);
  while (auto line = in.next_blocking()) {
    int index = -1;
    if (std::sscanf(line->c_str(), "%d", &index) < 1) break;
    if (index < 0 || static_cast<size_t>(index) >= service.jobs) break;
    running.store(index);
    const std::string answer = service.answer(index, *line);
    running.store(-1);
    write_all(out_fd, answer + "\n");
  }
  _exit(0);  // as main() does: no library teardown
}

struct WorkerPool::Slot {
  std::unique_ptr<WorkerProcess> process;
  std::ptrdiff_t job = -1;  // the job it is running; -1 when idle
  Clock::time_point sent;   // when that job was sent
  double limit_s = 0;       // its limit; 0: none
  bool busy() const { return job >= 0; }
};

struct WorkerPool::Run {
  const std::vector<PoolJob>& jobs;
  const PoolCallbacks& callbacks;
  size_t next = 0;   // the next job to send
  size_t ended = 0;  // answered or lost
};

namespace {

constexpr short kReady = POLLIN | POLLHUP | POLLERR;

}  // namespace

WorkerPool::WorkerPool(WorkerProcess::Serve serve, PoolOptions options) : options_(options) {
  const size_t count = static_cast<size_t>(std::max(1, options.parallelism));
  for (size_t i = 0; i < count; ++i) {
    auto slot = std::make_unique<Slot>();
    slot->process = std::make_unique<WorkerProcess>(
        [this, i, serve](int in_fd, int out_fd) {
          // The other workers' pipe ends: a copy held here would hide their end of file.
          for (size_t j = 0; j < slots_.size(); ++j) {
            if (j != i) slots_[j]->process->close_in_child();
          }
          serve(in_fd, out_fd);
        },
        options.stderr_mode);
    slots_.push_back(std::move(slot));
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &old_sigpipe_);
}

WorkerPool::~WorkerPool() {
  for (auto& slot : slots_) slot->process->stop(options_.kill_at_end);
  sigaction(SIGPIPE, &old_sigpipe_, nullptr);
}

void WorkerPool::run(const std::vector<PoolJob>& jobs, const PoolCallbacks& callbacks) {
  Run run{jobs, callbacks};
  while (run.ended < jobs.size()) {
    dispatch(run);
    wait(run);
  }
}

// Hands the next jobs to idle workers, starting workers as needed.
void WorkerPool::dispatch(Run& run) {
  for (auto& slot : slots_) {
    if (run.next >= run.jobs.size()) return;
    if (slot->busy()) continue;
    const size_t index = run.next++;
    const PoolJob& job = run.jobs[index];
    WorkerProcess& worker = *slot->process;
    if (job.fresh_worker && worker.alive()) worker.stop(true);
    if (!worker.alive() && !worker.start()) {
      LostJob lost;
      lost.loss = JobLoss::kNoWorker;
      lost.error = errno;
      lost.limit_s = job.limit_s;
      lost.sent = Clock::now();
      ++run.ended;
      run.callbacks.on_lost(index, lost);
      continue;
    }
    slot->job = static_cast<std::ptrdiff_t>(index);
    slot->sent = Clock::now();
    slot->limit_s = job.limit_s;
    worker.send(job.request);
  }
}

// Waits for an answer, an end of file or the nearest deadline of the busy workers.
void WorkerPool::wait(Run& run) {
  std::vector<pollfd> fds;
  std::vector<Slot*> owners;
  int wait_ms = -1;
  for (auto& slot : slots_) {
    if (!slot->busy()) continue;
    fds.push_back({slot->process->answer_fd(), POLLIN, 0});
    fds.push_back({slot->process->stderr_fd(), POLLIN, 0});  // poll skips a -1
    owners.push_back(slot.get());
    if (slot->limit_s > 0) {
      // poll takes an int of milliseconds: a deadline past INT_MAX ms (24 days) waits in steps.
      const double left = slot->limit_s * 1000.0 - ms_since(slot->sent);
      const int ms = static_cast<int>(std::clamp(std::ceil(left), 0.0, 2147483647.0));
      wait_ms = wait_ms < 0 ? ms : std::min(wait_ms, ms);
    }
  }
  if (owners.empty()) return;  // every job sent has been answered
  if (poll(fds.data(), fds.size(), wait_ms) < 0 && errno != EINTR) {
    for (Slot* slot : owners) lose(*slot, JobLoss::kEnded, run);
    return;
  }
  for (size_t i = 0; i < owners.size(); ++i) {
    Slot& slot = *owners[i];
    if (fds[2 * i + 1].revents & kReady) slot.process->read_stderr();
    if (fds[2 * i].revents & kReady) {
      read_answers(slot, run);
    } else if (slot.limit_s > 0 && ms_since(slot.sent) >= slot.limit_s * 1000.0) {
      lose(slot, JobLoss::kDeadline, run);
    }
  }
}

void WorkerPool::read_answers(Slot& slot, Run& run) {
  WorkerProcess& worker = *slot.process;
  const bool open = worker.read_answers();
  while (slot.busy()) {
    auto line = worker.take_line();
    if (!line) break;
    const AnswerUse use = run.callbacks.on_answer(static_cast<size_t>(slot.job), *line, slot.sent);
    if (use == AnswerUse::kIgnored) continue;
    if (use == AnswerUse::kUnreadable) return lose(slot, JobLoss::kUnreadable, run);
    slot.job = -1;
    ++run.ended;
    if (use == AnswerUse::kDoneWorkerEnds) {
      worker.stop(true);
      return;
    }
  }
  if (open || !worker.alive()) return;
  if (slot.busy()) return lose(slot, JobLoss::kEnded, run);
  worker.stop(true);
}

// Stops the slot's worker and reports its job lost.
void WorkerPool::lose(Slot& slot, JobLoss loss, Run& run) {
  LostJob lost;
  lost.loss = loss;
  lost.limit_s = slot.limit_s;
  lost.sent = slot.sent;
  lost.wait_status = slot.process->stop(true);
  lost.stderr_tail = slot.process->stderr_tail();
  const auto job = static_cast<size_t>(slot.job);
  slot.job = -1;
  ++run.ended;
  run.callbacks.on_lost(job, lost);
}

}  // namespace toyrun::harness
