#include "toyrun/harness/bench.hpp"

#include <chrono>
#include <limits>
#include <map>

#include "toyrun/clock.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/render_spec.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {
namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

struct BenchState {
  Renderer& renderer;
  Scene scene;  // the base scene; defines replaced per configuration
  FrameInput input;
  const RenderSpec& spec;
  int64_t frames_simulated = 0;
};

// Frame N of a scene whose buffers read their last frame is what frames 0..N-1 leave: from
// cleared buffers, run them (nothing for other scenes).
Status warm_up(BenchState& s) {
  if (!s.renderer.usage().feedback || first_frame(s.spec) <= 0) return {};
  if (Status st = s.renderer.reset_buffers(); !st) return st;
  auto n = simulate_frames_before(s.renderer, s.spec);
  if (!n) return std::move(n).error();
  s.frames_simulated += *n;
  return {};
}

Result<CompileReport> load_config(BenchState& s, const BenchConfig& c) {
  s.scene.defines = c.defines;
  return s.renderer.load(s.scene, s.spec.timeout_s);
}

// One frame of the loaded program at the configuration's render size, read back and
// box-downsampled to the output size.
Result<Image> render_frame(BenchState& s, const BenchConfig& c, bool float_target) {
  TargetOptions t{c.width * c.supersample, c.height * c.supersample, float_target};
  if (Status st = s.renderer.set_target(t); !st) return std::move(st).error();
  if (Status st = warm_up(s); !st) return std::move(st).error();
  if (Status st = s.renderer.draw(s.input, s.spec.timeout_s); !st) return std::move(st).error();
  auto img = s.renderer.read_pixels(float_target ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8);
  if (!img) return img;
  return box_downsample(*img, c.supersample);
}

struct Timed {
  double first_ms = 0;  // the first draw after load: llvmpipe JIT-compiles the shader there
  std::vector<double> samples;
};

Result<Timed> time_frames(BenchState& s, const BenchConfig& c, const BenchOptions& o) {
  TargetOptions t{c.width * c.supersample, c.height * c.supersample, false};
  if (Status st = s.renderer.set_target(t); !st) return std::move(st).error();
  // A feedback scene's timed frames run on from frame N's state (each draw is one more frame of
  // the simulation, as on the site); the image compared is rendered afresh after.
  if (Status st = warm_up(s); !st) return std::move(st).error();
  Timed timed;
  for (int i = 0; i < o.warmup_frames; ++i) {
    auto t0 = Clock::now();
    if (Status st = s.renderer.draw(s.input, s.spec.timeout_s); !st) return std::move(st).error();
    if (i == 0) timed.first_ms = ms_since(t0);
  }
  std::vector<double>& samples = timed.samples;
  auto start = Clock::now();
  while (
      static_cast<int>(samples.size()) < o.min_repeats ||
      (ms_since(start) < o.budget_s * 1000.0 && static_cast<int>(samples.size()) < o.max_repeats)) {
    auto t0 = Clock::now();
    if (Status st = s.renderer.draw(s.input, s.spec.timeout_s); !st) return std::move(st).error();
    samples.push_back(ms_since(t0));
  }
  if (o.warmup_frames == 0) timed.first_ms = samples.front();
  return timed;
}

}  // namespace

const char* to_string(ErrorMetric metric) {
  switch (metric) {
    case ErrorMetric::kRmse:
      return "rmse";
    case ErrorMetric::kMaxAbs:
      return "max_abs";
    case ErrorMetric::kSsim:
      return "ssim";
    case ErrorMetric::kFractionOver:
      return "fraction_over";
    case ErrorMetric::kFlip:
      return "flip";
  }
  return "?";
}

Result<ErrorMetric> parse_error_metric(const std::string& name) {
  for (ErrorMetric m : {ErrorMetric::kRmse, ErrorMetric::kMaxAbs, ErrorMetric::kSsim,
                        ErrorMetric::kFractionOver, ErrorMetric::kFlip}) {
    if (name == to_string(m)) return m;
  }
  return make_error(ErrorKind::kUsage, "BenchOptions.metric " + name +
                                           ": expected rmse, max_abs, ssim, fraction_over or flip");
}

double error_value(const Comparison& c, ErrorMetric metric) {
  switch (metric) {
    case ErrorMetric::kRmse:
      return c.rmse;
    case ErrorMetric::kMaxAbs:
      return c.max_abs;
    case ErrorMetric::kSsim:
      return 1.0 - c.ssim;
    case ErrorMetric::kFractionOver:
      return c.fraction_over;
    case ErrorMetric::kFlip:
      return c.flip.value_or(std::numeric_limits<double>::quiet_NaN());
  }
  return 0;
}

void mark_pareto(std::vector<BenchPoint>& points, ErrorMetric metric) {
  std::vector<std::pair<double, double>> xy;
  xy.reserve(points.size());
  for (const BenchPoint& p : points)
    xy.emplace_back(p.frame_ms.median, error_value(p.error, metric));
  std::vector<bool> front = pareto_front(xy);
  for (size_t i = 0; i < points.size(); ++i) points[i].pareto = front[i];
}

Status check_bench_options(const BenchOptions& o) {
  auto usage = [](const std::string& m) { return Status(make_error(ErrorKind::kUsage, m)); };
  if (!o.reference_image.empty() && !o.reference_shader.empty()) {
    return usage(
        "BenchOptions.reference_image and BenchOptions.reference_shader exclude each other");
  }
  if (o.sizes.empty()) return usage("bench: no BenchOptions.sizes");
  for (const SweepAxis& a : o.sweeps) {
    if (Status s = check_sweep(a); !s) return s;
  }
  // Counted before the reference is rendered, and before any configuration is built.
  if (auto n = count_configs(o.sweeps, o.sizes.size(), o.supersample.size()); !n) {
    return std::move(n).error();
  }
  for (int ss : o.supersample) {
    if (ss < 1 || ss > 16) return usage("BenchOptions.supersample: factors must be 1..16");
  }
  if (o.reference_supersample < 1 || o.reference_supersample > 16) {
    return usage("BenchOptions.reference_supersample must be 1..16");
  }
  if (o.min_repeats < 1 || o.max_repeats < o.min_repeats) {
    return usage("BenchOptions.min_repeats must be >= 1 and <= BenchOptions.max_repeats");
  }
  if (o.warmup_frames < 0 || !(o.budget_s >= 0)) {
    return usage("BenchOptions.warmup_frames and BenchOptions.budget_s must be >= 0");
  }
  return {};
}

namespace {

// The reference image of each output size: read from a file, or rendered from another shader's
// scene or the benchmarked one with the reference defines and supersampling.
Status make_references(BenchState& s, const BenchOptions& o, BenchResult& result,
                       std::map<std::pair<int, int>, Image>& references) {
  if (!o.reference_image.empty()) {
    auto img = read_image(o.reference_image, ReadAs::kRGBA8);
    if (!img) return std::move(img).error();
    for (const auto& [w, h] : o.sizes) {
      if (w != img->width || h != img->height) {
        return make_error(ErrorKind::kUsage, "BenchOptions.reference_image " + o.reference_image +
                                                 " is " + size_text(img->width, img->height) +
                                                 " but a configuration is " + size_text(w, h));
      }
    }
    references[o.sizes.front()] = *img;
    result.reference_label = o.reference_image;
  } else {
    // The reference's own scene: another shader's, or the benchmarked one.
    std::optional<BenchState> other;
    if (!o.reference_shader.empty()) {
      SceneOptions ref_options;
      ref_options.webgl = s.scene.webgl;
      ref_options.no_unroll = s.scene.no_unroll;
      ref_options.load_timeout_s = o.spec.timeout_s;
      auto ref_scene = load_scene(o.reference_shader, ref_options);
      if (!ref_scene) return std::move(ref_scene).error();
      for (const Diagnostic& d : ref_scene->warnings) result.warnings.push_back(d);
      other.emplace(BenchState{s.renderer, std::move(ref_scene).value(), s.input, o.spec});
    }
    BenchState& rs = other ? *other : s;
    for (const auto& [w, h] : o.sizes) {
      if (references.count({w, h})) continue;
      BenchConfig ref;
      ref.defines = o.spec.scene.defines;
      for (const Define& d : o.reference_defines) set_define(ref.defines, d);
      ref.width = w;
      ref.height = h;
      ref.supersample = o.reference_supersample;
      std::vector<std::string> names;
      for (const Define& d : o.reference_defines) names.push_back(d.name);
      result.reference_label = ref.label(names, false, ref.supersample > 1);
      result.reference_file = other ? o.reference_shader : o.spec.shader;
      result.reference_defines = ref.defines;
      std::sort(result.reference_defines.begin(), result.reference_defines.end(),
                [](const Define& a, const Define& b) { return a.name < b.name; });
      result.reference_supersample = ref.supersample;
      if (other) {  // "FILE.glsl", "FILE.glsl X=1 ss2"
        bool plain = names.empty() && ref.supersample == 1;
        result.reference_label =
            o.reference_shader + (plain ? std::string() : " " + result.reference_label);
      }
      auto report = load_config(rs, ref);
      if (!report) return std::move(report).error();
      auto t0 = Clock::now();
      auto img = render_frame(rs, ref, false);
      if (!img) return std::move(img).error();
      if (result.reference_frame_ms == 0) result.reference_frame_ms = ms_since(t0);
      references[{w, h}] = std::move(img).value();
    }
    if (other) s.frames_simulated += other->frames_simulated;
  }
  return {};
}

// One configuration's point: its compile time, frame times and error against the reference;
// the configuration's load warnings go to `warnings` when given.
Status measure_point(BenchState& s, const BenchOptions& o,
                     const std::map<std::pair<int, int>, Image>& references, BenchPoint& p,
                     std::vector<Diagnostic>* warnings) {
  auto report = load_config(s, p.config);
  if (!report) return std::move(report).error();
  if (warnings) {
    for (const Diagnostic& d : report->warnings) warnings->push_back(d);
  }
  p.compile_ms = report->compile_ms;
  auto samples = time_frames(s, p.config, o);
  if (!samples) return std::move(samples).error();
  p.first_frame_ms = samples->first_ms;
  p.frame_ms = summarize_times(std::move(samples->samples));
  // The timed draws ran a feedback scene on past its frame: render that frame again.
  auto img = s.renderer.usage().feedback ? render_frame(s, p.config, false)
                                         : s.renderer.read_pixels(PixelFormat::kRGBA8);
  if (!img) return std::move(img).error();
  Image out = s.renderer.usage().feedback ? std::move(img).value()
                                          : box_downsample(*img, p.config.supersample);
  const Image& ref = references.count({p.config.width, p.config.height})
                         ? references.at({p.config.width, p.config.height})
                         : references.begin()->second;
  CompareOptions co;
  co.threshold = o.threshold;
  co.flip = o.flip || o.metric == ErrorMetric::kFlip;
  auto cmp = compare_images(out, ref, co);
  if (!cmp) return std::move(cmp).error();
  p.error = *cmp;
  auto fimg = render_frame(s, p.config, true);
  if (!fimg) return std::move(fimg).error();
  p.non_finite = compute_stats(*fimg).non_finite;
  // The float render was downsampled: count over the full-resolution frame instead.
  if (p.config.supersample > 1) {
    auto full = s.renderer.read_pixels(PixelFormat::kRGBA32F);
    if (!full) return std::move(full).error();
    p.non_finite = compute_stats(*full).non_finite;
  }
  return {};
}

}  // namespace

Result<BenchResult> run_bench(Session& session, const Scene& scene, const BenchOptions& o,
                              const BenchProgress& progress) {
  if (Status st = check_bench_options(o); !st) return std::move(st).error();
  Renderer& renderer = session.renderer();
  renderer.set_redraw_every_frame(o.all_passes);
  struct Restore {
    Renderer& r;
    ~Restore() { r.set_redraw_every_frame(false); }
  } restore{renderer};

  BenchResult result;
  result.all_passes = o.all_passes;
  result.shader = o.spec.shader;
  result.device = renderer.device();
  result.metric = o.metric;
  result.threshold = o.threshold;
  result.size = o.sizes.front();
  result.warnings = scene.warnings;
  for (const SweepAxis& a : o.sweeps) result.axes.push_back(a.name);

  BenchState s{renderer, scene, frame_input(o.spec, std::nullopt), o.spec};

  // The reference, per output size.
  std::map<std::pair<int, int>, Image> references;
  if (Status st = make_references(s, o, result, references); !st) return std::move(st).error();

  auto expanded = expand_configs(o.spec.scene.defines, o.sweeps, o.sizes, o.supersample);
  if (!expanded) return std::move(expanded).error();
  const std::vector<BenchConfig>& configs = *expanded;
  bool show_size = o.sizes.size() > 1, show_ss = o.supersample.size() > 1;
  const int n = static_cast<int>(configs.size());
  for (int i = 0; i < n; ++i) {
    BenchPoint p;
    p.config = configs[i];
    p.label = p.config.label(result.axes, show_size, show_ss);
    if (progress.start) progress.start(i, n, p.label);
    if (Status st = measure_point(s, o, references, p, i == 0 ? &result.warnings : nullptr); !st) {
      return std::move(st).error();
    }
    result.points.push_back(std::move(p));
    if (progress.done) progress.done(i, n, result.points.back());
  }
  mark_pareto(result.points, o.metric);
  result.frames_simulated = s.frames_simulated;
  return result;
}

}  // namespace toyrun
