// shaders.hpp: the GLSL of shaders/, built into the executable (cmake/embed_shaders.cmake),
// so a lesson finds its shaders from any directory and after `cmake --install`.
#pragma once

#include <string_view>
#include <vector>

namespace hg {

struct EmbeddedShader {
  std::string_view name;    // the file name in shaders/, e.g. "lit.vert"
  std::string_view source;  // its text
};

const std::vector<EmbeddedShader>& embedded_shaders();

}  // namespace hg
