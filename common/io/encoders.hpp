// encoders.hpp: the PNG, GIF and MP4 encoders, in a module of their own.
//
// The encoders need OpenImageIO (PNG) and FFmpeg (MP4), whose shared libraries pull in
// about 260 more: loaded with the program, they took most of a lesson's start-up, also
// for --help. So they live in homogen-encoders.so, which the lesson opens with dlopen on
// a thread of its own once its context and render target are made (preload_encoders),
// while the first frame is drawn; the first encode waits for it. Earlier, the context's
// own dlopens would wait for it (glibc's loader lock; docs/HEADLESS.md).
//
// The module lies at ../lib/homogen/homogen-encoders.so from the program's own folder:
// in the build tree as where it is installed, so a lesson moved with its module runs.
// A still's one PNG is encoded by homogen-png beside it instead (png_process.hpp).
#pragma once

#include "base/image.hpp"
#include "base/sink.hpp"

#include <filesystem>
#include <memory>
#include <string_view>

namespace hg {

// An animation written a frame at a time, in order: a GIF (gif.hpp) or an MP4 (video.hpp).
// Errors are std::runtime_error naming the encoder's own reason; a write error is the
// sink's to report.
class AnimationWriter {
 public:
  virtual ~AnimationWriter() = default;
  virtual void add(const Image& frame) = 0;  // of the size the writer was made for
  virtual void close() = 0;
};

class Encoders {
 public:
  // A PNG file (png.hpp); an animation "gif" or "mp4", of frames width × height.
  virtual void write_png(const Image& image, Sink& sink) const = 0;
  virtual std::unique_ptr<AnimationWriter> animation(std::string_view format, Sink& sink,
                                                     int width, int height,
                                                     double fps) const = 0;

 protected:
  ~Encoders() = default;
};

// The file NAME of the encoders' folder, ../lib/homogen/ from the program's own.
std::filesystem::path encoder_file(std::string_view name);

// Starts loading the module on a thread of its own; later calls do nothing.
void preload_encoders();
// The module's encoders, once loaded (loading it now if nothing started it): a
// ResourceError naming the module and why, if it cannot be.
const Encoders& encoders();

}  // namespace hg
