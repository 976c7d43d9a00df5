// video.hpp: an MP4 video (H.264) written a frame at a time, for the projector and the
// gallery.
//
// FFmpeg's libraries do the work: libswscale turns each RGB frame into Y′CbCr 4:4:4
// (BT.709, limited range), libavcodec's libx264 encodes it (preset "veryfast", constant
// quality crf 14), libavformat puts it in an MP4. 4:4:4 keeps the colour of a two-pixel
// axis line that 4:2:0 would halve: at 4:2:0, 0.19% of a lesson frame's pixels end more
// than 24 levels off; at 4:4:4 crf 14, 0.03% (docs/performance.md). Chromium and
// FFmpeg-based players play it; a hardware or system decoder may take only 4:2:0.
//
// What is promised run to run: the same frame count, rate and pixel format, and every
// frame within 24 levels of the frame given on 99.95% of its pixels (unit tests). The
// bytes are the same almost always: x264 runs on a fixed number of threads, both
// libraries are asked for bit-exact output (no version or time stamps), and the frames'
// buffers are zeroed. Under heavy load the first frame's quantiser was seen to differ in
// about 1 of 10 runs of the unit tests (on one thread as on two; never in 20 runs with
// glibc's MALLOC_PERTURB_ set, so memory the encoder reads unwritten is the likely
// cause): the pictures stay within the bound, the bytes do not always repeat.
#pragma once

#include "io/encoders.hpp"

#include <memory>

namespace hg {

class VideoWriter final : public AnimationWriter {
 public:
  static constexpr int crf = 14;  // x264's constant quality: 0 lossless, 51 worst

  // Writes into `sink` (seeks back at close() to finish the MP4 header). Throws
  // std::runtime_error naming FFmpeg's error; a write error of the sink is left to the
  // sink to report.
  VideoWriter(Sink& sink, int width, int height, double fps);
  ~VideoWriter() override;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // One frame, RGB (8 bits per channel) of the size given above, shown for 1 / fps s.
  void add(const Image& frame) override;
  void close() override;

 private:
  struct Codec;  // FFmpeg's objects
  std::unique_ptr<Codec> codec_;
  int width_, height_;
  long frames_ = 0;
};

}  // namespace hg
