// gif.cpp: an animated GIF: libimagequant palettes, giflib, only changed pixels stored.
#include "io/gif.hpp"

#include <gif_lib.h>
#include <libimagequant.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hg {

int gif_delay_cs(int k, double fps) {
  return int(std::lround(100.0 * (k + 1) / fps) - std::lround(100.0 * k / fps));
}

namespace {

[[noreturn]] void gif_failed(const char* step, int error) {
  const char* what = GifErrorString(error);
  throw std::runtime_error(std::string("GIF ") + step + ": " + (what ? what : "giflib error"));
}

const char* liq_name(liq_error error) {
  switch (error) {
    case LIQ_QUALITY_TOO_LOW: return "quality too low";
    case LIQ_VALUE_OUT_OF_RANGE: return "value out of range";
    case LIQ_OUT_OF_MEMORY: return "out of memory";
    case LIQ_ABORTED: return "aborted";
    case LIQ_BITMAP_NOT_AVAILABLE: return "bitmap not available";
    case LIQ_BUFFER_TOO_SMALL: return "buffer too small";
    case LIQ_INVALID_POINTER: return "invalid pointer";
    case LIQ_UNSUPPORTED: return "unsupported";
    default: return "error";
  }
}

// libimagequant's objects, freed however the frame ends.
struct Quantized {
  liq_attr* attr = liq_attr_create();
  liq_image* image = nullptr;
  liq_result* result = nullptr;
  ~Quantized() {
    if (result) liq_result_destroy(result);
    if (image) liq_image_destroy(image);
    liq_attr_destroy(attr);
  }
};

// The box around the pixels to store: all of them for the first frame, else those more
// than keep_tolerance off what is shown. Empty (w = 0) when nothing changed.
struct Box {
  int x = 0, y = 0, w = 0, h = 0;
};

}  // namespace

struct GifWriter::Gif {
  GifFileType* file = nullptr;
  ~Gif() {
    if (file) EGifCloseFile(file, nullptr);
  }
};

GifWriter::GifWriter(Sink& sink, int width, int height, double fps)
    : gif_(std::make_unique<Gif>()), width_(width), height_(height), fps_(fps) {
  const OutputFunc write = [](GifFileType* gif, const GifByteType* data, int size) {
    auto* out = static_cast<Sink*>(gif->UserData);
    return int(out->write(data, size_t(size)));
  };
  int error = 0;
  gif_->file = EGifOpen(&sink, write, &error);
  if (!gif_->file) gif_failed("open", error);
  EGifSetGifVersion(gif_->file, true);  // GIF89a: delays, transparency, looping
  if (EGifPutScreenDesc(gif_->file, width, height, 8, 0, nullptr) == GIF_ERROR)
    gif_failed("screen", gif_->file->Error);
  // NETSCAPE2.0 with a loop count of 0: loop forever, as on a slide.
  const GifByteType loop[3] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif_->file, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif_->file, 11, "NETSCAPE2.0") == GIF_ERROR ||
      EGifPutExtensionBlock(gif_->file, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif_->file) == GIF_ERROR)
    gif_failed("loop", gif_->file->Error);
}

GifWriter::~GifWriter() = default;

void GifWriter::add(const Image& frame) {
  if (frame.width != width_ || frame.height != height_)
    throw std::logic_error("GIF: a frame of another size");
  const size_t pixels = size_t(width_) * size_t(height_);
  const std::vector<uint8_t>& rgb = frame.pixels;

  // Which pixels to store.
  const bool first = shown_.empty();
  std::vector<bool> store(pixels, first);
  Box box;
  if (first) {
    box = {0, 0, width_, height_};
  } else {
    int x0 = width_, y0 = height_, x1 = -1, y1 = -1;
    for (int y = 0; y < height_; ++y)
      for (int x = 0; x < width_; ++x) {
        const size_t i = size_t(y) * size_t(width_) + size_t(x);
        for (int c = 0; c < 3; ++c)
          if (std::abs(int(rgb[3 * i + c]) - int(shown_[3 * i + c])) > keep_tolerance) {
            store[i] = true;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y),
            y1 = std::max(y1, y);
            break;
          }
      }
    if (x1 >= 0) box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }
  const bool unchanged = box.w == 0;
  if (unchanged) box = {0, 0, 1, 1};  // a frame must hold a pixel: one transparent

  // The box as RGBA for libimagequant; a pixel kept is transparent.
  std::vector<uint8_t> rgba(size_t(box.w) * size_t(box.h) * 4, 0);
  for (int y = 0; y < box.h; ++y)
    for (int x = 0; x < box.w; ++x) {
      const size_t i = size_t(box.y + y) * size_t(width_) + size_t(box.x + x);
      if (!store[i]) continue;
      uint8_t* out = &rgba[4 * (size_t(y) * size_t(box.w) + size_t(x))];
      out[0] = rgb[3 * i], out[1] = rgb[3 * i + 1], out[2] = rgb[3 * i + 2], out[3] = 255;
    }
  Quantized q;
  liq_set_max_colors(q.attr, 256);
  liq_set_speed(q.attr, 8);
  q.image = liq_image_create_rgba(q.attr, rgba.data(), box.w, box.h, 0);
  if (!q.image) throw std::runtime_error("GIF quantisation: libimagequant refused the frame");
  if (const liq_error e = liq_image_quantize(q.image, q.attr, &q.result); e != LIQ_OK)
    throw std::runtime_error(std::string("GIF quantisation: ") + liq_name(e));
  liq_set_dithering_level(q.result, 0.0f);
  std::vector<uint8_t> indices(size_t(box.w) * size_t(box.h));
  if (const liq_error e =
          liq_write_remapped_image(q.result, q.image, indices.data(), indices.size());
      e != LIQ_OK)
    throw std::runtime_error(std::string("GIF quantisation: ") + liq_name(e));
  const liq_palette* palette = liq_get_palette(q.result);

  // The palette, padded to 256 (GIF palettes are powers of two); the transparent entry.
  GifColorType colours[256] = {};
  int transparent = NO_TRANSPARENT_COLOR;
  for (unsigned k = 0; k < palette->count; ++k) {
    colours[k] = {palette->entries[k].r, palette->entries[k].g, palette->entries[k].b};
    if (palette->entries[k].a < 128) transparent = int(k);
  }
  // What the viewer shows from now on.
  if (first) shown_.assign(pixels * 3, 0);
  for (int y = 0; y < box.h; ++y)
    for (int x = 0; x < box.w; ++x) {
      const int k = indices[size_t(y) * size_t(box.w) + size_t(x)];
      if (k == transparent) continue;
      uint8_t* s = &shown_[3 * (size_t(box.y + y) * size_t(width_) + size_t(box.x + x))];
      s[0] = colours[k].Red, s[1] = colours[k].Green, s[2] = colours[k].Blue;
    }

  GraphicsControlBlock control{};
  control.DisposalMode = DISPOSE_DO_NOT;  // the frame before stays under this one
  control.DelayTime = gif_delay_cs(frames_, fps_);
  control.TransparentColor = transparent;
  GifByteType extension[4];
  EGifGCBToExtension(&control, extension);
  ColorMapObject* map = GifMakeMapObject(256, colours);
  if (!map) throw std::runtime_error("GIF palette: out of memory");
  const bool written =
      EGifPutExtension(gif_->file, GRAPHICS_EXT_FUNC_CODE, 4, extension) != GIF_ERROR &&
      EGifPutImageDesc(gif_->file, box.x, box.y, box.w, box.h, false, map) != GIF_ERROR;
  GifFreeMapObject(map);
  if (!written) gif_failed("frame", gif_->file->Error);
  for (int y = 0; y < box.h; ++y)
    if (EGifPutLine(gif_->file, &indices[size_t(y) * size_t(box.w)], box.w) == GIF_ERROR)
      gif_failed("frame", gif_->file->Error);
  ++frames_;
}

void GifWriter::close() {
  int error = 0;
  GifFileType* file = gif_->file;
  gif_->file = nullptr;
  if (EGifCloseFile(file, &error) == GIF_ERROR) gif_failed("close", error);
}

}  // namespace hg
