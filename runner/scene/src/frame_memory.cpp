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

Status check_frame_memory(const FrameFootprint& f, std::optional<uint64_t> available) {
  const uint64_t need = frame_bytes(f);
  if (!available || need <= *available) return {};
  std::string parts = std::string(f.float_target ? "RGBA32F" : "RGBA8") + " target and read-back";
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
