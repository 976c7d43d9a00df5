// homogeneous.cpp: the homogeneous divide; points and directions transformed.
#include "math/homogeneous.hpp"

#include "math/internal.hpp"  // fail, number

#include <cmath>

namespace slide {

vec4 homogeneous_divide(const vec4& q) {
  if (q.w == 0.0 || !std::isfinite(q.w))
    fail("homogeneous_divide", "w = " + number(q.w) + " (a point at infinity)");
  return vec4(q.x / q.w, q.y / q.w, q.z / q.w, 1.0);  // slide: (x/w, y/w, z/w, 1)
}

vec3 transform_point(const mat4& M, const vec3& p) {
  return vec3(homogeneous_divide(M * point(p)));
}

vec3 transform_direction(const mat4& M, const vec3& v) { return vec3(M * direction(v)); }

}  // namespace slide
