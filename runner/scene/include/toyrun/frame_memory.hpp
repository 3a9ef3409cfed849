// The memory a frame needs, checked before anything is allocated: a 16384x16384 RGBA32F
// target with four buffers is within every driver's size limit and still needs ~90 GiB, which
// a software rasterizer (llvmpipe, softpipe) takes from the machine's memory. Past what the
// machine has, the allocation would fail inside the driver (or the kernel would kill the
// process); checked first, it is a usage error naming the size and the figures.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "toyrun/prelude.hpp"  // PassKind
#include "toyrun/result.hpp"

namespace toyrun {

struct FrameFootprint {
  int width = 0, height = 0;
  bool float_target = false;  // RGBA32F Image target and read-back (else RGBA8)
  int buffers = 0;            // Buffer A-D passes: two RGBA32F textures each, with mipmaps
  int cube_buffers = 0;       // Cube A: two RGBA16F cube maps of 1024x1024 faces, with mipmaps
  bool zero_buffer = false;   // a read of a buffer without a pass: RGBA32F zeros (and a host copy)
  bool software = true;       // the driver's textures live in this process's memory
};

// The footprint of a frame of this size whose passes are of these kinds (every Buffer A-D and
// Cube A pass counted); zero_buffer and software as defaults.
template <typename Passes, typename KindOf>
FrameFootprint frame_footprint(int width, int height, bool float_target, const Passes& passes,
                               KindOf kind_of) {
  FrameFootprint f;
  f.width = width;
  f.height = height;
  f.float_target = float_target;
  for (const auto& pass : passes) {
    const PassKind kind = kind_of(pass);
    if (kind == PassKind::kBuffer) ++f.buffers;
    if (kind == PassKind::kCubeMap) ++f.cube_buffers;
  }
  return f;
}

// Bytes: in process memory (the read-back image, the zero buffer's host copy, and with
// `software` every texture) — the figure compared with the memory available.
uint64_t frame_bytes(const FrameFootprint& frame);

// What this process may still take: MemAvailable of /proc/meminfo, and below an address-space
// limit (RLIMIT_AS, `ulimit -v`) what is left of it. nullopt where neither is known.
std::optional<uint64_t> available_memory_bytes();

// An error (ErrorKind::kUsage, naming the size, the figures and what makes them up) when
// frame_bytes exceeds `available`; success when it fits or `available` is unknown.
Status check_frame_memory(const FrameFootprint& frame, std::optional<uint64_t> available);

// "1.5 GiB", "640 MiB", "12 KiB".
std::string format_bytes(uint64_t bytes);

}  // namespace toyrun
