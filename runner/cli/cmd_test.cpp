// toyrun test: render the cases of golden manifests and check them against their goldens.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>

#include "cli_common.hpp"
#include "toyrun/harness/ci_shard.hpp"
#include "toyrun/harness/golden.hpp"
#include "toyrun/harness/review_page.hpp"
#include "toyrun/image_io.hpp"

namespace toyrun::cli {
namespace {

struct TestFlags {
  std::vector<std::string> paths;
  std::vector<std::string> filters, cases;
  std::optional<double> timeout;
  std::string shard, artifacts = "artifacts/golden", json, junit, require_renderer, html;
  std::string opt = "auto";
  bool update = false, list = false, quiet = false, chaos_check = false, no_isolate = false;
  double chaos_perturb = 1e-6;
  bool add_baseline = false;  // --add-baseline (with --update)
  int retries = 0;            // --retries
  int shard_count = 0;        // --shard-count, for --shard auto
};

struct PartialRun {
  std::mutex mutex;
  SuiteReport report;  // the cases finished so far
  std::string running, running_backend;
};

// --opt for the selected cases: one LLVM level for the process. Each case draws one picture,
// so auto is nopt (whose pixels are the optimised code's: CompileModes.* in tests/gl).
Status plan_cases_compile(const TestFlags& f, std::vector<GoldenCase>& cases) {
  auto decision = plan_opt(f.opt, Workload{}, {}, f.quiet);
  if (!decision) return std::move(decision).error();
  if (decision->mode.no_unroll) {
    for (GoldenCase& c : cases) c.spec.scene.no_unroll = true;
  }
  return {};
}

// Writes the --json and --junit files; 0 or the exit code of a write error.
// A case's texts as the command line says them: the harness names SuiteOptions fields, the
// report (terminal, JSON, JUnit, review page) names the flags.
CaseReport case_with_flag_names(CaseReport c) {
  for (std::string& m : c.messages) m = with_flag_names(std::move(m));
  for (std::string& w : c.warnings) w = with_flag_names(std::move(w));
  for (std::string& n : c.retry_notes) n = with_flag_names(std::move(n));
  return c;
}

void name_flags(SuiteReport& run) {
  for (CaseReport& c : run.cases) c = case_with_flag_names(std::move(c));
}

// The reports of `run`, whose texts name_flags has already given their flags.
int write_reports(const SuiteReport& run, const TestFlags& f) {
  int code = 0;
  if (!f.json.empty()) {
    if (Status s = write_file_atomic(f.json, report_json(run, f.json)); !s) {
      code = report_error(s.error(), false);
    }
  }
  if (!f.junit.empty()) {
    if (Status s = write_file_atomic(f.junit, junit_xml(run)); !s) {
      code = report_error(s.error(), false);
    }
  }
  if (!f.html.empty()) {
    // The page's folder gets the report too (its artifact paths relative to it), so that
    // `toyrun report html DIR/report.json` can rebuild the page.
    const std::string report_path = (std::filesystem::path(f.html) / "report.json").string();
    const std::string text = report_json(run, report_path);
    auto page = review_from_report_json(text, report_path);
    if (!page) return report_error(page.error(), false);
    page->title = "toyrun test: review";
    if (int c = write_review(*page, f.html); c != 0) {
      code = c;
    } else if (Status s = write_file_atomic(report_path, text); !s) {
      code = report_error(s.error(), false);
    }
  }
  return code;
}

// The summary table and the reports; the suite's exit code unless a report cannot be written.
int finish_run(SuiteReport& run, const SuiteReport& loaded, const TestFlags& f) {
  run.manifest_errors = loaded.manifest_errors;
  run.shard = loaded.shard;
  name_flags(run);
  std::cerr << "\n" << terminal_safe(summary_table(run));
  const int code = write_reports(run, f);
  return code == 0 ? run.exit_code() : code;
}

void print_case(const CaseReport& report, bool quiet) {
  const CaseReport c = case_with_flag_names(report);
  if (c.result == CaseResult::kPass && quiet && c.warnings.empty()) return;
  // Names, driver messages and shader text reach the terminal with control bytes escaped.
  std::fprintf(stderr, "%-7s %s (%.0f ms)\n", to_string(c.result), terminal_safe(c.name).c_str(),
               c.time_ms);
  for (const std::string& m : c.messages) {
    std::fprintf(stderr, "        %s\n", terminal_safe(m).c_str());
  }
  for (const std::string& w : c.warnings) {
    std::fprintf(stderr, "        warning: %s\n", terminal_safe(w).c_str());
  }
  if (!c.artifacts.empty()) {
    std::fprintf(stderr, "        artifacts: %s\n",
                 std::filesystem::path(c.artifacts.front()).parent_path().c_str());
  }
}

// --list: the selected names. An entry that could not be read is listed and reported, and fails
// the command with the code a run would give it (after an unusable manifest's).
int list_cases(const std::vector<GoldenCase>& cases, const SuiteReport& suite) {
  int code = suite.manifest_errors.empty() ? 0 : static_cast<int>(ExitCode::kInput);
  for (const GoldenCase& c : cases) {
    std::cout << terminal_safe(c.name) << "\n";
    if (c.error.empty()) continue;
    std::cerr << "toyrun: " << terminal_safe(with_flag_names(c.error)) << "\n";
    if (code == 0) code = static_cast<int>(ExitCode::kTestFailed);
  }
  return code;
}

// A test seam, for the tests of --retries only (tests/golden/baselines_test.cpp, docs/golden.md):
// TOYRUN_TEST_FAIL_ATTEMPTS=N[:crash], the value given here, fails the first N attempts of every
// case after their render, or kills the process rendering them with SIGKILL. The library reads
// no environment: this is the hook it is given (SuiteOptions::fail_attempt); none when unset.
std::function<std::optional<std::string>(int)> test_fail_hook(const char* value) {
  const FailHook hook = parse_fail_hook(value);
  if (hook.attempts == 0) return {};
  return [hook](int attempt) -> std::optional<std::string> {
    if (attempt >= hook.attempts) return std::nullopt;
    if (hook.crash) std::raise(SIGKILL);
    std::string message = "failed by the test hook TOYRUN_TEST_FAIL_ATTEMPTS on attempt ";
    message += std::to_string(attempt + 1);
    return message;
  };
}

int run(const TestFlags& f) {
  if (f.add_baseline && !f.update) {
    std::cerr << "toyrun: --add-baseline adds an accepted baseline while writing goldens: give "
                 "it with --update\n";
    return static_cast<int>(ExitCode::kUsage);
  }
  CaseSelection selection;
  selection.filters = f.filters;
  selection.exact = f.cases;
  if (f.shard == "auto") {
    auto shard = from_flag(shard_from_env(process_env(), f.shard_count), "--shard auto:");
    if (!shard) return report_error(shard.error(), false);
    if (!f.quiet) {
      std::cerr << "toyrun: shard " << shard->index << "/" << shard->count << " from "
                << shard->source << "\n";
    }
    selection.shard_index = shard->index;
    selection.shard_count = shard->count;
  } else if (f.shard_count > 0) {
    std::cerr << "toyrun: --shard-count " << f.shard_count
              << ": only with --shard auto (--shard K/N gives its own count)\n";
    return static_cast<int>(ExitCode::kUsage);
  } else if (!f.shard.empty()) {
    auto shard = parse_shard(f.shard);
    if (!shard) return report_error(shard.error(), false);
    selection.shard_index = shard->first;
    selection.shard_count = shard->second;
  }
  CaseSelection whole = selection;  // every shard: the suite the reports' "shard" names
  whole.shard_count = 1;
  std::vector<std::string> suite_names;
  auto files = find_manifests(f.paths.empty() ? std::vector<std::string>{"tests/golden"} : f.paths);
  if (!files) return report_error(files.error(), false);

  SuiteReport suite;
  std::vector<GoldenCase> cases;
  for (const std::string& file : *files) {
    auto manifest = load_manifest(file);
    if (!manifest) {
      std::cerr << "toyrun: " << terminal_safe(manifest.error().message) << "\n";
      suite.manifest_errors.push_back(manifest.error().message);
      continue;
    }
    for (GoldenCase& c : manifest->cases) {
      if (f.timeout) c.spec.timeout_s = *f.timeout;
      if (is_selected(c, whole)) suite_names.push_back(c.name);
      if (is_selected(c, selection)) cases.push_back(std::move(c));
    }
  }
  suite.shard = ShardInfo{selection.shard_index, selection.shard_count, suite_names.size(),
                          suite_id(suite_names)};
  if (f.list) return list_cases(cases, suite);
  // A shard the hash gives none of the suite's cases (any shard can be one, not only K past the
  // case count) passes with empty reports, so that report merge finds every shard's.
  const bool empty_shard = selection.shard_count > 1 && !suite_names.empty();
  if (cases.empty() && suite.manifest_errors.empty()) {
    if (!empty_shard) {
      std::cerr << "toyrun: no case matches the selection\n";
      return static_cast<int>(ExitCode::kUsage);
    }
    if (!f.quiet) {
      std::cerr << "toyrun: shard " << selection.shard_index << "/" << selection.shard_count
                << " holds none of the suite's " << suite_names.size() << " cases\n";
    }
  }
  if (Status s = plan_cases_compile(f, cases); !s) return report_error(s.error(), false);
  // Two updates of one golden folder run one after the other (held until this run returns).
  std::vector<FolderLock> update_locks;
  if (f.update) {
    auto locks = lock_golden_folders(cases, [](const std::string& folder) {
      std::cerr << "toyrun: waiting for another toyrun test --update of " << terminal_safe(folder)
                << "\n";
    });
    if (!locks) return report_error(locks.error(), false);
    update_locks = std::move(*locks);
  }
  SuiteOptions options;
  options.update = f.update;
  options.add_baseline = f.add_baseline;
  options.retries = f.retries;
  options.artifacts_dir = f.artifacts;
  options.require_renderer = f.require_renderer;
  options.version = TOYRUN_VERSION_STRING;
  options.chaos_perturb = f.chaos_check && !f.update ? f.chaos_perturb : 0;
  options.fail_attempt = test_fail_hook(std::getenv("TOYRUN_TEST_FAIL_ATTEMPTS"));
  const bool quiet = f.quiet;
  if (!f.no_isolate) {
    // The cases run in a worker process: a hung or crashed case is an error of its own and the
    // run goes on (run_golden_suite_isolated). No GL context exists in this process.
    options.on_case = [quiet](const CaseReport& c) { print_case(c, quiet); };
    SuiteReport run = run_golden_suite_isolated(cases, options);
    return finish_run(run, suite, f);
  }
  // --no-isolate: a case that hangs ends the process (a GPU frame cannot be interrupted), but
  // only after the reports hold every finished case and the hung one as an error.
  PartialRun partial;
  partial.report.manifest_errors = suite.manifest_errors;
  partial.report.shard = suite.shard;
  options.on_case_start = [&partial](const GoldenCase& c) {
    std::lock_guard<std::mutex> lock(partial.mutex);
    partial.running = c.name;
    partial.running_backend = to_string(c.spec.context.backend);
  };
  options.on_case = [quiet, &partial](const CaseReport& c) {
    print_case(c, quiet);
    std::lock_guard<std::mutex> lock(partial.mutex);
    partial.report.cases.push_back(c);
    partial.running.clear();
  };
  set_before_timeout_exit([&partial, &f] {
    std::lock_guard<std::mutex> lock(partial.mutex);
    SuiteReport run = partial.report;
    if (!partial.running.empty()) {
      CaseReport hung;
      hung.name = partial.running;
      hung.backend = partial.running_backend;
      hung.result = CaseResult::kError;
      hung.messages.push_back("timeout: the case did not finish within its time limit");
      run.cases.push_back(hung);
    }
    name_flags(run);
    write_reports(run, f);
  });
  SessionPool sessions;
  SuiteReport run = run_golden_suite(sessions, cases, options);
  set_before_timeout_exit({});
  return finish_run(run, suite, f);
}

}  // namespace

void register_test(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<TestFlags>();
  CLI::App* cmd = app.add_subcommand("test", "Check renders against golden images");
  cmd->add_option("manifests", flags->paths,
                  "Manifest files, or folders holding *.golden.json (default: tests/golden)");
  cmd->add_option("-f,--filter", flags->filters,
                  "Run the cases whose name contains this, or matches it as a glob (* ? [...]); "
                  "repeatable, any may match");
  cmd->add_option("--case", flags->cases, "Run the case with exactly this name (repeatable)");
  cmd->add_option("--shard", flags->shard,
                  "Run the K-th of N stable parts (K/N, by a hash of the case name); auto: K and "
                  "N from the CI's variables (GitLab, Kubernetes, Slurm; docs/ci.md)")
      ->check(not_empty("K/N or auto"));
  cmd->add_option("--shard-count", flags->shard_count,
                  "N of --shard auto where the CI gives only the index (a Kubernetes Indexed "
                  "Job's completions)")
      ->check(integer_in(1, kMaxShardCount));
  cmd->add_flag("--update", flags->update,
                "Write the goldens of the selected cases from this run's renders");
  cmd->add_flag("--add-baseline", flags->add_baseline,
                "With --update: keep each primary golden and add (or replace) an accepted "
                "baseline for this machine's renderer and CPU vendor where the render fails it");
  cmd->add_option("--retries", flags->retries,
                  "Render a failed, errored, timed-out or crashed case again up to N times; a "
                  "pass on a retry is reported as flaky and does not fail the run")
      ->check(integer_in(0, kMaxRetries));
  cmd->add_flag("--list", flags->list, "Print the selected case names and exit");
  cmd->add_option("--artifacts", flags->artifacts,
                  "Folder for the actual, golden and heatmap images of failed cases")
      ->capture_default_str();
  cmd->add_option("--json", flags->json, "Write a JSON report to this file");
  cmd->add_option("--junit", flags->junit, "Write a JUnit XML report to this file");
  cmd->add_option("--html", flags->html,
                  "Write the review page here: index.html with every case, failures first, "
                  "their images copied beside it (opens from file://)")
      ->check(not_empty("a folder"));
  cmd->add_option("--require-renderer", flags->require_renderer,
                  "Fail the cases unless GL_RENDERER contains this (e.g. softpipe)");
  add_max_file_flag(*cmd);
  cmd->add_option("--timeout", flags->timeout,
                  "Seconds each case's frame may take, instead of the manifests' (0: no limit)")
      ->check(real_in(0, kMaxTimeoutSeconds));
  add_opt_flag(*cmd, flags->opt,
               "GALLIVM_PERF=nopt: each case draws one picture, and nopt's pixels are Mesa's "
               "default's");
  cmd->add_flag("--no-isolate", flags->no_isolate,
                "Run the cases in this process instead of a worker process: a hung case then "
                "ends the run (exit 6, after writing the reports of the cases before it)");
  cmd->add_flag("-q,--quiet", flags->quiet, "Print only cases that did not pass");
  cmd->add_flag("--chaos-check", flags->chaos_check,
                "Render each case again with sin, cos, pow... scaled by 1+E; warn when that "
                "fails the case's checks (its golden cannot hold across GPUs)");
  cmd->add_option("--chaos-perturb", flags->chaos_perturb, "E of --chaos-check")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 0.5));
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
