// libtoyrun_video.so: FFmpeg behind the C ABI of video_plugin_abi.h. RGBA frames are converted
// to the codec's YUV 4:2:0 with libswscale and encoded at a constant frame rate: frame i has
// pts i, so the file has exactly the frames written, none dropped or repeated.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "video_plugin_abi.h"
#include "yuv_colour.hpp"

namespace {

char* copy_string(const std::string& s) {
  char* out = static_cast<char*>(std::malloc(s.size() + 1));
  if (out != nullptr) std::memcpy(out, s.c_str(), s.size() + 1);
  return out;
}

int32_t fail(char** error, const std::string& message) {
  if (error != nullptr) *error = copy_string(message);
  return 1;
}

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace

struct ToyrunVideoEncoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0, height = 0;
  int64_t next_pts = 0;
  bool header_written = false;

  ~ToyrunVideoEncoder() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(sws);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends `f` (null: flush) and writes every packet the encoder gives back.
  int drain(AVFrame* f, std::string& why) {
    int r = avcodec_send_frame(codec, f);
    if (r < 0) {
      why = "encode: " + av_error(r);
      return r;
    }
    for (;;) {
      r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return 0;
      if (r < 0) {
        why = "encode: " + av_error(r);
        return r;
      }
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      r = av_interleaved_write_frame(format, packet);
      if (r < 0) {
        why = "write: " + av_error(r);
        return r;
      }
    }
  }
};

extern "C" {

int32_t toyrun_video_abi_version(void) { return TOYRUN_VIDEO_ABI_VERSION; }

int32_t toyrun_video_open(const char* path, const char* container, const char* codec_name,
                          int32_t crf, int32_t width, int32_t height, int32_t fps_num,
                          int32_t fps_den, ToyrunVideoEncoder** out, char** error) {
  *out = nullptr;
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    return fail(error, "the size " + std::to_string(width) + "x" + std::to_string(height) +
                           " is not even on both sides (YUV 4:2:0 needs that)");
  }
  const std::string cont = container;
  std::string name = codec_name != nullptr ? codec_name : "";
  if (name.empty()) name = cont == "webm" ? "libvpx-vp9" : "libx264";
  auto* e = new ToyrunVideoEncoder;
  e->width = width;
  e->height = height;
  std::string why;
  auto bail = [&](const std::string& m) {
    delete e;
    return fail(error, m);
  };
  int r = avformat_alloc_output_context2(&e->format, nullptr, cont.c_str(), path);
  if (r < 0 || e->format == nullptr) return bail("container " + cont + ": " + av_error(r));
  const AVCodec* codec = avcodec_find_encoder_by_name(name.c_str());
  if (codec == nullptr) return bail("no FFmpeg encoder named '" + name + "'");
  if (codec->type != AVMEDIA_TYPE_VIDEO) return bail("'" + name + "' is not a video encoder");
  e->stream = avformat_new_stream(e->format, nullptr);
  e->codec = avcodec_alloc_context3(codec);
  if (e->stream == nullptr || e->codec == nullptr) return bail("out of memory");
  e->codec->width = width;
  e->codec->height = height;
  e->codec->time_base = AVRational{fps_den, fps_num};
  e->codec->framerate = AVRational{fps_num, fps_den};
  e->codec->pix_fmt = AV_PIX_FMT_YUV420P;
  toyrun_video::tag_bt601(e->codec);
  e->codec->gop_size = 60;
  if (e->format->oformat->flags & AVFMT_GLOBALHEADER) {
    e->codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  if (crf >= 0) {
    const std::string value = std::to_string(crf);
    if (av_opt_set(e->codec->priv_data, "crf", value.c_str(), 0) < 0) {
      return bail("encoder '" + name + "' takes no crf");
    }
    if (name == "libvpx-vp9" || name == "libvpx") e->codec->bit_rate = 0;  // constant quality
  }
  r = avcodec_open2(e->codec, codec, nullptr);
  if (r < 0) return bail("open encoder '" + name + "': " + av_error(r));
  r = avcodec_parameters_from_context(e->stream->codecpar, e->codec);
  if (r < 0) return bail("stream parameters: " + av_error(r));
  e->stream->time_base = e->codec->time_base;
  e->stream->avg_frame_rate = e->codec->framerate;
  r = avio_open(&e->format->pb, path, AVIO_FLAG_WRITE);
  if (r < 0) return bail(std::string("cannot open for writing: ") + av_error(r));
  r = avformat_write_header(e->format, nullptr);
  if (r < 0) return bail("write header: " + av_error(r));
  e->header_written = true;
  e->sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                          SWS_BICUBIC, nullptr, nullptr, nullptr);
  e->frame = av_frame_alloc();
  e->packet = av_packet_alloc();
  if (e->sws == nullptr || e->frame == nullptr || e->packet == nullptr)
    return bail("out of memory");
  e->frame->format = AV_PIX_FMT_YUV420P;
  e->frame->width = width;
  e->frame->height = height;
  r = av_frame_get_buffer(e->frame, 0);
  if (r < 0) return bail("frame buffer: " + av_error(r));
  *out = e;
  return 0;
}

int32_t toyrun_video_write(ToyrunVideoEncoder* e, const uint8_t* rgba, char** error) {
  int r = av_frame_make_writable(e->frame);
  if (r < 0) return fail(error, "frame: " + av_error(r));
  const uint8_t* src[1] = {rgba};
  const int stride[1] = {4 * e->width};
  sws_scale(e->sws, src, stride, 0, e->height, e->frame->data, e->frame->linesize);
  e->frame->pts = e->next_pts++;
  std::string why;
  if (e->drain(e->frame, why) < 0) return fail(error, why);
  return 0;
}

int32_t toyrun_video_close(ToyrunVideoEncoder* e, char** error) {
  if (e == nullptr) return 0;
  std::string why;
  int32_t rc = 0;
  if (error != nullptr && e->header_written) {
    if (e->drain(nullptr, why) < 0) {
      rc = fail(error, why);
    } else if (int r = av_write_trailer(e->format); r < 0) {
      rc = fail(error, "write trailer: " + av_error(r));
    }
  }
  delete e;
  return rc;
}

int32_t toyrun_video_decode(const char* path, int32_t* width, int32_t* height, int32_t* frames,
                            uint8_t** rgba, char** error) {
  *rgba = nullptr;
  *frames = 0;
  AVFormatContext* fmt = nullptr;
  int r = avformat_open_input(&fmt, path, nullptr, nullptr);
  if (r < 0) return fail(error, "open: " + av_error(r));
  struct Cleanup {
    AVFormatContext** fmt;
    AVCodecContext* dec = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    ~Cleanup() {
      sws_freeContext(sws);
      av_packet_free(&packet);
      av_frame_free(&frame);
      avcodec_free_context(&dec);
      avformat_close_input(fmt);
    }
  } c{&fmt};
  if ((r = avformat_find_stream_info(fmt, nullptr)) < 0)
    return fail(error, "probe: " + av_error(r));
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (stream < 0 || codec == nullptr) return fail(error, "no video stream");
  c.dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(c.dec, fmt->streams[stream]->codecpar);
  if ((r = avcodec_open2(c.dec, codec, nullptr)) < 0) return fail(error, "decoder: " + av_error(r));
  c.frame = av_frame_alloc();
  c.packet = av_packet_alloc();
  const int w = c.dec->width, h = c.dec->height;
  std::vector<uint8_t> out;
  auto take = [&]() -> int {
    for (;;) {
      int rr = avcodec_receive_frame(c.dec, c.frame);
      if (rr == AVERROR(EAGAIN) || rr == AVERROR_EOF) return 0;
      if (rr < 0) return rr;
      c.sws = sws_getCachedContext(c.sws, w, h, static_cast<AVPixelFormat>(c.frame->format), w, h,
                                   AV_PIX_FMT_RGBA, toyrun_video::kDecodeFlags, nullptr, nullptr,
                                   nullptr);
      toyrun_video::set_decode_colour(c.sws, c.frame, c.dec->codec_id);
      const size_t at = out.size();
      out.resize(at + static_cast<size_t>(w) * h * 4);
      uint8_t* dst[1] = {out.data() + at};
      const int stride[1] = {4 * w};
      sws_scale(c.sws, c.frame->data, c.frame->linesize, 0, h, dst, stride);
      ++*frames;
    }
  };
  while (av_read_frame(fmt, c.packet) >= 0) {
    if (c.packet->stream_index == stream) {
      if ((r = avcodec_send_packet(c.dec, c.packet)) < 0) {
        av_packet_unref(c.packet);
        return fail(error, "decode: " + av_error(r));
      }
      if ((r = take()) < 0) {
        av_packet_unref(c.packet);
        return fail(error, "decode: " + av_error(r));
      }
    }
    av_packet_unref(c.packet);
  }
  avcodec_send_packet(c.dec, nullptr);
  if ((r = take()) < 0) return fail(error, "decode: " + av_error(r));
  *width = w;
  *height = h;
  *rgba = static_cast<uint8_t*>(std::malloc(out.empty() ? 1 : out.size()));
  if (*rgba == nullptr) return fail(error, "out of memory");
  std::memcpy(*rgba, out.data(), out.size());
  return 0;
}

void toyrun_video_free(void* pointer) { std::free(pointer); }

}  // extern "C"
