// A window with a GL context, behind an interface free of GLFW: only glfw_context.cpp includes
// GLFW. Input arrives as plain events (JS key codes, window coordinates) that the viewer drains
// once per loop iteration.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "toyrun/gl_context.hpp"
#include "toyrun_viewer/controls.hpp"

namespace toyrun::viewer {

enum class EventType {
  kKey,          // key (JS code), down, repeat, mods
  kMouseButton,  // button (0 = left), down, x/y
  kCursor,       // x/y
  kResize,       // the framebuffer size changed
  kRefresh,      // the window needs its contents again (expose)
  kIconify,      // down = iconified
  kClose,        // the user closed the window
};

struct InputEvent {
  EventType type = EventType::kRefresh;
  int key = 0;  // JS keyCode, 0 when the key has none
  int button = 0;
  bool down = false;
  bool repeat = false;
  Modifiers mods;
  double x = 0, y = 0;  // cursor, window coordinates, top-left origin
};

struct WindowOptions {
  int width = 800, height = 450;  // window size in screen coordinates
  std::string title = "toyrun";
  bool prefer_es = true;  // an OpenGL ES 3.0 context first, else desktop GL 3.3 core
  bool vsync = true;
};

class Window : public GlContext {
 public:
  // Waits up to timeout_s for events (0: only polls), then queues them.
  virtual void wait_events(double timeout_s) = 0;
  virtual std::vector<InputEvent> take_events() = 0;
  virtual bool should_close() const = 0;
  virtual void request_close() = 0;
  virtual std::pair<int, int> framebuffer_size() const = 0;
  virtual std::pair<int, int> window_size() const = 0;
  virtual bool iconified() const = 0;
  virtual void set_title(const std::string& title) = 0;
  virtual void swap_buffers() = 0;
  // "OpenGL ES 3.0 (EGL)", "OpenGL 3.3 core (native)"...
  virtual std::string context_description() const = 0;
};

// Opens the window and makes its context current. No display (no DISPLAY / WAYLAND_DISPLAY, or
// a server that cannot be reached) is ErrorKind::kRender with a message suggesting
// `toyrun render`.
Result<std::unique_ptr<Window>> create_window(const WindowOptions& options);

}  // namespace toyrun::viewer
