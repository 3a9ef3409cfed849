// libtoyrun_oiio.so: every image format other than PNG, through OpenImageIO. The core dlopens
// this module on first use (see image_io.cpp) so that processes which only touch PNG never pay
// for loading OpenImageIO. The ABI is in oiio_plugin_abi.h; nothing here throws across it.
#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "oiio_plugin_abi.h"

namespace {

// A malloc'd copy of `message`, owned by the caller (toyrun_oiio_free).
void set_error(char** error, const std::string& message) {
  if (error == nullptr) return;
  char* copy = static_cast<char*>(std::malloc(message.size() + 1));
  if (copy != nullptr) std::memcpy(copy, message.c_str(), message.size() + 1);
  *error = copy;
}

std::string or_unknown(std::string message) {
  while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
  return message.empty() ? std::string("unknown OpenImageIO error") : message;
}

// Copies `channels` interleaved channels of `src` into RGBA at `dst`: 1 = gray, 2 = gray + alpha,
// 3 = RGB, 4 or more = the first four. `one` is the value of an opaque alpha.
template <typename T>
void expand_to_rgba(const T* src, int channels, size_t pixel_count, T one, T* dst) {
  for (size_t i = 0; i < pixel_count; ++i, src += channels, dst += 4) {
    switch (channels) {
      case 1:
        dst[0] = dst[1] = dst[2] = src[0];
        dst[3] = one;
        break;
      case 2:
        dst[0] = dst[1] = dst[2] = src[0];
        dst[3] = src[1];
        break;
      case 3:
        dst[0] = src[0];
        dst[1] = src[1];
        dst[2] = src[2];
        dst[3] = one;
        break;
      default:
        std::memcpy(dst, src, 4 * sizeof(T));
        break;
    }
  }
}

bool is_8bit(OIIO::TypeDesc type) {
  return type.basetype == OIIO::TypeDesc::UINT8 || type.basetype == OIIO::TypeDesc::INT8;
}

int32_t read_impl(const char* path, int32_t want, ToyrunOiioImage* out, char** error) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // alpha as stored, not premultiplied
  auto input = OIIO::ImageInput::open(path, &config);
  if (!input) {
    set_error(error, or_unknown(OIIO::geterror()));
    return 1;
  }
  const OIIO::ImageSpec& spec = input->spec();
  const int channels = spec.nchannels;
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0 || spec.depth > 1) {
    set_error(error, "not a 2D image with at least one channel");
    return 1;
  }
  if (spec.width > TOYRUN_MAX_IMAGE_SIDE || spec.height > TOYRUN_MAX_IMAGE_SIDE ||
      static_cast<int64_t>(spec.width) * spec.height > TOYRUN_MAX_IMAGE_PIXELS) {
    set_error(error,
              (std::to_string(spec.width) + "x" + std::to_string(spec.height) +
               " pixels; images may be at most " + std::to_string(TOYRUN_MAX_IMAGE_SIDE) +
               " pixels a side and " + std::to_string(TOYRUN_MAX_IMAGE_PIXELS) + " pixels in all")
                  .c_str());
    return 1;
  }
  const bool as_float =
      want == kToyrunOiioWantRgba32f || (want == kToyrunOiioWantNative && !is_8bit(spec.format));
  const size_t pixel_count = static_cast<size_t>(spec.width) * spec.height;
  const size_t value_size = as_float ? sizeof(float) : 1;
  const int read_channels = channels < 4 ? channels : 4;

  std::vector<unsigned char> staging(pixel_count * read_channels * value_size);
  const OIIO::TypeDesc type = as_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  if (!input->read_image(0, 0, 0, read_channels, type, staging.data())) {
    set_error(error, or_unknown(input->geterror()));
    return 1;
  }
  void* rgba = std::malloc(pixel_count * 4 * value_size);
  if (rgba == nullptr) {
    set_error(error, "out of memory");
    return 1;
  }
  if (as_float) {
    expand_to_rgba(reinterpret_cast<const float*>(staging.data()), read_channels, pixel_count, 1.0f,
                   static_cast<float*>(rgba));
  } else {
    expand_to_rgba(staging.data(), read_channels, pixel_count, static_cast<unsigned char>(255),
                   static_cast<unsigned char*>(rgba));
  }
  out->width = spec.width;
  out->height = spec.height;
  out->pixels = as_float ? kToyrunOiioRgba32f : kToyrunOiioRgba8;
  out->data = rgba;
  return 0;
}

int32_t write_impl(const char* path, const char* format_hint, int32_t width, int32_t height,
                   int32_t pixels, const void* data, char** error) {
  if (width <= 0 || height <= 0 || data == nullptr ||
      (pixels != kToyrunOiioRgba8 && pixels != kToyrunOiioRgba32f)) {
    set_error(error, "invalid image");
    return 1;
  }
  auto output = OIIO::ImageOutput::create(format_hint);
  if (!output) {
    set_error(error, or_unknown(OIIO::geterror()));
    return 1;
  }
  const bool is_float = pixels == kToyrunOiioRgba32f;
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  const int channels = output->supports("alpha") ? 4 : 3;
  OIIO::ImageSpec spec(width, height, channels, type);
  if (channels == 4) spec.alpha_channel = 3;
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight, not premultiplied
  if (!output->open(path, spec)) {
    set_error(error, or_unknown(output->geterror()));
    return 1;
  }
  const OIIO::stride_t pixel_stride = OIIO::stride_t{4} * (is_float ? 4 : 1);
  if (!output->write_image(type, data, pixel_stride)) {
    std::string message = or_unknown(output->geterror());
    output->close();
    set_error(error, message);
    return 1;
  }
  if (!output->close()) {
    set_error(error, or_unknown(output->geterror()));
    return 1;
  }
  return 0;
}

// Runs `body`; no exception crosses the C ABI: it becomes an error string and 1.
template <typename Body>
int32_t guarded(char** error, Body body) {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    set_error(error, "out of memory");
  } catch (const std::exception& e) {
    set_error(error, e.what());
  } catch (...) {
    set_error(error, "unknown exception in OpenImageIO");
  }
  return 1;
}

}  // namespace

extern "C" {

TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_abi_version(void) { return TOYRUN_OIIO_ABI_VERSION; }

TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_read(const char* path, int32_t want, ToyrunOiioImage* out,
                                            char** error) {
  if (error != nullptr) *error = nullptr;
  if (path == nullptr || out == nullptr) {
    set_error(error, "invalid arguments");
    return 1;
  }
  *out = ToyrunOiioImage{0, 0, kToyrunOiioRgba8, nullptr};
  return guarded(error, [&] { return read_impl(path, want, out, error); });
}

TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_write(const char* path, const char* format_hint,
                                             int32_t width, int32_t height, int32_t pixels,
                                             const void* data, char** error) {
  if (error != nullptr) *error = nullptr;
  if (path == nullptr) {
    set_error(error, "invalid arguments");
    return 1;
  }
  return guarded(error, [&] {
    return write_impl(path, format_hint != nullptr ? format_hint : path, width, height, pixels,
                      data, error);
  });
}

TOYRUN_OIIO_EXPORT void toyrun_oiio_free(void* pointer) { std::free(pointer); }

}  // extern "C"
