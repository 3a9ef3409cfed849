// GL contexts behind one small interface. Only the files that implement it include EGL, OSMesa or
// GLFW headers; the core never touches a window system. Every context is used the same way: the
// core renders into its own framebuffer and reads it back.
#pragma once

#include <memory>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

enum class Backend {
  kEgl,     // EGL: a real GPU through the device platform when present, else Mesa's surfaceless
            // platform (llvmpipe); OpenGL ES 3.x, so shaders compile exactly as on WebGL2
  kOsmesa,  // OSMesa: off-screen Mesa, desktop GL 3.3+ core (compiles #version 300 es too)
};
const char* to_string(Backend backend);
Result<Backend> parse_backend(const std::string& name);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  virtual Status make_current() = 0;
  // Core and extension functions alike; nullptr when absent.
  virtual void* get_proc_address(const char* name) const = 0;
  // An OpenGL ES context (EGL) or desktop GL (OSMesa, most windows).
  virtual bool is_es() const = 0;
  virtual std::string backend_name() const = 0;  // "egl-surfaceless", "egl-device", "osmesa"...
};

struct ContextOptions {
  Backend backend = Backend::kEgl;
  bool allow_device = true;  // EGL: use a hardware device when one is present
};

// Creates and makes current. A failure says which library or driver is missing.
Result<std::unique_ptr<GlContext>> create_context(const ContextOptions& options = {});

}  // namespace toyrun
