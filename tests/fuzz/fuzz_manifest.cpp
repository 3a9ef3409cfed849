// The golden manifest parser: JSON, list expansion, checks, names.
#include "fuzz_support.hpp"
#include "toyrun/harness/golden_manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = std::string(toyrun_fuzz::kVirtualDir) + "/fuzz.golden.json";
  auto manifest = toyrun::parse_manifest(toyrun_fuzz::as_text(data, size), path);
  if (manifest) {
    for (const auto& c : manifest->cases) {
      if (!c.error.empty()) continue;
      // What the runner does with every case before rendering it.
      (void)c.golden_path();
      (void)c.record_path();
      for (const auto& check : c.checks) (void)check.describe();
    }
  } else if (manifest.error().message.empty()) {
    __builtin_trap();
  }
  return 0;
}
