#include "video/sound_file.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
}

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "video/av_error.h"
#include "vislab/io/npy.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::video {

namespace {
// Sample i of channel c of a decoded frame as a float in [-1, 1], for every sample format libavcodec gives.
float sampleOf(const AVFrame* f, int c, int i, int channels) {
  const auto fmt = static_cast<AVSampleFormat>(f->format);
  const bool planar = av_sample_fmt_is_planar(fmt);
  const int at = planar ? i : i * channels + c;
  const uint8_t* d = f->extended_data[planar ? c : 0];
  switch (av_get_packed_sample_fmt(fmt)) {
    case AV_SAMPLE_FMT_U8:
      return (d[at] - 128) / 128.0f;
    case AV_SAMPLE_FMT_S16:
      return reinterpret_cast<const int16_t*>(d)[at] / 32768.0f;
    case AV_SAMPLE_FMT_S32:
      return static_cast<float>(reinterpret_cast<const int32_t*>(d)[at] / 2147483648.0);
    case AV_SAMPLE_FMT_S64:
      return static_cast<float>(reinterpret_cast<const int64_t*>(d)[at] / 9.223372036854775808e18);
    case AV_SAMPLE_FMT_FLT:
      return reinterpret_cast<const float*>(d)[at];
    case AV_SAMPLE_FMT_DBL:
      return static_cast<float>(reinterpret_cast<const double*>(d)[at]);
    default:
      return 0.0f;
  }
}

struct Decoding {
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  ~Decoding() {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&ctx);
    avformat_close_input(&fmt);
  }
};

// Every frame the decoder has ready, appended to s (channels averaged).
void drain(Decoding& d, audio::Sound& s) {
  while (avcodec_receive_frame(d.ctx, d.frame) >= 0) {
    const int channels = std::max(d.frame->ch_layout.nb_channels, 1);
    for (int i = 0; i < d.frame->nb_samples; ++i) {
      float sum = 0.0f;
      for (int c = 0; c < channels; ++c) sum += sampleOf(d.frame, c, i, channels);
      s.samples.push_back(sum / channels);
    }
    av_frame_unref(d.frame);
  }
}
}  // namespace

audio::Sound readSound(const std::string& path) {
  if (io::detail::extensionOf(path) == ".wav") {
    try {
      return audio::readWav(path);
    } catch (const Error&) {  // a compressed WAV (ADPCM, mu-law ...): FFmpeg's decoders below
    }
  }
  Decoding d;
  if (const int rc = avformat_open_input(&d.fmt, path.c_str(), nullptr, nullptr); rc < 0)
    throw Error(path, "cannot open the sound: " + averror(rc));
  if (const int rc = avformat_find_stream_info(d.fmt, nullptr); rc < 0)
    throw Error(path, "cannot read the sound's streams: " + averror(rc));
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(d.fmt, AVMEDIA_TYPE_AUDIO, -1, -1, &codec, 0);
  if (stream < 0 || !codec) throw Error(path, "has no audio stream that FFmpeg decodes");
  d.ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(d.ctx, d.fmt->streams[stream]->codecpar);
  if (const int rc = avcodec_open2(d.ctx, codec, nullptr); rc < 0)
    throw Error(path, std::string("cannot open the ") + codec->name + " decoder: " + averror(rc));
  audio::Sound s;
  s.rate = d.ctx->sample_rate;
  while (av_read_frame(d.fmt, d.packet) >= 0) {
    if (d.packet->stream_index == stream && avcodec_send_packet(d.ctx, d.packet) >= 0) drain(d, s);
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.ctx, nullptr);  // flush
  drain(d, s);
  if (s.samples.empty() || s.rate <= 0) throw Error(path, "decodes to no samples");
  return s;
}

namespace {
// Sends one frame (or the flush, frame = null) and writes the packets it gives.
void encodeFrame(AVCodecContext* ctx, AVFrame* frame, AVFormatContext* fmt, AVStream* st, AVPacket* p,
                 const std::string& path) {
  if (const int rc = avcodec_send_frame(ctx, frame); rc < 0) throw Error(path, "cannot encode: " + averror(rc));
  while (avcodec_receive_packet(ctx, p) >= 0) {
    av_packet_rescale_ts(p, ctx->time_base, st->time_base);
    p->stream_index = st->index;
    av_interleaved_write_frame(fmt, p);
  }
}

// The first sample format of the encoder (FLAC: s16, Vorbis: fltp, MP3: s16p / fltp ...).
void fillFrame(AVFrame* f, const audio::Sound& s, size_t from) {
  for (int i = 0; i < f->nb_samples; ++i) {
    const float v = from + i < s.samples.size() ? std::clamp(s.samples[from + i], -1.0f, 1.0f) : 0.0f;
    switch (av_get_packed_sample_fmt(static_cast<AVSampleFormat>(f->format))) {
      case AV_SAMPLE_FMT_S16:
        reinterpret_cast<int16_t*>(f->data[0])[i] = static_cast<int16_t>(v * 32767.0f);
        break;
      case AV_SAMPLE_FMT_S32:
        reinterpret_cast<int32_t*>(f->data[0])[i] = static_cast<int32_t>(v * 2147483647.0);
        break;
      default:
        reinterpret_cast<float*>(f->data[0])[i] = v;
        break;
    }
  }
}
}  // namespace

void writeSound(const audio::Sound& s, const std::string& path) {
  const std::string ext = io::detail::extensionOf(path);
  if (ext == ".wav") {
    const auto bytes = audio::encodeWav16(s, 1);
    io::writeFileAtomic(path, bytes.data(), bytes.size());
    return;
  }
  const AVCodec* codec = ext == ".flac"  ? avcodec_find_encoder(AV_CODEC_ID_FLAC)
                         : ext == ".ogg" ? avcodec_find_encoder_by_name("libvorbis")
                         : ext == ".mp3" ? avcodec_find_encoder(AV_CODEC_ID_MP3)
                                         : nullptr;
  if (!codec) throw Error(path, "no encoder for " + ext + " here (.flac, .ogg, .mp3, .wav)");
  AVFormatContext* fmt = nullptr;
  if (avformat_alloc_output_context2(&fmt, nullptr, nullptr, path.c_str()) < 0 || !fmt)
    throw Error(path, "no container for " + ext);
  std::unique_ptr<AVFormatContext, void (*)(AVFormatContext*)> fmtOwner(fmt, [](AVFormatContext* f) {
    if (f->pb) avio_closep(&f->pb);
    avformat_free_context(f);
  });
  AVCodecContext* ctx = avcodec_alloc_context3(codec);
  std::unique_ptr<AVCodecContext, void (*)(AVCodecContext*)> ctxOwner(
      ctx, [](AVCodecContext* c) { avcodec_free_context(&c); });
  ctx->sample_rate = s.rate;
  ctx->sample_fmt = codec->sample_fmts ? codec->sample_fmts[0] : AV_SAMPLE_FMT_S16;
  ctx->bit_rate = 128000;
  av_channel_layout_default(&ctx->ch_layout, 1);
  ctx->time_base = {1, s.rate};
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (const int rc = avcodec_open2(ctx, codec, nullptr); rc < 0)
    throw Error(path, std::string("cannot open the ") + codec->name + " encoder: " + averror(rc));
  AVStream* st = avformat_new_stream(fmt, nullptr);
  avcodec_parameters_from_context(st->codecpar, ctx);
  st->time_base = ctx->time_base;
  const std::string part = path + ".part";  // renamed into place when whole, as every file the lab writes
  if (const int rc = avio_open(&fmt->pb, part.c_str(), AVIO_FLAG_WRITE); rc < 0)
    throw Error(path, "cannot write: " + averror(rc));
  if (const int rc = avformat_write_header(fmt, nullptr); rc < 0) throw Error(path, "cannot write: " + averror(rc));
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  const int chunk = ctx->frame_size > 0 ? ctx->frame_size : 1024;
  for (size_t from = 0; from < s.samples.size(); from += chunk) {
    frame->nb_samples = chunk, frame->format = ctx->sample_fmt, frame->sample_rate = s.rate;
    av_channel_layout_copy(&frame->ch_layout, &ctx->ch_layout);
    av_frame_get_buffer(frame, 0);
    fillFrame(frame, s, from);
    frame->pts = static_cast<int64_t>(from);
    encodeFrame(ctx, frame, fmt, st, packet, path);
    av_frame_unref(frame);
  }
  encodeFrame(ctx, nullptr, fmt, st, packet, path);
  av_write_trailer(fmt);
  av_frame_free(&frame);
  av_packet_free(&packet);
  avio_closep(&fmt->pb);
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) throw Error(path, "cannot rename " + part + " into place: " + ec.message());
}

}  // namespace vislab::video
