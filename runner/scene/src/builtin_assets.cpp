#include "toyrun/builtin_assets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace toyrun {
namespace {

constexpr int kSkyFaceSize = 256;
constexpr int kFacesSize = 16;

// NOLINTNEXTLINE(bugprone-incorrect-roundings): the value is >= 0: + 0.5 and truncation rounds half up
uint8_t to_byte(float v) { return static_cast<uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

uint32_t hash(uint32_t x) {  // a well-known integer mix (lowbias32)
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

ChannelData make_cube(int size, std::array<float, 3> (*color)(std::array<float, 3>)) {
  ChannelData data{ChannelType::kCubeMap, {}, {}};
  for (int f = 0; f < 6; ++f) {
    Image img = Image::make(size, size, PixelFormat::kRGBA8);
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        float sc = 2.0f * (x + 0.5f) / size - 1.0f;
        float tc = 2.0f * (y + 0.5f) / size - 1.0f;
        std::array<float, 3> c = color(cube_face_direction(f, sc, tc));
        uint8_t* p = img.row(y) + x * 4;
        p[0] = to_byte(c[0]);
        p[1] = to_byte(c[1]);
        p[2] = to_byte(c[2]);
        p[3] = 255;
      }
    }
    data.faces.push_back(std::move(img));
  }
  return data;
}

// A cube map whose medium was not found (SceneOptions::missing_media black): six 1x1 faces of
// opaque black, what WebGL samples from a texture not loaded yet.
ChannelData make_empty_cube() {
  ChannelData data;
  data.type = ChannelType::kCubeMap;
  for (int f = 0; f < 6; ++f) {
    Image img = Image::make(1, 1, PixelFormat::kRGBA8);
    img.bytes = {0, 0, 0, 255};
    data.faces.push_back(std::move(img));
  }
  return data;
}

ChannelData make_faces() {
  ChannelData data{ChannelType::kCubeMap, {}, {}};
  for (int f = 0; f < 6; ++f) {
    Image img = Image::make(kFacesSize, kFacesSize, PixelFormat::kRGBA8);
    for (size_t i = 0; i < img.bytes.size(); i += 4) {
      img.bytes[i + 0] = kFaceColors[f][0];
      img.bytes[i + 1] = kFaceColors[f][1];
      img.bytes[i + 2] = kFaceColors[f][2];
      img.bytes[i + 3] = 255;
    }
    data.faces.push_back(std::move(img));
  }
  return data;
}

ChannelData make_noise() {
  Image img = Image::make(256, 256, PixelFormat::kRGBA8);
  for (uint32_t i = 0; i < 256u * 256u; ++i) {
    uint32_t h = hash(i * 4u + 0x9e3779b9u);
    for (int c = 0; c < 4; ++c) img.bytes[i * 4 + c] = static_cast<uint8_t>(h >> (8 * c));
  }
  return ChannelData{ChannelType::kTexture2D, {std::move(img)}, {}};
}

ChannelData make_checker() {
  Image img = Image::make(64, 64, PixelFormat::kRGBA8);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      uint8_t* p = img.row(y) + x * 4;
      p[0] = static_cast<uint8_t>(x * 4);
      p[1] = static_cast<uint8_t>(y * 4);
      p[2] = ((x / 8 + y / 8) % 2) ? 255 : 0;
      p[3] = 255;
    }
  }
  return ChannelData{ChannelType::kTexture2D, {std::move(img)}, {}};
}

}  // namespace

std::array<float, 3> cube_face_direction(int face, float sc, float tc) {
  switch (face) {
    case 0:
      return {1.0f, -tc, -sc};  // +X
    case 1:
      return {-1.0f, -tc, sc};  // -X
    case 2:
      return {sc, 1.0f, tc};  // +Y
    case 3:
      return {sc, -1.0f, -tc};  // -Y
    case 4:
      return {sc, -tc, 1.0f};  // +Z
    default:
      return {-sc, -tc, -1.0f};  // -Z
  }
}

std::array<float, 3> sky_color(std::array<float, 3> d) {
  float len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  float x = d[0] / len, y = d[1] / len, z = d[2] / len;
  std::array<float, 3> c;
  if (y >= 0.0f) {
    float t = std::sqrt(y);
    const float horizon[3] = {0.85f, 0.88f, 0.92f}, zenith[3] = {0.20f, 0.42f, 0.85f};
    for (int i = 0; i < 3; ++i) c[i] = horizon[i] + (zenith[i] - horizon[i]) * t;
    // A sun towards (0.48, 0.6, -0.64).
    float s = std::max(0.0f, x * 0.48f + y * 0.6f + z * -0.64f);
    float sun = std::pow(s, 400.0f) * 2.0f + std::pow(s, 8.0f) * 0.25f;
    for (int i = 0; i < 3; ++i) c[i] += sun * (i == 2 ? 0.7f : 1.0f);
  } else {
    // A checkered ground plane one unit below the centre, fading into haze at the horizon.
    float u = x / -y, v = z / -y;
    bool dark = (static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) & 1;
    float g = dark ? 0.18f : 0.42f;
    float haze = std::exp(-3.0f * -y);
    const float ground[3] = {g, g * 0.9f, g * 0.8f}, mist[3] = {0.6f, 0.62f, 0.65f};
    for (int i = 0; i < 3; ++i) c[i] = ground[i] + (mist[i] - ground[i]) * haze;
  }
  for (float& v : c) v = std::clamp(v, 0.0f, 1.0f);
  return c;
}

Result<ChannelData> builtin_channel(std::string_view source) {
  if (source == "builtin://sky") return make_cube(kSkyFaceSize, &sky_color);
  if (source == "builtin://faces") return make_faces();
  if (source == "builtin://noise") return make_noise();
  if (source == "builtin://checker") return make_checker();
  if (source == kEmptyCubeSource) return make_empty_cube();
  return make_error(ErrorKind::kInput,
                    "unknown built-in '" + std::string(source) +
                        "' (expected builtin://sky, builtin://faces, builtin://noise or "
                        "builtin://checker)");
}

}  // namespace toyrun
