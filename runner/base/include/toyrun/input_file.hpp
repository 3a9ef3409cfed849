// Bounded reading of input files: only regular files are read (a folder, a FIFO or a device is
// an error before anything is opened, so a FIFO never blocks and /dev/zero never fills memory),
// and each kind of input has a size limit (docs/reliability.md).
#pragma once

#include <cstdint>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

inline constexpr uint64_t kMiB = 1024 * 1024;
inline constexpr uint64_t kMaxSourceFileBytes = 4 * kMiB;    // a shader or one #include
inline constexpr uint64_t kMaxSourceTotalBytes = 16 * kMiB;  // a shader with all its includes
inline constexpr uint64_t kMaxManifestBytes = 16 * kMiB;     // a golden manifest, a JSON export
inline constexpr uint64_t kMaxImageFileBytes = 512 * kMiB;   // an image file, before decoding

// The limits in force: the constants above unless the front end raised them (`--max-file-mb`).
struct InputLimits {
  uint64_t source_file = kMaxSourceFileBytes;
  uint64_t source_total = kMaxSourceTotalBytes;
  uint64_t manifest = kMaxManifestBytes;
  uint64_t image_file = kMaxImageFileBytes;
};
inline constexpr uint64_t kMaxFileMbFlag = 65536;  // --max-file-mb at most 64 GiB

// Process-wide, set once by the front end before anything is loaded (and inherited by the
// worker processes it forks).
const InputLimits& input_limits();
void set_input_limits(const InputLimits& limits);
// The defaults, each raised to at least `mib` MiB (the shader-with-includes total to 4x that).
InputLimits input_limits_of_at_least(uint64_t mib);

// Why `path` cannot be read as an input of at most `max_bytes`, or success. The error
// (ErrorKind::kInput) is the reason alone, for the caller to put after the path: "no such
// file", "is a folder", "is a FIFO, not a regular file", "is 10485760 bytes; at most 4194304
// (4 MiB) are read".
Status check_input_file(const std::string& path, uint64_t max_bytes);

// The whole file, after check_input_file; opened without blocking and checked again on the
// open descriptor (a file swapped for a FIFO in between is still refused), and never more
// than max_bytes read (a file that grows past it is an error too).
Result<std::string> read_input_file(const std::string& path, uint64_t max_bytes);

// "4 MiB" for whole MiB, else the byte count.
std::string describe_bytes(uint64_t bytes);

}  // namespace toyrun
