// The chaos check: the shader rebuilt with its transcendental builtins scaled by (1 + e)
// (Scene::perturb) for each e of StressOptions::perturbations, against the base frame. A shader
// whose pixels move when sin or pow change by an ulp or two cannot keep a golden image across
// GPUs, whose implementations of these functions differ by more.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "stress_internal.hpp"
#include "toyrun/harness/golden_check.hpp"

namespace toyrun {

const char* classify_chaos(const std::vector<ChaosStep>& steps, const StressThresholds& t) {
  bool sensitive = false;
  for (const ChaosStep& s : steps) {
    if (std::fabs(s.perturb) <= t.chaos_probe && s.moved > t.chaotic_fraction) return "chaotic";
    sensitive = sensitive || s.moved > t.sensitive_fraction;
  }
  return sensitive ? "sensitive" : "stable";
}

namespace stress_detail {
namespace {

struct Step {
  double perturb = 0;
  double moved_float = 0;  // RGBA32F frames
  double moved_8bit = 0;   // both frames quantised to 8 bits, as a PNG golden sees them
  double max_abs = 0;
  Image heatmap;
};

// The share of pixels where a channel of two RGBA8 images differs by more than `threshold`,
// counted in whole levels: a one-level change is 1/255, never "more than 1/255" (the float
// difference of two levels can round either way).
double moved_levels(const Image& a, const Image& b, double threshold) {
  const double levels = threshold * 255.0 + 1e-6;
  size_t moved = 0;
  for (int y = 0; y < a.height; ++y) {
    const uint8_t *pa = a.row(y), *pb = b.row(y);
    for (int x = 0; x < a.width; ++x, pa += 4, pb += 4) {
      bool over = false;
      for (int c = 0; c < 3; ++c) over = over || std::abs(int{pa[c]} - int{pb[c]}) > levels;
      moved += over;
    }
  }
  const double total = static_cast<double>(a.width) * a.height;
  return total > 0 ? static_cast<double>(moved) / total : 0;
}

// One perturbed frame against the base; an error when the perturbed shader does not build.
Result<Step> measure(Ctx& ctx, double e, const Image& base8) {
  const StressOptions& o = ctx.options;
  const double threshold = o.thresholds.chaos_threshold;
  ctx.scene.perturb = e;
  if (Status s = load(ctx, ctx.scene.defines); !s) return std::move(s).error();
  auto img = render(ctx, o.spec.target.width, o.spec.target.height, ctx.input);
  if (!img) return std::move(img).error();
  Step s;
  s.perturb = e;
  s.moved_float = fraction_over(*img, ctx.base, threshold, CheckChannel::kAll);
  s.moved_8bit = moved_levels(img->to_rgba8(), base8, threshold);
  const Image diff = max_rgb_difference(*img, ctx.base);
  for (size_t i = 0; i < static_cast<size_t>(diff.width) * diff.height; ++i) {
    s.max_abs = std::max(s.max_abs, static_cast<double>(diff.floats()[i * 4]));
  }
  // Red at the threshold, yellow at twice, white from three times.
  s.heatmap = difference_heatmap(*img, ctx.base, 3 * threshold);
  return s;
}

std::string percent(double fraction) { return fmt("%.3g%%", fraction * 100); }

}  // namespace

Result<StressCheck> check_chaos(Ctx& ctx) {
  const StressThresholds& t = ctx.options.thresholds;
  StressCheck c;
  c.name = "chaos";
  const Image base8 = ctx.base.to_rgba8();
  std::vector<Step> steps;
  std::string build_error;
  for (double e : ctx.options.perturbations) {
    auto step = measure(ctx, e, base8);
    if (!step) {
      // Only a shader that defeats the macros gets here (its own macro games); the rest of the
      // battery still runs on the unperturbed shader.
      build_error = step.error().message;
      break;
    }
    steps.push_back(std::move(step).value());
  }
  ctx.scene.perturb = 0;
  if (Status s = load(ctx, ctx.scene.defines); !s) return std::move(s).error();
  if (!build_error.empty()) {
    c.verdict = Verdict::kWarn;
    c.summary = "not measured: the perturbed shader does not build: " +
                build_error.substr(0, build_error.find('\n'));
    return c;
  }

  std::vector<ChaosStep> moved;
  const Step* shown = steps.empty() ? nullptr : &steps.back();  // the largest e by default
  for (const Step& s : steps) {
    moved.push_back({s.perturb, s.moved_8bit});
    c.rows.push_back({fmt("e=%g", s.perturb),
                      {{"perturb", s.perturb},
                       {"moved", s.moved_8bit},
                       {"moved_float", s.moved_float},
                       {"max_abs", s.max_abs}},
                      ""});
  }
  // The heatmap of the smallest e at which pixels move: where the shader is most fragile.
  for (const Step& s : steps) {
    if (s.moved_8bit > 0 || s.moved_float > 0) {
      shown = &s;
      break;
    }
  }
  c.classification = classify_chaos(moved, t);
  c.verdict = c.classification == std::string("chaotic") ? Verdict::kWarn : Verdict::kPass;
  double at_probe = 0, worst = 0;
  for (const Step& s : steps) {
    if (std::fabs(s.perturb) <= t.chaos_probe) at_probe = std::max(at_probe, s.moved_8bit);
    worst = std::max(worst, s.moved_8bit);
  }
  c.figures = {{"moved_at_probe", at_probe},
               {"moved_max", worst},
               {"probe", t.chaos_probe},
               {"threshold", t.chaos_threshold}};
  if (shown) {
    c.heatmap = shown->heatmap;
    c.figures.push_back({"heatmap_perturb", shown->perturb});
  }
  const double largest = steps.empty() ? 0 : steps.back().perturb;
  c.summary = c.classification + ": " + percent(at_probe) + " of pixels move by more than " +
              fmt("%.3g", t.chaos_threshold) + " (8-bit) with sin, pow... scaled by 1+" +
              fmt("%g", t.chaos_probe) + ", " + percent(worst) + " by 1+" + fmt("%g", largest) +
              " (chaotic > " + percent(t.chaotic_fraction) + " at 1+" + fmt("%g", t.chaos_probe) +
              ", sensitive > " + percent(t.sensitive_fraction) + ")";
  if (c.classification == std::string("chaotic")) {
    c.summary += "; a golden of this shader will not hold across GPUs";
  }
  return c;
}

}  // namespace stress_detail
}  // namespace toyrun
