// The module homogen-encoders.so (encoders.hpp): its one entry point gives the encoders.
#include "io/encoders.hpp"
#include "io/gif.hpp"
#include "io/png.hpp"
#include "io/video.hpp"

#include <stdexcept>
#include <string>

namespace hg {

namespace {

class ModuleEncoders final : public Encoders {
 public:
  void write_png(const Image& image, Sink& sink) const override { encode_png(image, sink); }
  std::unique_ptr<AnimationWriter> animation(std::string_view format, Sink& sink, int width,
                                             int height, double fps) const override {
    if (format == "gif") return std::make_unique<GifWriter>(sink, width, height, fps);
    if (format == "mp4") return std::make_unique<VideoWriter>(sink, width, height, fps);
    throw std::logic_error("no animation format " + std::string(format));
  }
};

}  // namespace

}  // namespace hg

extern "C" __attribute__((visibility("default"))) const hg::Encoders* homogen_encoders() {
  static const hg::ModuleEncoders encoders;
  return &encoders;
}
