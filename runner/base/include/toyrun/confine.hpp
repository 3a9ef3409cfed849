// Confinement: the files a shader or an export reads (#include, #iChannel "file://...", an
// export's media, each face of a cube map: check_channel_confined in channel.hpp) resolve inside
// the folders the user gave: the shader's (or export's) own folder and the --media-dir folders.
// Explicit --channelN paths are the user's own choice and are not checked. Paths are compared
// after std::filesystem::weakly_canonical, so ".." and symbolic links count where they lead.
#pragma once

#include <string>
#include <vector>

#include "toyrun/result.hpp"

namespace toyrun {

// Whether `path` is `dir` or lies under it (both made absolute and weakly canonical).
bool path_is_inside(const std::string& path, const std::string& dir);

// Success when `path` lies inside `base_dir` or one of `media_dirs`; else ErrorKind::kInput:
// "<what> <path> is outside <base_dir> (the shader's or export's folder, symbolic links followed); allow its
// folder with --media-dir DIR". `what` names the reader
// ("#include", "iChannel0", "media input").
Status check_confined(const std::string& path, const std::string& base_dir,
                      const std::vector<std::string>& media_dirs, const std::string& what);

}  // namespace toyrun
