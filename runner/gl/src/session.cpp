#include "toyrun/session.hpp"

#include <future>

#include "toyrun/clock.hpp"
#include "toyrun/validate.hpp"

namespace toyrun {

Result<Session> Session::open(const ContextOptions& options,
                              const std::function<void()>& also_in_background) {
  const auto t0 = Clock::now();
  // glslang's one-time set-up (~20 ms, else on the critical path of the first compile) runs on
  // the other core while this one creates the context (~90 ms).
  auto background = std::async(std::launch::async, [&also_in_background] {
    warm_up_validator();
    if (also_in_background) also_in_background();
  });
  auto context = create_context(options);
  if (!context) return std::move(context).error();
  auto session = adopt(std::move(context).value());
  if (!session) return session;
  session->open_ms_ = ms_since(t0);
  background.get();  // (on an early return, the future's destructor waits for it as well)
  return session;
}

Result<Session> Session::adopt(std::unique_ptr<GlContext> context) {
  Session s;
  const auto t0 = Clock::now();
  s.context_ = std::move(context);
  auto renderer = Renderer::create(*s.context_);
  if (!renderer) return std::move(renderer).error();
  s.renderer_ = std::move(renderer).value();
  s.open_ms_ = ms_since(t0);
  return s;
}

Result<Session*> SessionPool::get(Backend backend) {
  if (auto f = failed_.find(backend); f != failed_.end()) return f->second;
  auto it = sessions_.find(backend);
  if (it == sessions_.end()) {
    ContextOptions options = base_;
    options.backend = backend;
    auto opened = Session::open(options);
    if (!opened) return failed_.emplace(backend, opened.error()).first->second;
    it = sessions_.emplace(backend, std::move(opened).value()).first;
    current_ = &it->second;  // a new context is current
  }
  Session* s = &it->second;
  if (current_ != s) {
    if (Status st = s->make_current(); !st) return std::move(st).error();
    current_ = s;
  }
  return s;
}

std::map<std::string, DeviceInfo> SessionPool::devices() const {
  std::map<std::string, DeviceInfo> out;
  for (const auto& [backend, session] : sessions_) out[to_string(backend)] = session.device();
  return out;
}

}  // namespace toyrun
