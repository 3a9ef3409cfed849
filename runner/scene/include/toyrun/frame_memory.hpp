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

// Bytes: in process memory (the read-back image, a float frame's RGBA8 copy for PNG output,
// the zero buffer's host copy, and with `software` every texture) — the figure compared with the
// memory available. Measured with /usr/bin/time -v (peak RSS less the 94 MB of a 16x16 render):
// 4096x4096 RGBA8 to PNG 133 MB for 128 MiB counted; RGBA32F to PNG 592 MB for 576 MiB.
uint64_t frame_bytes(const FrameFootprint& frame);

// One texture of Mesa's software rasterizers: llvmpipe addresses a texture with 32-bit signed
// offsets (LP_MAX_TEXTURE_SIZE), mip chain included; a larger one fails to allocate
// (GL_OUT_OF_MEMORY) however much memory is free.
inline constexpr uint64_t kSoftwareMaxTextureBytes = uint64_t{1} << 31;

// The bytes llvmpipe lays out for a width x height texture with its mip chain, which Mesa
// allocates at glTexImage2D for the default (mipmapped) minifying filter: every level down to
// 1x1, each rounded up to whole 4x4 blocks. Measured on Mesa 22.3: a RGBA32F texture allocates
// exactly while this is at most kSoftwareMaxTextureBytes (the largest height found for 11
// widths from 8192 to 16384, e.g. 16384x6140 and 8192x12284).
uint64_t software_texture_bytes(int width, int height, int bytes_per_texel);

// What this process may still take: MemAvailable of /proc/meminfo, and below an address-space
// limit (RLIMIT_AS, `ulimit -v`) what is left of it. nullopt where neither is known.
std::optional<uint64_t> available_memory_bytes();

// An error (ErrorKind::kUsage, naming the size, the figures and what makes them up) when, with
// `software`, one of the frame's textures is past kSoftwareMaxTextureBytes, or when frame_bytes
// exceeds `available`; success when it fits or `available` is unknown.
Status check_frame_memory(const FrameFootprint& frame, std::optional<uint64_t> available);

// "1.5 GiB", "640 MiB", "12 KiB".
std::string format_bytes(uint64_t bytes);

}  // namespace toyrun
