// `toyrun render` as a library call: load, compile, draw a frame range, write the images.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "toyrun/gl_context.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {

inline constexpr double kDefaultTimeoutSeconds = 10.0;
// Offline renders use a fixed date so that the same command gives the same bytes; iDate then
// advances with iTime. 2025-01-01 00:00:00.
inline constexpr Date kDefaultOfflineDate{2025.0f, 0.0f, 1.0f, 0.0f};

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
  int count() const { return last - first + 1; }
};
// "N" or "A:B" (inclusive).
Result<FrameRange> parse_frame_range(const std::string& text);

// Expands a printf-style frame pattern ("f%04d.png"); a name without a conversion is used as is.
// Anything other than one %d / %0Nd (and %%) is ErrorKind::kUsage.
Result<std::string> format_frame_path(const std::string& pattern, int frame);
bool has_frame_conversion(const std::string& pattern);

struct RenderJob {
  std::string shader;
  SceneOptions scene;
  ContextOptions context;
  TargetOptions target;
  std::string output;                // .png (RGBA8) or .exr etc.; may hold %04d for sequences
  std::optional<FrameRange> frames;  // unset: one frame
  std::optional<int> frame;
  std::optional<double> time;
  double fps = 60.0;
  Mouse mouse;
  std::optional<Date> date;  // unset: kDefaultOfflineDate advanced by iTime
  double timeout_s = kDefaultTimeoutSeconds;
};

// Where the time went, in milliseconds.
struct RenderStats {
  double context_ms = 0, load_ms = 0, validate_ms = 0, compile_ms = 0, upload_ms = 0;
  double draw_ms = 0, readback_ms = 0, encode_ms = 0, total_ms = 0;
  int frames_drawn = 0, frames_written = 0;
  DeviceInfo device;
  ShaderUsage usage;
  std::vector<Diagnostic> warnings;
};

// Called after each written frame: (index within the range, count).
using ProgressFn = std::function<void(int, int)>;

// The uniforms of frame `frame_index` (or of the job's single frame when unset).
FrameInput frame_input(const RenderJob& job, std::optional<int> frame_index);

Result<RenderStats> run_render_job(const RenderJob& job, const ProgressFn& progress = {});

}  // namespace toyrun
