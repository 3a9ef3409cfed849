// The source/directive loader: #include, #iChannelN directives, #line handling, line maps.
#include "fuzz_support.hpp"
#include "toyrun/source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = std::string(toyrun_fuzz::kVirtualDir) + "/shader.glsl";
  auto loaded = toyrun::load_source_from_string(toyrun_fuzz::as_text(data, size), path);
  if (loaded) {
    // Every line of the expanded code must map back to a source line.
    const auto& map = loaded->line_map;
    for (int line = 1; line <= map.size(); ++line) {
      if (map.lookup(line) == nullptr) __builtin_trap();
    }
  } else if (loaded.error().message.empty()) {
    __builtin_trap();  // an error must say what is wrong
  }
  return 0;
}
