// The atomic writer's temporary files (private to toyrun_image): a temporary beside the output,
// renamed over it when complete; image_io.hpp has the public side.
#pragma once

#include <cstddef>
#include <string>

#include "toyrun/result.hpp"

namespace toyrun {

struct TempFile {
  std::string path;
  int fd = -1;
  int slot = -1;  // the signal handler's slot, or -1
};

// Creates `.<name>.tmp.<pid>.<random>` beside `path`, exclusively, tracked for
// remove_pending_temp_files.
Result<TempFile> create_temp_beside(const std::string& path);
// Removes `temp` and stops tracking it.
void remove_temp(const TempFile& temp);
// Renames `temp` over `path` (a replaced file keeps its mode); removes `temp` when that fails.
Status commit_temp(const TempFile& temp, const std::string& path);
// `data` in a temporary file beside `path`, closed (commit_temp renames it over `path`).
Result<TempFile> stage_bytes(const std::string& path, const void* data, size_t size);
Status write_bytes_atomic(const std::string& path, const void* data, size_t size);

}  // namespace toyrun
