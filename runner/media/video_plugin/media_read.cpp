// libtoyrun_video.so, reading side: a video decoded frame by frame for a channel's clock
// (toyrun_video_reader_*), and a whole audio stream resampled to mono floats
// (toyrun_audio_decode). See video_plugin_abi.h.
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "video_plugin_abi.h"
#include "yuv_colour.hpp"

namespace {

int32_t fail(char** error, const std::string& message) {
  if (error != nullptr) {
    *error = static_cast<char*>(std::malloc(message.size() + 1));
    if (*error != nullptr) std::memcpy(*error, message.c_str(), message.size() + 1);
  }
  return 1;
}

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

// A demuxer and a decoder of one stream of `type`.
struct Input {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* dec = nullptr;
  AVPacket* packet = nullptr;
  int stream = -1;
  ~Input() {
    av_packet_free(&packet);
    avcodec_free_context(&dec);
    avformat_close_input(&fmt);
  }
  // "" on success, else why not.
  std::string open(const char* path, AVMediaType type) {
    // The reason comes back in the error; FFmpeg's own log lines would only repeat it on stderr.
    av_log_set_level(AV_LOG_QUIET);
    int r = avformat_open_input(&fmt, path, nullptr, nullptr);
    if (r < 0) return "open: " + av_error(r);
    if ((r = avformat_find_stream_info(fmt, nullptr)) < 0) return "probe: " + av_error(r);
    const AVCodec* codec = nullptr;
    stream = av_find_best_stream(fmt, type, -1, -1, &codec, 0);
    if (stream < 0 || codec == nullptr) {
      return type == AVMEDIA_TYPE_VIDEO ? "no video stream" : "no audio stream";
    }
    dec = avcodec_alloc_context3(codec);
    packet = av_packet_alloc();
    if (dec == nullptr || packet == nullptr) return "out of memory";
    avcodec_parameters_to_context(dec, fmt->streams[stream]->codecpar);
    if ((r = avcodec_open2(dec, codec, nullptr)) < 0) return "decoder: " + av_error(r);
    return "";
  }
  // The next decoded frame into `frame`: 0, AVERROR_EOF at the end, or an error.
  int next(AVFrame* frame) {
    for (;;) {
      int r = avcodec_receive_frame(dec, frame);
      if (r != AVERROR(EAGAIN)) return r;
      r = av_read_frame(fmt, packet);
      if (r == AVERROR_EOF) {
        avcodec_send_packet(dec, nullptr);  // drain what the decoder holds
        continue;
      }
      if (r < 0) return r;
      if (packet->stream_index == stream) r = avcodec_send_packet(dec, packet);
      av_packet_unref(packet);
      if (r < 0 && r != AVERROR(EAGAIN) && r != AVERROR_EOF) return r;
    }
  }
};

}  // namespace

struct ToyrunVideoReader {
  Input in;
  SwsContext* sws = nullptr;
  AVFrame* current = nullptr;  // the frame last returned (or decoded first)
  AVFrame* ahead = nullptr;    // decoded past `current`, not yet shown
  bool have_current = false, have_ahead = false, eof = false;
  int64_t index = -1;  // of `current`
  bool converted = false;
  int width = 0, height = 0;
  double start = 0;  // the stream's first timestamp, in seconds
  ~ToyrunVideoReader() {
    sws_freeContext(sws);
    av_frame_free(&current);
    av_frame_free(&ahead);
  }
  double seconds(const AVFrame* f) const {
    const int64_t pts =
        f->best_effort_timestamp != AV_NOPTS_VALUE ? f->best_effort_timestamp : f->pts;
    if (pts == AV_NOPTS_VALUE) return 0;
    return pts * av_q2d(in.fmt->streams[in.stream]->time_base) - start;
  }
  int rewind() {
    const int r = av_seek_frame(in.fmt, in.stream, INT64_MIN, AVSEEK_FLAG_BACKWARD);
    if (r < 0) return r;
    avcodec_flush_buffers(in.dec);
    have_current = have_ahead = eof = false;
    index = -1;
    return 0;
  }
  // Fills `ahead` if it is empty and the stream has frames left.
  int fill_ahead() {
    if (have_ahead || eof) return 0;
    av_frame_unref(ahead);
    const int r = in.next(ahead);
    if (r == AVERROR_EOF) {
      eof = true;
      return 0;
    }
    if (r < 0) return r;
    have_ahead = true;
    return 0;
  }
  void take_ahead() {
    av_frame_unref(current);
    av_frame_move_ref(current, ahead);
    have_ahead = false;
    have_current = true;
    converted = false;
    ++index;
  }
};

namespace {
// A frame is shown from its timestamp on, less this: webm and mkv keep timestamps in whole
// milliseconds, so frame 2 of a 30 fps video is at 67 ms, after 2 / 30 s.
constexpr double kTimestampSlack = 1e-3;
}  // namespace

extern "C" {

int32_t toyrun_video_reader_open(const char* path, int32_t* width, int32_t* height, double* fps,
                                 double* duration, ToyrunVideoReader** out, char** error) {
  *out = nullptr;
  auto* v = new ToyrunVideoReader;
  if (std::string why = v->in.open(path, AVMEDIA_TYPE_VIDEO); !why.empty()) {
    delete v;
    return fail(error, why);
  }
  v->current = av_frame_alloc();
  v->ahead = av_frame_alloc();
  const AVStream* s = v->in.fmt->streams[v->in.stream];
  v->width = v->in.dec->width;
  v->height = v->in.dec->height;
  if (v->current == nullptr || v->ahead == nullptr || v->width <= 0 || v->height <= 0) {
    delete v;
    return fail(error, "no frame size in the video stream");
  }
  if (s->start_time != AV_NOPTS_VALUE) v->start = s->start_time * av_q2d(s->time_base);
  const AVRational rate = s->avg_frame_rate.num > 0 ? s->avg_frame_rate : s->r_frame_rate;
  *fps = rate.num > 0 && rate.den > 0 ? av_q2d(rate) : 0;
  double d = 0;
  if (v->in.fmt->duration > 0) d = static_cast<double>(v->in.fmt->duration) / AV_TIME_BASE;
  if (d <= 0 && s->duration > 0) d = s->duration * av_q2d(s->time_base);
  *duration = d;
  *width = v->width;
  *height = v->height;
  *out = v;
  return 0;
}

int32_t toyrun_video_reader_frame(ToyrunVideoReader* v, double time, uint8_t* rgba, int64_t* index,
                                  char** error) {
  int r = 0;
  if (v->have_current && time + kTimestampSlack < v->seconds(v->current) && v->index > 0) {
    r = v->rewind();
  }
  if (r < 0) return fail(error, "seek: " + av_error(r));
  for (;;) {
    if ((r = v->fill_ahead()) < 0) return fail(error, "decode: " + av_error(r));
    if (!v->have_ahead) break;
    if (v->have_current && v->seconds(v->ahead) > time + kTimestampSlack) break;
    v->take_ahead();
  }
  if (!v->have_current) return fail(error, "the video has no frame");
  if (!v->converted || *index != v->index) {
    const AVFrame* f = v->current;
    v->sws = sws_getCachedContext(
        v->sws, f->width, f->height, static_cast<AVPixelFormat>(f->format), v->width, v->height,
        AV_PIX_FMT_RGBA, toyrun_video::kDecodeFlags, nullptr, nullptr, nullptr);
    if (v->sws == nullptr) return fail(error, "no conversion to RGBA");
    toyrun_video::set_decode_colour(v->sws, f, v->in.dec->codec_id);
    uint8_t* dst[1] = {rgba};
    const int stride[1] = {4 * v->width};
    sws_scale(v->sws, f->data, f->linesize, 0, f->height, dst, stride);
    v->converted = true;
  }
  *index = v->index;
  return 0;
}

void toyrun_video_reader_close(ToyrunVideoReader* reader) { delete reader; }

int32_t toyrun_audio_decode(const char* path, int32_t rate, float** samples, int64_t* count,
                            char** error) {
  *samples = nullptr;
  *count = 0;
  Input in;
  if (std::string why = in.open(path, AVMEDIA_TYPE_AUDIO); !why.empty()) return fail(error, why);
  const int channels = in.dec->ch_layout.nb_channels > 0 ? in.dec->ch_layout.nb_channels : 1;
  // Resampled with every channel kept, then mixed to mono here: Web Audio's analyser down-mixes
  // by the "speakers" rules, which for any layout up to stereo is the mean of the channels.
  SwrContext* swr = nullptr;
  AVChannelLayout layout;
  av_channel_layout_default(&layout, channels);
  int r = swr_alloc_set_opts2(&swr, &layout, AV_SAMPLE_FMT_FLT, rate,
                              in.dec->ch_layout.nb_channels > 0 ? &in.dec->ch_layout : &layout,
                              in.dec->sample_fmt, in.dec->sample_rate, 0, nullptr);
  if (r < 0 || swr == nullptr || (r = swr_init(swr)) < 0) {
    swr_free(&swr);
    return fail(error, "resampler: " + av_error(r));
  }
  AVFrame* frame = av_frame_alloc();
  std::vector<float> mono, buffer;
  auto convert = [&](const uint8_t** data, int n) -> int {
    const int room = swr_get_out_samples(swr, n);
    if (room <= 0) return 0;
    buffer.resize(static_cast<size_t>(room) * channels);
    uint8_t* out[1] = {reinterpret_cast<uint8_t*>(buffer.data())};
    const int got = swr_convert(swr, out, room, data, n);
    if (got < 0) return got;
    for (int i = 0; i < got; ++i) {
      float sum = 0;
      for (int c = 0; c < channels; ++c) sum += buffer[static_cast<size_t>(i) * channels + c];
      mono.push_back(sum / static_cast<float>(channels));
    }
    return 0;
  };
  std::string why;
  for (;;) {
    r = in.next(frame);
    if (r == AVERROR_EOF) break;
    if (r < 0 ||
        (r = convert(const_cast<const uint8_t**>(frame->extended_data), frame->nb_samples)) < 0) {
      why = "decode: " + av_error(r);
      break;
    }
  }
  if (why.empty() && (r = convert(nullptr, 0)) < 0) why = "resample: " + av_error(r);
  av_frame_free(&frame);
  swr_free(&swr);
  if (!why.empty()) return fail(error, why);
  *samples = static_cast<float*>(std::malloc(mono.empty() ? 1 : mono.size() * sizeof(float)));
  if (*samples == nullptr) return fail(error, "out of memory");
  if (!mono.empty()) std::memcpy(*samples, mono.data(), mono.size() * sizeof(float));
  *count = static_cast<int64_t>(mono.size());
  return 0;
}

}  // extern "C"
