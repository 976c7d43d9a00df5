// video.cpp: an MP4 (H.264 4:4:4) through FFmpeg's libraries.
#include "io/video.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace hg {

namespace {

// x264's threads: fixed, because its output depends on their number.
constexpr int encoder_threads = 2;

[[noreturn]] void video_failed(const char* step, int error) {
  char what[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(error, what, sizeof what);
  throw std::runtime_error(std::string("MP4 ") + step + ": " + what);
}

void check(const char* step, int result) {
  if (result < 0) video_failed(step, result);
}

// libavformat writes through these into the sink.
int write_packet(void* sink, uint8_t* data, int size) {
  auto& file = *static_cast<Sink*>(sink);
  return file.write(data, size_t(size)) == size_t(size) ? size : AVERROR(EIO);
}

int64_t seek(void* sink, int64_t offset, int whence) {
  auto& file = *static_cast<Sink*>(sink);
  if (whence == AVSEEK_SIZE) return int64_t(file.size());
  const int64_t to = whence == SEEK_SET   ? offset
                     : whence == SEEK_CUR ? file.tell() + offset
                                          : int64_t(file.size()) + offset;
  return file.seek(to) ? to : AVERROR(EIO);
}

}  // namespace

struct VideoWriter::Codec {
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* convert = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  ~Codec() {
    sws_freeContext(convert);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&encoder);
    if (io) av_freep(&io->buffer);
    avio_context_free(&io);
    avformat_free_context(format);
  }

  // Sends `input` (nullptr: the end) and writes every packet the encoder has ready.
  void encode(AVFrame* input) {
    check("encode", avcodec_send_frame(encoder, input));
    for (;;) {
      const int got = avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check("encode", got);
      packet->duration = 1;  // one frame: the last one too is shown for 1 / fps
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check("write", av_interleaved_write_frame(format, packet));
    }
  }
};

VideoWriter::VideoWriter(Sink& sink, int width, int height, double fps)
    : codec_(std::make_unique<Codec>()), width_(width), height_(height) {
  Codec& c = *codec_;
  if (!c.frame || !c.packet) throw std::bad_alloc();
  av_log_set_level(AV_LOG_QUIET);  // x264's statistics are not for the user; errors throw
  check("container", avformat_alloc_output_context2(&c.format, nullptr, "mp4", nullptr));
  c.format->flags |= AVFMT_FLAG_BITEXACT;
  constexpr int buffer_size = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(buffer_size));
  c.io = avio_alloc_context(buffer, buffer_size, 1, &sink, nullptr, write_packet, seek);
  if (!c.io) {
    av_free(buffer);
    throw std::bad_alloc();
  }
  c.format->pb = c.io;

  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) throw std::runtime_error("MP4: this FFmpeg has no libx264 encoder");
  c.encoder = avcodec_alloc_context3(h264);
  if (!c.encoder) throw std::bad_alloc();
  AVCodecContext& e = *c.encoder;
  e.width = width;
  e.height = height;
  e.framerate = av_d2q(fps, 100000);
  e.time_base = av_inv_q(e.framerate);                  // one tick per frame
  e.gop_size = std::max(1, int(std::lround(2 * fps)));  // a key frame every 2 s, to seek
  e.pix_fmt = AV_PIX_FMT_YUV444P;
  e.color_range = AVCOL_RANGE_MPEG;
  e.colorspace = AVCOL_SPC_BT709;
  e.color_primaries = AVCOL_PRI_BT709;
  e.color_trc = AVCOL_TRC_IEC61966_2_1;  // the frames are sRGB
  e.thread_count = encoder_threads;
  e.flags |= AV_CODEC_FLAG_BITEXACT;
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) e.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(e.priv_data, "preset", "veryfast", 0);
  av_opt_set_double(e.priv_data, "crf", crf, 0);
  check("encoder", avcodec_open2(c.encoder, h264, nullptr));

  c.stream = avformat_new_stream(c.format, nullptr);
  if (!c.stream) throw std::bad_alloc();
  c.stream->time_base = e.time_base;
  check("stream", avcodec_parameters_from_context(c.stream->codecpar, c.encoder));
  check("header", avformat_write_header(c.format, nullptr));

  c.frame->format = e.pix_fmt;
  c.frame->width = width;
  c.frame->height = height;
  check("frame", av_frame_get_buffer(c.frame, 0));
  for (AVBufferRef* plane : c.frame->buf)  // its padding too: nothing the encoder reads is
    if (plane) std::memset(plane->data, 0, plane->size);  // left to chance on our side
  // Full-range RGB in, BT.709 limited-range Y′CbCr out, each pixel on its own (4:4:4).
  c.convert =
      sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, e.pix_fmt,
                     SWS_POINT | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  if (!c.convert) throw std::runtime_error("MP4: libswscale cannot convert RGB to 4:4:4");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  sws_setColorspaceDetails(c.convert, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::add(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::logic_error("MP4: a frame of another size");
  Codec& c = *codec_;
  check("frame", av_frame_make_writable(c.frame));
  const uint8_t* planes[] = {frame.pixels.data()};
  const int strides[] = {3 * width_};
  sws_scale(c.convert, planes, strides, 0, height_, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_++;
  c.encode(c.frame);
}

void VideoWriter::close() {
  Codec& c = *codec_;
  c.encode(nullptr);
  check("trailer", av_write_trailer(c.format));
  avio_flush(c.io);
  if (c.io->error < 0) video_failed("write", c.io->error);
}

}  // namespace hg
