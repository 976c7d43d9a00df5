// homogeneous.hpp: Homogén koordináták (homogeneous coordinates): points, directions and
// the homogeneous divide.
#pragma once

#include "math/matrix.hpp"  // vec3, mat3, mat4

namespace slide {

// (x, y, z) → (x, y, z, 1), a point; (x, y, z) → (x, y, z, 0), a direction
// ("w = 0: a point at infinity").
inline vec4 point(const vec3& p) { return vec4(p, 1.0); }
inline vec4 direction(const vec3& v) { return vec4(v, 0.0); }

// Homogén osztás (homogeneous divide): (x, y, z, w) → (x/w, y/w, z/w, 1).
// Throws std::domain_error when w = 0 (a point at infinity has no Cartesian form).
vec4 homogeneous_divide(const vec4& q);

// M applied to the point (p, 1), then divided by w; M applied to the direction (v, 0).
vec3 transform_point(const mat4& M, const vec3& p);
vec3 transform_direction(const mat4& M, const vec3& v);

}  // namespace slide
