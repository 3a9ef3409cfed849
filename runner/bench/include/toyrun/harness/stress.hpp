// `toyrun stress`: a battery of numerical-stability checks, each pass / warn / fail with its
// figures and a heatmap:
//   non_finite  NaN/Inf in the RGBA32F output (counts, first pixel)
//   time        iTime at 0 .. 2^24: a static shader must not change; an animated one must keep
//               its frame-to-frame change (a 1/60 s step swallowed by float precision freezes it)
//   jitter      fragCoord moved by a tiny offset: pixels whose value jumps (acne, marching misses)
//   chaos       sin, cos, tan, exp, log, pow, sqrt... scaled by (1 + e), e = 1e-7 .. 1e-4
//               (Scene::perturb): the share of pixels that move by more than the golden
//               threshold; stable / sensitive / chaotic (a golden cannot hold across GPUs)
//   knob:NAME   -D sweeps of step counts and epsilons: where the image converges or stops doing so
//   resolution  1x1, 3x2, very wide, very tall, the driver's largest width and height, and a
//               large render with the base aspect: no error, no NaN, the expected mean
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "toyrun/gl_context.hpp"
#include "toyrun/harness/sweep.hpp"
#include "toyrun/image.hpp"
#include "toyrun/render_spec.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/scene.hpp"
#include "toyrun/session.hpp"

namespace toyrun {

enum class Verdict { kPass, kWarn, kFail };
const char* to_string(Verdict verdict);

// Defaults are documented in docs/stability.md; each is a `toyrun stress` option.
struct StressThresholds {
  uint64_t max_non_finite = 0;            // fail above this many NaN/Inf channel values
  double time_change = 0;                 // static shader: max |f(t) - f(0)| allowed
  double motion_warn = 0.5;               // animated: warn when the share of pixels that change
  double motion_fail = 0.1;               //   between t and t + 1/60 falls below this x (at t = 0)
  double time_horizon = 1e4;              // beyond this iTime a loss of motion only warns
  double jitter_offset = 1.0 / 64;        // pixels
  double jump = 0.1;                      // a pixel jumps when a channel changes by more than this
  double jitter_warn = 0.002;             // fraction of pixels that jump: warn above
  double jitter_fail = 0.01;              //   fail above
  double converge = 0.002;                // knob sweeps: neighbours "agree" below this fraction of
                                          //   pixels differing by more than 1/255
  double mean_warn = 0.01;                // resolution: |mean - base mean| (same aspect) warn above
  double mean_fail = 0.05;                //   fail above
  int64_t max_pixels = int64_t{1} << 24;  // cap on one render's pixel count
  int large_factor = 4;                   // the large same-aspect render is base x this (capped)
  double chaos_threshold = 1.0 / 255;     // chaos: a pixel moves when a channel changes by more
                                          //   (the golden's default fraction_over threshold)
  double chaos_probe = 1e-6;              // chaotic: at a perturbation <= this, more than
  double chaotic_fraction = 0.01;         //   this fraction of pixels moves (8-bit): warn
  double sensitive_fraction = 0;          // sensitive: more than this moves at any perturbation
};

struct StressOptions {
  // The shader, its scene options, the base size (target), iTime of every check but `time`,
  // and the per-frame time limit.
  RenderSpec spec = default_spec();
  StressThresholds thresholds;
  std::vector<SweepAxis> sweeps;  // user sweeps, coarse to fine; empty: found from the knobs
  bool auto_knobs = true;
  std::vector<double> times{0, 1e2, 1e4, 1e5, 1e6, 16777216.0};
  // A scene whose buffers read their last frame renders frame N after running frames 0..N-1;
  // frames (and `time` check iTimes) past this are left out: 6000 is iTime 100 s at 60 fps.
  int max_simulated_frames = 6000;
  bool chaos = true;                                          // run the chaos check
  std::vector<double> perturbations{1e-7, 1e-6, 1e-5, 1e-4};  // its e, small to large

  static RenderSpec default_spec() {
    RenderSpec s;
    s.target = {400, 225, false};
    return s;
  }
};

using Figures = std::vector<std::pair<std::string, double>>;

struct StressRow {
  std::string label;
  Figures figures;
  std::string note;
};

struct StressCheck {
  std::string name;  // "non_finite", "time", "jitter", "chaos", "knob:MAX_STEPS", "resolution"
  Verdict verdict = Verdict::kPass;
  std::string summary;  // one line
  Figures figures;
  std::vector<StressRow> rows;
  Image heatmap;               // RGBA8; empty when there is nothing to show
  std::string classification;  // chaos: "stable", "sensitive" or "chaotic"; empty for the others
};

struct StressReport {
  std::string shader;
  DeviceInfo device;
  ShaderUsage usage;
  int width = 0, height = 0;
  std::vector<StressCheck> checks;
  std::vector<Diagnostic> warnings;
  int64_t frames_simulated = 0;  // frames run before the ones checked (feedback scenes)
  Verdict overall() const;  // the worst verdict
};

using StressProgressFn = std::function<void(const std::string& check)>;

// Runs the battery on `scene` (loaded from options.spec.shader) through `session`.
Result<StressReport> run_stress(Session& session, const Scene& scene, const StressOptions& options,
                                const StressProgressFn& progress = {});

// The sweep values tried for a knob without --sweep, coarse to fine: step counts (integers)
// v/4 .. 4v, epsilons (names with EPS, TOL or PREC) 10v .. v/1000. Other knobs: none.
std::vector<std::string> auto_sweep_values(const Knob& knob);

// The chaos check's class from the share of pixels (8-bit, over chaos_threshold) that moved at
// each perturbation: "chaotic" when more than chaotic_fraction moved at some e <= chaos_probe,
// "sensitive" when more than sensitive_fraction moved at some e, else "stable".
struct ChaosStep {
  double perturb = 0;
  double moved = 0;
};
const char* classify_chaos(const std::vector<ChaosStep>& steps, const StressThresholds& t);

// Heatmap file of a check: "knob:MAX_STEPS" -> "knob_MAX_STEPS.png".
std::string heatmap_file_name(const std::string& check);

// The report as JSON; heatmap paths are given relative to `heatmap_dir` when it is not empty.
std::string stress_json(const StressReport& report, const std::string& heatmap_dir);

// Writes DIR/report.json and DIR/<check>.png for every check that has a heatmap.
Status write_stress_outputs(const StressReport& report, const std::string& dir);

}  // namespace toyrun
