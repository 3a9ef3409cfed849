// `toyrun test` with its cases in a worker process (golden.hpp, run_golden_suite_isolated): the
// parent keeps the report; a hung or crashed case is recorded and a fresh worker goes on.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

#include "toyrun/clock.hpp"
#include "toyrun/harness/golden.hpp"
#include "toyrun/harness/json_number.hpp"
#include "toyrun/harness/worker_pool.hpp"
#include "toyrun/render_spec.hpp"

namespace toyrun {
namespace {

using nlohmann::json;

json comparison_json(const Comparison& m) {
  return {json_number(m.max_abs),
          json_number(m.rmse),
          json_number(m.psnr),
          json_number(m.ssim),
          json_number(m.fraction_over),
          {json_number(m.mean_diff[0]), json_number(m.mean_diff[1]), json_number(m.mean_diff[2]),
           json_number(m.mean_diff[3])},
          {json_number(m.stddev_diff[0]), json_number(m.stddev_diff[1]),
           json_number(m.stddev_diff[2]), json_number(m.stddev_diff[3])},
          m.worst_x,
          m.worst_y};
}

Comparison comparison_from(const json& j) {
  Comparison m;
  m.max_abs = number_from_json(j.at(0));
  m.rmse = number_from_json(j.at(1));
  m.psnr = number_from_json(j.at(2));
  m.ssim = number_from_json(j.at(3));
  m.fraction_over = number_from_json(j.at(4));
  for (size_t i = 0; i < 4; ++i) {
    m.mean_diff[i] = number_from_json(j.at(5).at(i));
    m.stddev_diff[i] = number_from_json(j.at(6).at(i));
  }
  m.worst_x = j.at(7).get<int>();
  m.worst_y = j.at(8).get<int>();
  return m;
}

CaseReport error_report(const GoldenCase& c, const std::string& message) {
  CaseReport r;
  r.name = c.name;
  r.manifest = c.manifest;
  r.golden = c.error.empty() ? c.golden_path() : "";
  r.backend = to_string(c.spec.context.backend);
  r.result = CaseResult::kError;
  r.messages.push_back(message);
  return r;
}

// The worker: requests "INDEX ATTEMPT", answered with encode_case_answer's line.
[[noreturn]] void serve_cases(const std::vector<GoldenCase>& cases, const SuiteOptions& options,
                              int in_fd, int out_fd) {
  SuiteOptions worker_options = options;  // the callbacks belong to the parent
  worker_options.on_case_start = nullptr;
  worker_options.on_case = nullptr;
  SessionPool sessions;
  GoldenCaseRunner runner(sessions, worker_options);
  SuiteReport suite;
  harness::WorkerService service;
  service.jobs = cases.size();
  service.answer = [&](int index, const std::string& request) {
    int attempt = 0;
    std::sscanf(request.c_str(), "%*d %d", &attempt);
    CaseReport r = runner.run(cases[static_cast<size_t>(index)], suite, attempt);
    return encode_case_answer(r, suite.devices);
  };
  service.timeout_answer = [&cases](int index, const TimeoutEvent& e) {
    CaseReport r = error_report(cases[static_cast<size_t>(index)], "timeout: " + e.message);
    json j = json::parse(encode_case_answer(r, {}));
    j["worker_ends"] = true;
    return j.dump();
  };
  harness::serve_requests(in_fd, out_fd, service);
}

// The parent's limit for one case, beyond the worker's own watchdog: 0 = none.
double parent_limit_s(const GoldenCase& c, const SuiteOptions& options) {
  const double t = c.spec.timeout_s;
  if (!(t > 0)) return 0;
  const double renders = options.chaos_perturb != 0 ? 2 : 1;
  return t * (std::max(0, first_frame(c.spec)) + 2) * renders + 10.0;
}

}  // namespace

std::string encode_case_answer(const CaseReport& r,
                               const std::map<std::string, DeviceInfo>& devices) {
  json checks = json::array();
  for (const CheckOutcome& o : r.checks) {
    checks.push_back({static_cast<int>(o.check.metric), static_cast<int>(o.check.channel),
                      json_number(o.check.bound), json_number(o.check.threshold),
                      json_number(o.value), o.ok});
  }
  json devs = json::object();
  for (const auto& [name, d] : devices) {
    devs[name] = {d.backend,      d.vendor,    d.renderer,  d.version,
                  d.glsl_version, d.max_width, d.max_height};
  }
  json j = {{"name", r.name},
            {"manifest", r.manifest},
            {"golden", r.golden},
            {"backend", r.backend},
            {"renderer", r.renderer},
            {"result", static_cast<int>(r.result)},
            {"messages", r.messages},
            {"checks", checks},
            {"artifacts", r.artifacts},
            {"warnings", r.warnings},
            {"reused", r.reused},
            {"times", {r.time_ms, r.compile_ms, r.simulate_ms, r.draw_ms}},
            {"frames_simulated", r.frames_simulated},
            {"devices", devs}};
  if (r.comparison) j["comparison"] = comparison_json(*r.comparison);
  if (!r.baseline_file.empty()) j["baseline_file"] = r.baseline_file;
  if (r.accepted) {
    const Baseline& b = *r.accepted;
    j["accepted"] = {b.file, b.renderer, b.cpu_vendor, b.accepted, b.backend};
  }
  // A message may hold any byte a shader's name or the driver gave: never fail the answer.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::optional<CaseReport> decode_case_answer(const std::string& line,
                                             std::map<std::string, DeviceInfo>* devices) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("name")) return std::nullopt;
  try {
    CaseReport r;
    r.name = j.at("name").get<std::string>();
    r.manifest = j.at("manifest").get<std::string>();
    r.golden = j.at("golden").get<std::string>();
    r.backend = j.at("backend").get<std::string>();
    r.renderer = j.at("renderer").get<std::string>();
    const int result = j.at("result").get<int>();
    if (result < 0 || result > static_cast<int>(CaseResult::kSkipped)) return std::nullopt;
    r.result = static_cast<CaseResult>(result);
    r.messages = j.at("messages").get<std::vector<std::string>>();
    for (const json& o : j.at("checks")) {
      CheckOutcome c;
      c.check.metric = static_cast<Metric>(o.at(0).get<int>());
      c.check.channel = static_cast<CheckChannel>(o.at(1).get<int>());
      c.check.bound = number_from_json(o.at(2));
      c.check.threshold = number_from_json(o.at(3));
      c.value = number_from_json(o.at(4));
      c.ok = o.at(5).get<bool>();
      r.checks.push_back(c);
    }
    r.artifacts = j.at("artifacts").get<std::vector<std::string>>();
    r.warnings = j.at("warnings").get<std::vector<std::string>>();
    r.reused = j.at("reused").get<bool>();
    const json& t = j.at("times");
    r.time_ms = number_from_json(t.at(0));
    r.compile_ms = number_from_json(t.at(1));
    r.simulate_ms = number_from_json(t.at(2));
    r.draw_ms = number_from_json(t.at(3));
    r.frames_simulated = j.at("frames_simulated").get<int>();
    if (j.contains("comparison")) r.comparison = comparison_from(j.at("comparison"));
    if (j.contains("baseline_file")) r.baseline_file = j.at("baseline_file").get<std::string>();
    if (j.contains("accepted")) {
      const json& a = j.at("accepted");
      r.accepted = Baseline{a.at(0).get<std::string>(), a.at(1).get<std::string>(),
                            a.at(2).get<std::string>(), a.at(3).get<std::string>(),
                            a.at(4).get<std::string>()};
    }
    if (devices) {
      for (const auto& [name, d] : j.at("devices").items()) {
        DeviceInfo info;
        info.backend = d.at(0).get<std::string>();
        info.vendor = d.at(1).get<std::string>();
        info.renderer = d.at(2).get<std::string>();
        info.version = d.at(3).get<std::string>();
        info.glsl_version = d.at(4).get<std::string>();
        info.max_width = d.at(5).get<int>();
        info.max_height = d.at(6).get<int>();
        (*devices)[name] = info;
      }
    }
    return r;
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

namespace {

// The report of an attempt whose worker never answered.
CaseReport lost_report(const GoldenCase& c, const harness::LostJob& lost) {
  switch (lost.loss) {
    case harness::JobLoss::kNoWorker:
      return error_report(c, std::string("crash: no worker process could be started: ") +
                                 std::strerror(lost.error));
    case harness::JobLoss::kDeadline: {
      char why[160];
      std::snprintf(why, sizeof why, "timeout: no answer within %.3g s; the worker was stopped",
                    lost.limit_s);
      return error_report(c, why);
    }
    case harness::JobLoss::kUnreadable:
      return error_report(c, harness::crash_message(lost.wait_status, lost.stderr_tail) +
                                 " (its answer was unreadable)");
    case harness::JobLoss::kEnded:
      break;
  }
  return error_report(c, harness::crash_message(lost.wait_status, lost.stderr_tail));
}

// Attempt `n` of case `i` in the pool's worker (a retry in a fresh one: nothing the failed
// attempt left, caches or GL state, stays); a skipped case needs no worker.
CaseReport run_attempt(harness::WorkerPool& pool, const GoldenCase& c, size_t i, int n,
                       const SuiteOptions& options, SuiteReport& suite) {
  const auto started = Clock::now();
  CaseReport r;
  if (c.error.empty() && !c.skip_reason.empty()) {  // as the runner would
    r = error_report(c, "skipped: " + c.skip_reason);
    r.result = CaseResult::kSkipped;
    return r;
  }
  harness::PoolCallbacks callbacks;
  callbacks.on_answer = [&](size_t, const std::string& line, Clock::time_point) {
    std::optional<CaseReport> answer = decode_case_answer(line, &suite.devices);
    if (!answer) return harness::AnswerUse::kUnreadable;
    r = std::move(*answer);
    return json::parse(line, nullptr, false).value("worker_ends", false)
               ? harness::AnswerUse::kDoneWorkerEnds
               : harness::AnswerUse::kDone;
  };
  callbacks.on_lost = [&](size_t, const harness::LostJob& lost) { r = lost_report(c, lost); };
  pool.run({{std::to_string(i) + " " + std::to_string(n), parent_limit_s(c, options), n > 0}},
           callbacks);
  if (r.time_ms == 0) r.time_ms = ms_since(started);
  return r;
}

void run_cases(const std::vector<GoldenCase>& cases, const SuiteOptions& options,
               SuiteReport& suite) {
  harness::WorkerPool pool(
      [&cases, &options](int in_fd, int out_fd) { serve_cases(cases, options, in_fd, out_fd); },
      harness::PoolOptions{});
  for (size_t i = 0; i < cases.size(); ++i) {
    const GoldenCase& c = cases[i];
    if (options.on_case_start) options.on_case_start(c);
    CaseReport r = run_with_retries(
        c, options, [&](int n) { return run_attempt(pool, c, i, n, options, suite); });
    suite.cases.push_back(std::move(r));
    if (options.on_case) options.on_case(suite.cases.back());
  }
}

}  // namespace

SuiteReport run_golden_suite_isolated(const std::vector<GoldenCase>& cases,
                                      const SuiteOptions& options) {
  const auto t0 = Clock::now();
  SuiteReport suite;
  run_cases(cases, options, suite);  // its worker is gone when it returns
  suite.wall_ms = ms_since(t0);
  return suite;
}

}  // namespace toyrun
