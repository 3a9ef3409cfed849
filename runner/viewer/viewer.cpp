// The viewer's loop: events, reload on change, draw only when the image can change, present.
#include "toyrun_viewer/viewer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "event_log.hpp"
#include "scene_session.hpp"
#include "toyrun/clock.hpp"
#include "toyrun/image_io.hpp"
#include "toyrun/input_timeline.hpp"
#include "toyrun/terminal_text.hpp"
#include "toyrun_viewer/controls.hpp"
#include "toyrun_viewer/file_watcher.hpp"
#include "window.hpp"

namespace toyrun::viewer {
namespace {

// How long the loop sleeps in glfwWaitEventsTimeout when nothing needs drawing: the latency of
// noticing a saved file while idle (inotify cannot wake GLFW's wait itself).
constexpr double kIdleWaitSeconds = 0.05;
constexpr double kStepSeconds = 1.0 / 60.0;
constexpr double kTitleIntervalSeconds = 0.25;
constexpr double kFpsWindowSeconds = 0.5;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double unix_now() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

std::string format_ms(double ms) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", ms);
  return buf;
}

class Viewer {
 public:
  Viewer(const ViewerOptions& options, Window& window, FileWatcher& watcher, EventLog& log)
      : options_(options),
        window_(window),
        watcher_(watcher),
        log_(log),
        session_(window, options.shader, options.scene),
        scale_(options.scale),
        paused_(options.start_paused) {}

  int run();

 private:
  void handle_events();
  void handle_key(const InputEvent& e);
  void do_action(Action action);
  void reload(const std::vector<std::string>& changed, bool fresh);
  Status update_target();
  Status draw_frame();
  void present();
  void screenshot(const char* reason);
  void update_title(bool force);
  bool wants_frame() const { return dirty_ || step_ || (!paused_ && session_.continuous()); }

  const ViewerOptions& options_;
  Window& window_;
  FileWatcher& watcher_;
  EventLog& log_;
  SceneSession session_;
  MouseTracker mouse_;
  KeyboardState keyboard_;
  double scale_;
  bool paused_;
  bool dirty_ = true;          // the next loop iteration draws
  bool step_ = false;          // draw one frame while paused
  bool need_present_ = false;  // the window needs the last frame again
  bool screenshot_pending_ = false;
  bool iconified_ = false;
  bool mouse_held_ = false;
  bool drawn_ = false;  // a frame exists in the core's framebuffer
  bool target_set_ = false;
  double time_ = 0;  // iTime
  double last_frame_time_ = 0;
  int frame_ = 0;  // iFrame of the next frame
  int frames_drawn_ = 0;
  FrameInput last_input_;
  double last_draw_ms_ = 0;
  double fps_ = 0;
  int fps_frames_ = 0;
  Clock::time_point start_ = Clock::now();
  Clock::time_point fps_since_ = start_;
  Clock::time_point title_at_{};
  std::string error_text_;  // the last failed reload's first diagnostic, for the title
  int screenshots_ = 0;
  int exit_code_ = 0;
  toyrun::InputTimeline recorded_;  // --record: what the shader was given, by iFrame
  void record(toyrun::InputEvent e);
  void write_recording();
};

void Viewer::record(toyrun::InputEvent e) {
  if (options_.record.empty()) return;
  e.frame = frame_;  // the events reach the next frame drawn
  auto& ev = recorded_.events;
  // Only a frame's last position matters: consecutive moves in one frame are one event.
  if (e.kind == toyrun::InputEvent::Kind::kMouseMove && !ev.empty() && ev.back().frame == e.frame &&
      ev.back().kind == toyrun::InputEvent::Kind::kMouseMove) {
    ev.back() = e;
    return;
  }
  ev.push_back(e);
}

void Viewer::write_recording() {
  if (options_.record.empty()) return;
  if (Status s = write_file_atomic(options_.record, input_timeline_json(recorded_)); !s) {
    std::cerr << "toyrun view: --record: " << terminal_safe(s.error().message) << "\n";
    if (exit_code_ == 0) exit_code_ = static_cast<int>(exit_code_for(s.error().kind));
    return;
  }
  std::cerr << "toyrun view: recorded " << recorded_.events.size() << " input events to "
            << terminal_safe(options_.record) << "\n";
}

void Viewer::reload(const std::vector<std::string>& changed, bool fresh) {
  LoadOutcome out = session_.load(fresh);
  for (const std::string& w : watcher_.watch(session_.watched_paths())) {
    std::cerr << "toyrun view: warning: " << terminal_safe(w) << "\n";
  }
  nlohmann::json changed_json = changed;
  if (out.ok) {
    error_text_.clear();
    for (const Diagnostic& d : out.warnings) std::cerr << terminal_safe(d.format()) << "\n";
    std::cerr << "toyrun view: loaded " << terminal_safe(options_.shader) << " ("
              << format_ms(out.compile_ms) << ")\n";
    log_.write("load", {{"ok", true},
                        {"generation", session_.generation()},
                        {"changed", changed_json},
                        {"fresh_renderer", fresh},
                        {"files", session_.watched_paths()},
                        {"continuous", session_.continuous()},
                        {"compile_ms", out.compile_ms},
                        {"warnings", diagnostics_json(out.warnings)}});
    if (Renderer* r = session_.renderer()) r->set_keyboard(keyboard_.bytes());
  } else {
    const Error& e = out.error;
    for (const Diagnostic& d : e.diagnostics) std::cerr << terminal_safe(d.format()) << "\n";
    std::cerr << "toyrun: " << terminal_safe(e.message)
              << (session_.renderer() ? " (the last good program keeps running)" : "") << "\n";
    error_text_ = e.diagnostics.empty() ? e.message : e.diagnostics.front().format();
    log_.write("load", {{"ok", false},
                        {"generation", session_.generation()},
                        {"changed", changed_json},
                        {"kind", to_string(e.kind)},
                        {"message", e.message},
                        {"diagnostics", diagnostics_json(e.diagnostics)}});
  }
  if (session_.renderer()) {
    dirty_ = true;
    if (options_.screenshot_on_reload) screenshot_pending_ = true;
  }
  update_title(true);
}

Status Viewer::update_target() {
  auto [fw, fh] = window_.framebuffer_size();
  if (fw < 1 || fh < 1) return {};
  auto [tw, th] = scaled_size(fw, fh, scale_);
  const TargetOptions& cur = session_.target();
  if (target_set_ && cur.width == tw && cur.height == th) return {};
  TargetOptions target;
  target.width = tw;
  target.height = th;
  if (Status s = session_.set_target(target); !s) return s;
  target_set_ = true;
  dirty_ = true;
  return {};
}

Status Viewer::draw_frame() {
  Renderer* r = session_.renderer();
  if (r == nullptr) return {};
  if (step_) {
    time_ += kStepSeconds;
  }
  FrameInput in;
  in.timing.frame = frame_;
  in.timing.time = static_cast<float>(time_);
  double delta = step_ ? kStepSeconds : (frame_ == 0 ? kStepSeconds : time_ - last_frame_time_);
  in.timing.time_delta = static_cast<float>(std::max(0.0, delta));
  in.timing.frame_rate = static_cast<float>(fps_ > 0 ? fps_ : 60.0);
  in.mouse = mouse_.next_frame();
  in.date = date_from_unix(unix_now());
  if (keyboard_.take_changed()) r->set_keyboard(keyboard_.bytes());
  auto t0 = Clock::now();
  if (Status s = r->draw(in, options_.timeout_s); !s) return s;
  last_draw_ms_ = seconds_between(t0, Clock::now()) * 1e3;
  last_input_ = in;
  last_frame_time_ = time_;
  drawn_ = true;
  dirty_ = false;
  step_ = false;
  need_present_ = true;
  ++frame_;
  ++frames_drawn_;
  ++fps_frames_;
  const TargetOptions& t = session_.target();
  log_.write("frame", {{"frame", in.timing.frame},
                       {"time", in.timing.time},
                       {"generation", session_.generation()},
                       {"size", {t.width, t.height}},
                       {"mouse", {in.mouse.x, in.mouse.y, in.mouse.z, in.mouse.w}},
                       {"draw_ms", last_draw_ms_}});
  // Inputs that change the next frame by themselves: iMouse's click sign, the keyboard's
  // pressed-this-frame row.
  if (session_.reads_mouse() && in.mouse.w > 0) dirty_ = true;
  if (keyboard_.end_frame() && session_.reads_keyboard()) dirty_ = true;
  if (screenshot_pending_) {
    screenshot_pending_ = false;
    screenshot("reload");
  }
  return {};
}

void Viewer::present() {
  Renderer* r = session_.renderer();
  if (r == nullptr || !drawn_) return;
  auto [fw, fh] = window_.framebuffer_size();
  if (Status s = r->present(fw, fh); !s) {
    std::cerr << "toyrun view: " << terminal_safe(s.error().message) << "\n";
  }
  window_.swap_buffers();
  need_present_ = false;
}

void Viewer::screenshot(const char* reason) {
  Renderer* r = session_.renderer();
  if (r == nullptr || !drawn_) {
    std::cerr << "toyrun view: no frame to write yet\n";
    return;
  }
  auto img = r->read_pixels(PixelFormat::kRGBA8);
  if (!img) {
    std::cerr << "toyrun view: screenshot: " << terminal_safe(img.error().message) << "\n";
    return;
  }
  std::string stem = std::filesystem::path(options_.shader).stem().string();
  char name[64];
  std::snprintf(name, sizeof name, "-%04d.png", ++screenshots_);
  std::string path = (std::filesystem::path(options_.screenshot_dir) / (stem + name)).string();
  if (Status s = write_image(path, *img); !s) {
    std::cerr << "toyrun view: screenshot: " << terminal_safe(s.error().message) << "\n";
    return;
  }
  const TargetOptions& t = session_.target();
  char time_text[32];
  std::snprintf(time_text, sizeof time_text, "%.9g", static_cast<double>(last_input_.timing.time));
  std::cerr << "toyrun view: wrote " << terminal_safe(path) << " (" << t.width << "x" << t.height
            << ", iTime " << time_text << ", iFrame " << last_input_.timing.frame << ")\n";
  log_.write("screenshot", {{"path", path},
                            {"reason", reason},
                            {"frame", last_input_.timing.frame},
                            {"time", last_input_.timing.time},
                            {"generation", session_.generation()},
                            {"size", {t.width, t.height}}});
}

void Viewer::do_action(Action action) {
  switch (action) {
    case Action::kNone:
      return;
    case Action::kQuit:
      window_.request_close();
      break;
    case Action::kTogglePause:
      paused_ = !paused_;
      if (!paused_) dirty_ = true;  // input that arrived while paused shows now
      break;
    case Action::kRestart:
      recorded_.events.clear();
      time_ = 0;
      last_frame_time_ = 0;
      frame_ = 0;
      dirty_ = true;
      break;
    case Action::kStep:
      paused_ = true;
      step_ = true;
      break;
    case Action::kScreenshot:
      screenshot("control");
      break;
    case Action::kScaleUp:
    case Action::kScaleDown:
    case Action::kScaleReset:
      scale_ = action == Action::kScaleReset
                   ? 1.0
                   : next_scale(scale_, action == Action::kScaleUp ? 1 : -1);
      break;
    case Action::kHelp:
      std::cerr << controls_help();
      break;
  }
  log_.write("control", {{"action", to_string(action)}, {"paused", paused_}, {"scale", scale_}});
  update_title(true);
}

void Viewer::handle_key(const InputEvent& e) {
  if (e.down && !e.repeat) {
    Action action = action_for_key(e.key, e.mods);
    if (action != Action::kNone) {
      do_action(action);
      return;  // a control key does not reach the shader
    }
  }
  if (e.repeat) return;
  if (!keyboard_.key(e.key, e.down)) return;
  toyrun::InputEvent ev;
  ev.kind = e.down ? toyrun::InputEvent::Kind::kKeyDown : toyrun::InputEvent::Kind::kKeyUp;
  ev.key = e.key;
  record(ev);
  if (session_.reads_keyboard() && !paused_) dirty_ = true;
}

void Viewer::handle_events() {
  for (const InputEvent& e : window_.take_events()) {
    switch (e.type) {
      case EventType::kKey:
        handle_key(e);
        break;
      case EventType::kMouseButton: {
        if (e.button != 0) break;
        auto [ww, wh] = window_.window_size();
        const TargetOptions& t = session_.target();
        TargetPoint p = cursor_to_target(e.x, e.y, ww, wh, t.width, t.height);
        toyrun::InputEvent ev;
        if (e.down) {
          mouse_.press(p.x, p.y);
          ev = {0, toyrun::InputEvent::Kind::kMouseDown, p.x, p.y, 0};
        } else {
          mouse_.release();
          ev.kind = toyrun::InputEvent::Kind::kMouseUp;
        }
        record(ev);
        mouse_held_ = e.down;
        if (session_.reads_mouse() && !paused_) dirty_ = true;
        break;
      }
      case EventType::kCursor: {
        if (!mouse_held_) break;
        auto [ww, wh] = window_.window_size();
        const TargetOptions& t = session_.target();
        TargetPoint p = cursor_to_target(e.x, e.y, ww, wh, t.width, t.height);
        mouse_.move(p.x, p.y);
        record({0, toyrun::InputEvent::Kind::kMouseMove, p.x, p.y, 0});
        if (session_.reads_mouse() && !paused_) dirty_ = true;
        break;
      }
      case EventType::kResize:
        need_present_ = true;
        break;  // update_target() redraws
      case EventType::kRefresh:
        need_present_ = true;
        break;
      case EventType::kIconify:
        iconified_ = e.down;
        log_.write("iconify", {{"iconified", iconified_}});
        break;
      case EventType::kClose:
        break;  // should_close() is set
    }
  }
}

void Viewer::update_title(bool force) {
  auto now = Clock::now();
  double since_fps = seconds_between(fps_since_, now);
  if (since_fps >= kFpsWindowSeconds) {
    fps_ = fps_frames_ / since_fps;
    fps_frames_ = 0;
    fps_since_ = now;
  }
  if (!force && seconds_between(title_at_, now) < kTitleIntervalSeconds) return;
  title_at_ = now;
  std::string title = "toyrun: " + std::filesystem::path(options_.shader).filename().string();
  if (!error_text_.empty()) title += "  [ERROR " + error_text_ + "]";
  const TargetOptions& t = session_.target();
  title += "  " + std::to_string(t.width) + "x" + std::to_string(t.height);
  if (scale_ != 1.0) {
    char s[32];
    std::snprintf(s, sizeof s, " (scale %g)", scale_);
    title += s;
  }
  if (session_.renderer() == nullptr) {
    title += "  no program yet: waiting for a good save";
    window_.set_title(title);
    return;
  }
  if (paused_) {
    title += "  paused";
  } else if (session_.continuous()) {
    char s[64];
    std::snprintf(s, sizeof s, "  %.1f fps", fps_);
    title += s;
  } else {
    title += "  static";
  }
  title += "  frame " + format_ms(last_draw_ms_);
  window_.set_title(title);
}

int Viewer::run() {
  log_.write("start", {{"shader", options_.shader},
                       {"context", window_.context_description()},
                       {"es", window_.is_es()},
                       {"window", {window_.window_size().first, window_.window_size().second}},
                       {"framebuffer",
                        {window_.framebuffer_size().first, window_.framebuffer_size().second}}});
  std::cerr << "toyrun view: " << window_.context_description() << "; F1 lists the controls\n";
  if (Status s = update_target(); !s) {
    std::cerr << "toyrun: " << terminal_safe(s.error().message) << "\n";
    return static_cast<int>(exit_code_for(s.error().kind));
  }
  reload({}, false);
  auto last_tick = Clock::now();
  while (!window_.should_close()) {
    bool busy = !iconified_ && (wants_frame() || need_present_);
    double wait = busy ? 0 : kIdleWaitSeconds;
    if (options_.exit_after_s > 0) {
      double left = options_.exit_after_s - seconds_between(start_, Clock::now());
      if (left <= 0) break;
      if (wait > 0) wait = std::min(wait, left);
    }
    window_.wait_events(wait);
    handle_events();
    if (std::vector<std::string> changed = watcher_.poll(); !changed.empty()) {
      reload(changed, session_.touches_channel_image(changed));
    }
    auto now = Clock::now();
    if (!paused_) time_ += seconds_between(last_tick, now);
    last_tick = now;
    iconified_ = window_.iconified();
    if (iconified_) continue;  // a minimized window does not render
    if (Status s = update_target(); !s) {
      std::cerr << "toyrun: " << terminal_safe(s.error().message) << "\n";
      scale_ = 1.0;  // e.g. a scale beyond the driver's limit: back to 1
      continue;
    }
    if (session_.renderer() != nullptr && wants_frame()) {
      if (Status s = draw_frame(); !s) {
        std::cerr << "toyrun: " << terminal_safe(s.error().message) << "\n";
        exit_code_ = static_cast<int>(exit_code_for(s.error().kind));
        break;
      }
    }
    if (need_present_) present();
    update_title(false);
    if (options_.max_frames > 0 && frames_drawn_ >= options_.max_frames) break;
    // A static shader is drawn once and then only on a reload: no more frames would come, so
    // --max-frames ends the run instead of waiting for ever.
    if (options_.max_frames > 0 && frames_drawn_ > 0 && !wants_frame() && !need_present_) break;
  }
  write_recording();
  log_.write("exit", {{"code", exit_code_}, {"frames", frames_drawn_}});
  return exit_code_;
}

}  // namespace

int run_viewer(const ViewerOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.shader, ec)) {
    std::cerr << "toyrun: " << terminal_safe(options.shader) << ": no such shader file\n";
    return static_cast<int>(ExitCode::kInput);
  }
  auto log = EventLog::open(options.event_log);
  if (!log) {
    std::cerr << "toyrun: " << terminal_safe(log.error().message) << "\n";
    return static_cast<int>(exit_code_for(log.error().kind));
  }
  auto watcher = FileWatcher::create();
  if (!watcher) {
    std::cerr << "toyrun: " << terminal_safe(watcher.error().message) << "\n";
    return static_cast<int>(exit_code_for(watcher.error().kind));
  }
  WindowOptions wo;
  wo.width = options.width;
  wo.height = options.height;
  wo.prefer_es = options.prefer_es;
  wo.vsync = options.vsync;
  wo.title = "toyrun: " + std::filesystem::path(options.shader).filename().string();
  auto window = create_window(wo);
  if (!window) {
    std::cerr << "toyrun: " << terminal_safe(window.error().message) << "\n";
    return static_cast<int>(exit_code_for(window.error().kind));
  }
  Viewer viewer(options, **window, **watcher, **log);
  return viewer.run();
}

}  // namespace toyrun::viewer
