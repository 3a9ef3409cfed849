// `toyrun view`: a window running a shader through the render core, reloading it whenever the
// shader, one of its includes or one of its channel images is saved.
#pragma once

#include <string>

#include "toyrun/render_job.hpp"
#include "toyrun/scene.hpp"

namespace toyrun::viewer {

struct ViewerOptions {
  std::string shader;
  SceneOptions scene;
  int width = 800, height = 450;  // the window; the render target is its framebuffer x scale
  double scale = 1.0;             // resolution scale (Ctrl+= / Ctrl+-)
  bool prefer_es = true;          // --backend egl: OpenGL ES 3.0 first; osmesa: desktop GL 3.3
  bool vsync = true;
  double timeout_s = kDefaultTimeoutSeconds;  // a frame running longer ends the process (6)
  // Machine-readable JSON lines: start, load (ok or failed with diagnostics), frame, screenshot,
  // control, exit. Empty: none.
  std::string event_log;
  std::string screenshot_dir = ".";   // where Ctrl+S / F12 write
  bool screenshot_on_reload = false;  // also write the first frame after every reload attempt
  bool start_paused = false;
  double exit_after_s = 0;  // > 0: quit after this many seconds (wall clock)
  int max_frames = 0;       // > 0: quit after drawing this many frames
  // Non-empty: the mouse and key events given to the shader, per iFrame, are written here on
  // exit as an input timeline (input_timeline.hpp) that `render --input` replays. A restart
  // (iFrame back to 0) starts the recording anew.
  std::string record;
};

// Runs until the window is closed; returns the process exit code (0, 3 for a missing shader at
// start, 5 when there is no display or no context).
int run_viewer(const ViewerOptions& options);

}  // namespace toyrun::viewer
