// A CPU image: RGBA, 8-bit or 32-bit float, rows top row first (as image files store them).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace toyrun {

enum class PixelFormat { kRGBA8, kRGBA32F };

struct Image {
  int width = 0;
  int height = 0;
  PixelFormat format = PixelFormat::kRGBA8;
  std::vector<uint8_t> bytes;  // width * height * 4 * (1 or 4)

  static Image make(int width, int height, PixelFormat format);
  bool empty() const { return width == 0 || height == 0; }
  size_t bytes_per_pixel() const { return format == PixelFormat::kRGBA8 ? 4 : 16; }
  size_t row_bytes() const { return bytes_per_pixel() * static_cast<size_t>(width); }

  // Channel c (0-3) of pixel (x, y), y = 0 the top row, as a float in [0, 1] for RGBA8.
  float at(int x, int y, int c) const {
    size_t i = (static_cast<size_t>(y) * width + x) * 4 + c;
    if (format == PixelFormat::kRGBA8) return bytes[i] / 255.0f;
    float f;
    std::memcpy(&f, bytes.data() + i * 4, 4);
    return f;
  }
  uint8_t* row(int y) { return bytes.data() + row_bytes() * y; }
  const uint8_t* row(int y) const { return bytes.data() + row_bytes() * y; }
  const float* floats() const { return reinterpret_cast<const float*>(bytes.data()); }
  float* floats() { return reinterpret_cast<float*>(bytes.data()); }

  // Conversions: to RGBA8 clamps to [0, 1] and rounds; to float divides by 255.
  Image to_rgba8() const;
  Image to_rgba32f() const;
  void flip_vertically();
};

}  // namespace toyrun
