// The animated GIF: what a viewer composites from it (giflib decodes, the frames are laid
// over each other as the format says) stays within 24 levels of each frame given.
#include "io/gif.hpp"

#include "../support/frames.hpp"

#include <doctest/doctest.h>
#include <gif_lib.h>

#include <OpenImageIO/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using test_frames::frame, test_frames::share_off, test_frames::W, test_frames::H;

// Decodes `bytes` and returns what a viewer shows after each frame, with each frame's
// delay and box.
struct Shown {
  std::vector<std::vector<uint8_t>> frames;
  std::vector<int> delays;
  std::vector<int> widths;
  int loop_count = -1;
};

Shown shown_by_viewer(const std::vector<unsigned char>& bytes) {
  struct Reader {
    const std::vector<unsigned char>* bytes;
    size_t at = 0;
  } reader{&bytes};
  const InputFunc read = [](GifFileType* gif, GifByteType* out, int size) {
    auto* r = static_cast<Reader*>(gif->UserData);
    const size_t n = std::min(size_t(size), r->bytes->size() - r->at);
    std::memcpy(out, r->bytes->data() + r->at, n);
    r->at += n;
    return int(n);
  };
  int error = 0;
  GifFileType* gif = DGifOpen(&reader, read, &error);
  REQUIRE(gif);
  REQUIRE(DGifSlurp(gif) == GIF_OK);
  Shown shown;
  std::vector<uint8_t> canvas(W * H * 3, 0);
  for (int k = 0; k < gif->ImageCount; ++k) {
    const SavedImage& image = gif->SavedImages[k];
    GraphicsControlBlock control;
    REQUIRE(DGifSavedExtensionToGCB(gif, k, &control) == GIF_OK);
    CHECK(control.DisposalMode == DISPOSE_DO_NOT);
    const GifImageDesc& box = image.ImageDesc;
    const ColorMapObject* map = box.ColorMap ? box.ColorMap : gif->SColorMap;
    for (int y = 0; y < box.Height; ++y)
      for (int x = 0; x < box.Width; ++x) {
        const int index = image.RasterBits[y * box.Width + x];
        if (index == control.TransparentColor) continue;
        uint8_t* p = &canvas[3 * ((box.Top + y) * W + box.Left + x)];
        p[0] = map->Colors[index].Red, p[1] = map->Colors[index].Green,
        p[2] = map->Colors[index].Blue;
      }
    shown.frames.push_back(canvas);
    shown.delays.push_back(control.DelayTime);
    shown.widths.push_back(box.Width);
    for (int e = 0; e + 1 < image.ExtensionBlockCount; ++e)
      if (image.ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE &&
          image.ExtensionBlocks[e].ByteCount == 11 &&
          std::memcmp(image.ExtensionBlocks[e].Bytes, "NETSCAPE2.0", 11) == 0)
        shown.loop_count =
            image.ExtensionBlocks[e + 1].Bytes[1] | image.ExtensionBlocks[e + 1].Bytes[2] << 8;
  }
  DGifCloseFile(gif, &error);
  return shown;
}

std::vector<unsigned char> gif_of(const std::vector<int>& steps, double fps) {
  std::vector<unsigned char> bytes;
  test_frames::MemorySink sink(bytes);
  hg::GifWriter gif(sink, W, H, fps);
  for (int k : steps) gif.add(frame(k));
  gif.close();
  return bytes;
}

}  // namespace

TEST_CASE("gif: every frame a viewer shows is within 24 levels of the frame given") {
  const std::vector<int> steps = {0, 1, 2, 3, 5, 8, 8, 13, 21, 34};
  const Shown shown = shown_by_viewer(gif_of(steps, 30));
  REQUIRE(shown.frames.size() == steps.size());
  for (size_t k = 0; k < steps.size(); ++k) {
    INFO("frame " << k);
    CHECK(share_off(shown.frames[k], frame(steps[k])) <= 0.0005);  // 99.95% within 24
  }
  CHECK(shown.loop_count == 0);  // forever
}

TEST_CASE("gif: a frame stores only what changed") {
  const Shown shown = shown_by_viewer(gif_of({0, 1, 1}, 30));
  CHECK(shown.widths[0] == W);
  CHECK(shown.widths[1] < 40);  // the square's two edges, not the picture
  CHECK(shown.widths[2] == 1);  // nothing changed: one transparent pixel
}

TEST_CASE("gif: delays keep the animation's length at any rate") {
  // Frame k starts at round(100 k / fps) cs: 30 fps alternates 3, 3, 4 (wait 3, 4, 3).
  int total = 0;
  for (int k = 0; k < 30; ++k) total += hg::gif_delay_cs(k, 30);
  CHECK(total == 100);
  CHECK(hg::gif_delay_cs(0, 30) == 3);
  CHECK(hg::gif_delay_cs(1, 30) == 4);
  CHECK(hg::gif_delay_cs(0, 25) == 4);
  CHECK(hg::gif_delay_cs(7, 25) == 4);
  const Shown shown = shown_by_viewer(gif_of({0, 1, 2}, 30));
  CHECK(shown.delays == std::vector<int>{3, 4, 3});
}

TEST_CASE("gif: the same frames give the same bytes") {
  CHECK(gif_of({0, 4, 9}, 30) == gif_of({0, 4, 9}, 30));
}
