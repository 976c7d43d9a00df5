// difference.hpp: comparing, entry by entry: the largest difference of two matrices,
// vectors or quaternions.
#pragma once

#include "math/matrix.hpp"      // vec3, mat3, mat4
#include "math/quaternion.hpp"  // Quat

namespace slide {

// max_ij |a_ij − b_ij|, entry by entry.
double max_abs_diff(const mat4& A, const mat4& B);
double max_abs_diff(const mat3& A, const mat3& B);
double max_abs_diff(const vec4& a, const vec4& b);
double max_abs_diff(const vec3& a, const vec3& b);
double max_abs_diff(const Quat& a, const Quat& b);

}  // namespace slide
