// The stress battery's driver and its first checks: non-finite values, large iTime, jitter.
#include "toyrun/harness/stress.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stress_internal.hpp"
#include "toyrun/render_spec.hpp"

namespace toyrun {
namespace stress_detail {

FrameInput input_at(double time) {
  FrameInput in;
  in.timing = fixed_timestep(std::nullopt, time, 60.0);
  in.date = kDefaultOfflineDate;
  in.date.seconds = static_cast<float>(std::fmod(time, 86400.0));
  return in;
}

Status load(Ctx& ctx, const std::vector<Define>& defines) {
  ctx.scene.defines = defines;
  auto report =
      ctx.renderer.load(ctx.scene, ctx.options.spec.timeout_s);  // programs are cached by source
  if (!report) return std::move(report).error();
  return {};
}

// Frame N of a scene whose buffers read their last frame is what frames 0..N-1 leave in them
// (render_spec.hpp): each render of one starts from cleared buffers and runs those frames first.
Result<Image> render(Ctx& ctx, int width, int height, const FrameInput& input) {
  if (Status s = ctx.renderer.set_target({width, height, true}); !s) return std::move(s).error();
  if (ctx.renderer.usage().feedback && input.timing.frame > 0) {
    if (input.timing.frame > ctx.options.max_simulated_frames) {
      return make_error(ErrorKind::kUsage,
                        "frame " + std::to_string(input.timing.frame) +
                            " of a scene whose buffers read their last frame needs every frame "
                            "before it drawn; stress runs at most " +
                            std::to_string(ctx.options.max_simulated_frames));
    }
    if (Status s = ctx.renderer.reset_buffers(); !s) return std::move(s).error();
    RenderSpec spec = ctx.options.spec;
    spec.frames.reset();
    spec.frame = input.timing.frame;
    spec.time = input.timing.time;
    auto simulated = simulate_frames_before(ctx.renderer, spec);
    if (!simulated) return std::move(simulated).error();
    ctx.frames_simulated += *simulated;
  }
  if (Status s = ctx.renderer.draw(input, ctx.options.spec.timeout_s); !s)
    return std::move(s).error();
  return ctx.renderer.read_pixels(PixelFormat::kRGBA32F);
}

Image max_rgb_difference(const Image& a, const Image& b) {
  Image out = Image::make(a.width, a.height, PixelFormat::kRGBA32F);
  float* o = out.floats();
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      float m = 0;
      for (int c = 0; c < 3; ++c) {
        float d = std::fabs(a.at(x, y, c) - b.at(x, y, c));
        m = std::isfinite(d) ? std::max(m, d) : 1e9f;
      }
      o[(static_cast<size_t>(y) * a.width + x) * 4] = m;
    }
  }
  return out;
}

double mean_rgb(const ImageStats& s) {
  return (s.channels[0].mean + s.channels[1].mean + s.channels[2].mean) / 3.0;
}

void worsen(Verdict& v, Verdict to) {
  if (static_cast<int>(to) > static_cast<int>(v)) v = to;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

namespace {

Image zeros_like(const Image& img) {
  return Image::make(img.width, img.height, PixelFormat::kRGBA32F);
}

// Fraction of pixels whose max RGB difference exceeds `threshold`.
double fraction_over(const Image& diff, double threshold) {
  size_t n = 0, total = static_cast<size_t>(diff.width) * diff.height;
  for (size_t i = 0; i < total; ++i) n += diff.floats()[i * 4] > threshold;
  return total ? static_cast<double>(n) / static_cast<double>(total) : 0;
}

StressCheck check_non_finite(Ctx& ctx) {
  StressCheck c;
  c.name = "non_finite";
  ImageStats s = compute_stats(ctx.base);
  const NonFinite& nf = s.non_finite;
  c.figures = {{"nan", static_cast<double>(nf.nan_count)},
               {"inf", static_cast<double>(nf.inf_count)},
               {"first_x", nf.first_x},
               {"first_y", nf.first_y}};
  uint64_t bad = nf.nan_count + nf.inf_count;
  c.verdict = bad > ctx.options.thresholds.max_non_finite ? Verdict::kFail : Verdict::kPass;
  c.summary = std::to_string(nf.nan_count) + " NaN, " + std::to_string(nf.inf_count) +
              " Inf channel values in the " + std::to_string(ctx.base.width) + "x" +
              std::to_string(ctx.base.height) + " RGBA32F output";
  if (bad) {
    c.summary += "; first at (" + std::to_string(nf.first_x) + ", " + std::to_string(nf.first_y) +
                 ") from the top left";
  }
  // White where a channel is not finite.
  Image mask = zeros_like(ctx.base);
  for (int y = 0; y < ctx.base.height; ++y) {
    for (int x = 0; x < ctx.base.width; ++x) {
      bool finite = true;
      for (int ch = 0; ch < 4; ++ch) finite = finite && std::isfinite(ctx.base.at(x, y, ch));
      mask.floats()[(static_cast<size_t>(y) * mask.width + x) * 4] = finite ? 0.0f : 1.0f;
    }
  }
  c.heatmap = difference_heatmap(mask, zeros_like(mask), 1.0);
  return c;
}

// A static shader: every iTime's picture against the first's.
Status check_static_time(Ctx& ctx, const std::vector<double>& times, const Image& first,
                         StressCheck& c) {
  const StressOptions& o = ctx.options;
  const StressThresholds& t = o.thresholds;
  double worst = -1;
  for (double time : times) {
    auto img = render(ctx, o.spec.target.width, o.spec.target.height, input_at(time));
    if (!img) return std::move(img).error();
    auto cmp = compare_images(*img, first);
    if (!cmp) return std::move(cmp).error();
    c.rows.push_back(
        {fmt("iTime=%g", time),
         {{"time", time}, {"max_abs", cmp->max_abs}, {"fraction_over", cmp->fraction_over}},
         ""});
    if (cmp->max_abs > worst) {
      worst = cmp->max_abs;
      c.heatmap = difference_heatmap(*img, first, 0.1);
    }
    if (cmp->max_abs > t.time_change) worsen(c.verdict, Verdict::kFail);
  }
  c.figures = {{"max_abs", worst}};
  c.summary = c.verdict == Verdict::kPass
                  ? "static shader: identical output at every iTime tested (up to " +
                        fmt("%g", times.empty() ? 0 : times.back()) + " s)"
                  : "static shader changes with iTime: max |f(t) - f(0)| = " + fmt("%.4g", worst);
  return {};
}

// An animated shader: how many pixels change over one 1/60 s step at each iTime, relative to
// the change at the first.
Status check_motion(Ctx& ctx, const std::vector<double>& times, StressCheck& c) {
  const StressOptions& o = ctx.options;
  const StressThresholds& t = o.thresholds;
  const double dt = 1.0 / 60.0;
  double base_changed = -1, worst_ratio = 2;
  std::string first_loss;
  for (double time : times) {
    auto a = render(ctx, o.spec.target.width, o.spec.target.height, input_at(time));
    if (!a) return std::move(a).error();
    auto b = render(ctx, o.spec.target.width, o.spec.target.height, input_at(time + dt));
    if (!b) return std::move(b).error();
    Image diff = max_rgb_difference(*a, *b);
    double changed = fraction_over(diff, 0.5 / 255.0);
    if (base_changed < 0) base_changed = changed;
    double ratio = base_changed > 0 ? changed / base_changed : 1.0;
    // What float32 leaves of the step itself.
    float ft = static_cast<float>(time), ft2 = static_cast<float>(time + dt);
    double step = static_cast<double>(ft2) - static_cast<double>(ft);
    Verdict v = Verdict::kPass;
    if (base_changed > 0 && ratio < t.motion_warn) v = Verdict::kWarn;
    if (base_changed > 0 && ratio < t.motion_fail && time <= t.time_horizon) v = Verdict::kFail;
    worsen(c.verdict, v);
    if (v != Verdict::kPass && first_loss.empty()) first_loss = fmt("%g", time);
    if (ratio < worst_ratio) {
      worst_ratio = ratio;
      c.heatmap = difference_heatmap(*b, *a, 0.1);
    }
    c.rows.push_back(
        {fmt("iTime=%g", time),
         {{"time", time}, {"changed", changed}, {"motion_kept", ratio}, {"float_step_s", step}},
         step == 0 ? "the 1/60 s step is lost in float32" : ""});
  }
  c.figures = {{"changed_at_0", base_changed}, {"worst_motion_kept", worst_ratio}};
  if (base_changed <= 0) {
    c.summary = "animated, but nothing changes between iTime 0 and 1/60: motion not measurable";
  } else if (first_loss.empty()) {
    c.summary = "frame-to-frame change kept at every iTime tested (worst " +
                fmt("%.0f%%", worst_ratio * 100) + " of the change at iTime=0)";
  } else {
    c.summary = "frame-to-frame change lost from iTime=" + first_loss + " (worst " +
                fmt("%.0f%%", worst_ratio * 100) + " of the change at iTime=0; fail within " +
                fmt("%g", t.time_horizon) + " s)";
  }
  return {};
}

Result<StressCheck> check_time(Ctx& ctx) {
  const StressOptions& o = ctx.options;
  StressCheck c;
  c.name = "time";
  const double dt = 1.0 / 60.0;
  bool animated = ctx.renderer.usage().animated();
  // A feedback scene's frame at iTime t needs t * 60 frames run before it: times past the cap
  // are left out, and said so.
  std::vector<double> times;
  std::string skipped;
  for (double time : o.times) {
    if (!ctx.renderer.usage().feedback ||
        input_at(time + dt).timing.frame <= o.max_simulated_frames) {
      times.push_back(time);
    } else {
      skipped += (skipped.empty() ? "" : ", ") + fmt("%g", time);
    }
  }
  if (!skipped.empty()) {
    c.rows.push_back({"skipped",
                      {},
                      "iTime " + skipped +
                          ": the buffers read their last frame, and reaching it "
                          "would need more than " +
                          std::to_string(o.max_simulated_frames) +
                          " frames (StressOptions.max_simulated_frames)"});
  }
  auto first = render(ctx, o.spec.target.width, o.spec.target.height,
                      input_at(times.empty() ? 0 : times[0]));
  if (!first) return std::move(first).error();
  if (!animated) {
    if (Status st = check_static_time(ctx, times, *first, c); !st) return std::move(st).error();
    return c;
  }
  if (Status st = check_motion(ctx, times, c); !st) return std::move(st).error();
  return c;
}

Result<StressCheck> check_jitter(Ctx& ctx) {
  const StressOptions& o = ctx.options;
  const StressThresholds& t = o.thresholds;
  StressCheck c;
  c.name = "jitter";
  const float d = static_cast<float>(t.jitter_offset);
  const std::array<std::array<float, 2>, 4> offsets = {{{d, 0}, {-d, 0}, {0, d}, {0, -d}}};
  Image worst = zeros_like(ctx.base);
  for (const auto& off : offsets) {
    FrameInput in = ctx.input;
    in.frag_offset = off;
    auto img = render(ctx, o.spec.target.width, o.spec.target.height, in);
    if (!img) return std::move(img).error();
    Image diff = max_rgb_difference(*img, ctx.base);
    double f = fraction_over(diff, t.jump);
    c.rows.push_back(
        {fmt("offset (%+g", off[0]) + fmt(", %+g) px", off[1]), {{"fraction_jumped", f}}, ""});
    for (size_t i = 0; i < static_cast<size_t>(diff.width) * diff.height; ++i) {
      worst.floats()[i * 4] = std::max(worst.floats()[i * 4], diff.floats()[i * 4]);
    }
  }
  double frac = fraction_over(worst, t.jump);
  c.figures = {{"fraction_jumped", frac}, {"offset_px", t.jitter_offset}, {"jump", t.jump}};
  c.verdict = frac > t.jitter_fail   ? Verdict::kFail
              : frac > t.jitter_warn ? Verdict::kWarn
                                     : Verdict::kPass;
  c.summary = fmt("%.3f%%", frac * 100) + " of pixels change by more than " + fmt("%g", t.jump) +
              " when fragCoord moves by " + fmt("%g", t.jitter_offset) + " px (warn > " +
              fmt("%g%%", t.jitter_warn * 100) + ", fail > " + fmt("%g%%", t.jitter_fail * 100) +
              ")";
  c.heatmap = difference_heatmap(worst, zeros_like(worst), t.jump);
  return c;
}

}  // namespace
}  // namespace stress_detail

using namespace stress_detail;

Verdict StressReport::overall() const {
  Verdict v = Verdict::kPass;
  for (const StressCheck& c : checks) worsen(v, c.verdict);
  return v;
}

namespace {

// The axes the knob checks sweep, each with the knob's default: the -D sweeps, or without them
// (and with auto_knobs) every knob of the image pass that no define overrides.
std::vector<std::pair<SweepAxis, std::string>> knob_axes(const Scene& scene,
                                                         const StressOptions& o) {
  std::vector<Knob> knobs = find_knobs(scene.passes.back().source);
  std::vector<std::pair<SweepAxis, std::string>> axes;
  auto default_of = [&](const std::string& name) {
    for (const Define& d : o.spec.scene.defines) {
      if (d.name == name) return d.value;
    }
    for (const Knob& k : knobs) {
      if (k.name == name) return k.value;
    }
    return std::string();
  };
  for (const SweepAxis& a : o.sweeps) axes.emplace_back(a, default_of(a.name));
  if (o.sweeps.empty() && o.auto_knobs) {
    for (const Knob& k : knobs) {
      bool overridden = std::any_of(o.spec.scene.defines.begin(), o.spec.scene.defines.end(),
                                    [&](const Define& d) { return d.name == k.name; });
      std::vector<std::string> values = auto_sweep_values(k);
      if (!values.empty() && !overridden) axes.push_back({{k.name, values}, k.value});
    }
  }
  return axes;
}

}  // namespace

Result<StressReport> run_stress(Session& session, const Scene& scene, const StressOptions& o,
                                const StressProgressFn& progress) {
  if (o.spec.target.width < 1 || o.spec.target.height < 1) {
    return make_error(ErrorKind::kUsage, "stress: the size must be at least 1x1");
  }
  for (const SweepAxis& a : o.sweeps) {
    if (Status s = check_sweep(a); !s) return std::move(s).error();
  }
  if (Status s = check_stress_sweeps(o.sweeps); !s) return std::move(s).error();
  Renderer& renderer = session.renderer();
  auto loaded = renderer.load(scene, o.spec.timeout_s);
  if (!loaded) return std::move(loaded).error();

  StressReport report;
  report.shader = o.spec.shader;
  report.device = renderer.device();
  report.usage = loaded->usage;
  report.width = o.spec.target.width;
  report.height = o.spec.target.height;
  report.warnings = scene.warnings;
  for (const Diagnostic& d : loaded->warnings) report.warnings.push_back(d);

  Ctx ctx{o, renderer, scene, input_at(o.spec.time.value_or(0.0)), {}};
  auto step = [&](const std::string& name) {
    if (progress) progress(name);
  };
  step("non_finite");
  auto base = render(ctx, o.spec.target.width, o.spec.target.height, ctx.input);
  if (!base) return std::move(base).error();
  ctx.base = std::move(base).value();
  report.checks.push_back(check_non_finite(ctx));

  step("time");
  auto time = check_time(ctx);
  if (!time) return std::move(time).error();
  report.checks.push_back(std::move(time).value());

  step("jitter");
  auto jitter = check_jitter(ctx);
  if (!jitter) return std::move(jitter).error();
  report.checks.push_back(std::move(jitter).value());

  if (o.chaos) {
    step("chaos");
    auto chaos = check_chaos(ctx);
    if (!chaos) return std::move(chaos).error();
    report.checks.push_back(std::move(chaos).value());
  }

  const std::vector<std::pair<SweepAxis, std::string>> axes = knob_axes(scene, o);
  for (const auto& [axis, def] : axes) {
    // The knobs' own values too: every define goes through the one check.
    if (Status s = check_sweep(axis); !s) return std::move(s).error();
    step("knob:" + axis.name);
    auto knob = check_knob(ctx, axis, def);
    if (!knob) return std::move(knob).error();
    report.checks.push_back(std::move(knob).value());
  }
  if (Status s = load(ctx, o.spec.scene.defines); !s) return std::move(s).error();

  step("resolution");
  auto res = check_resolution(ctx);
  if (!res) return std::move(res).error();
  report.checks.push_back(std::move(res).value());
  report.frames_simulated = ctx.frames_simulated;
  return report;
}

}  // namespace toyrun
