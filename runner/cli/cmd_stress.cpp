// toyrun stress: numerical stability battery; exit code 1 when a check failed.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/harness/stress.hpp"

namespace toyrun::cli {
namespace {

struct StressFlags {
  std::string shader, out, times, perturbations;
  std::vector<std::string> sweeps;
  SceneFlags scene;
  double time = 0, timeout = kDefaultTimeoutSeconds;
  StressOptions o;
  bool json = false, no_knobs = false, no_chaos = false;
};

Result<StressOptions> make_options(StressFlags& f) {
  StressOptions o = f.o;
  auto spec = resolve_spec(f.shader, f.scene);
  if (!spec) return std::move(spec).error();
  o.spec = std::move(spec).value();
  o.spec.time = f.time;
  o.spec.timeout_s = f.timeout;
  for (const std::string& s : f.sweeps) {
    auto axis = parse_sweep(s);
    if (!axis) return std::move(axis).error();
    o.sweeps.push_back(*axis);
  }
  o.auto_knobs = !f.no_knobs;
  o.chaos = !f.no_chaos;
  if (!f.perturbations.empty()) {
    o.perturbations.clear();
    for (const std::string& t : split_top_level(f.perturbations)) {
      char* end = nullptr;
      double v = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0' || !(std::fabs(v) > 0 && std::fabs(v) < 1)) {
        return make_error(ErrorKind::kUsage, "--perturbations " + f.perturbations +
                                                 ": expected values with 0 < |e| < 1");
      }
      o.perturbations.push_back(v);
    }
    std::sort(o.perturbations.begin(), o.perturbations.end(),
              [](double a, double b) { return std::fabs(a) < std::fabs(b); });
  }
  if (!f.times.empty()) {
    o.times.clear();
    for (const std::string& t : split_top_level(f.times)) {
      char* end = nullptr;
      double v = std::strtod(t.c_str(), &end);
      if (t.empty() || *end != '\0' || !(v >= 0)) {
        return make_error(ErrorKind::kUsage, "--times " + f.times + ": expected seconds >= 0");
      }
      o.times.push_back(v);
    }
  }
  const StressThresholds& t = o.thresholds;
  if (!(t.jitter_offset > 0) || !(t.jump > 0) || t.max_pixels < 1 || t.large_factor < 2) {
    return make_error(ErrorKind::kUsage,
                      "--jitter-offset and --jump must be > 0, --max-pixels >= 1, "
                      "--large-factor >= 2");
  }
  if (!(t.chaos_threshold >= 0) || !(t.chaos_probe > 0) ||
      !(t.chaotic_fraction >= 0 && t.chaotic_fraction <= 1) ||
      !(t.sensitive_fraction >= 0 && t.sensitive_fraction <= 1)) {
    return make_error(ErrorKind::kUsage,
                      "--chaos-threshold must be >= 0, --chaos-probe > 0, --chaotic-fraction and "
                      "--sensitive-fraction in [0, 1]");
  }
  return o;
}

void print_report(const StressReport& r) {
  std::printf("%s at %dx%d (%s)\n", r.shader.c_str(), r.width, r.height,
              r.usage.animated() ? "animated" : "static");
  for (const StressCheck& c : r.checks) {
    std::printf("%-4s  %-20s %s\n",
                c.verdict == Verdict::kPass   ? "pass"
                : c.verdict == Verdict::kWarn ? "WARN"
                                              : "FAIL",
                c.name.c_str(), with_flag_names(c.summary).c_str());
    for (const StressRow& row : c.rows) {
      std::string figs;
      for (const auto& [k, v] : row.figures) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "  %s %.4g", k.c_str(), v);
        figs += buf;
      }
      std::printf("        %-22s%s%s%s\n", row.label.c_str(), figs.c_str(),
                  row.note.empty() ? "" : "  # ", with_flag_names(row.note).c_str());
    }
  }
  if (r.frames_simulated > 0) {
    std::printf("(%lld frames run before the frames checked: the buffers read their last frame)\n",
                static_cast<long long>(r.frames_simulated));
  }
  std::printf("overall: %s\n", to_string(r.overall()));
}

int run(StressFlags& f) {
  auto options = make_options(f);
  if (!options) return report_error(options.error(), f.json);
  StressProgressFn progress;
  bool tty = isatty(STDERR_FILENO);
  if (tty) {
    progress = [](const std::string& check) {
      std::fprintf(stderr, "\r\033[Kstress: %s ...", check.c_str());
      std::fflush(stderr);
    };
  }
  auto opened = open_spec(options->spec);
  if (!opened) return report_error(opened.error(), f.json);
  auto report = run_stress(opened->session, opened->scene, *options, progress);
  if (tty) std::fprintf(stderr, "\r\033[K");
  if (!report) return report_error(report.error(), f.json);
  print_warnings(report->warnings);
  if (!f.out.empty()) {
    if (Status s = write_stress_outputs(*report, f.out); !s) {
      return report_error(s.error(), f.json);
    }
  }
  if (f.json) {
    std::cout << stress_json(*report, f.out);
  } else {
    print_report(*report);
    if (!f.out.empty()) std::printf("wrote %s/report.json and heatmaps\n", f.out.c_str());
  }
  return report->overall() == Verdict::kFail ? static_cast<int>(ExitCode::kTestFailed) : 0;
}

}  // namespace

void register_stress(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<StressFlags>();
  f->scene.size = "400x225";
  StressThresholds& t = f->o.thresholds;
  CLI::App* cmd = app.add_subcommand(
      "stress",
      "Stress-test numerical stability: NaN/Inf, large iTime, jitter, chaos, knobs, sizes");
  cmd->add_option("shader", f->shader, "Shadertoy-style shader (mainImage)")->required();
  add_scene_flags(*cmd, f->scene);
  cmd->add_option("--sweep", f->sweeps,
                  "NAME=V1,V2,... coarse to fine (repeatable); default: the shader's #ifndef "
                  "step and epsilon knobs");
  cmd->add_flag("--no-knobs", f->no_knobs, "Do not sweep the shader's knobs");
  cmd->add_flag("--no-chaos", f->no_chaos, "Do not run the chaos (perturbed builtins) check");
  cmd->add_option("--perturbations", f->perturbations,
                  "Chaos: the e of sin, cos, pow... scaled by 1+e (default 1e-7,1e-6,1e-5,1e-4)");
  cmd->add_option("--chaos-threshold", t.chaos_threshold,
                  "Chaos: a pixel moves when a channel changes by more (the golden threshold)")
      ->capture_default_str();
  cmd->add_option("--chaos-probe", t.chaos_probe,
                  "Chaos: the largest e at which moving pixels make the shader chaotic")
      ->capture_default_str();
  cmd->add_option("--chaotic-fraction", t.chaotic_fraction,
                  "Chaos: chaotic (warn) when more than this share of pixels moves at the probe")
      ->capture_default_str();
  cmd->add_option("--sensitive-fraction", t.sensitive_fraction,
                  "Chaos: sensitive when more than this share moves at any e (0: any pixel)")
      ->capture_default_str();
  cmd->add_option("--time", f->time, "iTime of the checks other than `time`")
      ->check(real_in(0, kMaxTimeSeconds))
      ->capture_default_str();
  cmd->add_option("--times", f->times,
                  "iTime values of the time check (default 0,1e2,1e4,1e5,"
                  "1e6,16777216)");
  cmd->add_option("--max-nonfinite", t.max_non_finite, "Fail above this many NaN/Inf values")
      ->capture_default_str();
  cmd->add_option("--time-change", t.time_change,
                  "Static shader: the largest change with iTime allowed")
      ->capture_default_str();
  cmd->add_option("--motion-warn", t.motion_warn,
                  "Animated: warn when the frame-to-frame change falls below this share of "
                  "iTime=0's")
      ->capture_default_str();
  cmd->add_option("--motion-fail", t.motion_fail, "... fail below this share")
      ->capture_default_str();
  cmd->add_option("--time-horizon", t.time_horizon,
                  "Seconds within which a loss of motion fails (beyond: warns)")
      ->capture_default_str();
  cmd->add_option("--jitter-offset", t.jitter_offset, "fragCoord offset in pixels")
      ->capture_default_str();
  cmd->add_option("--jump", t.jump, "A pixel jumps when a channel changes by more")
      ->capture_default_str();
  cmd->add_option("--jitter-warn", t.jitter_warn, "Fraction of jumping pixels that warns")
      ->capture_default_str();
  cmd->add_option("--jitter-fail", t.jitter_fail, "... that fails")->capture_default_str();
  cmd->add_option("--converge", t.converge,
                  "Knob sweeps: neighbours agree below this fraction of pixels over 1/255")
      ->capture_default_str();
  cmd->add_option("--mean-warn", t.mean_warn, "Sizes: |mean - base mean| that warns")
      ->capture_default_str();
  cmd->add_option("--mean-fail", t.mean_fail, "... that fails")->capture_default_str();
  cmd->add_option("--max-pixels", t.max_pixels, "Largest render (pixels) the battery tries")
      ->capture_default_str();
  cmd->add_option("--large-factor", t.large_factor, "The large render is size x this (capped)")
      ->capture_default_str();
  cmd->add_option("--max-simulated-frames", f->o.max_simulated_frames,
                  "Buffers reading their last frame: frame N runs frames 0..N-1 first; at most "
                  "this many (larger iTimes are left out of the time check)")
      ->capture_default_str()
      ->check(CLI::Range(0, kMaxSimulatedFrames));
  cmd->add_option("--timeout", f->timeout, "Seconds a frame may take (0: no limit)")
      ->check(real_in(0, kMaxTimeoutSeconds))
      ->capture_default_str();
  cmd->add_option("--out", f->out, "Folder for report.json and one heatmap PNG per check");
  cmd->add_flag("--json", f->json, "Print the report as JSON");
  cmd->callback([f, &exit_code] { exit_code = run(*f); });
}

}  // namespace toyrun::cli
