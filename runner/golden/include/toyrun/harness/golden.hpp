// `toyrun test` as a library call: render golden cases in one process (one GL context per
// backend, compiled programs and decoded textures reused through the Renderer's caches) and check
// each render against its golden image. Only `update` ever writes goldens.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "toyrun/folder_lock.hpp"
#include "toyrun/harness/golden_baselines.hpp"
#include "toyrun/harness/golden_check.hpp"
#include "toyrun/harness/golden_manifest.hpp"
#include "toyrun/metrics.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/session.hpp"

namespace toyrun {

// kFlaky: failed, then passed on a retry (--retries, or a case the manifest lists as flaky); it
// does not fail the run but is counted and reported apart. kSkipped: listed in the manifest's
// "skip" (not rendered).
enum class CaseResult { kPass, kFail, kError, kUpdated, kFlaky, kSkipped };
const char* to_string(CaseResult result);

struct CaseReport {
  std::string name, manifest, golden;
  std::string backend;   // "egl" / "osmesa"
  std::string renderer;  // GL_RENDERER of the context that drew it
  CaseResult result = CaseResult::kError;
  std::vector<std::string> messages;  // one line each: failed checks, errors, notes
  std::vector<CheckOutcome> checks;
  std::optional<Comparison> comparison;  // when the golden was compared
  std::vector<std::string> artifacts;    // files written for a failure
  // Not failures: e.g. the chaos probe's "chaotic at its tolerance" (SuiteOptions::chaos_perturb).
  std::vector<std::string> warnings;
  bool reused = false;  // the image of an earlier case was reused (the shader is not animated)
  // The golden file the render passed against: the primary golden or an accepted baseline
  // beside it (accepted then holds its entry); empty when none passed or none was compared.
  std::string baseline_file;
  std::optional<Baseline> accepted;
  int attempts = 1;                      // renders of the case (retries + 1)
  std::vector<std::string> retry_notes;  // per failed attempt before the last: why it failed
  std::string known_flaky;               // the manifest's reason when it lists the case as flaky
  double time_ms = 0;
  // Where a render's time went: GL compile + link (0 when the program was cached by an earlier
  // case), the frames run before a feedback scene's frame, and the frame's draw (llvmpipe
  // generates the shader's code inside the first draw of a new program).
  double compile_ms = 0, simulate_ms = 0, draw_ms = 0;
  int frames_simulated = 0;

  // The check that used most of its tolerance (the failed one first); nullptr without checks.
  const CheckOutcome* worst() const;
};

struct SuiteOptions {
  bool update = false;
  // With update: keep the primary golden and add (or replace) an accepted baseline for this
  // machine's renderer and CPU vendor, unless the render already passes against one of them.
  // Without it, update replaces the primary and, when its pixels change, removes the accepted
  // baselines beside it (they showed the old image).
  bool add_baseline = false;
  // A failed or errored case is rendered again up to this many times (never with update); one
  // that then passes is kFlaky. A case listed as flaky in its manifest gets at least its
  // entry's retries.
  int retries = 0;
  std::string artifacts_dir = "artifacts/golden";  // per failed case: DIR/<case name>/
  // When set, a context whose GL_RENDERER does not contain this fails its cases (guards
  // calibration runs, e.g. "softpipe" under GALLIUM_DRIVER=softpipe).
  std::string require_renderer;
  std::string version = "";  // toyrun version for records; empty: the core's
  // --chaos-check: each compared case is rendered again with sin, cos, pow... scaled by
  // (1 + this) (Scene::perturb) and warns when that render fails the case's own checks against
  // the unperturbed one: its golden cannot hold across GPUs. 0 = off.
  double chaos_perturb = 0;
  std::function<void(const GoldenCase&)> on_case_start;  // called before each case
  std::function<void(const CaseReport&)> on_case;        // called after each case
  // A test seam, none by default: called after each attempt's render (in the process that
  // renders: the worker when isolated) with the attempt (0 first); a message fails the attempt
  // with it. Never called with update. toyrun test sets it for the tests of --retries
  // (runner/cli/cmd_test.cpp, from FailHook).
  std::function<std::optional<std::string>(int attempt)> fail_attempt;
};

// Which part of a suite a run is (`toyrun test --shard`), for `toyrun report merge` to check
// that the reports it joins are the shards of one suite: the report's "shard" object.
struct ShardInfo {
  int index = 1, count = 1;  // K/N
  size_t suite_cases = 0;    // the cases of the whole selection, every shard together
  std::string suite_id;      // suite_id() of their names
};
// FNV-1a (hex) of the sorted case names: equal for the shards of one checkout and selection.
std::string suite_id(std::vector<std::string> case_names);

struct SuiteReport {
  std::vector<CaseReport> cases;
  std::map<std::string, DeviceInfo> devices;  // by backend name
  std::vector<std::string> manifest_errors;   // unusable manifest files
  double wall_ms = 0;
  std::optional<ShardInfo> shard;  // the report's "shard"; toyrun test always sets it

  int count(CaseResult result) const;
  // 3 when a manifest file was unusable, else 1 when a case failed or errored, else 0 (flaky and
  // skipped cases do not fail the run).
  int exit_code() const;
};

// Before an update: the lock of every golden folder the cases write (created if missing), taken
// in a fixed order, so that two updates of one folder run one after the other (the second
// waits; `on_wait` is told the folder first). Hold the result until the run has finished.
Result<std::vector<FolderLock>> lock_golden_folders(
    const std::vector<GoldenCase>& cases,
    const std::function<void(const std::string& folder)>& on_wait = {});

// Renders every case through the caller's sessions (one per backend, opened on first use).
SuiteReport run_golden_suite(SessionPool& sessions, const std::vector<GoldenCase>& cases,
                             const SuiteOptions& options);

// One case at a time, keeping what run_golden_suite keeps between cases (the render cache of
// identical renders, the goldens written by --update). `suite.devices` is filled as contexts open.
class SuiteRunner;
class GoldenCaseRunner {
 public:
  GoldenCaseRunner(SessionPool& sessions, const SuiteOptions& options);
  ~GoldenCaseRunner();
  // attempt > 0 (a retry) renders again instead of reusing an earlier render of the same key.
  CaseReport run(const GoldenCase& c, SuiteReport& suite, int attempt = 0);

 private:
  std::unique_ptr<SuiteRunner> impl_;
};

// The retry policy: how many times a failed attempt of `c` may be rendered again (0 with
// update, for a manifest error or a skipped case; else options.retries, at least the flaky
// entry's retries for a case listed as flaky).
int allowed_retries(const GoldenCase& c, const SuiteOptions& options);
// Runs attempt(0), and while the result is a failure or an error and retries are left,
// attempt(1), attempt(2)...: the last attempt's report, with attempts, retry_notes (one line per
// earlier attempt) and time_ms summed; a pass after a failure becomes kFlaky with a message
// "flaky: passed on attempt K of K; attempt 1: ..." (and "known flaky: REASON" for a listed
// case); a failure after retries gets "failed N attempts". Used by both suite runners.
CaseReport run_with_retries(const GoldenCase& c, const SuiteOptions& options,
                            const std::function<CaseReport(int attempt)>& attempt);

// The value of the CLI's test seam TOYRUN_TEST_FAIL_ATTEMPTS=N[:crash] (docs/golden.md), read
// by toyrun test into SuiteOptions::fail_attempt: the first N attempts of every case fail after
// their render ("fail", the default) or kill their process with SIGKILL ("crash"); for the
// tests of --retries only. {0, false} when null or unreadable.
struct FailHook {
  int attempts = 0;
  bool crash = false;
};
FailHook parse_fail_hook(const char* value);

// run_golden_suite in a worker process (golden_isolated.cpp; the machinery of worker.hpp): the
// calling process never creates a GL context (call it before any exists) and keeps the report.
// The cases go, in order, to one long-lived worker, so its render and program caches still help.
// A case whose frame passes its time limit ("timeout: <the watchdog's message>"), whose worker
// says nothing for timeout_s x (frames simulated + 2) x (2 with the chaos check) + 10 s
// ("timeout: no answer within N s; the worker was stopped") or whose worker dies ("crash:
// signal 11 (SIGSEGV, ...) while running the case; stderr tail: ...") is an error; a fresh
// worker takes the next case and the suite goes on. on_case_start / on_case run in the caller.
SuiteReport run_golden_suite_isolated(const std::vector<GoldenCase>& cases,
                                      const SuiteOptions& options);

// The worker's answer for one case on its pipe (one JSON line) and back; non-finite numbers
// survive. decode gives nullopt for a line that is not an encoded case.
std::string encode_case_answer(const CaseReport& report,
                               const std::map<std::string, DeviceInfo>& devices);
std::optional<CaseReport> decode_case_answer(const std::string& line,
                                             std::map<std::string, DeviceInfo>* devices);

// The chaos probe of one case (golden_chaos.cpp): `c` rendered with Scene::perturb = `perturb`
// through `renderer`, checked against `actual` (the case's unperturbed render) with the case's
// checks. A warning line naming the case, the failed check and the share of pixels that moved,
// with a coarser metric to use; nullopt when every check holds. A perturbed render that cannot
// be made is a warning too.
std::optional<std::string> chaos_warning(Renderer& renderer, const GoldenCase& c,
                                         const Image& actual, double perturb);

// Reports (golden_report.cpp).
std::string summary_table(const SuiteReport& report);
// The --json file. With `report_path` (where it will be written), each case with artifacts
// also gets "artifacts_relative" ({"actual": path, ...} relative to that file's folder).
std::string report_json(const SuiteReport& report, const std::string& report_path = "");
std::string junit_xml(const SuiteReport& report);  // the --junit file

}  // namespace toyrun
