// `toyrun render --pointcloud FILE.ply`: the hit pixels of a position pass as a PLY point cloud.
//
// The convention: a pixel of the pass whose w is exactly 1 is a hit and its xyz is a world-space
// position (shadow_map_buffer.glsl's Buffer A: the point the light's ray hits, zeros on a miss);
// any other w is a miss and is left out. Each point is coloured from the Image pass's pixel at
// the same coordinate: meaningful when the pass is a camera-view pass of the same size; for a
// light-view pass (the shadow map) it is only the Image pixel that happens to be there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "toyrun/image.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

struct CloudPoint {
  float x = 0, y = 0, z = 0;
  uint8_t red = 0, green = 0, blue = 0;
};

// The hit pixels of `positions` (RGBA32F, top row first, as Renderer::read_pass_into gives it)
// in fragCoord order: the bottom row first, left to right. `colors` (RGBA8 of the same size)
// gives each point's colour. `what` names the pass in errors. Errors (ErrorKind::kInput: the
// shader, an input, wrote what the convention does not allow): no pixel with w == 1; a hit whose x,
// y or z is NaN or infinite, named by its pixel ("pixel (12, 7) from the bottom left").
Result<std::vector<CloudPoint>> extract_point_cloud(const Image& positions, const Image& colors,
                                                    const std::string& what);

// A binary little-endian PLY 1.0 file: the header (exactly ply_header's text), then per point
// x, y, z as IEEE float32 and red, green, blue as one byte each: 15 bytes a point.
std::string ply_header(size_t count);
std::string ply_bytes(const std::vector<CloudPoint>& points);
// ply_bytes written atomically (image_io's write_file_atomic).
Status write_ply(const std::string& path, const std::vector<CloudPoint>& points);

}  // namespace toyrun
