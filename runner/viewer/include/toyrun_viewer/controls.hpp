// The viewer's input model, free of any window system: JS key codes (what Shadertoy's keyboard
// texture is indexed by), the control keys, the keyboard texture's state and the mapping from
// window cursor coordinates to render-target pixels.
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include "toyrun/renderer.hpp"

namespace toyrun::viewer {

// JavaScript KeyboardEvent.keyCode values (letters are 'A'..'Z', digits '0'..'9').
namespace keys {
inline constexpr int kBackspace = 8, kTab = 9, kEnter = 13, kShift = 16, kControl = 17, kAlt = 18,
                     kPause = 19, kCapsLock = 20, kEscape = 27, kSpace = 32, kPageUp = 33,
                     kPageDown = 34, kEnd = 35, kHome = 36, kLeft = 37, kUp = 38, kRight = 39,
                     kDown = 40, kInsert = 45, kDelete = 46, kNumpad0 = 96, kNumpadMultiply = 106,
                     kNumpadAdd = 107, kNumpadSubtract = 109, kNumpadDecimal = 110,
                     kNumpadDivide = 111, kF1 = 112, kF5 = 116, kF10 = 121, kF12 = 123,
                     kSemicolon = 186, kEqual = 187, kComma = 188, kMinus = 189, kPeriod = 190,
                     kSlash = 191, kBackquote = 192, kBracketLeft = 219, kBackslash = 220,
                     kBracketRight = 221, kQuote = 222;
}  // namespace keys

struct Modifiers {
  bool control = false, shift = false, alt = false;
};

// What a key press does in the viewer. Controls use Ctrl combinations and F-keys so that plain
// keys (space, letters, arrows, Escape) reach shaders that read the keyboard.
enum class Action {
  kNone,         // an ordinary key: goes to the keyboard texture
  kQuit,         // Ctrl+Q
  kTogglePause,  // Ctrl+P, Pause
  kRestart,      // Ctrl+R, F5: iTime and iFrame back to 0
  kStep,         // Ctrl+Right, F10: one frame (pauses first when running)
  kScreenshot,   // Ctrl+S, F12
  kScaleUp,      // Ctrl+= / Ctrl++ / Ctrl+numpad +
  kScaleDown,    // Ctrl+- / Ctrl+numpad -
  kScaleReset,   // Ctrl+0
  kHelp,         // F1: print the controls
};
Action action_for_key(int js_key, Modifiers mods);
const char* to_string(Action action);

// The controls as printed by --help and F1.
const char* controls_help();

// Shadertoy's keyboard texture: 256x3 bytes, row 0 = key is down, row 1 = went down since the
// last drawn frame, row 2 = toggled by each press. 255 or 0.
class KeyboardState {
 public:
  // A key event (JS key code 0..255; others are ignored). Returns whether the bytes changed.
  // Call it for presses and releases only: auto-repeat is not a new press.
  bool key(int js_key, bool down);
  // After a frame is drawn: clears row 1. True when that changed anything (the next frame
  // differs for a shader reading the keyboard).
  bool end_frame();
  // Set by key() and end_frame() when the bytes changed; cleared by take_changed().
  bool take_changed();
  const std::array<uint8_t, kKeyboardBytes>& bytes() const { return bytes_; }
  bool down(int js_key) const;

 private:
  std::array<uint8_t, kKeyboardBytes> bytes_{};
  bool changed_ = false;
};

struct TargetPoint {
  float x = 0, y = 0;
};
// A cursor position in window coordinates (top-left origin, screen units, as GLFW reports it)
// as render-target pixels with Shadertoy's convention: bottom-left origin, floor of the pixel
// (x = floor(cx / window_w * target_w), y = floor(target_h - cy / window_h * target_h)). The
// target is the framebuffer times the resolution scale; the window may differ from the
// framebuffer (HiDPI), which the ratio absorbs.
TargetPoint cursor_to_target(double cursor_x, double cursor_y, int window_w, int window_h,
                             int target_w, int target_h);

// Resolution scales offered by Ctrl+= / Ctrl+-.
inline constexpr std::array<double, 8> kScaleSteps{0.125, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 4.0};
// The next step above (direction > 0) or below the current scale; stays at the ends.
double next_scale(double current, int direction);
// The render target for a framebuffer at a scale (at least 1x1).
std::pair<int, int> scaled_size(int framebuffer_w, int framebuffer_h, double scale);

}  // namespace toyrun::viewer
