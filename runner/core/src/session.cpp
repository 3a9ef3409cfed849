#include "toyrun/session.hpp"

#include <chrono>
#include <future>

#include "toyrun/validate.hpp"

namespace toyrun {

Result<Session> open_session(const std::string& shader, const SceneOptions& scene_options,
                             const ContextOptions& context_options,
                             const std::function<void()>& also_in_background) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  Session s;
  auto t0 = Clock::now();
  auto scene = load_scene(shader, scene_options);
  if (!scene) return std::move(scene).error();
  s.scene = std::move(scene).value();
  s.load_ms = ms(t0);
  t0 = Clock::now();
  // glslang's one-time set-up (~20 ms, else on the critical path of the first compile) runs on
  // the other core while this one creates the context (~90 ms).
  auto background = std::async(std::launch::async, [&also_in_background] {
    warm_up_validator();
    if (also_in_background) also_in_background();
  });
  auto context = create_context(context_options);
  if (!context) return std::move(context).error();
  s.context = std::move(context).value();
  auto renderer = Renderer::create(*s.context);
  if (!renderer) return std::move(renderer).error();
  s.renderer = std::move(renderer).value();
  s.context_ms = ms(t0);
  background.get();  // (on an early return, the future's destructor waits for it as well)
  return s;
}

}  // namespace toyrun
