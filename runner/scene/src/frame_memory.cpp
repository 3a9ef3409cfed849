#include "toyrun/frame_memory.hpp"

#include <sys/resource.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace toyrun {
namespace {

constexpr uint64_t kCubeFace = 1024;  // the site's Cube A faces (renderer_impl.hpp)

// A full mip chain adds a third.
uint64_t with_mipmaps(uint64_t bytes) { return bytes + bytes / 3; }

// A field of /proc/self/status or /proc/meminfo in kB, as bytes.
std::optional<uint64_t> proc_kb(const char* file, const std::string& field) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, field.size(), field) == 0 && line.size() > field.size() &&
        line[field.size()] == ':') {
      std::istringstream rest(line.substr(field.size() + 1));
      uint64_t kb = 0;
      if (rest >> kb) return kb * 1024;
    }
  }
  return std::nullopt;
}

}  // namespace

uint64_t frame_bytes(const FrameFootprint& f) {
  const uint64_t pixels = static_cast<uint64_t>(f.width) * static_cast<uint64_t>(f.height);
  const uint64_t target = pixels * (f.float_target ? 16 : 4);
  uint64_t bytes = target;                  // the read-back image
  if (f.float_target) bytes += pixels * 4;  // its RGBA8 copy (a PNG output, the previews)
  if (f.zero_buffer) bytes += pixels * 16;  // its zeros, uploaded from the host
  if (f.software) {
    bytes += target;  // the Image target itself
    bytes += static_cast<uint64_t>(f.buffers) * 2 * with_mipmaps(pixels * 16);
    bytes +=
        static_cast<uint64_t>(f.cube_buffers) * 2 * 6 * with_mipmaps(kCubeFace * kCubeFace * 8);
    if (f.zero_buffer) bytes += with_mipmaps(pixels * 16);
  }
  return bytes;
}

uint64_t software_texture_bytes(int width, int height, int bytes_per_texel) {
  const auto blocks = [](uint64_t n) { return (n + 3) / 4 * 4; };
  uint64_t bytes = 0;
  for (uint64_t w = static_cast<uint64_t>(width), h = static_cast<uint64_t>(height);;) {
    bytes += blocks(w) * blocks(h) * static_cast<uint64_t>(bytes_per_texel);
    if (w == 1 && h == 1) break;
    w = w > 1 ? w / 2 : 1;
    h = h > 1 ? h / 2 : 1;
  }
  return bytes;
}

std::optional<uint64_t> available_memory_bytes() {
  std::optional<uint64_t> available = proc_kb("/proc/meminfo", "MemAvailable");
  struct rlimit limit {};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const uint64_t used = proc_kb("/proc/self/status", "VmSize").value_or(0);
    const uint64_t cap = static_cast<uint64_t>(limit.rlim_cur);
    const uint64_t left = cap > used ? cap - used : 0;
    if (!available || left < *available) available = left;
  }
  return available;
}

std::string format_bytes(uint64_t bytes) {
  char buf[32];
  const double b = static_cast<double>(bytes);
  if (bytes >= (uint64_t{1} << 30)) {
    std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1 << 30));
  } else if (bytes >= (uint64_t{1} << 20)) {
    std::snprintf(buf, sizeof buf, "%.0f MiB", b / (1 << 20));
  } else {
    std::snprintf(buf, sizeof buf, "%.0f KiB", b / 1024);
  }
  return buf;
}

namespace {

// The frame's largest texture past what the software rasterizer allocates for one, or success:
// the Image target (RGBA8 or RGBA32F), a buffer pass's and the zero buffer's (RGBA32F).
Status check_software_textures(const FrameFootprint& f) {
  const bool float_buffers = f.buffers > 0 || f.zero_buffer;
  const bool float_texture = f.float_target || float_buffers;
  const uint64_t bytes = software_texture_bytes(f.width, f.height, float_texture ? 16 : 4);
  if (!f.software || bytes <= kSoftwareMaxTextureBytes) return {};
  const std::string which = f.float_target  ? "its RGBA32F Image target"
                            : f.buffers > 0 ? "a buffer pass's RGBA32F texture"
                                            : "the zero buffer's RGBA32F texture";
  std::string need = format_bytes(bytes), limit = format_bytes(kSoftwareMaxTextureBytes);
  if (need == limit) {  // just past it: "2.0 GiB, more than the 2.0 GiB" would say nothing
    need = std::to_string(bytes) + " bytes";
    limit = std::to_string(kSoftwareMaxTextureBytes) + " bytes";
  }
  return make_error(ErrorKind::kUsage, "target size " + std::to_string(f.width) + "x" +
                                           std::to_string(f.height) + ": " + which + " needs " +
                                           need + " with its mip chain, more than the " + limit +
                                           " the software rasterizer allocates for one texture");
}

}  // namespace

Status check_frame_memory(const FrameFootprint& f, std::optional<uint64_t> available) {
  if (Status s = check_software_textures(f); !s) return s;
  const uint64_t need = frame_bytes(f);
  if (!available || need <= *available) return {};
  std::string parts =
      f.float_target ? "RGBA32F target, read-back and RGBA8 copy" : "RGBA8 target and read-back";
  if (f.buffers > 0) parts += ", " + std::to_string(f.buffers) + " buffer pass(es) x 2 RGBA32F";
  if (f.cube_buffers > 0) parts += ", Cube A x 2";
  if (f.zero_buffer) parts += ", a zero buffer";
  return make_error(ErrorKind::kUsage,
                    "target size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                        ": the frame needs " + format_bytes(need) + " (" + parts +
                        (f.software ? ", in the software rasterizer's memory" : "") +
                        "), more than the " + format_bytes(*available) + " of memory available");
}

}  // namespace toyrun
