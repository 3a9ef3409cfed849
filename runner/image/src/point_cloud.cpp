#include "toyrun/point_cloud.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

void append_float_le(std::string& out, float v) {
  uint32_t bits = std::bit_cast<uint32_t>(v);
  for (int i = 0; i < 4; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xff);
}

}  // namespace

Result<std::vector<CloudPoint>> extract_point_cloud(const Image& positions, const Image& colors,
                                                    const std::string& what) {
  if (positions.format != PixelFormat::kRGBA32F || colors.format != PixelFormat::kRGBA8 ||
      positions.width != colors.width || positions.height != colors.height) {
    return make_error(ErrorKind::kUsage, what +
                                             ": the positions must be RGBA32F and the colours "
                                             "RGBA8 of the same size");
  }
  std::vector<CloudPoint> points;
  for (int y = 0; y < positions.height; ++y) {  // y from the bottom, as fragCoord
    const int row = positions.height - 1 - y;
    const float* p = reinterpret_cast<const float*>(positions.row(row));
    const uint8_t* c = colors.row(row);
    for (int x = 0; x < positions.width; ++x, p += 4, c += 4) {
      if (p[3] != 1.0f) continue;
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
        return make_error(ErrorKind::kInput,
                          what + ": pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                              ") from the bottom left has w = 1 but a position that is not "
                              "finite");
      }
      points.push_back({p[0], p[1], p[2], c[0], c[1], c[2]});
    }
  }
  if (points.empty()) {
    return make_error(ErrorKind::kInput,
                      what + ": no pixel has w = 1 (a hit), so there is no point to write");
  }
  return points;
}

std::string ply_header(size_t count) {
  return "ply\n"
         "format binary_little_endian 1.0\n"
         "comment toyrun point cloud: the hit pixels (w = 1) of a position pass\n"
         "element vertex " +
         std::to_string(count) +
         "\n"
         "property float x\n"
         "property float y\n"
         "property float z\n"
         "property uchar red\n"
         "property uchar green\n"
         "property uchar blue\n"
         "end_header\n";
}

std::string ply_bytes(const std::vector<CloudPoint>& points) {
  std::string out = ply_header(points.size());
  out.reserve(out.size() + points.size() * 15);
  for (const CloudPoint& p : points) {
    append_float_le(out, p.x);
    append_float_le(out, p.y);
    append_float_le(out, p.z);
    out += static_cast<char>(p.red);
    out += static_cast<char>(p.green);
    out += static_cast<char>(p.blue);
  }
  return out;
}

Status write_ply(const std::string& path, const std::vector<CloudPoint>& points) {
  return write_file_atomic(path, ply_bytes(points));
}

}  // namespace toyrun
