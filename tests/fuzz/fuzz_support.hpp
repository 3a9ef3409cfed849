// Shared by the libFuzzer targets: the input as a string, and a folder no input names, so paths
// a fuzzed file resolves (includes, media, shaders) are relative to a place that holds nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace toyrun_fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline constexpr const char* kVirtualDir = "/nonexistent-toyrun-fuzz";

}  // namespace toyrun_fuzz
