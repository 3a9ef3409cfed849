// What to render, as one value: the shader, its scene options, the backend, the target and the
// frame (or frames) with their inputs. A front end resolves its flags into one RenderSpec; golden
// cases, bench and stress options hold one instead of copies of its fields.
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "toyrun/gl_context.hpp"
#include "toyrun/input_timeline.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/scene.hpp"
#include "toyrun/uniforms.hpp"

namespace toyrun {

inline constexpr double kDefaultTimeoutSeconds = 10.0;
// Offline renders use a fixed date so that the same command gives the same bytes; iDate then
// advances with iTime. 2025-01-01 00:00:00.
inline constexpr Date kDefaultOfflineDate{2025.0f, 0.0f, 1.0f, 0.0f};

// Limits of the frame inputs (docs/reliability.md), checked by the parsers below, by the front
// ends' flags and by check_frame_inputs. A frame index (--frame, the last of --frames, or
// floor(time * fps)) is at most kMaxFrameIndex (46 hours at 60 fps), so frame counters and
// sequence loops stay far from int overflow.
inline constexpr int kMaxFrameIndex = 10000000;
inline constexpr double kMaxTimeSeconds = 10000000.0;  // iTime, --time
inline constexpr double kMinFps = 0.001, kMaxFps = 10000.0;
inline constexpr double kMaxTimeoutSeconds = 1000000.0;  // --timeout (0: no limit)
// Each side of WxH as parsed (the driver's own maximum, checked when the target is made, is
// usually far lower: 16384 for llvmpipe).
inline constexpr int kMaxSizeSide = 1000000;

struct FrameRange {
  int first = 0;
  int last = 0;  // inclusive
  int count() const { return last - first + 1; }
};
// "N" or "A:B" (inclusive), 0 <= A <= B <= kMaxFrameIndex. Errors name the text, not where it
// came from.
Result<FrameRange> parse_frame_range(const std::string& text);

// "WxH", each from 1 to kMaxSizeSide. Errors name the text, not where it came from.
Result<std::pair<int, int>> parse_size(const std::string& text);

struct RenderSpec {
  std::string shader;  // a .glsl file or a shadertoy.com .json export
  SceneOptions scene;
  ContextOptions context;
  TargetOptions target;
  std::optional<FrameRange> frames;  // a sequence; unset: one frame
  std::optional<int> frame;          // the single frame's iFrame (default 0 or time * fps)
  std::optional<double> time;        // the single frame's iTime (default frame / fps)
  double fps = 60.0;
  Mouse mouse;
  // Mouse and keyboard events per frame (input_timeline.hpp); when set, iMouse comes from it
  // (not `mouse`) and the keyboard texture is set before every frame drawn or simulated.
  std::optional<InputTimeline> input;
  std::optional<Date> date;  // unset: kDefaultOfflineDate advanced by iTime
  double timeout_s = kDefaultTimeoutSeconds;
};

// load_scene(spec.shader, spec.scene) with the spec's timeout_s as the time its files (the
// includes of every pass) may take to read (SceneOptions::load_timeout_s).
Result<Scene> load_spec_scene(const RenderSpec& spec);

// The spec's time, fps, frame, frames and timeout within the limits above (ErrorKind::kUsage
// naming the values): a time of 1e7 s at 60 fps is frame 6e8, past kMaxFrameIndex.
Status check_frame_inputs(const RenderSpec& spec);

// The uniforms of frame `frame_index` of a sequence, or of the spec's single frame when unset.
FrameInput frame_input(const RenderSpec& spec, std::optional<int> frame_index);
// With an input timeline, sets the renderer's keyboard texture to frame `frame`'s (else
// nothing): call before drawing or simulating that frame.
void apply_frame_keyboard(Renderer& renderer, const RenderSpec& spec, int frame);

// The first frame the spec draws: its sequence's first, or its single frame's iFrame.
int first_frame(const RenderSpec& spec);

// On shadertoy.com frame N of a scene whose passes read last frame's output is what N+1 frames
// of accumulation give. When the loaded scene has such feedback (ShaderUsage::feedback), this
// runs frames 0..first_frame(spec)-1 with the fixed timestep, buffers only, and returns how
// many it ran; a scene without feedback needs none (0). More than kMaxSimulatedFrames is
// ErrorKind::kUsage.
inline constexpr int kMaxSimulatedFrames = 1000000;
Result<int> simulate_frames_before(Renderer& renderer, const RenderSpec& spec);

}  // namespace toyrun
