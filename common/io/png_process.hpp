// png_process.hpp: a still's PNG, encoded in a process of its own.
//
// OpenImageIO's 260 libraries take about 0.3 s to load. In the lesson's own process the
// load holds glibc's loader lock, on which llvmpipe's shader compiler waits, so it can
// hardly overlap the drawing (docs/HEADLESS.md). A still, one PNG, is therefore encoded
// by homogen-png, a program beside the encoder module (encoders.hpp), started as soon as
// the outputs are checked: it loads OpenImageIO while the lesson makes its context and
// draws, then takes the picture over a socket and answers with the PNG's bytes, which the
// lesson writes through its own checked output, as the module's would be. An animation's
// many frames stay with the module, encoded on the lesson's threads.
#pragma once

#include "base/image.hpp"
#include "base/sink.hpp"

namespace hg {

// Starts homogen-png, once: a ResourceError naming it if it cannot be started.
void start_png_process();
bool png_process_started();

// The picture as a PNG into `sink`, by the process, once (the process then ends): a
// ResourceError naming the program and why if it failed (how it ended, the first line it
// printed), a std::runtime_error with the encoder's own reason if the picture could not be
// encoded.
void encode_png_in_process(const Image& image, Sink& sink);

}  // namespace hg
