#include "toyrun/mipmap.hpp"

#include <algorithm>

namespace toyrun {
namespace {

Image half(const Image& src) {
  const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
  Image dst = Image::make(w, h, src.format);
  for (int y = 0; y < h; ++y) {
    const int y0 = std::min(2 * y, src.height - 1), y1 = std::min(2 * y + 1, src.height - 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, src.width - 1), x1 = std::min(2 * x + 1, src.width - 1);
      for (int c = 0; c < 4; ++c) {
        if (src.format == PixelFormat::kRGBA8) {
          auto at = [&](int xx, int yy) { return src.row(yy)[xx * 4 + c]; };
          int sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
          dst.row(y)[x * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
        } else {
          auto at = [&](int xx, int yy) { return src.floats()[(yy * src.width + xx) * 4 + c]; };
          dst.floats()[(y * w + x) * 4 + c] =
              0.25f * (at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1));
        }
      }
    }
  }
  return dst;
}

}  // namespace

std::vector<Image> build_mip_chain(const Image& base) {
  std::vector<Image> levels;
  const Image* prev = &base;
  while (prev->width > 1 || prev->height > 1) {
    levels.push_back(half(*prev));
    prev = &levels.back();
  }
  return levels;
}

}  // namespace toyrun
