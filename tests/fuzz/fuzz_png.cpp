// The PNG decoder (libspng through decode_png_bytes, what read_image does with a PNG file), with
// the size limits checked on the header; a file that decodes is decoded again as RGBA8 (16-bit
// files are narrowed).
#include "fuzz_support.hpp"
#include "toyrun/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes = toyrun_fuzz::as_text(data, size);
  for (auto as : {toyrun::ReadAs::kNative, toyrun::ReadAs::kRGBA8}) {
    auto image = toyrun::decode_png_bytes(bytes, "fuzz.png", as);
    if (image) {
      if (image->width <= 0 || image->height <= 0 || image->width > toyrun::kMaxImageSide ||
          image->height > toyrun::kMaxImageSide) {
        __builtin_trap();
      }
    } else {
      if (image.error().message.empty()) __builtin_trap();
      break;  // the second format decodes the same file: it fails the same way
    }
  }
  return 0;
}
