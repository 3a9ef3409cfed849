// One GL context and the renderer on it: the one type every front end and the harness render
// through. Move-only; the renderer is destroyed before its context. The caller owns sessions and
// hands them to the harness (as an engine is handed to an executor), so nothing below the front
// ends creates a context.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "toyrun/gl_context.hpp"
#include "toyrun/renderer.hpp"

namespace toyrun {

class Session {
 public:
  // Creates the context (current on this thread) and a renderer on it. Context creation keeps
  // one core busy for ~90 ms; meanwhile the other runs glslang's one-time set-up and then
  // `also_in_background`, if given (it has finished when this returns).
  static Result<Session> open(const ContextOptions& options,
                              const std::function<void()>& also_in_background = {});
  // A renderer on a context made elsewhere (a window's); the session owns it from now on.
  static Result<Session> adopt(std::unique_ptr<GlContext> context);

  Session(Session&&) noexcept = default;
  Session& operator=(Session&&) noexcept = default;
  ~Session() = default;

  Renderer& renderer() const { return *renderer_; }
  GlContext& context() const { return *context_; }
  const DeviceInfo& device() const { return renderer_->device(); }
  Status make_current() { return context_->make_current(); }
  double open_ms() const { return open_ms_; }  // context and renderer creation

 private:
  Session() = default;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;  // declared after the context: destroyed before it
  double open_ms_ = 0;
};

// One session per backend, opened on first use and kept; get() makes the one asked for current.
// A backend that failed to open is not retried: get() returns its first error again.
class SessionPool {
 public:
  explicit SessionPool(ContextOptions base = {}) : base_(base) {}
  Result<Session*> get(Backend backend);
  // The devices of the sessions opened so far, by backend name ("egl", "osmesa").
  std::map<std::string, DeviceInfo> devices() const;

 private:
  ContextOptions base_;
  std::map<Backend, Session> sessions_;
  std::map<Backend, Error> failed_;
  Session* current_ = nullptr;
};

}  // namespace toyrun
