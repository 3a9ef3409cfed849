#include "toyrun_viewer/controls.hpp"

#include <algorithm>
#include <cmath>

namespace toyrun::viewer {

Action action_for_key(int key, Modifiers mods) {
  if (key == keys::kF1) return Action::kHelp;
  if (key == keys::kPause) return Action::kTogglePause;
  if (key == keys::kF5) return Action::kRestart;
  if (key == keys::kF10) return Action::kStep;
  if (key == keys::kF12) return Action::kScreenshot;
  if (!mods.control || mods.alt) return Action::kNone;
  switch (key) {
    case 'Q':
      return Action::kQuit;
    case 'P':
      return Action::kTogglePause;
    case 'R':
      return Action::kRestart;
    case keys::kRight:
      return Action::kStep;
    case 'S':
      return Action::kScreenshot;
    case keys::kEqual:
    case keys::kNumpadAdd:
      return Action::kScaleUp;
    case keys::kMinus:
    case keys::kNumpadSubtract:
      return Action::kScaleDown;
    case '0':
    case keys::kNumpad0:
      return Action::kScaleReset;
    default:
      return Action::kNone;
  }
}

const char* to_string(Action action) {
  switch (action) {
    case Action::kNone:
      return "none";
    case Action::kQuit:
      return "quit";
    case Action::kTogglePause:
      return "pause";
    case Action::kRestart:
      return "restart";
    case Action::kStep:
      return "step";
    case Action::kScreenshot:
      return "screenshot";
    case Action::kScaleUp:
      return "scale_up";
    case Action::kScaleDown:
      return "scale_down";
    case Action::kScaleReset:
      return "scale_reset";
    case Action::kHelp:
      return "help";
  }
  return "none";
}

const char* controls_help() {
  return "Controls (plain keys, Space, arrows and Escape go to the shader's keyboard texture):\n"
         "  Ctrl+P, Pause        pause / resume\n"
         "  Ctrl+R, F5           restart time (iTime = 0, iFrame = 0)\n"
         "  Ctrl+Right, F10      step one frame (1/60 s; pauses first)\n"
         "  Ctrl+S, F12          screenshot to PNG (the render target's pixels)\n"
         "  Ctrl+= / Ctrl+-      resolution scale up / down; Ctrl+0: scale 1\n"
         "  F1                   print these controls\n"
         "  Ctrl+Q, close        quit\n"
         "  left mouse button    iMouse (Shadertoy's click / held / released signs)\n";
}

bool KeyboardState::key(int key, bool down) {
  if (key < 0 || key > 255) return false;
  uint8_t& is_down = bytes_[key];
  uint8_t now = down ? 255 : 0;
  if (is_down == now) return false;
  if (down) {
    bytes_[256 + key] = 255;
    bytes_[512 + key] = bytes_[512 + key] ? 0 : 255;
  }
  is_down = now;
  changed_ = true;
  return true;
}

bool KeyboardState::end_frame() {
  bool any = false;
  for (int k = 0; k < 256; ++k) {
    if (bytes_[256 + k] != 0) {
      bytes_[256 + k] = 0;
      any = true;
    }
  }
  if (any) changed_ = true;
  return any;
}

bool KeyboardState::take_changed() {
  bool c = changed_;
  changed_ = false;
  return c;
}

bool KeyboardState::down(int key) const { return key >= 0 && key < 256 && bytes_[key] != 0; }

TargetPoint cursor_to_target(double cx, double cy, int window_w, int window_h, int target_w,
                             int target_h) {
  if (window_w < 1 || window_h < 1) return {};
  double x = std::floor(cx / window_w * target_w);
  double y = std::floor(target_h - cy / window_h * target_h);
  return {static_cast<float>(x), static_cast<float>(y)};
}

double next_scale(double current, int direction) {
  if (direction > 0) {
    for (double s : kScaleSteps) {
      if (s > current + 1e-9) return s;
    }
    return kScaleSteps.back();
  }
  for (auto it = kScaleSteps.rbegin(); it != kScaleSteps.rend(); ++it) {
    if (*it < current - 1e-9) return *it;
  }
  return kScaleSteps.front();
}

std::pair<int, int> scaled_size(int fb_w, int fb_h, double scale) {
  int w = static_cast<int>(std::lround(fb_w * scale));
  int h = static_cast<int>(std::lround(fb_h * scale));
  return {std::max(1, w), std::max(1, h)};
}

}  // namespace toyrun::viewer
