// run_batch (batch.hpp): the batch's jobs rendered in a pool of worker processes
// (worker_pool.hpp), each answering with its BatchResult as one JSON line.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>

#include "toyrun/clock.hpp"
#include "toyrun/harness/batch.hpp"
#include "toyrun/harness/worker_pool.hpp"
#include "toyrun/session.hpp"

namespace toyrun::harness {
namespace {

// "FILE: ... within 2 s (stage: compile and first draw)" -> "compile and first draw".
std::string stage_of(const std::string& message) {
  const std::string key = "(stage: ";
  size_t a = message.find(key);
  if (a == std::string::npos) return "frame";
  a += key.size();
  size_t b = message.find(')', a);
  return message.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

BatchResult result_base(const RenderJob& job) {
  BatchResult r;
  r.shader = job.spec.shader;
  r.output = job.output;
  return r;
}

BatchResult failed_result(const RenderJob& job, const Error& e) {
  BatchResult r = result_base(job);
  r.status = e.kind == ErrorKind::kTimeout ? BatchStatus::kTimedOut : BatchStatus::kFailed;
  r.exit_code = static_cast<int>(exit_code_for(e.kind));
  r.kind = to_string(e.kind);
  r.message = e.message;
  r.diagnostics = e.diagnostics;
  if (r.status == BatchStatus::kTimedOut) r.stage = stage_of(e.message);
  return r;
}

// One worker's sessions (one per backend, opened by the first job that needs it) and read-back
// storage, reused while the size stays.
struct WorkerState {
  explicit WorkerState(const std::vector<RenderJob>& jobs)
      : pool(jobs.empty() ? ContextOptions{} : jobs.front().spec.context) {}
  SessionPool pool;
  std::map<Backend, bool> opened;
  Image image;
};

BatchResult render_job(WorkerState& state, const RenderJob& job) {
  BatchResult r;
  const auto t0 = Clock::now();
  auto session = state.pool.get(job.spec.context.backend);
  double context_ms = 0;
  if (!state.opened[job.spec.context.backend]) {
    state.opened[job.spec.context.backend] = true;
    context_ms = ms_since(t0);
  }
  if (!session) {
    r = failed_result(job, session.error());
  } else {
    auto stats = render_in_session(**session, job, {}, &state.image);
    if (!stats) {
      r = failed_result(job, stats.error());
    } else {
      r = result_base(job);
      r.status = BatchStatus::kRendered;
      r.load_ms = stats->load_ms;
      r.compile_ms = stats->compile_ms;
      r.first_draw_ms = stats->first_draw_ms;
      r.draw_ms = stats->draw_ms;
      r.encode_ms = stats->encode_ms;
      r.frames_written = stats->frames_written;
      r.compile_mode = stats->compile_mode;
      r.warnings = stats->warnings;
    }
  }
  r.context_ms = context_ms;
  r.total_ms = ms_since(t0);
  return r;
}

[[noreturn]] void worker_main(const std::vector<RenderJob>& jobs, int in_fd, int out_fd) {
  WorkerState state(jobs);
  WorkerService service;
  service.jobs = jobs.size();
  service.answer = [&](int index, const std::string&) {
    return encode_result(render_job(state, jobs[static_cast<size_t>(index)]));
  };
  service.timeout_answer = [&jobs](int index, const TimeoutEvent& e) {
    const RenderJob& job = jobs[static_cast<size_t>(index)];
    return encode_result(failed_result(job, make_error(ErrorKind::kTimeout, e.message)));
  };
  serve_requests(in_fd, out_fd, service);
}

// The parent's limit for one job, beyond the worker's own per-frame watchdog.
double parent_limit_s(const RenderJob& job) {
  const double t = job.spec.timeout_s;
  if (!(t > 0)) return 0;
  const int frames = job.spec.frames ? job.spec.frames->count() : 1;
  return t * (frames + std::max(0, first_frame(job.spec)) + 1) + 10.0;
}

std::string describe_exit(int status) {
  char buf[128];
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    std::snprintf(buf, sizeof buf, "the worker rendering it was killed by signal %d (%s)", sig,
                  name ? name : "?");
  } else if (WIFEXITED(status)) {
    std::snprintf(buf, sizeof buf, "the worker rendering it exited with status %d and no answer",
                  WEXITSTATUS(status));
  } else {
    std::snprintf(buf, sizeof buf, "the worker rendering it ended without an answer");
  }
  return buf;
}

// The result of a job its worker never answered.
BatchResult lost_result(const RenderJob& job, const LostJob& lost) {
  BatchResult r = result_base(job);
  const bool timed_out = lost.loss == JobLoss::kDeadline;
  r.status = timed_out ? BatchStatus::kTimedOut : BatchStatus::kCrashed;
  r.exit_code = static_cast<int>(timed_out ? ExitCode::kTimeout : ExitCode::kRender);
  r.kind = to_string(timed_out ? ErrorKind::kTimeout : ErrorKind::kRender);
  if (lost.loss == JobLoss::kNoWorker) {
    r.message = r.shader + ": no worker process could be started: " + std::strerror(lost.error);
  } else if (timed_out) {
    char why[128];
    std::snprintf(why, sizeof why, "no answer within %.3g s; the worker was stopped", lost.limit_s);
    r.message = r.shader + ": " + why;
    r.stage = "unknown";
  } else {
    r.message = r.shader + ": " + describe_exit(lost.wait_status);
  }
  return r;
}

}  // namespace

std::vector<BatchResult> run_batch(const std::vector<RenderJob>& jobs,
                                   const BatchOptions& options) {
  std::vector<BatchResult> results(jobs.size());
  if (jobs.empty()) return results;
  // LLVM's level is the process's, set before the workers make their contexts: each job draws
  // its own picture, so auto (as fast) is nopt; the first job's request decides.
  (void)plan_compile(jobs.front().opt, Workload{}, {});
  PoolOptions pool_options;
  pool_options.parallelism = std::min<int>(options.workers, static_cast<int>(jobs.size()));
  pool_options.stderr_mode = WorkerStderr::kInherit;
  pool_options.kill_at_end = true;
  WorkerPool pool([&jobs](int in_fd, int out_fd) { worker_main(jobs, in_fd, out_fd); },
                  pool_options);
  std::vector<PoolJob> requests;
  for (size_t i = 0; i < jobs.size(); ++i) {
    requests.push_back({std::to_string(i), parent_limit_s(jobs[i]), false});
  }
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  auto finish = [&](size_t index, BatchResult r, Clock::time_point sent) {
    r.wall_ms = ms_since(sent);
    results[index] = std::move(r);
    ++done;
    if (options.on_result) options.on_result(results[index], done, total);
  };
  PoolCallbacks callbacks;
  callbacks.on_answer = [&](size_t index, const std::string& line, Clock::time_point sent) {
    auto r = decode_result(line);
    if (!r) return AnswerUse::kIgnored;
    const bool timed_out = r->status == BatchStatus::kTimedOut;
    finish(index, std::move(r).value(), sent);
    // The worker ends itself after a timeout.
    return timed_out ? AnswerUse::kDoneWorkerEnds : AnswerUse::kDone;
  };
  callbacks.on_lost = [&](size_t index, const LostJob& lost) {
    finish(index, lost_result(jobs[index], lost), lost.sent);
  };
  pool.run(requests, callbacks);
  return results;
}

}  // namespace toyrun::harness
