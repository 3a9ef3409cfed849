// The values of Shadertoy's uniforms, computed without GL.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "toyrun/channel.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

inline constexpr float kSampleRate = 44100.0f;

// iMouse as Shadertoy defines it: xy position (updated only while held), zw where the button
// went down; z > 0 while held, negative after release; w > 0 only on the click frame.
struct Mouse {
  float x = 0, y = 0, z = 0, w = 0;
};

// Turns pointer events (pixels, bottom-left origin) into per-frame iMouse values. Used by the
// viewer; the offline renderer takes a Mouse directly (--mouse x,y,z,w).
class MouseTracker {
 public:
  void move(float x, float y);   // pointer moved (only tracked while held)
  void press(float x, float y);  // button went down
  void release();                // button went up
  // The value for the frame about to be drawn. Call once per frame: the click frame's w > 0 is
  // reported once, then w < 0.
  Mouse next_frame();

 private:
  Mouse m_;
  bool held_ = false;
  bool clicked_this_frame_ = false;
};

// iDate = (year, month 0-11, day 1-31, seconds since local midnight with fractions).
struct Date {
  float year = 0, month = 0, day = 0, seconds = 0;
};
// From seconds since the Unix epoch, in local time (or UTC when utc is set).
Date date_from_unix(double unix_seconds, bool utc = false);
// Parses --date "YYYY-MM-DD[THH:MM:SS[.fff]]" (month 1-12 as people write it).
Result<Date> parse_date(const std::string& text);

struct FrameTiming {
  int frame = 0;
  float time = 0;
  float time_delta = 0;
  float frame_rate = 60;
};
// Offline: time = frame / fps, unless `time` is given; then frame = floor(time * fps) unless
// `frame` is given too. iTimeDelta = 1 / fps.
FrameTiming fixed_timestep(std::optional<int> frame, std::optional<double> time, double fps);

// Everything the prelude declares, in the site's order.
struct UniformValues {
  std::array<float, 3> resolution{0, 0, 1};
  float time = 0;
  std::array<float, 4> channel_time{};
  Mouse mouse;
  Date date;
  float sample_rate = kSampleRate;
  std::array<std::array<float, 3>, kChannelCount> channel_resolution{};
  int frame = 0;
  float time_delta = 0;
  float frame_rate = 60;
};

// iChannelResolution[i] for a bound input of the given size: (w, h, 1) for 2D, buffers and the
// keyboard (256, 3, 1), (size, size, 1) for a cube map, zero for an empty channel.
std::array<float, 3> channel_resolution(ChannelType type, int width, int height);

// Parses --mouse "x,y,z,w" (or "x,y", meaning held at x,y since a click there on an earlier
// frame: z=x, w=-y).
Result<Mouse> parse_mouse(const std::string& text);

}  // namespace toyrun
