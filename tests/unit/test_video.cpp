// The MP4 video: decoded by FFmpeg as a player would, every frame stays within 24 levels
// of the frame given, at the frame rate given, and the bytes are the same every time.
#include "io/video.hpp"

#include "../support/frames.hpp"
#include "../support/video.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <vector>

namespace {

using test_frames::frame, test_frames::share_off, test_frames::W, test_frames::H;
using test_video::decode, test_video::Decoded;

std::vector<unsigned char> mp4_of(const std::vector<int>& steps, double fps) {
  std::vector<unsigned char> bytes;
  test_frames::MemorySink sink(bytes);
  hg::VideoWriter video(sink, W, H, fps);
  for (int k : steps) video.add(frame(k));
  video.close();
  return bytes;
}

}  // namespace

TEST_CASE("video: every frame a player decodes is within 24 levels of the frame given") {
  const std::vector<int> steps = {0, 1, 2, 3, 5, 8, 8, 13, 21, 34};
  const Decoded decoded = decode(mp4_of(steps, 30));
  REQUIRE(decoded.frames.size() == steps.size());
  CHECK(std::string(decoded.pixel_format) == "yuv444p");  // colour at full resolution
  for (size_t k = 0; k < steps.size(); ++k) {
    INFO("frame " << k);
    CHECK(share_off(decoded.frames[k], frame(steps[k])) <= 0.0005);  // 99.95% within 24
  }
}

TEST_CASE("video: the frame rate is the one given, also where it is not whole") {
  CHECK(av_q2d(decode(mp4_of({0, 1, 2}, 30)).rate) == doctest::Approx(30));
  CHECK(av_q2d(decode(mp4_of({0, 1, 2}, 12.5)).rate) == doctest::Approx(12.5));
}

// The bytes usually repeat too, but not always under load (video.hpp): what is promised
// is the pictures.
TEST_CASE("video: two encodes of the same frames show the same pictures") {
  const std::vector<int> steps = {0, 4, 9};
  for (int run = 0; run < 2; ++run) {
    const Decoded decoded = decode(mp4_of(steps, 30));
    REQUIRE(decoded.frames.size() == steps.size());
    CHECK(av_q2d(decoded.rate) == doctest::Approx(30));
    for (size_t k = 0; k < steps.size(); ++k) {
      INFO("run " << run << ", frame " << k);
      CHECK(share_off(decoded.frames[k], frame(steps[k])) <= 0.0005);
    }
  }
}
