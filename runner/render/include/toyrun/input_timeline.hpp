// Input timelines: mouse and keyboard events per frame (`render --input FILE.json`, a golden
// case's "input", what `view --record FILE` writes), so that interactive shaders render the
// same frames offline. The file:
//   {"events": [{"frame": 0, "mouse": "down", "x": 10, "y": 20},
//               {"frame": 3, "mouse": "move", "x": 15, "y": 22},
//               {"frame": 5, "mouse": "up"},
//               {"frame": 2, "key": 65, "down": true},
//               {"frame": 4, "key": 65, "down": false}]}
// An event at frame F happens before frame F is drawn; events of one frame apply in file order.
// x, y are pixels with a bottom-left origin; key is a JavaScript key code (0-255), what the
// site's keyboard texture is indexed by.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "toyrun/renderer.hpp"
#include "toyrun/result.hpp"
#include "toyrun/uniforms.hpp"

namespace toyrun {

struct InputEvent {
  enum class Kind { kMouseDown, kMouseMove, kMouseUp, kKeyDown, kKeyUp };
  int frame = 0;
  Kind kind = Kind::kMouseMove;
  float x = 0, y = 0;  // mouse events (up: unused)
  int key = 0;         // key events
};

inline constexpr size_t kMaxInputEvents = 1000000;

struct InputTimeline {
  std::vector<InputEvent> events;  // sorted by frame (stable: a frame's keep their order)
  bool empty() const { return events.empty(); }
  bool has_keys() const;
};

// What the shader sees on one frame.
struct InputState {
  Mouse mouse;  // iMouse as the site computes it (see MouseTracker)
  std::array<uint8_t, kKeyboardBytes> keyboard{};  // rows: down, pressed this frame, toggled
};

// iMouse and the keyboard texture of frame `frame`, from the events up to it: xy is the last
// position while the button was down; zw the press position, z > 0 while held and negative after
// the release, w > 0 on the press frame only. Keyboard row 1 is 255 for a key that went down on
// this frame; row 2 flips with each press. Never clicked: iMouse is all zeros.
InputState input_at(const InputTimeline& timeline, int frame);

// Parses the JSON text; errors are ErrorKind::kInput as "ORIGIN: events[3].x: expected a
// number" (frames 0-kMaxFrameIndex, keys 0-255, coordinates finite).
Result<InputTimeline> parse_input_timeline(const std::string& text, const std::string& origin);
Result<InputTimeline> load_input_timeline(const std::string& path);
// The file format above (what the viewer's recorder writes), one event per line.
std::string input_timeline_json(const InputTimeline& timeline);

}  // namespace toyrun
