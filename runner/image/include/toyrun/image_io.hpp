// Image files. PNG goes through libspng directly (every render and golden takes this path, and it
// keeps process start-up fast); every other format (JPEG, EXR, HDR, TIFF...) goes through
// OpenImageIO, which lives in a plugin (libtoyrun_oiio.so) opened on first use.
#pragma once

#include <cstdint>
#include <string>

#include "toyrun/image.hpp"
#include "toyrun/result.hpp"

namespace toyrun {

// The largest image read_image decodes, checked on the file's header before any pixel is
// allocated (a 74-byte PNG may claim 32768x32768): 16384 a side (llvmpipe's
// GL_MAX_TEXTURE_SIZE; a larger texture could not be uploaded anyway) and 64 Mpixels (256 MiB
// as RGBA8, 1 GiB as RGBA32F). Only regular files of at most kMaxImageFileBytes are read.
inline constexpr int kMaxImageSide = 16384;
inline constexpr int64_t kMaxImagePixels = int64_t{1} << 26;

enum class ReadAs { kNative, kRGBA8, kRGBA32F };

// Reads any supported file as RGBA (gray and RGB are expanded, alpha 1). kNative gives RGBA8 for
// 8-bit files and RGBA32F for anything deeper or floating point. Errors: ErrorKind::kInput
// naming the path.
Result<Image> read_image(const std::string& path, ReadAs as = ReadAs::kNative);
// Decodes a PNG already in memory (what read_image does after reading a PNG file), with the
// same size limits; `name` is the path errors name.
Result<Image> decode_png_bytes(const std::string& bytes, const std::string& name,
                               ReadAs as = ReadAs::kNative);

// Writes by extension (.png: RGBA8, 16-bit never; .exr/.hdr/.tif...: through OpenImageIO,
// floats kept). Atomic: written to a temporary file in the same folder, then renamed, so a
// reader never sees a half-written file and a failure leaves the old file in place.
Status write_image(const std::string& path, const Image& image);
// An image and a file that belong to it (a golden and its JSON record) written as one unit:
// both are written to temporary files first and renamed only when both are complete (the file
// first, then the image), so a failure (a full disk, a folder in either place) replaces neither
// and leaves no temporary behind. The error names the path that failed.
Status write_image_with_file(const std::string& image_path, const Image& image,
                             const std::string& file_path, const std::string& bytes);
// What write_image would refuse for the path alone, checked before anything is rendered: no
// file extension to choose a format, or a folder in the file's place (ErrorKind::kInput).
Status check_output_path(const std::string& path);

// True when the extension is handled without OpenImageIO.
bool is_direct_format(const std::string& path);

// Whether the OpenImageIO plugin was loaded in this process (for tests and --stats).
bool oiio_plugin_loaded();

// Writes `bytes` to `path` atomically (temp file + rename). Used for every output file.
Status write_file_atomic(const std::string& path, const std::string& bytes);

// The atomic writer's temporary files are `.NAME.tmp.PID.XXXXXXXX` beside the output. A front
// end's SIGINT/SIGTERM/SIGHUP handler removes them (remove_pending_temp_files); a process killed with SIGKILL (or a crash) cannot, so the
// first write into a folder in each process removes the leftovers of dead writers: files of
// that form whose PID is not a live process on this machine and that were not modified for
// `min_age_s` seconds (a writer on another machine sharing the folder keeps its file's mtime
// fresh). Returns how many were removed; errors are ignored (a leftover is only untidy).
int remove_stale_temps(const std::string& dir, double min_age_s = 60);

// Unlinks every temporary file this process is writing now. Async-signal-safe: for a front
// end's signal handler (the library installs none), which then dies of the signal.
void remove_pending_temp_files();

}  // namespace toyrun
