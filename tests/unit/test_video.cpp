// The MP4 video: decoded by FFmpeg as a player would, every frame stays within 24 levels
// of the frame given, at the frame rate given, and the bytes are the same every time.
#include "video.hpp"

#include "../support/frames.hpp"

#include <doctest/doctest.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <OpenImageIO/filesystem.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

using test_frames::frame, test_frames::share_off, test_frames::W, test_frames::H;

std::vector<unsigned char> encode(const std::vector<int>& steps, double fps) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput sink(bytes);
  hg::VideoWriter video(sink, W, H, fps);
  for (int k : steps) video.add(frame(k));
  video.close();
  return bytes;
}

struct Decoded {
  std::vector<std::vector<uint8_t>> frames;  // RGB
  AVRational rate{0, 1};
  const char* pixel_format = "";
};

// Reads the MP4 back from memory: libavformat demuxes, libavcodec decodes, libswscale
// turns each frame back into RGB with the colour space the file declares.
Decoded decode(const std::vector<unsigned char>& bytes) {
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

}  // namespace

TEST_CASE("video: every frame a player decodes is within 24 levels of the frame given") {
  const std::vector<int> steps = {0, 1, 2, 3, 5, 8, 8, 13, 21, 34};
  const Decoded decoded = decode(encode(steps, 30));
  REQUIRE(decoded.frames.size() == steps.size());
  CHECK(std::string(decoded.pixel_format) == "yuv444p");  // colour at full resolution
  for (size_t k = 0; k < steps.size(); ++k) {
    INFO("frame " << k);
    CHECK(share_off(decoded.frames[k], frame(steps[k])) <= 0.0005);  // 99.95% within 24
  }
}

TEST_CASE("video: the frame rate is the one given, also where it is not whole") {
  CHECK(av_q2d(decode(encode({0, 1, 2}, 30)).rate) == doctest::Approx(30));
  CHECK(av_q2d(decode(encode({0, 1, 2}, 12.5)).rate) == doctest::Approx(12.5));
}

TEST_CASE("video: the same frames give the same bytes") {
  CHECK(encode({0, 4, 9}, 30) == encode({0, 4, 9}, 30));
}
