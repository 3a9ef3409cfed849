// Image files: PNG through libspng, every other format through the OpenImageIO plugin
// (libtoyrun_oiio.so, see oiio_plugin_abi.h), and the atomic temp-file-and-rename writer that
// every output goes through.
#include "toyrun/image_io.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spng.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "oiio_plugin_abi.h"
#include "temp_file.hpp"
#include "toyrun/input_file.hpp"
#include "toyrun/plugin.hpp"

namespace toyrun {
namespace {

// zlib level 1 with the Paeth filter only. Measured (spng 0.7.3, one core) on a smooth
// shader-like image: 800x450 level 1 18 ms vs level 6 35 ms with spng's all-filters heuristic,
// 8 ms vs 25 ms with Paeth only; 1920x1080: 96 vs 164 ms (all), 38 vs 103 ms (Paeth). On noise
// level 6 is 4-5x slower and no smaller. Level 1 files are ~1.7x larger on smooth images, and
// Paeth-only costs ~8% size on noise only. Renders are written far more often than archived.
constexpr int kPngCompressionLevel = 1;
constexpr int kPngFilterChoice = SPNG_FILTER_CHOICE_PAETH;
static_assert(kMaxImageSide == TOYRUN_MAX_IMAGE_SIDE && kMaxImagePixels == TOYRUN_MAX_IMAGE_PIXELS,
              "the OpenImageIO plugin checks the same limits");
constexpr const char* kPluginFileName = "libtoyrun_oiio.so";
constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string quoted(const std::string& path) { return "'" + path + "'"; }

Error input_error(std::string message) { return make_error(ErrorKind::kInput, std::move(message)); }

std::string errno_text(int error) { return std::strerror(error); }

std::string lower_extension(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}

Status check_image(const std::string& path, const Image& image) {
  if (image.empty()) return input_error("cannot write " + quoted(path) + ": the image is empty");
  if (image.bytes.size() != image.row_bytes() * static_cast<size_t>(image.height)) {
    return input_error("cannot write " + quoted(path) + ": pixel data does not match its size");
  }
  return Status::success();
}


// ---------------------------------------------------------------------------------------------
// PNG through libspng.

struct SpngDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using SpngContext = std::unique_ptr<spng_ctx, SpngDeleter>;

Error png_error(const std::string& path, int code) {
  return input_error("unsupported or corrupt PNG " + quoted(path) + ": " + spng_strerror(code));
}

Error too_large_image(const std::string& path, uint64_t width, uint64_t height) {
  return input_error("cannot read " + quoted(path) + ": " + std::to_string(width) + "x" +
                     std::to_string(height) + " pixels; images may be at most " +
                     std::to_string(kMaxImageSide) + " pixels a side and " +
                     std::to_string(kMaxImagePixels) + " pixels in all");
}

inline constexpr uint64_t kMaxDeflateRatio = 1032;

// The bytes of a PNG's filtered rows (what its compressed data inflates to), without interlacing.
uint64_t png_raw_bytes(const spng_ihdr& ihdr) {
  int channels = 1;  // gray, palette
  if (ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR) channels = 3;
  if (ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA) channels = 2;
  if (ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA) channels = 4;
  const uint64_t row_bits = uint64_t{ihdr.width} * channels * ihdr.bit_depth;
  return uint64_t{ihdr.height} * (1 + (row_bits + 7) / 8);
}

Result<Image> decode_png(const std::string& path, const std::string& file, ReadAs as) {
  SpngContext ctx(spng_ctx_new(0));
  if (!ctx) return input_error("cannot read " + quoted(path) + ": out of memory");
  int r = spng_set_png_buffer(ctx.get(), file.data(), file.size());
  spng_ihdr ihdr{};
  if (r == 0) r = spng_get_ihdr(ctx.get(), &ihdr);
  if (r != 0) return png_error(path, r);
  if (ihdr.width > static_cast<uint32_t>(kMaxImageSide) ||
      ihdr.height > static_cast<uint32_t>(kMaxImageSide) ||
      static_cast<uint64_t>(ihdr.width) * ihdr.height > static_cast<uint64_t>(kMaxImagePixels)) {
    return too_large_image(path, ihdr.width, ihdr.height);
  }
  const int width = static_cast<int>(ihdr.width), height = static_cast<int>(ihdr.height);
  const size_t values = static_cast<size_t>(width) * height * 4;
  // Deflate compresses at most 1032:1, so a file shorter than its rows' data / 1032 cannot hold
  // them: refused before the pixels are allocated (found by fuzzing: a 29-byte header claiming
  // 7428x3843 16-bit gray allocated and cleared 228 MB before the decoder found no data).
  if (uint64_t raw = png_raw_bytes(ihdr); raw / kMaxDeflateRatio > file.size()) {
    return input_error("unsupported or corrupt PNG " + quoted(path) + ": " + std::to_string(width) +
                       "x" + std::to_string(height) + " pixels cannot fit in " +
                       std::to_string(file.size()) + " bytes");
  }

  if (ihdr.bit_depth == 16) {
    std::vector<uint16_t> wide(values);  // host order
    r = spng_decode_image(ctx.get(), wide.data(), values * 2, SPNG_FMT_RGBA16, SPNG_DECODE_TRNS);
    if (r != 0) return png_error(path, r);
    if (as == ReadAs::kRGBA8) {
      Image image = Image::make(width, height, PixelFormat::kRGBA8);
      for (size_t i = 0; i < values; ++i) {
        image.bytes[i] = static_cast<uint8_t>((wide[i] * 255u + 32767u) / 65535u);
      }
      return image;
    }
    Image image = Image::make(width, height, PixelFormat::kRGBA32F);
    float* out = image.floats();
    for (size_t i = 0; i < values; ++i) out[i] = wide[i] / 65535.0f;
    return image;
  }
  Image image = Image::make(width, height, PixelFormat::kRGBA8);
  r = spng_decode_image(ctx.get(), image.bytes.data(), values, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
  if (r != 0) return png_error(path, r);
  if (as == ReadAs::kRGBA32F) return image.to_rgba32f();
  return image;
}

Result<TempFile> stage_png(const std::string& path, const Image& rgba8) {
  SpngContext ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) return input_error("cannot write " + quoted(path) + ": out of memory");
  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(rgba8.width);
  ihdr.height = static_cast<uint32_t>(rgba8.height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  int r = spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, kPngCompressionLevel);
  if (r == 0) r = spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, kPngFilterChoice);
  if (r == 0) r = spng_set_ihdr(ctx.get(), &ihdr);
  if (r == 0) {
    r = spng_encode_image(ctx.get(), rgba8.bytes.data(), rgba8.bytes.size(), SPNG_FMT_PNG,
                          SPNG_ENCODE_FINALIZE);
  }
  size_t size = 0;
  void* png = r == 0 ? spng_get_png_buffer(ctx.get(), &size, &r) : nullptr;
  if (png == nullptr) {
    return input_error("cannot encode PNG " + quoted(path) + ": " + spng_strerror(r));
  }
  Result<TempFile> temp = stage_bytes(path, png, size);
  std::free(png);
  return temp;
}

// ---------------------------------------------------------------------------------------------
// The OpenImageIO plugin: the one process-wide handle, loaded on first use.

struct OiioPlugin {
  std::once_flag once;
  std::atomic<bool> loaded{false};
  std::string error;  // why loading failed
  ToyrunOiioReadFn read = nullptr;
  ToyrunOiioWriteFn write = nullptr;
  ToyrunOiioFreeFn free = nullptr;
};

OiioPlugin& plugin_state() {
  static OiioPlugin plugin;  // constructing it loads nothing
  return plugin;
}

// Fills `plugin` from the first candidate that opens; returns an empty string or the reason.
std::string open_plugin(OiioPlugin& plugin) {
  std::string error;
  toyrun::open_plugin({"the OpenImageIO plugin", kPluginFileName, "TOYRUN_OIIO_PLUGIN"},
              [&plugin](void* handle) -> std::string {
                auto version = reinterpret_cast<ToyrunOiioAbiVersionFn>(
                    dlsym(handle, "toyrun_oiio_abi_version"));
                plugin.read = reinterpret_cast<ToyrunOiioReadFn>(dlsym(handle, "toyrun_oiio_read"));
                plugin.write =
                    reinterpret_cast<ToyrunOiioWriteFn>(dlsym(handle, "toyrun_oiio_write"));
                plugin.free = reinterpret_cast<ToyrunOiioFreeFn>(dlsym(handle, "toyrun_oiio_free"));
                if (version == nullptr || plugin.read == nullptr || plugin.write == nullptr ||
                    plugin.free == nullptr) {
                  return "missing toyrun_oiio_* symbols";
                }
                if (int v = version(); v != TOYRUN_OIIO_ABI_VERSION) {
                  return "plugin ABI version " + std::to_string(v) + ", expected " +
                         std::to_string(TOYRUN_OIIO_ABI_VERSION);
                }
                return "";
              },
              error);
  return error;
}

Result<const OiioPlugin*> load_plugin() {
  OiioPlugin& plugin = plugin_state();
  std::call_once(plugin.once, [&plugin] {
    plugin.error = open_plugin(plugin);
    plugin.loaded.store(plugin.error.empty(), std::memory_order_release);
  });
  if (!plugin.loaded.load(std::memory_order_acquire)) return input_error(plugin.error);
  return &plugin;
}

std::string take_plugin_error(const OiioPlugin& plugin, char* error) {
  std::string message = error != nullptr ? error : "unknown error";
  plugin.free(error);
  return message;
}

Result<Image> read_with_plugin(const std::string& path, ReadAs as) {
  Result<const OiioPlugin*> plugin = load_plugin();
  if (!plugin) return input_error("cannot read " + quoted(path) + ": " + plugin.error().message);
  // Native, then converted here, so that float -> 8-bit rounds exactly as Image::to_rgba8.
  const int32_t want = as == ReadAs::kRGBA32F ? kToyrunOiioWantRgba32f : kToyrunOiioWantNative;
  ToyrunOiioImage raw{};
  char* error = nullptr;
  if ((*plugin)->read(path.c_str(), want, &raw, &error) != 0) {
    return input_error("cannot read " + quoted(path) + ": " + take_plugin_error(**plugin, error));
  }
  const PixelFormat format =
      raw.pixels == kToyrunOiioRgba32f ? PixelFormat::kRGBA32F : PixelFormat::kRGBA8;
  Image image = Image::make(raw.width, raw.height, format);
  if (!image.bytes.empty()) std::memcpy(image.bytes.data(), raw.data, image.bytes.size());
  (*plugin)->free(raw.data);
  if (as == ReadAs::kRGBA8 && format == PixelFormat::kRGBA32F) return image.to_rgba8();
  return image;
}

Result<TempFile> stage_with_plugin(const std::string& path, const Image& image) {
  Result<const OiioPlugin*> plugin = load_plugin();
  if (!plugin) return input_error("cannot write " + quoted(path) + ": " + plugin.error().message);
  Result<TempFile> temp = create_temp_beside(path);
  if (!temp) return std::move(temp).error();
  close(temp->fd);  // the name is reserved; the plugin rewrites the file
  const int32_t pixels =
      image.format == PixelFormat::kRGBA32F ? kToyrunOiioRgba32f : kToyrunOiioRgba8;
  char* error = nullptr;
  if ((*plugin)->write(temp->path.c_str(), path.c_str(), image.width, image.height, pixels,
                       image.bytes.data(), &error) != 0) {
    remove_temp(*temp);
    return input_error("cannot write " + quoted(path) + ": " + take_plugin_error(**plugin, error));
  }
  return temp;
}

// The encoded image in a temporary file beside `path`, by extension (write_image's formats).
Result<TempFile> stage_image(const std::string& path, const Image& image) {
  if (Status ok = check_image(path, image); !ok) return std::move(ok).error();
  if (is_direct_format(path)) {
    if (image.format == PixelFormat::kRGBA8) return stage_png(path, image);
    return stage_png(path, image.to_rgba8());
  }
  if (Status s = check_output_path(path); !s) return std::move(s).error();
  return stage_with_plugin(path, image);
}

}  // namespace

Result<Image> read_image(const std::string& path, ReadAs as) {
  // A folder, FIFO or device is refused before it is opened (a FIFO would block here); a
  // missing file is open's error below.
  struct stat st {};
  if (stat(path.c_str(), &st) == 0) {
    if (Status s = check_input_file(path, input_limits().image_file); !s) {
      return input_error("cannot read " + quoted(path) + ": " + s.error().message);
    }
  }
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  FILE* file = fd >= 0 ? fdopen(fd, "rb") : nullptr;
  if (file == nullptr) {
    const int error = errno;
    if (fd >= 0) close(fd);
    return input_error("cannot open " + quoted(path) + ": " + errno_text(error));
  }
  unsigned char head[8] = {};
  size_t got = std::fread(head, 1, sizeof head, file);
  bool is_png = got == sizeof head && std::memcmp(head, kPngSignature, sizeof head) == 0;
  if (!is_png && !is_direct_format(path)) {
    std::fclose(file);
    return read_with_plugin(path, as);
  }
  std::string bytes(reinterpret_cast<const char*>(head), got);
  char buffer[1 << 16];
  int error = 0;
  while (true) {
    size_t n = std::fread(buffer, 1, sizeof buffer, file);
    bytes.append(buffer, n);
    if (n < sizeof buffer) {
      if (std::ferror(file)) error = errno != 0 ? errno : EIO;
      break;
    }
  }
  std::fclose(file);
  if (error != 0) return input_error("cannot read " + quoted(path) + ": " + errno_text(error));
  if (!is_png) {
    return input_error("unsupported or corrupt PNG " + quoted(path) + ": not a PNG file");
  }
  return decode_png(path, bytes, as);
}

Result<Image> decode_png_bytes(const std::string& bytes, const std::string& name, ReadAs as) {
  return decode_png(name, bytes, as);
}

Status write_image(const std::string& path, const Image& image) {
  Result<TempFile> temp = stage_image(path, image);
  if (!temp) return std::move(temp).error();
  return commit_temp(*temp, path);
}

Status write_image_with_file(const std::string& image_path, const Image& image,
                             const std::string& file_path, const std::string& bytes) {
  Result<TempFile> staged_image = stage_image(image_path, image);
  if (!staged_image) return std::move(staged_image).error();
  Result<TempFile> staged_file = stage_bytes(file_path, bytes.data(), bytes.size());
  if (!staged_file) {
    remove_temp(*staged_image);
    return std::move(staged_file).error();
  }
  // The image is renamed second: a folder in its place is found before the file is replaced.
  std::error_code ec;
  if (std::filesystem::is_directory(image_path, ec)) {
    remove_temp(*staged_image);
    remove_temp(*staged_file);
    return input_error("cannot write " + quoted(image_path) + ": it is a folder");
  }
  if (Status s = commit_temp(*staged_file, file_path); !s) {
    remove_temp(*staged_image);
    return s;
  }
  return commit_temp(*staged_image, image_path);
}

Status check_output_path(const std::string& path) {
  if (lower_extension(path).empty()) {
    return input_error("cannot write " + quoted(path) +
                       ": no file extension to choose an image format");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return input_error("cannot write " + quoted(path) + ": it is a folder");
  }
  return {};
}

bool is_direct_format(const std::string& path) { return lower_extension(path) == "png"; }

bool oiio_plugin_loaded() { return plugin_state().loaded.load(std::memory_order_acquire); }

Status write_file_atomic(const std::string& path, const std::string& bytes) {
  return write_bytes_atomic(path, bytes.data(), bytes.size());
}

}  // namespace toyrun
