// The chaos probe of `toyrun test --chaos-check`: one more render of a case with the
// transcendental builtins scaled by (1 + e), held to the case's own checks against the case's
// unperturbed render. GPUs differ in sin, pow... by more than an ulp or two; a case that fails
// its checks on such a change has a golden that only holds on the machine that wrote it.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "toyrun/harness/golden.hpp"
#include "toyrun/render_spec.hpp"

namespace toyrun {
namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

Result<Image> perturbed_render(Renderer& renderer, const GoldenCase& c, double perturb) {
  SceneOptions options = c.spec.scene;
  options.perturb = perturb;
  options.load_timeout_s = c.spec.timeout_s;
  auto scene = load_scene(c.spec.shader, options);
  if (!scene) return std::move(scene).error();
  if (auto loaded = renderer.load(*scene, c.spec.timeout_s); !loaded) {
    return std::move(loaded).error();
  }
  const TargetOptions& t = renderer.target();
  if (t.width != c.spec.target.width || t.height != c.spec.target.height ||
      t.float_target != c.spec.target.float_target) {
    if (Status s = renderer.set_target(c.spec.target); !s) return std::move(s).error();
  }
  if (auto simulated = simulate_frames_before(renderer, c.spec); !simulated) {
    return std::move(simulated).error();
  }
  if (Status s = renderer.draw(frame_input(c.spec, std::nullopt), c.spec.timeout_s); !s) {
    return std::move(s).error();
  }
  return renderer.read_pixels(c.spec.target.float_target ? PixelFormat::kRGBA32F
                                                         : PixelFormat::kRGBA8);
}

}  // namespace

std::optional<std::string> chaos_warning(Renderer& renderer, const GoldenCase& c,
                                         const Image& actual, double perturb) {
  const std::string scaled = "with sin, cos, pow... scaled by 1+" + fmt("%g", perturb);
  auto img = perturbed_render(renderer, c, perturb);
  if (!img) {
    const std::string why = img.error().message;
    return "chaos: no render " + scaled + ": " + why.substr(0, why.find('\n'));
  }
  Comparison all;
  auto outcomes = evaluate_checks(*img, actual, c.checks, &all);
  if (!outcomes) return "chaos: " + outcomes.error().message;
  const CheckOutcome* failed = nullptr;
  for (const CheckOutcome& o : *outcomes) {
    if (!o.ok) {
      failed = &o;
      break;
    }
  }
  if (!failed) return std::nullopt;
  double mean_diff = 0, stddev_diff = 0;
  for (int ch = 0; ch < 3; ++ch) {
    mean_diff = std::max(mean_diff, std::fabs(all.mean_diff[ch]));
    stddev_diff = std::max(stddev_diff, std::fabs(all.stddev_diff[ch]));
  }
  return "chaotic at its tolerance: " + scaled + " the render fails " + failed->message() +
         " against this one (" + fmt("%.3g%%", all.fraction_over * 100) +
         " of pixels move by more than 1/255), so its golden will not hold across GPUs; check a "
         "coarser metric with a margin over the perturbed render's (mean_diff " +
         fmt("%.3g", mean_diff) + ", stddev_diff " + fmt("%.3g", stddev_diff) + ", ssim " +
         fmt("%.3g", all.ssim) + ")";
}

}  // namespace toyrun
