// Image allocation and the RGBA8 <-> RGBA32F conversions.
#include "toyrun/image.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace toyrun {

Image Image::make(int width, int height, PixelFormat format) {
  Image image;
  if (width <= 0 || height <= 0) return image;  // an empty image keeps its format only
  image.width = width;
  image.height = height;
  image.format = format;
  image.bytes.assign(image.row_bytes() * static_cast<size_t>(height), 0);
  return image;
}

namespace {

// Clamps to [0, 1] and rounds to nearest (v * 255 + 0.5); NaN becomes 0, +Inf 255.
inline uint8_t to_byte(float v) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return 255;
  // NOLINTNEXTLINE(bugprone-incorrect-roundings): the value is >= 0: + 0.5 and truncation rounds half up
  return static_cast<uint8_t>(v * 255.0f + 0.5f);
}

}  // namespace

Image Image::to_rgba8() const {
  if (format == PixelFormat::kRGBA8) return *this;
  Image out = make(width, height, PixelFormat::kRGBA8);
  const size_t count = static_cast<size_t>(width) * height * 4;
  const float* src = floats();
  uint8_t* dst = out.bytes.data();
  for (size_t i = 0; i < count; ++i) dst[i] = to_byte(src[i]);
  return out;
}

Image Image::to_rgba32f() const {
  if (format == PixelFormat::kRGBA32F) return *this;
  Image out = make(width, height, PixelFormat::kRGBA32F);
  const size_t count = static_cast<size_t>(width) * height * 4;
  const uint8_t* src = bytes.data();
  float* dst = out.floats();
  for (size_t i = 0; i < count; ++i) dst[i] = src[i] / 255.0f;
  return out;
}

void Image::flip_vertically() {
  const size_t stride = row_bytes();
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(row(top), row(top) + stride, row(bottom));
  }
}

}  // namespace toyrun
