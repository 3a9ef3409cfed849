// Shared between the stress checks (stress.cpp, stress_sweeps.cpp, stress_chaos.cpp).
#pragma once

#include "toyrun/harness/stress.hpp"
#include "toyrun/metrics.hpp"

namespace toyrun::stress_detail {

struct Ctx {
  const StressOptions& options;
  Renderer& renderer;
  Scene scene;       // defines replaced by the knob sweeps, perturb by the chaos check
  FrameInput input;  // the base frame (options.time)
  Image base;        // RGBA32F at the base size and input
  int64_t frames_simulated = 0;  // run before the frames asked for (feedback scenes)
};

FrameInput input_at(double time);
// Loads `defines` (recompiling only when they differ) and renders one RGBA32F frame.
Result<Image> render(Ctx& ctx, int width, int height, const FrameInput& input);
Status load(Ctx& ctx, const std::vector<Define>& defines);

// Per-pixel max |a - b| over RGB as an RGBA32F image in R (for difference_heatmap).
Image max_rgb_difference(const Image& a, const Image& b);
double mean_rgb(const ImageStats& stats);
void worsen(Verdict& v, Verdict to);
std::string fmt(const char* format, double v);

Result<StressCheck> check_knob(Ctx& ctx, const SweepAxis& axis, const std::string& default_value);
Result<StressCheck> check_resolution(Ctx& ctx);
Result<StressCheck> check_chaos(Ctx& ctx);  // stress_chaos.cpp

}  // namespace toyrun::stress_detail
