// translation.cpp: T(t), row by row as the slide prints it.
#include "math/translation.hpp"

namespace slide {

mat4 T(const vec3& t) {
  // clang-format off: the matrix as the slide prints it
  return from_rows({{
      {1, 0, 0, t.x},
      {0, 1, 0, t.y},
      {0, 0, 1, t.z},
      {0, 0, 0, 1},
  }});
  // clang-format on
}

}  // namespace slide
