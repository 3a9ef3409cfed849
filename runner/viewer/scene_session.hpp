// The shader being viewed: loads the scene, keeps the last good program when a reload fails, and
// knows which files to watch. Channel images are cached by the Renderer, so a changed image is
// picked up by a fresh Renderer on the same context (swapped in only if it loads).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "toyrun/gl_context.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/scene.hpp"

namespace toyrun::viewer {

struct LoadOutcome {
  bool ok = false;
  Error error;                       // when !ok
  std::vector<Diagnostic> warnings;  // when ok
  double compile_ms = 0;
};

class SceneSession {
 public:
  SceneSession(GlContext& context, std::string shader, SceneOptions options);

  // (Re)loads from disk. `fresh_renderer` rereads every channel image. On failure the previous
  // program (if any) keeps running.
  LoadOutcome load(bool fresh_renderer);

  // Whether any of `changed` is a channel image (rather than a shader or include).
  bool touches_channel_image(const std::vector<std::string>& changed) const;

  Renderer* renderer() { return renderer_ && renderer_->loaded() ? renderer_.get() : nullptr; }
  // Sets the render target now and for every later renderer.
  Status set_target(const TargetOptions& target);
  const TargetOptions& target() const { return target_; }

  int generation() const { return generation_; }  // successful loads so far
  const std::vector<std::string>& watched_paths() const { return watched_; }
  bool reads_keyboard() const { return reads_keyboard_; }
  // Changes between two frames of the same size without any input (time, frame, date, buffer
  // passes carrying state).
  // iMouse alone does not count: the viewer redraws on mouse input instead.
  bool continuous() const;
  bool reads_mouse() const;

 private:
  void update_watched(const Scene& scene);
  GlContext& context_;
  std::string shader_;
  SceneOptions options_;
  std::unique_ptr<Renderer> renderer_;
  TargetOptions target_;
  int generation_ = 0;
  std::vector<std::string> watched_;
  std::vector<std::string> channel_files_;
  bool reads_keyboard_ = false;
};

}  // namespace toyrun::viewer
