// The GLFW window and its GL context: the only file of toyrun that includes GLFW.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <utility>

#include "window.hpp"

namespace toyrun::viewer {
namespace {

std::string glfw_error_text() {
  const char* description = nullptr;
  int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "unknown GLFW error";
  return description ? std::string(description) : "GLFW error " + std::to_string(code);
}

// GLFW keys -> JavaScript keyCodes, as a browser reports them to Shadertoy (beside the ranges
// js_key_code maps: letters, digits, F1-F12 and the numeric pad's digits).
constexpr std::pair<int, int> kJsKeyCodes[] = {
    {GLFW_KEY_SPACE, keys::kSpace},
    {GLFW_KEY_ENTER, keys::kEnter},
    {GLFW_KEY_KP_ENTER, keys::kEnter},
    {GLFW_KEY_ESCAPE, keys::kEscape},
    {GLFW_KEY_TAB, keys::kTab},
    {GLFW_KEY_BACKSPACE, keys::kBackspace},
    {GLFW_KEY_LEFT_SHIFT, keys::kShift},
    {GLFW_KEY_RIGHT_SHIFT, keys::kShift},
    {GLFW_KEY_LEFT_CONTROL, keys::kControl},
    {GLFW_KEY_RIGHT_CONTROL, keys::kControl},
    {GLFW_KEY_LEFT_ALT, keys::kAlt},
    {GLFW_KEY_RIGHT_ALT, keys::kAlt},
    {GLFW_KEY_PAUSE, keys::kPause},
    {GLFW_KEY_CAPS_LOCK, keys::kCapsLock},
    {GLFW_KEY_PAGE_UP, keys::kPageUp},
    {GLFW_KEY_PAGE_DOWN, keys::kPageDown},
    {GLFW_KEY_END, keys::kEnd},
    {GLFW_KEY_HOME, keys::kHome},
    {GLFW_KEY_LEFT, keys::kLeft},
    {GLFW_KEY_UP, keys::kUp},
    {GLFW_KEY_RIGHT, keys::kRight},
    {GLFW_KEY_DOWN, keys::kDown},
    {GLFW_KEY_INSERT, keys::kInsert},
    {GLFW_KEY_DELETE, keys::kDelete},
    {GLFW_KEY_KP_MULTIPLY, keys::kNumpadMultiply},
    {GLFW_KEY_KP_ADD, keys::kNumpadAdd},
    {GLFW_KEY_KP_SUBTRACT, keys::kNumpadSubtract},
    {GLFW_KEY_KP_DECIMAL, keys::kNumpadDecimal},
    {GLFW_KEY_KP_DIVIDE, keys::kNumpadDivide},
    {GLFW_KEY_SEMICOLON, keys::kSemicolon},
    {GLFW_KEY_EQUAL, keys::kEqual},
    {GLFW_KEY_COMMA, keys::kComma},
    {GLFW_KEY_MINUS, keys::kMinus},
    {GLFW_KEY_PERIOD, keys::kPeriod},
    {GLFW_KEY_SLASH, keys::kSlash},
    {GLFW_KEY_GRAVE_ACCENT, keys::kBackquote},
    {GLFW_KEY_LEFT_BRACKET, keys::kBracketLeft},
    {GLFW_KEY_BACKSLASH, keys::kBackslash},
    {GLFW_KEY_RIGHT_BRACKET, keys::kBracketRight},
    {GLFW_KEY_APOSTROPHE, keys::kQuote},
};

// GLFW key -> JavaScript keyCode, as a browser reports it to Shadertoy; 0 for a key it has none.
int js_key_code(int key) {
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) return 'A' + (key - GLFW_KEY_A);
  if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) return '0' + (key - GLFW_KEY_0);
  if (key >= GLFW_KEY_F1 && key <= GLFW_KEY_F12) return keys::kF1 + (key - GLFW_KEY_F1);
  if (key >= GLFW_KEY_KP_0 && key <= GLFW_KEY_KP_9) return keys::kNumpad0 + (key - GLFW_KEY_KP_0);
  for (const auto& [glfw, js] : kJsKeyCodes) {
    if (glfw == key) return js;
  }
  return 0;
}

Modifiers modifiers(int mods) {
  return {(mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0};
}

InputEvent event(EventType type) {
  InputEvent e;
  e.type = type;
  return e;
}

struct Attempt {
  bool es;
  int creation_api;
  const char* description;
};

class GlfwWindow final : public Window {
 public:
  GlfwWindow(GLFWwindow* window, bool es, std::string description)
      : window_(window), es_(es), description_(std::move(description)) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
      InputEvent e = event(EventType::kKey);
      e.key = js_key_code(key);
      e.down = action != GLFW_RELEASE;
      e.repeat = action == GLFW_REPEAT;
      e.mods = modifiers(mods);
      self(w).events_.push_back(e);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
      InputEvent e = event(EventType::kMouseButton);
      e.button = button;
      e.down = action == GLFW_PRESS;
      e.mods = modifiers(mods);
      glfwGetCursorPos(w, &e.x, &e.y);
      self(w).events_.push_back(e);
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
      InputEvent e = event(EventType::kCursor);
      e.x = x;
      e.y = y;
      self(w).events_.push_back(e);
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int, int) {
      self(w).events_.push_back(event(EventType::kResize));
    });
    glfwSetWindowRefreshCallback(
        window_, [](GLFWwindow* w) { self(w).events_.push_back(event(EventType::kRefresh)); });
    glfwSetWindowIconifyCallback(window_, [](GLFWwindow* w, int iconified) {
      InputEvent e = event(EventType::kIconify);
      e.down = iconified == GLFW_TRUE;
      self(w).events_.push_back(e);
    });
    glfwSetWindowCloseCallback(
        window_, [](GLFWwindow* w) { self(w).events_.push_back(event(EventType::kClose)); });
  }
  ~GlfwWindow() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  Status make_current() override {
    glfwMakeContextCurrent(window_);
    return {};
  }
  void* get_proc_address(const char* name) const override {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
  }
  bool is_es() const override { return es_; }
  std::string backend_name() const override { return es_ ? "glfw-es" : "glfw-gl"; }

  void wait_events(double timeout_s) override {
    if (timeout_s > 0) {
      glfwWaitEventsTimeout(timeout_s);
    } else {
      glfwPollEvents();
    }
  }
  std::vector<InputEvent> take_events() override { return std::exchange(events_, {}); }
  bool should_close() const override { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
  void request_close() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
  std::pair<int, int> framebuffer_size() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {w, h};
  }
  std::pair<int, int> window_size() const override {
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    return {w, h};
  }
  bool iconified() const override {
    return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE;
  }
  void set_title(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
  void swap_buffers() override { glfwSwapBuffers(window_); }
  std::string context_description() const override { return description_; }

 private:
  static GlfwWindow& self(GLFWwindow* w) {
    return *static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
  }
  GLFWwindow* window_;
  bool es_;
  std::string description_;
  std::vector<InputEvent> events_;
};

Error no_display(const std::string& why) {
  return make_error(ErrorKind::kRender,
                    "no display: " + why +
                        ". `toyrun view` needs a window system; use `toyrun render` to render "
                        "offscreen (no display needed), or run the viewer under xvfb-run");
}

}  // namespace

Result<std::unique_ptr<Window>> create_window(const WindowOptions& options) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 == nullptr || *x11 == '\0') && (wayland == nullptr || *wayland == '\0')) {
    return no_display("neither DISPLAY nor WAYLAND_DISPLAY is set");
  }
  if (glfwInit() != GLFW_TRUE) {
    return no_display("cannot connect to the window system (" + glfw_error_text() + ")");
  }
  const Attempt es_attempts[] = {
      {true, GLFW_EGL_CONTEXT_API, "OpenGL ES 3.0 (EGL)"},
      {true, GLFW_NATIVE_CONTEXT_API, "OpenGL ES 3.0 (native)"},
  };
  const Attempt gl_attempts[] = {
      {false, GLFW_NATIVE_CONTEXT_API, "OpenGL 3.3 core (native)"},
      {false, GLFW_EGL_CONTEXT_API, "OpenGL 3.3 core (EGL)"},
  };
  std::vector<Attempt> attempts;
  if (options.prefer_es)
    attempts.insert(attempts.end(), std::begin(es_attempts), std::end(es_attempts));
  attempts.insert(attempts.end(), std::begin(gl_attempts), std::end(gl_attempts));
  if (!options.prefer_es)
    attempts.insert(attempts.end(), std::begin(es_attempts), std::end(es_attempts));

  std::string failures;
  for (const Attempt& a : attempts) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, a.creation_api);
    if (a.es) {
      glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    } else {
      glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
      glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
      glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
      glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    }
    glfwWindowHint(GLFW_SAMPLES, 0);
    GLFWwindow* w =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (w == nullptr) {
      failures += std::string("\n  ") + a.description + ": " + glfw_error_text();
      continue;
    }
    glfwMakeContextCurrent(w);
    glfwSwapInterval(options.vsync ? 1 : 0);
    return std::unique_ptr<Window>(std::make_unique<GlfwWindow>(w, a.es, a.description));
  }
  glfwTerminate();
  return make_error(ErrorKind::kRender,
                    "cannot create a window with an OpenGL ES 3.0 or OpenGL "
                    "3.3 context:" +
                        failures);
}

}  // namespace toyrun::viewer
