// Private: decoding what a ChannelSpec names (files through image_io, built-ins procedurally).
#pragma once

#include "toyrun/builtin_assets.hpp"
#include "toyrun/channel.hpp"

namespace toyrun {

// The six face files of a cube map: a path with "{}" is tried with each naming convention
// (px..nz, posx..negz, right..back, 0..5, e/w/u/d/n/s, and Shadertoy's "", _1.._5); a folder is
// searched for those names with the usual image extensions. Errors name what was tried.
Result<std::array<std::string, 6>> resolve_cube_faces(const std::string& source);

Result<ChannelData> load_channel_data(const ChannelSpec& spec);

// The decoded faces against the driver's limits (GL_MAX_TEXTURE_SIZE, and
// GL_MAX_CUBE_MAP_TEXTURE_SIZE for cube maps): a larger image is an input error naming the
// channel's origin and both sizes, before any upload (read_image already bounded the decode to
// kMaxImageSide on the file's header).
Status check_channel_size(const ChannelData& data, const ChannelSpec& spec, int max_2d,
                          int max_cube);

}  // namespace toyrun
