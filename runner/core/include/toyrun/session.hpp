// What every offline front end starts with: the scene loaded, a context and a renderer on it.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "toyrun/gl_context.hpp"
#include "toyrun/renderer.hpp"
#include "toyrun/scene.hpp"

namespace toyrun {

struct Session {
  Scene scene;
  std::unique_ptr<GlContext> context;
  std::unique_ptr<Renderer> renderer;  // declared after the context: destroyed before it
  double load_ms = 0;                  // reading the shader files
  double context_ms = 0;               // context and renderer creation
};

// Loads `shader` (files are read before a context is created, so a missing file costs no GL
// start-up), then creates the context and renderer. Nothing is compiled yet: Renderer::load.
// Context creation keeps one core busy for ~90 ms; meanwhile the other runs glslang's one-time
// set-up and then `also_in_background`, if given (it has finished when this returns).
Result<Session> open_session(const std::string& shader, const SceneOptions& scene_options,
                             const ContextOptions& context_options,
                             const std::function<void()>& also_in_background = {});

}  // namespace toyrun
