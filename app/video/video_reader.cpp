#include "video/video_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>

#include "vislab/util/error.h"

namespace vislab::video {

struct VideoReader::Impl {
  std::string path;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  SwsContext* sws = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  int stream = -1;
  double timeBase = 0.0, duration = 0.0;
  double shown = -1.0;   // the time of the frame in rgba (-1: none yet)
  bool pending = false;  // m.frame holds a decoded frame not yet shown, due at pendingAt
  double pendingAt = 0.0;
  bool ended = false;
  std::vector<uint8_t> rgba;
  ~Impl() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&ctx);
    avformat_close_input(&fmt);
  }
  // The next decoded frame into `frame`; false at the end of the file.
  bool decodeNext() {
    while (true) {
      if (avcodec_receive_frame(ctx, frame) >= 0) return true;
      if (ended) return false;
      if (av_read_frame(fmt, packet) < 0) {
        ended = true;
        avcodec_send_packet(ctx, nullptr);  // the decoder's last frames
        continue;
      }
      if (packet->stream_index == stream) avcodec_send_packet(ctx, packet);
      av_packet_unref(packet);
    }
  }
  void rewind() {
    av_seek_frame(fmt, stream, 0, AVSEEK_FLAG_BACKWARD);
    avcodec_flush_buffers(ctx);
    ended = false;
    shown = -1.0;
    pending = false;
  }
  void convert() {
    sws = sws_getCachedContext(sws, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), ctx->width,
                               ctx->height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    uint8_t* dst[1] = {rgba.data()};
    const int stride[1] = {4 * ctx->width};
    sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
  }
  double timeOf(const AVFrame* f) const {
    const int64_t ts = f->best_effort_timestamp != AV_NOPTS_VALUE ? f->best_effort_timestamp : f->pts;
    return ts == AV_NOPTS_VALUE ? shown + 1.0 / 30.0 : ts * timeBase;
  }
};

VideoReader::VideoReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  if (const int rc = avformat_open_input(&m.fmt, path.c_str(), nullptr, nullptr); rc < 0)
    throw Error(path, "cannot open the video");
  if (avformat_find_stream_info(m.fmt, nullptr) < 0) throw Error(path, "cannot read the video's streams");
  const AVCodec* codec = nullptr;
  m.stream = av_find_best_stream(m.fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (m.stream < 0 || !codec) throw Error(path, "has no video stream that FFmpeg decodes");
  m.ctx = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(m.ctx, m.fmt->streams[m.stream]->codecpar);
  if (avcodec_open2(m.ctx, codec, nullptr) < 0 || m.ctx->width < 1 || m.ctx->height < 1)
    throw Error(path, std::string("cannot open the ") + codec->name + " decoder");
  m.timeBase = av_q2d(m.fmt->streams[m.stream]->time_base);
  m.duration = m.fmt->duration > 0 ? static_cast<double>(m.fmt->duration) / AV_TIME_BASE : 0.0;
  m.rgba.assign(static_cast<size_t>(m.ctx->width) * m.ctx->height * 4, 0);
  frameAt(0.0);
}

VideoReader::~VideoReader() = default;

const std::vector<uint8_t>& VideoReader::frameAt(double t) {
  Impl& m = *impl_;
  if (m.duration > 0.0) t = std::fmod(std::max(t, 0.0), m.duration);
  if (t < m.shown) m.rewind();
  // Frames are decoded forward; the one decoded but not yet due waits in m.frame (pending) for a later call.
  while (true) {
    if (!m.pending) {
      if (!m.decodeNext()) break;  // the end: the last frame stays
      m.pendingAt = m.timeOf(m.frame);
      m.pending = true;
    }
    if (m.shown >= 0.0 && m.pendingAt > t) break;
    m.convert();
    m.shown = m.pendingAt;
    m.pending = false;
  }
  return m.rgba;
}

int VideoReader::width() const {
  return impl_->ctx->width;
}
int VideoReader::height() const {
  return impl_->ctx->height;
}
double VideoReader::seconds() const {
  return impl_->duration;
}

}  // namespace vislab::video
