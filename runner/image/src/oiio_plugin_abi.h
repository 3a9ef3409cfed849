// The C ABI between the core and libtoyrun_oiio.so, the module that wraps OpenImageIO. The core
// dlopens the module on the first image that is not a PNG, looks these symbols up by name and
// refuses a module whose toyrun_oiio_abi_version() is not kToyrunOiioAbiVersion.
//
// Rules: no C++ type and no exception crosses this boundary. Buffers and strings the plugin
// returns are allocated by the plugin and released with toyrun_oiio_free(). Every function
// returns 0 on success; on failure it returns nonzero and, when `error` is not null, stores a
// message (without the path: the core adds it) that the caller frees with toyrun_oiio_free().
#ifndef TOYRUN_OIIO_PLUGIN_ABI_H_
#define TOYRUN_OIIO_PLUGIN_ABI_H_

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

// Bumped whenever a signature or struct below changes.
#define TOYRUN_OIIO_ABI_VERSION 1

#if defined(__GNUC__)
#define TOYRUN_OIIO_EXPORT __attribute__((visibility("default")))
#else
#define TOYRUN_OIIO_EXPORT
#endif

// The largest image either side reads (the core's kMaxImageSide / kMaxImagePixels): checked on
// the header, before any pixel is decoded or allocated.
#define TOYRUN_MAX_IMAGE_SIDE 16384
#define TOYRUN_MAX_IMAGE_PIXELS (1 << 26)

// Pixel layouts: always 4 interleaved channels, RGBA, rows top row first, no padding.
enum ToyrunOiioPixels {
  kToyrunOiioRgba8 = 0,    // uint8_t per channel
  kToyrunOiioRgba32f = 1,  // float per channel
};

// What a read should produce.
enum ToyrunOiioWant {
  kToyrunOiioWantNative = 0,  // RGBA8 for 8-bit files, RGBA32F for anything deeper or float
  kToyrunOiioWantRgba8 = 1,
  kToyrunOiioWantRgba32f = 2,
};

typedef struct ToyrunOiioImage {
  int32_t width;
  int32_t height;
  int32_t pixels;  // a ToyrunOiioPixels value
  void* data;      // width * height * 4 channels, allocated by the plugin
} ToyrunOiioImage;

typedef int32_t (*ToyrunOiioAbiVersionFn)(void);
typedef int32_t (*ToyrunOiioReadFn)(const char* path, int32_t want, ToyrunOiioImage* out,
                                    char** error);
typedef int32_t (*ToyrunOiioWriteFn)(const char* path, const char* format_hint, int32_t width,
                                     int32_t height, int32_t pixels, const void* data,
                                     char** error);
typedef void (*ToyrunOiioFreeFn)(void* pointer);

// Returns TOYRUN_OIIO_ABI_VERSION as the plugin was built.
TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_abi_version(void);

// Reads the first subimage of `path` as RGBA: 1 channel is gray, 2 gray + alpha, 3 RGB with alpha
// 1, more than 4 keep the first 4. Alpha is left as stored (not premultiplied).
TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_read(const char* path, int32_t want, ToyrunOiioImage* out,
                                            char** error);

// Writes an RGBA image to `path` in the format named by `format_hint` (a file name or extension
// such as "out.exr" or "exr"; `path` itself may be a temporary name without that extension).
// Float data is written as float where the format can hold it (EXR keeps NaN and Inf); alpha is
// dropped for formats without it (JPEG).
TOYRUN_OIIO_EXPORT int32_t toyrun_oiio_write(const char* path, const char* format_hint,
                                             int32_t width, int32_t height, int32_t pixels,
                                             const void* data, char** error);

// Releases a buffer or string the plugin returned. Null is allowed.
TOYRUN_OIIO_EXPORT void toyrun_oiio_free(void* pointer);

#ifdef __cplusplus
}  // extern "C"
#endif

#endif  // TOYRUN_OIIO_PLUGIN_ABI_H_
