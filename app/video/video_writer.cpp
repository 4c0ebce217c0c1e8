#include "video/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

#include "video/av_error.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"

namespace vislab::video {

struct VideoWriter::Impl {
  std::string path, part;
  int width = 0, height = 0, count = 0, encoded = 0;  // even sizes; frames queued, frames encoded
  int srcWidth = 0, srcHeight = 0;                    // of the pixels addFrame is given
  AVFormatContext* fmt = nullptr;
  AVCodecContext* ctx = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  bool finished = false;
  // The encoder runs on its own thread: addFrame queues a copy (at most kQueue frames, then it waits, so every
  // frame is kept) and the lab's frame goes on while the previous ones are converted and encoded.
  static constexpr size_t kQueue = 3;
  struct Queued {
    std::vector<uint8_t> pixels;
    bool bottomUp, bgra;
    std::vector<float> audio;  // the sound during the frame
  };
  // The sound track: its encoder and stream, the samples waiting for a whole codec frame, and those sent.
  int audioRate = 0;
  AVCodecContext* actx = nullptr;
  AVStream* astream = nullptr;
  AVFrame* aframe = nullptr;
  std::vector<float> pending;
  int64_t audioSent = 0;
  void openAudio(bool mp4);
  void pushAudio(const std::vector<float>& samples, bool flush);
  std::deque<Queued> queue;
  std::vector<std::vector<uint8_t>> spare;  // pixel buffers of encoded frames, for buffer()
  std::mutex lock;
  std::condition_variable changed;
  bool closing = false;
  std::string failure;  // the worker's error, rethrown on the lab's thread
  std::thread worker;

  SwsContext* swsBgra = nullptr;
  void convertAndEncode(const Queued& q);
  void work() {
    for (;;) {
      std::unique_lock<std::mutex> l(lock);
      changed.wait(l, [&] { return !queue.empty() || closing; });
      if (queue.empty()) return;
      auto item = std::move(queue.front());
      queue.pop_front();
      changed.notify_all();
      l.unlock();
      try {
        if (failure.empty()) convertAndEncode(item);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> g(lock);
        failure = e.what();
      }
      std::lock_guard<std::mutex> g(lock);
      if (spare.size() < kQueue) spare.push_back(std::move(item.pixels));
    }
  }
  void stopWorker() {
    {
      std::lock_guard<std::mutex> g(lock);
      closing = true;
    }
    changed.notify_all();
    if (worker.joinable()) worker.join();
  }

  void check(int rc, const char* what) const {
    if (rc < 0) throw Error(path, std::string(what) + ": " + averror(rc));
  }
  // Sends a frame (null: flush) to the encoder c of stream st and writes every packet it gives back.
  void encode(AVFrame* f, AVCodecContext* c = nullptr, AVStream* st = nullptr) {
    if (!c) c = ctx, st = stream;
    check(avcodec_send_frame(c, f), "cannot encode a frame");
    for (;;) {
      const int rc = avcodec_receive_packet(c, packet);
      if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
      check(rc, "cannot encode a frame");
      if (packet->duration == 0 && c == ctx) packet->duration = 1;  // the file's duration counts the last frame
      av_packet_rescale_ts(packet, c->time_base, st->time_base);
      packet->stream_index = st->index;
      check(av_interleaved_write_frame(fmt, packet), "cannot write a frame");
    }
  }
  void open(int fps);
  void release() {
    sws_freeContext(sws);
    sws_freeContext(swsBgra);
    sws = swsBgra = nullptr;
    av_frame_free(&frame);
    av_frame_free(&aframe);
    av_packet_free(&packet);
    avcodec_free_context(&ctx);
    avcodec_free_context(&actx);
    if (fmt && fmt->pb) avio_closep(&fmt->pb);
    avformat_free_context(fmt);
    fmt = nullptr;
  }
};

void VideoWriter::Impl::open(int fps) {
  const std::string ext = io::detail::extensionOf(path);
  if (ext != ".mp4" && ext != ".webm")
    throw Error(path, "record to .mp4 (H.264) or .webm (VP9), or to a folder of PNGs");
  check(avformat_alloc_output_context2(&fmt, nullptr, ext == ".mp4" ? "mp4" : "webm", part.c_str()),
        "cannot make the container");
  const AVCodec* codec = avcodec_find_encoder(ext == ".mp4" ? AV_CODEC_ID_H264 : AV_CODEC_ID_VP9);
  if (!codec) throw Error(path, std::string("this FFmpeg has no ") + (ext == ".mp4" ? "H.264" : "VP9") + " encoder");
  stream = avformat_new_stream(fmt, nullptr);
  ctx = avcodec_alloc_context3(codec);
  if (!stream || !ctx) throw Error(path, "out of memory");
  ctx->width = width;
  ctx->height = height;
  ctx->time_base = {1, fps};
  ctx->framerate = {fps, 1};
  ctx->pix_fmt = AV_PIX_FMT_YUV420P;
  ctx->gop_size = 2 * fps;
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (ext == ".mp4") {  // ultrafast: the lab keeps its frame rate on two cores; crf 18 keeps figures clean
    av_opt_set(ctx->priv_data, "preset", "ultrafast", 0);
    // zerolatency: no lookahead and no B-frames, so each frame is encoded as it comes (about 1 ms less a frame
    // beside the lab on two cores; the file is somewhat larger).
    av_opt_set(ctx->priv_data, "tune", "zerolatency", 0);
    av_opt_set(ctx->priv_data, "crf", "18", 0);
  } else {
    av_opt_set(ctx->priv_data, "deadline", "realtime", 0);
    av_opt_set(ctx->priv_data, "cpu-used", "8", 0);
    av_opt_set(ctx->priv_data, "crf", "24", 0);
    ctx->bit_rate = 0;
  }
  check(avcodec_open2(ctx, codec, nullptr), "cannot open the encoder");
  check(avcodec_parameters_from_context(stream->codecpar, ctx), "cannot set the stream");
  stream->time_base = ctx->time_base;
  if (audioRate > 0) openAudio(ext == ".mp4");
  check(avio_open(&fmt->pb, part.c_str(), AVIO_FLAG_WRITE), "cannot write the file");
  check(avformat_write_header(fmt, nullptr), "cannot write the header");
  sws = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                       nullptr, nullptr);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (!sws || !frame || !packet) throw Error(path, "out of memory");
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = width;
  frame->height = height;
  check(av_frame_get_buffer(frame, 0), "cannot allocate a frame");
}

// AAC in MP4 and Vorbis in WebM (both take any common rate; Opus would need 48 kHz), mono float planes.
void VideoWriter::Impl::openAudio(bool mp4) {
  const AVCodec* codec = mp4 ? avcodec_find_encoder(AV_CODEC_ID_AAC) : avcodec_find_encoder_by_name("libvorbis");
  if (!codec) throw Error(path, std::string("this FFmpeg has no ") + (mp4 ? "AAC" : "Vorbis") + " encoder");
  astream = avformat_new_stream(fmt, nullptr);
  actx = avcodec_alloc_context3(codec);
  if (!astream || !actx) throw Error(path, "out of memory");
  actx->sample_rate = audioRate;
  actx->sample_fmt = AV_SAMPLE_FMT_FLTP;
  actx->bit_rate = 128000;
  actx->time_base = {1, audioRate};
  av_channel_layout_default(&actx->ch_layout, 1);
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) actx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check(avcodec_open2(actx, codec, nullptr), "cannot open the sound encoder");
  check(avcodec_parameters_from_context(astream->codecpar, actx), "cannot set the sound stream");
  astream->time_base = actx->time_base;
  aframe = av_frame_alloc();
  if (!aframe) throw Error(path, "out of memory");
  aframe->format = AV_SAMPLE_FMT_FLTP;
  aframe->sample_rate = audioRate;
  aframe->nb_samples = actx->frame_size > 0 ? actx->frame_size : 1024;
  check(av_channel_layout_copy(&aframe->ch_layout, &actx->ch_layout), "cannot set the sound layout");
  check(av_frame_get_buffer(aframe, 0), "cannot allocate a sound frame");
}

// Whole codec frames of the samples so far (with flush: the rest too, padded with silence, then the encoder's tail).
void VideoWriter::Impl::pushAudio(const std::vector<float>& samples, bool flush) {
  if (!actx) return;
  pending.insert(pending.end(), samples.begin(), samples.end());
  const size_t n = static_cast<size_t>(aframe->nb_samples);
  size_t used = 0;
  while (pending.size() - used >= n || (flush && used < pending.size())) {
    check(av_frame_make_writable(aframe), "cannot reuse a sound frame");
    auto* d = reinterpret_cast<float*>(aframe->data[0]);
    const size_t take = std::min(n, pending.size() - used);
    std::copy_n(pending.begin() + static_cast<std::ptrdiff_t>(used), take, d);
    std::fill(d + take, d + n, 0.0f);
    aframe->pts = audioSent;
    audioSent += static_cast<int64_t>(n);
    encode(aframe, actx, astream);
    used += take;
  }
  pending.erase(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(used));
  if (flush) encode(nullptr, actx, astream);
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps, int audioRate)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.audioRate = std::clamp(audioRate, 0, 384000);
  m.part = path + ".part";
  m.srcWidth = width;
  m.srcHeight = height;
  m.width = width & ~1;
  m.height = height & ~1;
  if (m.width < 2 || m.height < 2 || fps < 1 || fps > 1000) throw Error(path, "video size or rate out of range");
  av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not the lab's output
  try {
    m.open(fps);
    m.worker = std::thread([&m] { m.work(); });
  } catch (...) {
    m.release();
    std::remove(m.part.c_str());
    throw;
  }
}

VideoWriter::~VideoWriter() {
  try {
    finish();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
}

void VideoWriter::addFrame(const uint8_t* rgba, bool bottomUp, bool bgra, std::vector<float> audio) {
  std::vector<uint8_t> px = buffer();
  std::copy_n(rgba, px.size(), px.data());
  addFrame(std::move(px), bottomUp, bgra, std::move(audio));
}

std::vector<uint8_t> VideoWriter::buffer() {
  Impl& m = *impl_;
  const size_t size = static_cast<size_t>(m.srcWidth) * m.srcHeight * 4;
  std::lock_guard<std::mutex> g(m.lock);
  if (m.spare.empty()) return std::vector<uint8_t>(size);
  std::vector<uint8_t> b = std::move(m.spare.back());
  m.spare.pop_back();
  b.resize(size);
  return b;
}

void VideoWriter::addFrame(std::vector<uint8_t>&& pixels, bool bottomUp, bool bgra, std::vector<float> audio) {
  Impl& m = *impl_;
  if (pixels.size() != static_cast<size_t>(m.srcWidth) * m.srcHeight * 4)
    throw Error(m.path, "a frame of another size");
  std::unique_lock<std::mutex> l(m.lock);
  if (!m.failure.empty()) throw Error(m.path, m.failure);
  m.changed.wait(l, [&] { return m.queue.size() < Impl::kQueue; });
  m.queue.push_back({std::move(pixels), bottomUp, bgra, std::move(audio)});
  ++m.count;
  m.changed.notify_all();
}

void VideoWriter::Impl::convertAndEncode(const Queued& q) {
  Impl& m = *this;
  const uint8_t* rgba = q.pixels.data();
  const bool bottomUp = q.bottomUp;
  if (q.bgra && !m.swsBgra)
    m.swsBgra = sws_getContext(m.width, m.height, AV_PIX_FMT_BGRA, m.width, m.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                               nullptr, nullptr, nullptr);
  m.check(av_frame_make_writable(m.frame), "cannot reuse a frame");
  // The rows are those of the size asked for (before it was made even): the top m.height of them.
  const int stride = 4 * m.srcWidth;
  const uint8_t* src[1] = {bottomUp ? rgba + static_cast<size_t>(m.srcHeight - 1) * stride : rgba};
  const int strides[1] = {bottomUp ? -stride : stride};
  sws_scale(q.bgra ? m.swsBgra : m.sws, src, strides, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.encoded++;
  m.encode(m.frame);
  m.pushAudio(q.audio, false);
}

void VideoWriter::finish() {
  Impl& m = *impl_;
  if (m.finished || !m.fmt) return;
  m.finished = true;
  m.stopWorker();
  if (!m.failure.empty()) {
    m.release();
    throw Error(m.path, m.failure);
  }
  m.encode(nullptr);
  m.pushAudio({}, true);
  m.check(av_write_trailer(m.fmt), "cannot finish the file");
  m.release();
  std::error_code ec;
  std::filesystem::rename(m.part, m.path, ec);
  if (ec) throw Error(m.path, "cannot rename " + m.part + " into place: " + ec.message());
}

int VideoWriter::frames() const {
  return impl_->count;
}

int VideoWriter::width() const {
  return impl_->width;
}

int VideoWriter::height() const {
  return impl_->height;
}

VideoInfo probeVideo(const std::string& path) {
  AVFormatContext* fmt = nullptr;
  if (const int rc = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr); rc < 0)
    throw Error(path, "cannot open the video: " + averror(rc));
  VideoInfo info;
  if (avformat_find_stream_info(fmt, nullptr) >= 0) {
    const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (s >= 0) {
      const AVStream* st = fmt->streams[s];
      info.width = st->codecpar->width;
      info.height = st->codecpar->height;
      info.codec = avcodec_get_name(st->codecpar->codec_id);
      info.seconds = fmt->duration > 0 ? static_cast<double>(fmt->duration) / AV_TIME_BASE : 0.0;
      const int a = av_find_best_stream(fmt, AVMEDIA_TYPE_AUDIO, -1, -1, nullptr, 0);
      if (a >= 0) {
        info.audioCodec = avcodec_get_name(fmt->streams[a]->codecpar->codec_id);
        info.audioRate = fmt->streams[a]->codecpar->sample_rate;
      }
      int64_t audioEnd = 0;
      AVPacket* p = av_packet_alloc();
      while (av_read_frame(fmt, p) >= 0) {
        if (p->stream_index == s) ++info.frames;
        if (p->stream_index == a && p->pts != AV_NOPTS_VALUE) audioEnd = std::max(audioEnd, p->pts + p->duration);
        av_packet_unref(p);
      }
      if (a >= 0) info.audioSeconds = static_cast<double>(audioEnd) * av_q2d(fmt->streams[a]->time_base);
      av_packet_free(&p);
    }
  }
  avformat_close_input(&fmt);
  return info;
}

}  // namespace vislab::video
