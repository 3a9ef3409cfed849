#include "channel_loader.hpp"

#include <filesystem>

#include "toyrun/image_io.hpp"

namespace toyrun {
namespace {

namespace fs = std::filesystem;

constexpr std::array<std::array<const char*, 6>, 6> kFaceNames = {{
    {"px", "nx", "py", "ny", "pz", "nz"},
    {"posx", "negx", "posy", "negy", "posz", "negz"},
    {"right", "left", "top", "bottom", "front", "back"},
    {"0", "1", "2", "3", "4", "5"},
    {"e", "w", "u", "d", "n", "s"},
    {"", "_1", "_2", "_3", "_4", "_5"},
}};
constexpr std::array<const char*, 8> kExtensions = {".png", ".jpg", ".jpeg", ".exr",
                                                    ".hdr", ".tga", ".bmp",  ".tif"};

bool exists(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

Result<std::array<std::string, 6>> resolve_cube_faces(const std::string& source) {
  std::error_code ec;
  auto pos = source.find("{}");
  if (pos != std::string::npos) {
    for (const auto& names : kFaceNames) {
      std::array<std::string, 6> faces;
      bool all = true;
      for (int f = 0; f < 6 && all; ++f) {
        faces[f] = source.substr(0, pos) + names[f] + source.substr(pos + 2);
        all = exists(faces[f]);
      }
      if (all) return faces;
    }
    return make_error(ErrorKind::kInput,
                      "cube map '" + source +
                          "': no complete set of six faces (tried {} = px..nz, posx..negz, "
                          "right..back, 0..5, e/w/u/d/n/s, \"\"/_1.._5)");
  }
  if (fs::is_directory(source, ec)) {
    for (const auto& names : kFaceNames) {
      if (names[0][0] == '\0') continue;
      for (const char* ext : kExtensions) {
        std::array<std::string, 6> faces;
        bool all = true;
        for (int f = 0; f < 6 && all; ++f) {
          faces[f] = (fs::path(source) / (std::string(names[f]) + ext)).string();
          all = exists(faces[f]);
        }
        if (all) return faces;
      }
    }
    return make_error(ErrorKind::kInput,
                      "cube map folder '" + source +
                          "': no six faces named px..nz, posx..negz, right..back, 0..5 or "
                          "e/w/u/d/n/s with an image extension");
  }
  return make_error(ErrorKind::kInput, "cube map '" + source +
                                           "': give a path with {} for the face name, or a "
                                           "folder of six faces");
}

Result<ChannelData> load_channel_data(const ChannelSpec& spec) {
  auto with_origin = [&](Error e) {
    if (!spec.origin.empty()) e.message = spec.origin + ": " + e.message;
    return e;
  };
  if (spec.source.rfind("builtin://", 0) == 0) {
    auto data = builtin_channel(spec.source);
    if (!data) return with_origin(std::move(data).error());
    if (spec.type != ChannelType::kNone && data->type != spec.type) {
      return with_origin(make_error(ErrorKind::kInput,
                                    spec.source + " is a " + to_string(data->type) +
                                        ", but the channel was declared " + to_string(spec.type)));
    }
    return data;
  }
  ChannelData data{spec.type, {}};
  if (spec.type == ChannelType::kCubeMap) {
    auto faces = resolve_cube_faces(spec.source);
    if (!faces) return with_origin(std::move(faces).error());
    for (const std::string& f : *faces) {
      auto img = read_image(f);
      if (!img) return with_origin(std::move(img).error());
      if (img->width != img->height || (!data.faces.empty() && img->width != data.faces[0].width)) {
        return with_origin(make_error(
            ErrorKind::kInput, "cube map face '" + f + "' is " + std::to_string(img->width) + "x" +
                                   std::to_string(img->height) +
                                   ": faces must be square and all the same size"));
      }
      data.faces.push_back(std::move(img).value());
    }
    return data;
  }
  auto img = read_image(spec.source);
  if (!img) return with_origin(std::move(img).error());
  data.type = ChannelType::kTexture2D;
  data.faces.push_back(std::move(img).value());
  return data;
}

Status check_channel_size(const ChannelData& data, const ChannelSpec& spec, int max_2d,
                          int max_cube) {
  const bool cube = data.type == ChannelType::kCubeMap;
  const int limit = cube ? max_cube : max_2d;
  for (const Image& face : data.faces) {
    if (limit > 0 && (face.width > limit || face.height > limit)) {
      std::string message = "'" + spec.source + "' is " + std::to_string(face.width) + "x" +
                            std::to_string(face.height) + " pixels; this driver's " +
                            (cube ? "cube map faces" : "textures") + " are at most " +
                            std::to_string(limit) + " a side";
      if (!spec.origin.empty()) message = spec.origin + ": " + message;
      return make_error(ErrorKind::kInput, std::move(message));
    }
  }
  return {};
}

}  // namespace toyrun
