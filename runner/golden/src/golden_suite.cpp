// What both suite runners (golden_runner.cpp in process, golden_isolated.cpp in a worker)
// share: the retry policy and its test seam's parser, and the case results and suite counts.
#include <algorithm>
#include <cctype>
#include <string>

#include "toyrun/harness/golden.hpp"

namespace toyrun {

FailHook parse_fail_hook(const char* value) {
  FailHook hook;
  if (!value || !*value) return hook;
  const std::string text = value;
  const size_t colon = text.find(':');
  const std::string count = text.substr(0, colon);
  if (count.empty() || count.size() > 2 ||
      !std::all_of(count.begin(), count.end(), [](unsigned char ch) { return std::isdigit(ch); })) {
    return hook;
  }
  if (colon != std::string::npos) {
    const std::string mode = text.substr(colon + 1);
    if (mode != "crash" && mode != "fail") return hook;
    hook.crash = mode == "crash";
  }
  hook.attempts = std::stoi(count);
  return hook;
}

int allowed_retries(const GoldenCase& c, const SuiteOptions& options) {
  if (options.update || !c.error.empty() || !c.skip_reason.empty()) return 0;
  int n = std::clamp(options.retries, 0, kMaxRetries);
  if (!c.flaky_reason.empty()) n = std::max(n, c.flaky_retries);
  return n;
}

CaseReport run_with_retries(const GoldenCase& c, const SuiteOptions& options,
                            const std::function<CaseReport(int attempt)>& attempt) {
  const int retries = allowed_retries(c, options);
  CaseReport r = attempt(0);
  std::vector<std::string> notes;
  double total_ms = r.time_ms;
  int done = 1;
  while ((r.result == CaseResult::kFail || r.result == CaseResult::kError) && done <= retries) {
    notes.push_back("attempt " + std::to_string(done) + ": " + to_string(r.result) + ": " +
                    (r.messages.empty() ? std::string("-") : r.messages.front()));
    r = attempt(done);
    total_ms += r.time_ms;
    ++done;
  }
  r.attempts = done;
  r.retry_notes = notes;
  r.time_ms = total_ms;
  if (!c.flaky_reason.empty()) r.known_flaky = c.flaky_reason;
  std::vector<std::string> lead;
  if (done > 1 && r.result == CaseResult::kPass) {
    r.result = CaseResult::kFlaky;
    std::string line = "flaky: passed on attempt " + std::to_string(done) + " of at most " +
                       std::to_string(retries + 1);
    for (const std::string& n : notes) line += "; " + n;
    lead.push_back(line);
  } else if (done > 1) {
    lead.push_back(
        "failed " + std::to_string(done) + " attempts; earlier: " + notes.front() +
        (notes.size() > 1 ? " (and " + std::to_string(notes.size() - 1) + " more)" : ""));
  }
  if (!c.flaky_reason.empty() && r.result != CaseResult::kSkipped) {
    lead.push_back("known flaky (manifest): " + c.flaky_reason);
  }
  // The failure's own messages stay first (reports quote the first one as the failure).
  if (r.result == CaseResult::kFlaky) {
    r.messages.insert(r.messages.begin(), lead.begin(), lead.end());
  } else {
    r.messages.insert(r.messages.end(), lead.begin(), lead.end());
  }
  return r;
}

const char* to_string(CaseResult result) {
  switch (result) {
    case CaseResult::kPass:
      return "pass";
    case CaseResult::kFail:
      return "fail";
    case CaseResult::kError:
      return "error";
    case CaseResult::kUpdated:
      return "updated";
    case CaseResult::kFlaky:
      return "flaky";
    case CaseResult::kSkipped:
      return "skipped";
  }
  return "?";
}

const CheckOutcome* CaseReport::worst() const {
  const CheckOutcome* worst = nullptr;
  for (const CheckOutcome& o : checks) {
    if (!worst || (!o.ok && worst->ok) ||
        (o.ok == worst->ok && o.budget_used() > worst->budget_used())) {
      worst = &o;
    }
  }
  return worst;
}

int SuiteReport::count(CaseResult result) const {
  return static_cast<int>(std::count_if(cases.begin(), cases.end(),
                                        [&](const CaseReport& c) { return c.result == result; }));
}

int SuiteReport::exit_code() const {
  if (!manifest_errors.empty()) return static_cast<int>(ExitCode::kInput);
  if (count(CaseResult::kFail) + count(CaseResult::kError) > 0) {  // not kFlaky, kSkipped
    return static_cast<int>(ExitCode::kTestFailed);
  }
  return 0;
}

}  // namespace toyrun
