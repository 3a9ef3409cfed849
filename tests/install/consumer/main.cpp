// Renders a 4x2 shader through the installed core (scene, session, renderer) and prints the
// first pixel: "0.25 0.5 0.75 1" (fragColor = vec4(0.25, 0.5, 0.75, 1): exact in RGBA32F).
#include <cstdio>

#include "toyrun/scene.hpp"
#include "toyrun/session.hpp"

int main() {
  using namespace toyrun;
  auto scene = scene_from_string(
      "void mainImage(out vec4 c, in vec2 f) { c = vec4(0.25, 0.5, 0.75, 1.0); }\n", "inline.glsl");
  if (!scene) {
    std::fprintf(stderr, "%s\n", scene.error().format().c_str());
    return 3;
  }
  auto session = Session::open({});
  if (!session) {
    std::fprintf(stderr, "%s\n", session.error().format().c_str());
    return 5;
  }
  Renderer& renderer = session->renderer();
  if (auto loaded = renderer.load(*scene); !loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().format().c_str());
    return 4;
  }
  if (Status s = renderer.set_target({4, 2, true}); !s) return 5;
  if (Status s = renderer.draw({}, 30.0); !s) {
    std::fprintf(stderr, "%s\n", s.error().format().c_str());
    return 5;
  }
  auto image = renderer.read_pixels(PixelFormat::kRGBA32F);
  if (!image) return 5;
  std::printf("%g %g %g %g\n", image->at(0, 0, 0), image->at(0, 0, 1), image->at(0, 0, 2),
              image->at(0, 0, 3));
  return 0;
}
