// png.hpp: a picture as a PNG file, by OpenImageIO's PNG writer (in the encoder module).
#pragma once

#include "base/image.hpp"
#include "base/sink.hpp"

namespace hg {

// zlib level 6 with libpng's "up" filter on every row. Throws std::runtime_error with
// OpenImageIO's reason; a write error is the sink's to report.
void encode_png(const Image& image, Sink& sink);

}  // namespace hg
