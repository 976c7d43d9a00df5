// An MP4 read back as a player reads it: libavformat demuxes, libavcodec decodes,
// libswscale turns each frame back into RGB with the colour space the file declares.
// (OpenImageIO's FFmpeg reader loses frames of short videos, so the tests use this.)
#pragma once

#include <doctest/doctest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace test_video {

struct Decoded {
  std::vector<std::vector<uint8_t>> frames;  // RGB
  int width = 0, height = 0;
  AVRational rate{0, 1};
  const char* pixel_format = "";
};

// The frames of the MP4 `bytes`.
inline Decoded decode(const std::vector<unsigned char>& bytes) {
  struct Reader {
    const std::vector<unsigned char>* bytes;
    int64_t at = 0;
  } reader{&bytes};
  const auto read = [](void* opaque, uint8_t* out, int size) {
    auto* r = static_cast<Reader*>(opaque);
    const int64_t n = std::min<int64_t>(size, int64_t(r->bytes->size()) - r->at);
    if (n <= 0) return AVERROR_EOF;
    std::memcpy(out, r->bytes->data() + r->at, size_t(n));
    r->at += n;
    return int(n);
  };
  const auto seek = [](void* opaque, int64_t offset, int whence) -> int64_t {
    auto* r = static_cast<Reader*>(opaque);
    if (whence == AVSEEK_SIZE) return int64_t(r->bytes->size());
    r->at = whence == SEEK_SET   ? offset
            : whence == SEEK_CUR ? r->at + offset
                                 : int64_t(r->bytes->size()) + offset;
    return r->at;
  };
  constexpr int buffer_size = 1 << 14;
  AVIOContext* io = avio_alloc_context(static_cast<unsigned char*>(av_malloc(buffer_size)),
                                       buffer_size, 0, &reader, read, nullptr, seek);
  AVFormatContext* format = avformat_alloc_context();
  format->pb = io;
  REQUIRE(avformat_open_input(&format, nullptr, nullptr, nullptr) == 0);
  REQUIRE(avformat_find_stream_info(format, nullptr) >= 0);
  REQUIRE(format->nb_streams == 1);
  const AVStream* stream = format->streams[0];
  const AVCodec* h264 = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* decoder = avcodec_alloc_context3(h264);
  avcodec_parameters_to_context(decoder, stream->codecpar);
  REQUIRE(avcodec_open2(decoder, h264, nullptr) == 0);

  Decoded decoded;
  const int W = stream->codecpar->width, H = stream->codecpar->height;
  decoded.width = W;
  decoded.height = H;
  decoded.rate = stream->avg_frame_rate;
  decoded.pixel_format = av_get_pix_fmt_name(AVPixelFormat(stream->codecpar->format));
  AVPacket* packet = av_packet_alloc();
  AVFrame* picture = av_frame_alloc();
  const auto take = [&] {
    while (avcodec_receive_frame(decoder, picture) == 0) {
      REQUIRE(picture->colorspace == AVCOL_SPC_BT709);
      REQUIRE(picture->color_range == AVCOL_RANGE_MPEG);
      SwsContext* convert =
          sws_getContext(W, H, AVPixelFormat(picture->format), W, H, AV_PIX_FMT_RGB24,
                         SWS_POINT, nullptr, nullptr, nullptr);
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(convert, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      std::vector<uint8_t> rgb(W * H * 3);
      uint8_t* planes[] = {rgb.data()};
      const int strides[] = {3 * W};
      sws_scale(convert, picture->data, picture->linesize, 0, H, planes, strides);
      sws_freeContext(convert);
      decoded.frames.push_back(std::move(rgb));
    }
  };
  while (av_read_frame(format, packet) == 0) {
    avcodec_send_packet(decoder, packet);
    av_packet_unref(packet);
    take();
  }
  avcodec_send_packet(decoder, nullptr);
  take();
  av_frame_free(&picture);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  av_freep(&io->buffer);
  avio_context_free(&io);
  return decoded;
}

}  // namespace test_video
