// The YUV <-> RGB conversion of the video plugin, as a browser does it: decoding follows the
// matrix and range the stream is tagged with; encoding tags what it writes.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libswscale/swscale.h>
}

namespace toyrun_video {

// swscale's flags for YUV -> RGBA: exact rounding and interpolated chroma. The default fast path
// rounds the matrix coarsely (up to 3/255 from the exact conversion on flat colours, where
// Chromium is within 1/255) and repeats each chroma sample over two pixels.
inline constexpr int kDecodeFlags = SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT;

// The matrix a browser decodes `f` with: the stream's own tag; an untagged VP9 stream as BT.709
// and anything else untagged as BT.601 (BT.470BG), which is what Chromium shows (measured with
// the webgl probes video/*: docs/fidelity.md, "Video and audio").
inline int decode_matrix(const AVFrame* f, AVCodecID codec) {
  switch (f->colorspace) {
    case AVCOL_SPC_BT709:
      return SWS_CS_ITU709;
    case AVCOL_SPC_FCC:
      return SWS_CS_FCC;
    case AVCOL_SPC_SMPTE240M:
      return SWS_CS_SMPTE240M;
    case AVCOL_SPC_BT2020_NCL:
    case AVCOL_SPC_BT2020_CL:
      return SWS_CS_BT2020;
    case AVCOL_SPC_BT470BG:
    case AVCOL_SPC_SMPTE170M:
      return SWS_CS_ITU601;
    default:
      return codec == AV_CODEC_ID_VP9 ? SWS_CS_ITU709 : SWS_CS_ITU601;
  }
}

inline bool full_range(const AVFrame* f) {
  const auto fmt = static_cast<AVPixelFormat>(f->format);
  return f->color_range == AVCOL_RANGE_JPEG || fmt == AV_PIX_FMT_YUVJ420P ||
         fmt == AV_PIX_FMT_YUVJ422P || fmt == AV_PIX_FMT_YUVJ444P;
}

// Sets `sws` (YUV `f` -> full-range RGBA) to the frame's matrix and range; sws_scale's default
// would be BT.601 limited range whatever the tags say.
inline void set_decode_colour(SwsContext* sws, const AVFrame* f, AVCodecID codec) {
  sws_setColorspaceDetails(sws, sws_getCoefficients(decode_matrix(f, codec)), full_range(f) ? 1 : 0,
                           sws_getCoefficients(SWS_CS_DEFAULT), 1, 0, 1 << 16, 1 << 16);
}

// What the writer's RGBA -> YUV420P conversion makes (swscale's default: BT.601, limited
// range), written into the stream so that a player need not guess: Chromium shows an untagged
// VP9 stream as BT.709, which shifts saturated colours by up to 20/255.
inline void tag_bt601(AVCodecContext* c) {
  c->colorspace = AVCOL_SPC_SMPTE170M;
  c->color_range = AVCOL_RANGE_MPEG;
  c->color_primaries = AVCOL_PRI_SMPTE170M;
  c->color_trc = AVCOL_TRC_SMPTE170M;
}

}  // namespace toyrun_video
