// The shadertoy.com JSON export loader (export and save formats, passes, inputs, media).
#include "fuzz_support.hpp"
#include "toyrun/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = std::string(toyrun_fuzz::kVirtualDir) + "/export.json";
  auto scene = toyrun::shadertoy_json_from_string(toyrun_fuzz::as_text(data, size), path);
  if (scene) {
    for (const auto& pass : scene->passes) (void)scene->sampler_types(pass);
    (void)scene->source_files();
  } else if (scene.error().message.empty()) {
    __builtin_trap();
  }
  return 0;
}
